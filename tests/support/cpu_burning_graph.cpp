#include "support/cpu_burning_graph.h"

#include <algorithm>
#include <chrono>

namespace mrmha::test {
namespace {

struct BurnContext final : GraphContext {
  std::unique_ptr<GraphContext> base;
  std::vector<Edge> scratch;
};

}  // namespace

std::uint64_t CpuBurningGraph::burn(std::uint64_t iterations, std::uint64_t seed) noexcept {
  std::uint64_t x = seed | 1U;
  for (std::uint64_t i = 0; i < iterations; ++i) {  // xorshift64*: a dependent chain the CPU cannot skip
    x ^= x >> 12U;
    x ^= x << 25U;
    x ^= x >> 27U;
    x *= 2685821657736338717ULL;
  }
  return x;
}

CpuBurningGraph::CpuBurningGraph(const Graph& base, double microseconds_per_edge) : base_(base), iterations_(0) {
  if (microseconds_per_edge > 0.0) {
    // Calibrate: iterations per microsecond, best of a few runs.
    const std::uint64_t probe = 200000;
    double best = 1e30;
    for (int i = 0; i < 5; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      sink_ += burn(probe, static_cast<std::uint64_t>(i) + 1U);
      best = std::min(best, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    const double per_us = static_cast<double>(probe) / std::max(best, 1e-3);
    iterations_ = static_cast<std::uint64_t>(per_us * microseconds_per_edge);
  }
}

std::unique_ptr<GraphContext> CpuBurningGraph::make_context() const {
  auto c = std::make_unique<BurnContext>();
  c->base = base_.make_context();
  return c;
}

void CpuBurningGraph::successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const {
  auto& c = context_cast<BurnContext>(ctx);
  const std::size_t first = out.size();
  base_.successors(s, *c.base, out);
  std::uint64_t acc = 0;
  for (std::size_t i = first; i < out.size(); ++i) acc += burn(iterations_, out[i].to.value());
  checks_.fetch_add(out.size() - first, std::memory_order_relaxed);
  sink_.fetch_add(acc, std::memory_order_relaxed);
}

std::size_t CpuBurningGraph::candidate_count(StateId s) const {
  // Counting needs the wrapped successors; a local context keeps this const
  // function thread-safe (wrapped graphs with cheap edges have cheap contexts).
  auto ctx = base_.make_context();
  std::vector<Edge> tmp;
  base_.successors(s, *ctx, tmp);
  return tmp.size();
}

bool CpuBurningGraph::evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const {
  auto& c = context_cast<BurnContext>(ctx);
  c.scratch.clear();
  base_.successors(s, *c.base, c.scratch);
  if (k >= c.scratch.size()) return false;
  out = c.scratch[k];
  checks_.fetch_add(1, std::memory_order_relaxed);
  sink_.fetch_add(burn(iterations_, out.to.value()), std::memory_order_relaxed);
  return true;
}

}  // namespace mrmha::test
