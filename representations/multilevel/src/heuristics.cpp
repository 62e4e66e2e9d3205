#include "mrmha/multilevel/heuristics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/heuristics/dijkstra.h"
#include "mrmha/heuristics/distance.h"

namespace mrmha::multilevel {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require_walk_goal(const MultiLevelGraph& graph, StateId goal, const char* who) {
  if (!graph.is_valid_state(goal) || graph.representation_of(goal) != kWalk) {
    throw std::invalid_argument(std::string(who) + ": the goal must be a walk state of the graph, got " +
                                graph.describe(goal));
  }
}

/// Costs along staircase k: prefix[i] = cost from walk(end A) to step i,
/// prefix[n] = cost to walk(end B).
std::vector<double> stair_prefix(const Scene& scene, std::size_t k) {
  const Stairs& st = scene.stairs[k];
  const CostModel& cm = scene.costs;
  std::vector<double> p;
  p.reserve(st.steps.size() + 1);
  double acc = stair_move_cost(cm, st.a.cell, scene.levels[st.a.level].z, st.steps[0].cell, st.steps[0].z);
  p.push_back(acc);
  for (std::size_t i = 1; i < st.steps.size(); ++i) {
    acc += stair_move_cost(cm, st.steps[i - 1].cell, st.steps[i - 1].z, st.steps[i].cell, st.steps[i].z);
    p.push_back(acc);
  }
  acc += stair_move_cost(cm, st.steps.back().cell, st.steps.back().z, st.b.cell, scene.levels[st.b.level].z);
  p.push_back(acc);
  return p;
}

/// Costs along ladder k: prefix[i] = cost from walk(foot) to rung i,
/// prefix[rungs] = cost to walk(top).
std::vector<double> ladder_prefix(const Scene& scene, std::size_t k) {
  const Ladder& ld = scene.ladders[k];
  const CostModel& cm = scene.costs;
  std::vector<double> p;
  double acc = cm.mount;
  p.push_back(acc);
  for (std::int32_t i = 1; i < ld.rungs; ++i) {
    acc += cm.rung;
    p.push_back(acc);
  }
  acc += cm.dismount;
  p.push_back(acc);
  return p;
}

}  // namespace

Euclidean3D::Euclidean3D(const MultiLevelGraph& graph, StateId goal) : TabulatedHeuristic("euclidean3d", true, true) {
  if (!graph.is_valid_state(goal)) throw std::invalid_argument("Euclidean3D: the goal is not a state of the graph");
  const double k = graph.cost_per_distance() * (1.0 - 1e-9);
  const Vec3 g = graph.position(goal);
  values_.resize(graph.state_capacity());
  for (std::size_t s = 0; s < values_.size(); ++s) {
    values_[s] = k * distance(graph.position(StateId{static_cast<std::uint32_t>(s)}), g);
  }
}

ExactDistance::ExactDistance(const MultiLevelGraph& graph, std::span<const StateId> goals)
    : TabulatedHeuristic("exact", true, true) {
  const std::size_t n = graph.state_capacity();
  // Reversed edges: pred[v] holds (u, c) for every edge u -> v.
  std::vector<std::uint32_t> count(n + 1, 0);
  for (std::size_t u = 0; u < n; ++u) {
    graph.for_each_successor(StateId{static_cast<std::uint32_t>(u)},
                             [&](StateId v, double) { ++count[v.value() + 1]; });
  }
  for (std::size_t i = 0; i < n; ++i) count[i + 1] += count[i];
  std::vector<std::pair<std::uint32_t, double>> pred(count[n]);
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  for (std::size_t u = 0; u < n; ++u) {
    graph.for_each_successor(StateId{static_cast<std::uint32_t>(u)}, [&](StateId v, double c) {
      pred[fill[v.value()]++] = {static_cast<std::uint32_t>(u), c};
    });
  }
  std::vector<heuristics::DijkstraSource> sources;
  for (const StateId g : goals) {
    if (graph.is_valid_state(g)) sources.push_back(heuristics::DijkstraSource{g.value(), 0.0});
  }
  values_ = heuristics::dense_dijkstra(n, sources, [&](std::uint32_t v, auto&& relax) {
    for (std::uint32_t e = count[v]; e < count[v + 1]; ++e) relax(pred[e].first, pred[e].second);
  });
}

