#pragma once
// ParallelOptions: how many worker threads a planner may use, and when the
// lock-aware parallel engine runs (docs/threading.md tells the whole model).
// Part of PlannerConfig (planner_config.h), which checks the values.

#include "mrmha/engine/vocabulary.h"

namespace mrmha {

struct ParallelOptions {
  /// Worker threads, 1..256. 1 is the serial planner, bit for bit.
  unsigned threads = 1;
  /// Auto: threads > 1 runs the parallel engine only on graphs with costly
  /// edges (a plain grid stays serial: its locks cost more than a core gains).
  ParallelMode mode = ParallelMode::Auto;
  /// Check the candidate edges of one expansion concurrently when the graph
  /// offers candidates (Graph::candidate_count() > 0) and threads > 1.
  bool edge_parallel = true;
  /// Most expansions in progress at once, 1..threads; 0: threads. 1 keeps the
  /// expansions one at a time, in the serial search's order, their candidate
  /// edges checked on all threads (edge_parallel): for graphs whose every
  /// expansion has many costly candidates (the full-body tracking graph).
  unsigned expansions_in_flight = 0;
};

}  // namespace mrmha
