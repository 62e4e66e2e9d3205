#pragma once
// dense_dijkstra: Dijkstra's algorithm over a dense, implicitly given graph
// with nodes 0 .. node_count-1, from one or more sources, computing the full
// distance field. The building block of the exact grid heuristics (2-D in
// grid_dijkstra.h; 3-D lattices and other dense spaces reuse it by supplying
// their own edge enumeration).
//
// The graph is given by a callable
//     for_each_edge(std::uint32_t u, Relax&& relax)
// which must call relax(std::uint32_t v, double cost) once for every edge to
// explore out of u. For a forward search those are the successors v of u at
// cost c(u, v); for a backward search (a cost-to-go field, the usual use for
// heuristics) the predecessors v of u at cost c(v, u). Costs must be finite
// and >= 0; v must be < node_count.
//
// The result r satisfies, exactly in floating point, r[v] <= r[u] + c for every
// edge relaxed (u, v, c), and r[source] <= source cost, so a field computed
// backward is a consistent heuristic. Unreached nodes are +infinity. The pop
// order is deterministic: (distance, node) ascending.
//
// Time O(E log V), memory O(V) plus the heap. Not for use in an inner loop:
// it allocates.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mrmha::heuristics {

struct DijkstraSource {
  std::uint32_t node = 0;
  double cost = 0.0;  // initial distance of the source
};

template <class ForEachEdge>
[[nodiscard]] std::vector<double> dense_dijkstra(std::size_t node_count, std::span<const DijkstraSource> sources,
                                                 ForEachEdge&& for_each_edge) {
  if (node_count > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("dense_dijkstra: more than 2^32 - 1 nodes");
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(node_count, kInf);
  std::vector<std::uint8_t> closed(node_count, 0);
  using Entry = std::pair<double, std::uint32_t>;
  std::vector<Entry> heap;
  heap.reserve(std::min<std::size_t>(node_count, 1u << 16));
  const auto greater = std::greater<>{};

  for (const DijkstraSource& src : sources) {
    if (src.node >= node_count) throw std::out_of_range("dense_dijkstra: source node out of range");
    if (src.cost < dist[src.node]) {
      dist[src.node] = src.cost;
      heap.emplace_back(src.cost, src.node);
      std::push_heap(heap.begin(), heap.end(), greater);
    }
  }

  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), greater);
    const double d = heap.back().first;
    const std::uint32_t u = heap.back().second;
    heap.pop_back();
    if (closed[u] != 0 || d > dist[u]) continue;
    closed[u] = 1;
    for_each_edge(u, [&](std::uint32_t v, double cost) {
      const double nd = d + cost;
      if (nd < dist[v]) {
        dist[v] = nd;
        heap.emplace_back(nd, v);
        std::push_heap(heap.begin(), heap.end(), greater);
      }
    });
  }
  return dist;
}

}  // namespace mrmha::heuristics