RelaxedScene::RelaxedScene(const MultiLevelGraph& graph, StateId goal) : graph_(graph), goal_(goal) {
  require_walk_goal(graph, goal, "RelaxedScene");
  const StateInfo& gi = graph.info(goal);
  goal_cell_ = LevelCell{gi.owner, gi.cell};
  const Scene& scene = graph.scene();
  for (std::size_t k = 0; k < scene.stairs.size(); ++k) {
    connectors_.push_back(Connector{kStairs, k, scene.stairs[k].a, scene.stairs[k].b, stair_prefix(scene, k).back()});
  }
  for (std::size_t k = 0; k < scene.ladders.size(); ++k) {
    connectors_.push_back(
        Connector{kLadder, k, scene.ladders[k].a, scene.ladders[k].b, ladder_prefix(scene, k).back()});
  }
  // Dijkstra over the portals (two per connector) and the goal (last node):
  // portals on one level are joined by their octile distance, the two ends
  // of a connector by its cost. Small and dense: O(P^2).
  const std::size_t p = 2 * connectors_.size();
  std::vector<LevelCell> node(p + 1);
  for (std::size_t k = 0; k < connectors_.size(); ++k) {
    node[2 * k] = connectors_[k].a;
    node[2 * k + 1] = connectors_[k].b;
  }
  node[p] = goal_cell_;
  std::vector<double> dist(p + 1, kInf);
  std::vector<bool> done(p + 1, false);
  dist[p] = 0.0;
  for (std::size_t round = 0; round <= p; ++round) {
    std::size_t u = p + 1;
    for (std::size_t i = 0; i <= p; ++i) {
      if (!done[i] && dist[i] < kInf && (u > p || dist[i] < dist[u])) u = i;
    }
    if (u > p) break;
    done[u] = true;
    for (std::size_t v = 0; v <= p; ++v) {
      if (done[v]) continue;
      double c = kInf;
      if (node[v].level == node[u].level) c = heuristics::octile_distance(node[u].cell, node[v].cell);
      if (u < p && v < p && u / 2 == v / 2) c = std::min(c, connectors_[u / 2].cost);
      if (dist[u] + c < dist[v]) dist[v] = dist[u] + c;
    }
  }
  portal_value_.assign(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(p));
}

double RelaxedScene::walk_value(std::size_t level, Cell2 cell) const {
  double best = level == goal_cell_.level ? heuristics::octile_distance(cell, goal_cell_.cell) : kInf;
  for (std::size_t k = 0; k < connectors_.size(); ++k) {
    if (connectors_[k].a.level == level) {
      best = std::min(best, heuristics::octile_distance(cell, connectors_[k].a.cell) + portal_value_[2 * k]);
    }
    if (connectors_[k].b.level == level) {
      best = std::min(best, heuristics::octile_distance(cell, connectors_[k].b.cell) + portal_value_[2 * k + 1]);
    }
  }
  return best;
}

namespace {

/// Relaxed value of every state: walk cells by walk_value, chain states by the
/// cheaper way out along their connector.
std::vector<double> relaxed_table(const RelaxedScene& r) {
  const MultiLevelGraph& g = r.graph();
  const Scene& scene = g.scene();
  std::vector<double> v(g.state_capacity(), kInf);
  for (std::size_t s = 0; s < g.walk_state_count(); ++s) {
    const StateInfo& i = g.info(StateId{static_cast<std::uint32_t>(s)});
    v[s] = r.walk_value(i.owner, i.cell);
  }
  for (std::size_t k = 0; k < scene.stairs.size(); ++k) {
    const std::vector<double> pre = stair_prefix(scene, k);
    const std::size_t c = r.stairs_connector(k);
    for (std::size_t i = 0; i < scene.stairs[k].steps.size(); ++i) {
      v[g.stair_state(k, i).value()] =
          std::min(pre[i] + r.end_value(c, false), (pre.back() - pre[i]) + r.end_value(c, true));
    }
  }
  for (std::size_t k = 0; k < scene.ladders.size(); ++k) {
    const std::vector<double> pre = ladder_prefix(scene, k);
    const std::size_t c = r.ladder_connector(k);
    for (std::size_t i = 0; i < static_cast<std::size_t>(scene.ladders[k].rungs); ++i) {
      v[g.ladder_state(k, i).value()] =
          std::min(pre[i] + r.end_value(c, false), (pre.back() - pre[i]) + r.end_value(c, true));
    }
  }
  return v;
}

}  // namespace

RelaxedDistance::RelaxedDistance(const RelaxedScene& relaxed) : TabulatedHeuristic("relaxed", true, true) {
  values_ = relaxed_table(relaxed);
}

