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
};

}  // namespace mrmha
