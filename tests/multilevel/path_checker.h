#pragma once
// An independent checker for paths over a MultiLevelGraph: it does not use the
// graph's edge table, only the Scene (the level rows as written, the stair
// steps, the ladder data, the cost model) and the state decoding, and
// recomputes whether each step is a legal move and what it costs.

#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mrmha/engine/search_result.h"
#include "mrmha/multilevel/multilevel_graph.h"

namespace mrmha::multilevel::test {

inline bool walkable(const Scene& sc, std::size_t level, std::int32_t x, std::int32_t y) {
  if (x < 0 || y < 0 || x >= sc.width || y >= sc.height) return false;
  return sc.levels[level].rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '.';
}

/// The cost of the move u -> v recomputed from the scene, or nullopt when it is
/// not a move of the scene.
inline std::optional<double> scene_move_cost(const MultiLevelGraph& g, StateId u, StateId v) {
  const Scene& sc = g.scene();
  const StateInfo& a = g.info(u);
  const StateInfo& b = g.info(v);
  if (a.rep == kWalk && b.rep == kWalk) {
    if (a.owner != b.owner) return std::nullopt;
    const std::int32_t dx = b.cell.x - a.cell.x;
    const std::int32_t dy = b.cell.y - a.cell.y;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return std::nullopt;
    if (!walkable(sc, a.owner, a.cell.x, a.cell.y) || !walkable(sc, b.owner, b.cell.x, b.cell.y)) return std::nullopt;
    if (dx != 0 && dy != 0) {
      if (!walkable(sc, a.owner, a.cell.x + dx, a.cell.y) || !walkable(sc, a.owner, a.cell.x, a.cell.y + dy)) {
        return std::nullopt;  // corner cutting
      }
      return std::sqrt(2.0);
    }
    return 1.0;
  }
  auto step_cost = [&](Cell2 c1, double z1, Cell2 c2, double z2) {
    const auto px = static_cast<double>(c1.x - c2.x);
    const auto py = static_cast<double>(c1.y - c2.y);
    return sc.costs.stair_move * std::sqrt(px * px + py * py) + sc.costs.stair_climb * std::abs(z1 - z2);
  };
  auto is_end = [&](const StateInfo& w, const LevelCell& e) { return w.owner == e.level && w.cell == e.cell; };
  if (a.rep == kStairs && b.rep == kStairs) {
    if (a.owner != b.owner) return std::nullopt;
    if (a.index + 1 != b.index && b.index + 1 != a.index) return std::nullopt;
    const Stairs& st = sc.stairs[a.owner];
    return step_cost(st.steps[a.index].cell, st.steps[a.index].z, st.steps[b.index].cell, st.steps[b.index].z);
  }
  if ((a.rep == kWalk && b.rep == kStairs) || (a.rep == kStairs && b.rep == kWalk)) {
    const StateInfo& w = a.rep == kWalk ? a : b;
    const StateInfo& s = a.rep == kWalk ? b : a;
    const Stairs& st = sc.stairs[s.owner];
    const StairStep& step = st.steps[s.index];
    if (s.index == 0 && is_end(w, st.a)) return step_cost(st.a.cell, sc.levels[st.a.level].z, step.cell, step.z);
    if (s.index + 1 == st.steps.size() && is_end(w, st.b)) {
      return step_cost(st.b.cell, sc.levels[st.b.level].z, step.cell, step.z);
    }
    return std::nullopt;
  }
  if (a.rep == kLadder && b.rep == kLadder) {
    if (a.owner != b.owner) return std::nullopt;
    if (a.index + 1 != b.index && b.index + 1 != a.index) return std::nullopt;
    return sc.costs.rung;
  }
  if ((a.rep == kWalk && b.rep == kLadder) || (a.rep == kLadder && b.rep == kWalk)) {
    const StateInfo& w = a.rep == kWalk ? a : b;
    const StateInfo& r = a.rep == kWalk ? b : a;
    const Ladder& ld = sc.ladders[r.owner];
    if (r.index == 0 && is_end(w, ld.a)) return sc.costs.mount;
    if (r.index + 1 == static_cast<std::uint32_t>(ld.rungs) && is_end(w, ld.b)) return sc.costs.dismount;
    return std::nullopt;
  }
  return std::nullopt;
}

/// The first problem with `r` as a path from `start` to `goal`, or nullopt.
inline std::optional<std::string> check_path(const MultiLevelGraph& g, StateId start, StateId goal,
                                             const SearchResult& r) {
  std::ostringstream os;
  if (!r.solved()) return "not solved: " + r.message;
  if (r.path.empty()) return std::string("empty path");
  if (r.edge_costs.size() + 1 != r.path.size()) return std::string("edge_costs size does not match the path");
  if (r.path.front() != start) return "starts at " + g.describe(r.path.front());
  if (r.path.back() != goal) return "ends at " + g.describe(r.path.back());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    if (!g.is_valid_state(r.path[i]) || !g.is_valid_state(r.path[i + 1]))
      return "invalid state at " + std::to_string(i);
    const std::optional<double> c = scene_move_cost(g, r.path[i], r.path[i + 1]);
    if (!c)
      return "step " + std::to_string(i) + " " + g.describe(r.path[i]) + " -> " + g.describe(r.path[i + 1]) +
             " is no move";
    if (std::abs(*c - r.edge_costs[i]) > 1e-9 * std::max(1.0, *c)) {
      os << "step " << i << " costs " << *c << " but the result says " << r.edge_costs[i];
      return os.str();
    }
    sum += *c;
  }
  if (std::abs(sum - r.cost) > 1e-9 * std::max(1.0, std::abs(r.cost))) {
    os << "costs add up to " << sum << " but the result says " << r.cost;
    return os.str();
  }
  return std::nullopt;
}

}  // namespace mrmha::multilevel::test