RouteHeuristic::RouteHeuristic(const RelaxedScene& relaxed, std::size_t connector)
    : TabulatedHeuristic("", false, false) {
  if (connector >= relaxed.connectors().size()) throw std::out_of_range("RouteHeuristic: no such connector");
  const MultiLevelGraph& g = relaxed.graph();
  const RelaxedScene::Connector& c = relaxed.connectors()[connector];
  const std::string cname = c.rep == kStairs ? g.scene().stairs[c.index].name : g.scene().ladders[c.index].name;
  set_name(std::string(c.rep == kStairs ? "via_stairs:" : "via_ladder:") + cname);
  values_ = relaxed_table(relaxed);
  const bool at_b = relaxed.entered_at_b(connector);
  const LevelCell entry = at_b ? c.b : c.a;
  const double beyond = c.cost + relaxed.end_value(connector, !at_b);
  const std::size_t goal_level = g.info(relaxed.goal()).owner;
  if (entry.level == goal_level) return;
  for (std::uint32_t s = g.level_begin(entry.level); s < g.level_begin(entry.level + 1); ++s) {
    values_[s] = heuristics::octile_distance(g.info(StateId{s}).cell, entry.cell) + beyond;
  }
}

StairProgress::StairProgress(const RelaxedScene& relaxed) : TabulatedHeuristic("stair_progress", false, false) {
  values_ = relaxed_table(relaxed);
  const MultiLevelGraph& g = relaxed.graph();
  const Scene& scene = g.scene();
  for (std::size_t k = 0; k < scene.stairs.size(); ++k) {
    const std::vector<double> pre = stair_prefix(scene, k);
    const std::size_t c = relaxed.stairs_connector(k);
    const bool exit_b = !relaxed.entered_at_b(c);
    for (std::size_t i = 0; i < scene.stairs[k].steps.size(); ++i) {
      values_[g.stair_state(k, i).value()] =
          exit_b ? (pre.back() - pre[i]) + relaxed.end_value(c, true) : pre[i] + relaxed.end_value(c, false);
    }
  }
}

LadderProgress::LadderProgress(const RelaxedScene& relaxed) : TabulatedHeuristic("ladder_progress", false, false) {
  values_ = relaxed_table(relaxed);
  const MultiLevelGraph& g = relaxed.graph();
  const Scene& scene = g.scene();
  for (std::size_t k = 0; k < scene.ladders.size(); ++k) {
    const std::vector<double> pre = ladder_prefix(scene, k);
    const std::size_t c = relaxed.ladder_connector(k);
    const bool exit_b = !relaxed.entered_at_b(c);
    for (std::size_t i = 0; i < static_cast<std::size_t>(scene.ladders[k].rungs); ++i) {
      values_[g.ladder_state(k, i).value()] =
          exit_b ? (pre.back() - pre[i]) + relaxed.end_value(c, true) : pre[i] + relaxed.end_value(c, false);
    }
  }
}

std::string_view to_string(AnchorKind a) noexcept {
  switch (a) {
    case AnchorKind::Euclidean3D: return "euclidean3d";
    case AnchorKind::Relaxed: return "relaxed";
    case AnchorKind::Exact: return "exact";
  }
  return "unknown";
}

AnchorKind parse_anchor_kind(std::string_view s) {
  if (s == "euclidean3d") return AnchorKind::Euclidean3D;
  if (s == "relaxed") return AnchorKind::Relaxed;
  if (s == "exact") return AnchorKind::Exact;
  throw std::invalid_argument("unknown anchor '" + std::string(s) + "' (expected euclidean3d, relaxed or exact)");
}

HeuristicLists SceneHeuristics::lists() const {
  HeuristicLists l;
  l.anchor = anchor.get();
  l.inadmissible.resize(3);
  for (const auto& h : walk) l.inadmissible[kWalk].push_back(h.get());
  if (stairs) l.inadmissible[kStairs].push_back(stairs.get());
  if (ladder) l.inadmissible[kLadder].push_back(ladder.get());
  return l;
}

SceneHeuristics make_scene_heuristics(const MultiLevelGraph& graph, StateId goal, AnchorKind anchor) {
  require_walk_goal(graph, goal, "make_scene_heuristics");
  SceneHeuristics h;
  h.relaxed = std::make_unique<RelaxedScene>(graph, goal);
  switch (anchor) {
    case AnchorKind::Euclidean3D: h.anchor = std::make_unique<Euclidean3D>(graph, goal); break;
    case AnchorKind::Relaxed: h.anchor = std::make_unique<RelaxedDistance>(*h.relaxed); break;
    case AnchorKind::Exact: h.anchor = std::make_unique<ExactDistance>(graph, goal); break;
  }
  for (std::size_t c = 0; c < h.relaxed->connectors().size(); ++c) {
    h.walk.push_back(std::make_unique<RouteHeuristic>(*h.relaxed, c));
  }
  if (h.walk.empty()) h.walk.push_back(std::make_unique<RelaxedDistance>(*h.relaxed));
  if (!graph.scene().stairs.empty()) h.stairs = std::make_unique<StairProgress>(*h.relaxed);
  if (!graph.scene().ladders.empty()) h.ladder = std::make_unique<LadderProgress>(*h.relaxed);
  return h;
}

}  // namespace mrmha::multilevel
