#pragma once
// The seeded-starts harness of the experiment programs (bench_footsteps,
// bench_industrial), after OMPL's tools/benchmark/Benchmark.h: a list of
// trials (one PlannerConfig on one problem, with its budgets) times the same
// seeded starts (starts.h). Experiment::run() plans every trial from every
// start through the program's callback, one plan after another, in the order
// asked for, keeps the program's record of each run and reports progress on
// stderr. The program then summarises the records, with Table (text and
// Markdown) and CsvFile below and JsonWriter (json_writer.h).
//
// Record: the program's per-run measurements; it needs `bool solved() const`.
// Not thread-safe (one experiment, one thread).

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/starts.h"
#include "mrmha/engine/planner_config.h"

namespace mrmha::cli {

/// What every experiment records of one plan, from a planner façade's report
/// (footstep::PlanReport, multirep::MultiPlanReport: record_plan()). A program's
/// Record derives from it and adds its own measurements.
struct PlanRecord {
  std::string status;  // the report's status word: "solved", "timeout", ...
  std::string message;
  double cost = std::nan("");  // NaN unless solved
  double bound = std::nan("");
  std::uint64_t expansions = 0;
  std::uint64_t generated = 0;
  double plan_seconds = 0.0;   // the search
  double field_seconds = 0.0;  // building the goal's fields (the first plan to a goal only)
  bool solved_plan = false;
  [[nodiscard]] bool solved() const { return solved_plan; }
};

/// Fills `rec` from a façade's report (to_string(report.status) found by ADL).
template <class Report>
void record_plan(PlanRecord& rec, const Report& r, bool solved) {
  rec.status = to_string(r.status);
  rec.message = r.message;
  rec.solved_plan = solved;
  if (solved) rec.cost = r.cost;
  rec.bound = r.bound;
  rec.expansions = r.search.expansions;
  rec.generated = r.search.generated;
  rec.plan_seconds = r.plan_seconds;
  rec.field_seconds = r.field_seconds;
}

/// One planner configuration on one problem: a run per start.
template <class Record>
struct Trial {
  std::string name;     // the configuration's name in tables ("wastar", "on_demand")
  std::string problem;  // the goal
  PlannerConfig search;
  Budget budget;
  std::vector<Record> runs;  // one per start, in start order

  [[nodiscard]] std::size_t solved() const {
    std::size_t n = 0;
    for (const Record& r : runs) n += r.solved() ? 1U : 0U;
    return n;
  }
};

enum class RunOrder {
  TrialByTrial,  // every start of the first trial, then the next trial
  StartByStart,  // every trial from the first start, then the next start
};

/// "1:05:03", "4:07", "12s".
[[nodiscard]] std::string duration_text(double seconds);

/// Progress on stderr: a bar redrawn in place on a terminal, else a line each tenth of the plans (and at the end).
class Progress {
 public:
  Progress(std::string program, std::size_t total);
  /// One more plan done; `status` says what ("on_demand T2 12/20 solved").
  void step(const std::string& status);

 private:
  std::string program_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t reported_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
};

template <class Record>
class Experiment {
 public:
  using Plan = std::function<Record(const Trial<Record>& trial, const Start& start)>;
  /// `label` names a trial in the progress line.
  using Label = std::function<std::string(const Trial<Record>& trial)>;

  Experiment(std::string program, std::vector<Start> starts)
      : program_(std::move(program)), starts_(std::move(starts)) {}

  void add(Trial<Record> trial) { trials_.push_back(std::move(trial)); }

  /// Plans every trial from every start; returns the wall seconds of all plans.
  double run(RunOrder order, const Plan& plan, const Label& label) {
    Progress progress(program_, starts_.size() * trials_.size());
    const auto one = [&](Trial<Record>& t, const Start& s) {
      t.runs.push_back(plan(t, s));
      progress.step(label(t) + " " + std::to_string(t.solved()) + "/" + std::to_string(t.runs.size()) + " solved");
    };
    const auto t0 = std::chrono::steady_clock::now();
    if (order == RunOrder::TrialByTrial) {
      for (Trial<Record>& t : trials_)
        for (const Start& s : starts_) one(t, s);
    } else {
      for (const Start& s : starts_)
        for (Trial<Record>& t : trials_) one(t, s);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  [[nodiscard]] const std::vector<Start>& starts() const noexcept { return starts_; }
  [[nodiscard]] std::vector<Trial<Record>>& trials() noexcept { return trials_; }
  [[nodiscard]] const std::vector<Trial<Record>>& trials() const noexcept { return trials_; }

 private:
  std::string program_;
  std::vector<Start> starts_;
  std::vector<Trial<Record>> trials_;
};

/// A summary table, written as aligned text or as Markdown.
class Table {
 public:
  struct Column {
    Column(std::string header_, int width_, bool left_ = false, int gap_ = 1, std::string markdown_ = "")
        : header(std::move(header_)), width(width_), left(left_), gap(gap_), markdown(std::move(markdown_)) {}
    std::string header;    // text header; "" with width 0: not in the text table
    int width = 0;         // text: padded to this width (0: not padded)
    bool left = false;     // text: left-aligned
    int gap = 1;           // text: spaces before the column (none before the first)
    std::string markdown;  // Markdown header; "": not in the Markdown table
  };
  explicit Table(std::vector<Column> columns) : columns_(std::move(columns)) {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void write_text(std::ostream& os) const;
  void write_markdown(std::ostream& os) const;

 private:
  [[nodiscard]] bool in_text(const Column& c) const { return !c.header.empty() || c.width > 0; }
  void text_line(std::ostream& os, const std::vector<std::string>& cells) const;

  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// A CSV file: a header line, then rows of fields (text quoted when it holds a
/// comma, a quote or a line break; numbers in printf formats, NaN as nan).
/// Written all or nothing by commit() (OutputStream: a temporary file renamed
/// into place; a failure throws std::runtime_error with the reason).
class CsvFile {
 public:
  /// Starts the file with the header line (nothing is written before commit()).
  CsvFile(const std::string& path, const std::string& header);
  /// Writes the file; throws std::runtime_error "PATH: cannot write: REASON".
  void commit() { out_.commit(); }
  CsvFile& text(const std::string& s);
  CsvFile& number(double v);   // %.6f
  CsvFile& general(double v);  // %g
  CsvFile& integer(std::uint64_t n);
  void end_row();

 private:
  void separator();
  OutputStream out_;
  bool first_ = true;
};

}  // namespace mrmha::cli
