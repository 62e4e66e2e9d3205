#pragma once
// CpuBurningGraph: a decorator that makes every edge check of another graph
// cost a calibrated amount of real CPU work (not sleep), the stand-in for a
// collision check in benchmarks and tests of the parallel planners.
//
// It reports costly_edges() and enumerates candidates: candidate k of state s
// is the k-th successor of the wrapped graph, and checking it burns
// `microseconds_per_edge` of CPU before returning the wrapped edge. successors()
// burns the same per edge, so serial and parallel searches see the same cost.
//
// Thread-safe as the wrapped graph: the scratch buffer lives in the context.
// A test and benchmark tool (tests/support/, compiled into test_parallel and
// bench_parallel), not part of the engine library.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "mrmha/engine/graph.h"

namespace mrmha::test {

class CpuBurningGraph final : public Graph {
 public:
  /// Borrows `base`. Calibrates the busy loop once (about 20 ms).
  CpuBurningGraph(const Graph& base, double microseconds_per_edge);

  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override;
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] std::size_t state_capacity() const override { return base_.state_capacity(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override { return base_.is_valid_state(s); }
  [[nodiscard]] double min_edge_cost() const override { return base_.min_edge_cost(); }
  [[nodiscard]] bool costly_edges() const override { return true; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] RepresentationId representation_of(StateId s) const override { return base_.representation_of(s); }
  [[nodiscard]] std::size_t representation_count() const override { return base_.representation_count(); }
  [[nodiscard]] std::string representation_name(RepresentationId r) const override {
    return base_.representation_name(r);
  }
  [[nodiscard]] std::string describe(StateId s) const override { return base_.describe(s); }

  /// Edge checks done so far (all threads).
  [[nodiscard]] std::uint64_t checks() const noexcept { return checks_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t iterations_per_edge() const noexcept { return iterations_; }

  /// Burns `iterations` of a dependent integer chain; returns its value so the
  /// work cannot be optimised away.
  static std::uint64_t burn(std::uint64_t iterations, std::uint64_t seed) noexcept;

 private:
  const Graph& base_;
  std::uint64_t iterations_;
  mutable std::atomic<std::uint64_t> checks_{0};
  mutable std::atomic<std::uint64_t> sink_{0};
};

}  // namespace mrmha::test
