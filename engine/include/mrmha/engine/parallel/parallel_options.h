#pragma once
// Knobs of the parallel planners (docs/threading.md tells the whole model).

#include <cstdint>
#include <string_view>

namespace mrmha {

enum class ParallelMode {
  /// The engine decides: with threads > 1 it runs the parallel search when the
  /// graph says its edges are costly (Graph::costly_edges()), and the serial
  /// algorithm otherwise, because on cheap edges (a plain grid: ~0.1 us per
  /// edge) the locks cost more than a second core gains.
  Auto,
  /// Always run the parallel search when threads > 1 (tests, experiments).
  Always,
};

struct ParallelOptions {
  /// Worker threads. 1 is the serial planner, bit for bit.
  unsigned threads = 1;
  ParallelMode mode = ParallelMode::Auto;
  /// Check the candidate edges of one expansion concurrently when the graph
  /// offers candidates (Graph::candidate_count() > 0) and threads > 1.
  bool edge_parallel = true;
};

[[nodiscard]] std::string_view to_string(ParallelMode m) noexcept;

}  // namespace mrmha
