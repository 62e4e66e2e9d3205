#pragma once
// NodeTable: the per-state search data of one search (g, back pointer,
// closed flags, cached heuristic values), in flat side tables indexed by
// StateId. Internal to the planners.
//
// Re-solving is O(1): every record carries the number of the search that
// wrote it, and a record from an older search reads as "never visited". The
// table grows on demand when a graph hands out new ids during the search.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "mrmha/engine/state_id.h"

namespace mrmha::detail {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum NodeFlags : std::uint8_t {
  kClosedAnchor = 1U << 0U,  // expanded by the anchor search (or the only search)
  kClosedInad = 1U << 1U,    // expanded by an inadmissible search (MHA*)
  kGoal = 1U << 2U,          // satisfies the goal
  kDeadEnd = 1U << 3U,       // anchor heuristic is infinite: never queued
};

struct NodeRecord {
  double g = kInfinity;
  double bp_cost = 0.0;  // cost of the edge bp -> this state
  StateId bp;
  std::uint32_t stamp = 0;
  std::uint8_t flags = 0;
  std::uint16_t expansions_anchor = 0;  // expansions from OPEN_0 (or the only queue), saturating
  std::uint16_t expansions_inad = 0;    // expansions from the inadmissible queues, saturating
};

inline void count_expansion(std::uint16_t& c) noexcept {
  if (c != UINT16_MAX) ++c;
}

class NodeTable {
 public:
  /// `heuristics_per_state` cached h-values per state (index 0 is the anchor
  /// or the only heuristic).
  explicit NodeTable(std::size_t heuristics_per_state = 1) : stride_(std::max<std::size_t>(1, heuristics_per_state)) {}

  /// Starts a new search in O(1): the table keeps its memory, and grows on
  /// demand as states are touched (no allocation for unvisited parts of a
  /// large graph).
  void begin_search() {
    if (++stamp_ == 0) {
      for (NodeRecord& r : nodes_) r.stamp = 0;
      stamp_ = 1;
    }
  }

  /// The record of `s`; `fresh` is set when this search has not seen `s` yet
  /// (the record is then reset and the caller fills in the h-values).
  NodeRecord& touch(StateId s, bool& fresh) {
    const std::size_t i = s.value();
    if (i >= nodes_.size()) grow(std::max<std::size_t>({i + 1, nodes_.size() * 2, 1024}));
    NodeRecord& r = nodes_[i];
    fresh = r.stamp != stamp_;
    if (fresh) r = NodeRecord{kInfinity, 0.0, StateId::invalid(), stamp_, 0, 0, 0};
    return r;
  }

  /// The record of `s` if this search has seen it, else nullptr.
  [[nodiscard]] const NodeRecord* find(StateId s) const {
    const std::size_t i = s.value();
    if (i >= nodes_.size() || nodes_[i].stamp != stamp_) return nullptr;
    return &nodes_[i];
  }
  [[nodiscard]] NodeRecord& at(StateId s) { return nodes_[s.value()]; }
  [[nodiscard]] const NodeRecord& at(StateId s) const { return nodes_[s.value()]; }

  [[nodiscard]] double* h(StateId s) { return &h_[static_cast<std::size_t>(s.value()) * stride_]; }
  [[nodiscard]] const double* h(StateId s) const { return &h_[static_cast<std::size_t>(s.value()) * stride_]; }
  [[nodiscard]] std::size_t stride() const noexcept { return stride_; }

 private:
  void grow(std::size_t n) {
    nodes_.resize(n);
    h_.resize(n * stride_, kInfinity);
  }

  std::size_t stride_;
  std::vector<NodeRecord> nodes_;
  std::vector<double> h_;
  std::uint32_t stamp_ = 0;
};

}  // namespace mrmha::detail
