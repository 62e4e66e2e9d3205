// bench_industrial's plot (bench/experiment_plot.h): what it draws per row and what it refuses.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "experiment_plot.h"

namespace mrmha::bench {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

TEST(ExperimentPlot, ThesisValuesOnlyForTheIndustrialScene) {
  const auto mr1 = thesis_values("industrial", "mrmha", "goal1");
  ASSERT_TRUE(mr1.has_value());
  EXPECT_DOUBLE_EQ(mr1->success_percent, 63.4);
  EXPECT_DOUBLE_EQ(*mr1->total_mean, 94.55);
  EXPECT_DOUBLE_EQ(*mr1->planning_mean + *mr1->tracking_mean, 94.55);  // Table 2.2 sums to Table 2.1
  const auto wa2 = thesis_values("industrial", "wastar", "goal2");
  ASSERT_TRUE(wa2.has_value());
  EXPECT_EQ(wa2->success_percent, 0.0);
  EXPECT_FALSE(wa2->total_mean.has_value());  // no run solved: no time
  EXPECT_FALSE(thesis_values("stairs", "mrmha", "goal1").has_value());
  EXPECT_FALSE(thesis_values("industrial", "astar", "goal1").has_value());
}

TEST(ExperimentPlot, DrawsEveryRunAndTheThesisMarks) {
  PlotRow a;
  a.planner = "mrmha";
  a.goal = "goal1";
  a.runs = 4;
  a.solved = 3;
  a.planning = {0.0, 0.5, 2.0};  // 0 s: drawn at the axis' left end
  a.tracking = {1.0, 3.0, 9.0};
  a.total = {1.0, 3.5, 11.0};
  a.thesis = thesis_values("industrial", "mrmha", "goal1");
  PlotRow b = a;
  b.planner = "wastar";
  b.solved = 0;
  b.planning.clear();
  b.tracking.clear();
  b.total.clear();
  b.thesis = thesis_values("industrial", "wastar", "goal2");
  PlotOptions o;
  o.track = true;
  o.title = "t";
  const std::string svg = render_experiment_svg({a, b}, o);
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_NE(svg.find("MR-MHA* goal1"), std::string::npos);
  EXPECT_NE(svg.find("75.0 %"), std::string::npos);
  EXPECT_NE(svg.find("0.0 %"), std::string::npos);
  EXPECT_EQ(count(svg, "r=\"1.6\""), 9U);                      // a dot per run and phase
  EXPECT_EQ(count(svg, "fill=\"none\" stroke=\"#000\""), 3U);  // a mean ring per phase with runs
  EXPECT_EQ(count(svg, "no solved run"), 3U);                  // wA*'s three phases
  // Diamonds: row a's success and three means, row b's success (no times in the thesis), the legend's.
  EXPECT_EQ(count(svg, "fill=\"#000\"/>"), 6U);
  // Without --track only the planning row.
  o.track = false;
  const std::string plan_only = render_experiment_svg({a}, o);
  EXPECT_EQ(count(plan_only, "r=\"1.6\""), 3U);
}

TEST(ExperimentPlot, RefusesWhatItCannotDraw) {
  PlotRow a;
  a.planner = "mrmha";
  a.goal = "goal1";
  a.runs = 1;
  a.solved = 2;
  EXPECT_THROW((void)render_experiment_svg({a}, {}), std::invalid_argument);
  a.solved = 1;
  a.planning = {std::nan("")};
  try {
    (void)render_experiment_svg({a}, {});
    FAIL() << "a NaN time was drawn";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "experiment plot: a planning time is not finite and >= 0");
  }
  EXPECT_THROW((void)render_experiment_svg({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::bench
