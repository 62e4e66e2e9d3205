#pragma once
// HeuristicLists (thesis Fig. 2.5, lines 1-4): for one planning phase, one
// consistent anchor h_0 shared by all representations, and for each
// representation r its own list of inadmissible heuristics h_1^r, h_2^r, ...
// A state of representation r is keyed by h_0 in OPEN_0 and by the heuristics
// of list r in their queues, never by another representation's heuristics.
//
// Borrowed pointers: the heuristics must outlive every planner using the lists.

#include <vector>

#include "mrmha/engine/heuristic.h"

namespace mrmha {

struct HeuristicLists {
  const Heuristic* anchor = nullptr;
  std::vector<std::vector<const Heuristic*>> inadmissible;  // [representation][k]

  /// Lists for a graph with a single representation (SMHA*, IMHA*).
  [[nodiscard]] static HeuristicLists single(const Heuristic& anchor, std::vector<const Heuristic*> inadmissible) {
    HeuristicLists l;
    l.anchor = &anchor;
    l.inadmissible.push_back(std::move(inadmissible));
    return l;
  }

  [[nodiscard]] std::size_t inadmissible_count() const {
    std::size_t n = 0;
    for (const auto& v : inadmissible) n += v.size();
    return n;
  }
};

}  // namespace mrmha
