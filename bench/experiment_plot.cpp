#include "experiment_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrmha/world/input_text.h"

namespace mrmha::bench {

std::optional<ThesisValues> thesis_values(const std::string& scene, const std::string& planner,
                                          const std::string& goal) {
  if (scene != "industrial") return std::nullopt;
  // Thesis Table 2.1 (total time, success rate) and Table 2.2 (planning and tracking times), 220 starts.
  if (planner == "mrmha" && goal == "goal1") return ThesisValues{63.4, 27.33, 67.22, 94.55};
  if (planner == "mrmha" && goal == "goal2") return ThesisValues{51.1, 25.7, 48.91, 74.61};
  if (planner == "wastar" && goal == "goal1") return ThesisValues{4.1, 7.87, 3.03, 10.91};
  if (planner == "wastar" && goal == "goal2") return ThesisValues{0.0, std::nullopt, std::nullopt, std::nullopt};
  return std::nullopt;
}

namespace {

constexpr double kWidth = 1000.0;
constexpr double kLabelRight = 150.0;  // row labels end here
constexpr double kSuccessLeft = 165.0;
constexpr double kSuccessWidth = 200.0;  // 100 %
constexpr double kTimeLeft = 470.0;
constexpr double kTimeRight = 975.0;
constexpr double kTop = 78.0;
constexpr double kSubRow = 22.0;
constexpr double kGroupGap = 16.0;
constexpr double kFloor = 1e-3;  // seconds: shorter times are drawn at the axis' left end

struct Phase {
  const char* name;
  const char* colour;
};
constexpr Phase kPhases[] = {{"planning", "#1f77b4"}, {"tracking", "#ff7f0e"}, {"total", "#2ca02c"}};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string planner_name(const std::string& p) {
  if (p == "mrmha") return "MR-MHA*";
  if (p == "mrmha_sod") return "MR-MHA* SoD";
  if (p == "wastar") return "wA*";
  if (p == "astar") return "A*";
  return p;
}

/// The p-quantile (p in [0, 1]) of sorted values, linear between order statistics.
double quantile(const std::vector<double>& sorted, double p) {
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::string text(double x, double y, const std::string& s, const char* anchor = "start", int size = 12,
                 const char* fill = "#222") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + std::to_string(size) + "\" text-anchor=\"" +
         anchor + "\" fill=\"" + fill + "\">" + world::markup_text(s) + "</text>\n";
}

std::string line(double x1, double y1, double x2, double y2, const char* stroke, double width = 1.0,
                 const char* extra = "") {
  return "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) + "\" stroke=\"" +
         stroke + "\" stroke-width=\"" + num(width) + "\"" + extra + "/>\n";
}

std::string diamond(double x, double y, double r) {
  return "<path d=\"M" + num(x) + " " + num(y - r) + " L" + num(x + r) + " " + num(y) + " L" + num(x) + " " +
         num(y + r) + " L" + num(x - r) + " " + num(y) + " Z\" fill=\"#000\"/>\n";
}

void check(const std::vector<double>& v, const char* what) {
  for (const double t : v) {
    if (!std::isfinite(t) || t < 0.0)
      throw std::invalid_argument(std::string("experiment plot: a ") + what + " time is not finite and >= 0");
  }
}

}  // namespace

std::string render_experiment_svg(const std::vector<PlotRow>& rows, const PlotOptions& options) {
  if (rows.empty()) throw std::invalid_argument("experiment plot: no rows");
  double hi = 1.0;  // seconds: the axis' right end covers every time and thesis value
  for (const PlotRow& r : rows) {
    if (r.solved > r.runs) throw std::invalid_argument("experiment plot: more solved runs than runs");
    check(r.planning, "planning");
    check(r.tracking, "tracking");
    check(r.total, "total");
    for (const auto* v : {&r.planning, &r.tracking, &r.total})
      for (const double t : *v) hi = std::max(hi, t);
    if (r.thesis) {
      for (const auto& t : {r.thesis->planning_mean, r.thesis->tracking_mean, r.thesis->total_mean})
        if (t) hi = std::max(hi, *t);
    }
  }
  const double lo_decade = std::log10(kFloor);
  const double hi_decade = std::ceil(std::log10(hi) - 1e-9);
  auto tx = [&](double t) {
    const double d = std::log10(std::max(t, kFloor));
    return kTimeLeft + (d - lo_decade) / (hi_decade - lo_decade) * (kTimeRight - kTimeLeft);
  };
  const std::size_t phases = options.track ? 3 : 1;
  const double group_h = static_cast<double>(phases) * kSubRow;
  const double plot_h = static_cast<double>(rows.size()) * (group_h + kGroupGap);
  const double height = kTop + plot_h + 70.0;

  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(height) +
                  "\" viewBox=\"0 0 " + num(kWidth) + " " + num(height) + "\" font-family=\"sans-serif\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  s += text(12, 22, options.title, "start", 15);
  s += text(12, 40, options.subtitle, "start", 11, "#555");
  s += text(kSuccessLeft, kTop - 14, "success (% of all runs)", "start", 12);
  s += text(kTimeLeft, kTop - 14,
            options.track ? "time per solved run (s, log scale): planning, tracking, total"
                          : "planning time per solved "
                            "run (s, log scale)",
            "start", 12);
  // Grids: success every 25 %, time every decade.
  const double y0 = kTop - 6;
  const double y1 = kTop + plot_h - kGroupGap + 6;
  for (int p = 0; p <= 100; p += 25) {
    const double x = kSuccessLeft + kSuccessWidth * p / 100.0;
    s += line(x, y0, x, y1, "#ddd");
    s += text(x, y1 + 14, std::to_string(p), "middle", 10, "#555");
  }
  for (double d = lo_decade; d <= hi_decade + 1e-9; d += 1.0) {
    const double x = tx(std::pow(10.0, d));
    s += line(x, y0, x, y1, "#ddd");
    char b[16];
    std::snprintf(b, sizeof b, "%g", std::pow(10.0, d));
    s += text(x, y1 + 14, d == lo_decade ? std::string("<=") + b : std::string(b), "middle", 10, "#555");
  }

  double y = kTop;
  for (const PlotRow& r : rows) {
    const double mid = y + group_h / 2.0;
    s += text(kLabelRight, mid - 2, planner_name(r.planner) + " " + r.goal, "end", 12);
    s += text(kLabelRight, mid + 12, std::to_string(r.solved) + "/" + std::to_string(r.runs), "end", 10, "#555");
    const double rate = r.runs == 0 ? 0.0 : 100.0 * static_cast<double>(r.solved) / static_cast<double>(r.runs);
    s += "<rect x=\"" + num(kSuccessLeft) + "\" y=\"" + num(mid - 8) + "\" width=\"" +
         num(kSuccessWidth * rate / 100.0) + "\" height=\"16\" fill=\"#4c72b0\"/>\n";
    s += text(kSuccessLeft + kSuccessWidth + 8, mid + 4, num(rate) + " %", "start", 10);
    if (r.thesis) s += diamond(kSuccessLeft + kSuccessWidth * r.thesis->success_percent / 100.0, mid, 6);

    for (std::size_t p = 0; p < phases; ++p) {
      const std::vector<double>& v = p == 0 ? r.planning : (p == 1 ? r.tracking : r.total);
      const double cy = y + kSubRow * (static_cast<double>(p) + 0.5);
      const char* colour = kPhases[p].colour;
      if (options.track) s += text(kTimeLeft - 6, cy + 3, kPhases[p].name, "end", 9, "#555");
      if (!v.empty()) {
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        const double q1 = quantile(sorted, 0.25);
        const double med = quantile(sorted, 0.5);
        const double q3 = quantile(sorted, 0.75);
        s += line(tx(sorted.front()), cy, tx(sorted.back()), cy, colour, 1.0);
        s += "<rect x=\"" + num(tx(q1)) + "\" y=\"" + num(cy - 7) + "\" width=\"" +
             num(std::max(1.0, tx(q3) - tx(q1))) + "\" height=\"14\" fill=\"" + colour +
             "\" fill-opacity=\"0.35\" stroke=\"" + colour + "\"/>\n";
        for (const double t : v) {
          s += "<circle cx=\"" + num(tx(t)) + "\" cy=\"" + num(cy) + "\" r=\"1.6\" fill=\"" + colour +
               "\" fill-opacity=\"0.5\"/>\n";
        }
        s += line(tx(med), cy - 8, tx(med), cy + 8, "#000", 2.0);
        double mean = 0.0;
        for (const double t : v) mean += t;
        mean /= static_cast<double>(v.size());
        s += "<circle cx=\"" + num(tx(mean)) + "\" cy=\"" + num(cy) + "\" r=\"4\" fill=\"none\" stroke=\"#000\"/>\n";
      } else {
        s += text(kTimeLeft + 4, cy + 4, "no solved run", "start", 10, "#888");
      }
      if (r.thesis) {
        const std::optional<double>& t =
            p == 0 ? r.thesis->planning_mean : (p == 1 ? r.thesis->tracking_mean : r.thesis->total_mean);
        if (t && (options.track || p == 0)) s += diamond(tx(*t), cy, 5);
      }
    }
    y += group_h + kGroupGap;
  }

  // Legend.
  const double ly = height - 22;
  double lx = 12;
  for (std::size_t p = 0; p < phases; ++p) {
    s += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly - 9) + "\" width=\"14\" height=\"10\" fill=\"" +
         kPhases[p].colour + "\" fill-opacity=\"0.35\" stroke=\"" + kPhases[p].colour + "\"/>\n";
    s += text(lx + 18, ly, kPhases[p].name, "start", 11);
    lx += 90;
  }
  s += text(lx, ly, "box: quartiles; bar: median; ring: mean; whiskers: min to max; dots: runs", "start", 11);
  s += diamond(lx + 440, ly - 4, 5);
  s += text(lx + 450, ly, "thesis (Tables 2.1, 2.2: success, mean times)", "start", 11);
  s += "</svg>\n";
  return s;
}

}  // namespace mrmha::bench
