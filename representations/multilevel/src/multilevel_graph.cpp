#include "mrmha/multilevel/multilevel_graph.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace mrmha::multilevel {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::uint32_t to_u32(std::size_t v) {
  if (v >= kNone) throw std::length_error("MultiLevelGraph: more than 2^32 - 2 states");
  return static_cast<std::uint32_t>(v);
}

}  // namespace

double distance(const Vec3& a, const Vec3& b) noexcept {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  const double dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

MultiLevelGraph::MultiLevelGraph(Scene scene) : scene_(std::move(scene)) {
  validate_scene(scene_);
  const auto cells = static_cast<std::size_t>(scene_.width) * static_cast<std::size_t>(scene_.height);

  // States: walk cells level by level, then steps, then rungs.
  walk_index_.assign(scene_.levels.size(), std::vector<std::uint32_t>(cells, kNone));
  for (std::size_t l = 0; l < scene_.levels.size(); ++l) {
    level_begin_.push_back(to_u32(info_.size()));
    const Level& lv = scene_.levels[l];
    for (std::size_t i = 0; i < cells; ++i) {
      if (!lv.walkable.passable_at(i)) continue;
      walk_index_[l][i] = to_u32(info_.size());
      info_.push_back(StateInfo{kWalk, to_u32(l), to_u32(i), lv.walkable.cell(i), lv.z});
    }
  }
  level_begin_.push_back(to_u32(info_.size()));
  walk_count_ = info_.size();
  for (std::size_t k = 0; k < scene_.stairs.size(); ++k) {
    stair_begin_.push_back(to_u32(info_.size()));
    const Stairs& st = scene_.stairs[k];
    for (std::size_t i = 0; i < st.steps.size(); ++i) {
      info_.push_back(StateInfo{kStairs, to_u32(k), to_u32(i), st.steps[i].cell, st.steps[i].z});
    }
  }
  stair_begin_.push_back(to_u32(info_.size()));
  for (std::size_t k = 0; k < scene_.ladders.size(); ++k) {
    ladder_begin_.push_back(to_u32(info_.size()));
    const Ladder& ld = scene_.ladders[k];
    for (std::int32_t i = 0; i < ld.rungs; ++i) {
      info_.push_back(
          StateInfo{kLadder, to_u32(k), static_cast<std::uint32_t>(i), ld.a.cell, rung_height(scene_, ld, i)});
    }
  }
  ladder_begin_.push_back(to_u32(info_.size()));
  to_u32(info_.size());

  // Edges, per state in a fixed order: walk moves (kGridMoves order), then
  // transitions and chain moves in scene order.
  std::vector<std::vector<Edge>> adj(info_.size());
  for (std::size_t l = 0; l < scene_.levels.size(); ++l) {
    const OccupancyGrid2D& g = scene_.levels[l].walkable;
    for (std::uint32_t id = level_begin_[l]; id < level_begin_[l + 1]; ++id) {
      const Cell2 c = info_[id].cell;
      for (const heuristics::GridMove& m : heuristics::kGridMoves) {
        if (!heuristics::move_allowed(g, c, m)) continue;
        const StateId to = walk_state(l, Cell2{c.x + m.dx, c.y + m.dy});
        adj[id].push_back(Edge{to, m.cost});
      }
    }
  }
  const CostModel& cm = scene_.costs;
  for (std::size_t k = 0; k < scene_.stairs.size(); ++k) {
    const Stairs& st = scene_.stairs[k];
    const double za = scene_.levels[st.a.level].z;
    const double zb = scene_.levels[st.b.level].z;
    const std::size_t n = st.steps.size();
    add_edge(adj, walk_state(st.a), stair_state(k, 0),
             stair_move_cost(cm, st.a.cell, za, st.steps[0].cell, st.steps[0].z));
    for (std::size_t i = 0; i + 1 < n; ++i) {
      add_edge(adj, stair_state(k, i), stair_state(k, i + 1),
               stair_move_cost(cm, st.steps[i].cell, st.steps[i].z, st.steps[i + 1].cell, st.steps[i + 1].z));
    }
    add_edge(adj, stair_state(k, n - 1), walk_state(st.b),
             stair_move_cost(cm, st.steps[n - 1].cell, st.steps[n - 1].z, st.b.cell, zb));
  }
  for (std::size_t k = 0; k < scene_.ladders.size(); ++k) {
    const Ladder& ld = scene_.ladders[k];
    const auto n = static_cast<std::size_t>(ld.rungs);
    add_edge(adj, walk_state(ld.a), ladder_state(k, 0), cm.mount);
    for (std::size_t i = 0; i + 1 < n; ++i) add_edge(adj, ladder_state(k, i), ladder_state(k, i + 1), cm.rung);
    add_edge(adj, ladder_state(k, n - 1), walk_state(ld.b), cm.dismount);
  }

  row_.reserve(info_.size() + 1);
  row_.push_back(0);
  double min_cost = std::numeric_limits<double>::infinity();
  double k_min = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < adj.size(); ++s) {
    const Vec3 ps = position(StateId{static_cast<std::uint32_t>(s)});
    for (const Edge& e : adj[s]) {
      edges_.push_back(e);
      min_cost = std::min(min_cost, e.cost);
      const double d = distance(ps, position(e.to));
      if (d > 0.0) k_min = std::min(k_min, e.cost / d);
    }
    row_.push_back(to_u32(edges_.size()));
  }
  min_edge_cost_ = std::isfinite(min_cost) ? min_cost : 1.0;
  cost_per_distance_ = std::isfinite(k_min) ? k_min : 1.0;
}

void MultiLevelGraph::add_edge(std::vector<std::vector<Edge>>& adj, StateId a, StateId b, double cost) {
  adj[a.value()].push_back(Edge{b, cost});
  adj[b.value()].push_back(Edge{a, cost});
}

void MultiLevelGraph::successors(StateId s, GraphContext& /*ctx*/, std::vector<Edge>& out) const {
  if (!is_valid_state(s)) return;
  out.insert(out.end(), edges_.begin() + row_[s.value()], edges_.begin() + row_[s.value() + 1]);
}

std::string MultiLevelGraph::representation_name(RepresentationId r) const {
  switch (r) {
    case kWalk: return "walk";
    case kStairs: return "stairs";
    case kLadder: return "ladder";
    default: return "rep" + std::to_string(r);
  }
}

Vec3 MultiLevelGraph::position(StateId s) const {
  const StateInfo& i = info_.at(s.value());
  return Vec3{static_cast<double>(i.cell.x), static_cast<double>(i.cell.y), i.z};
}

std::string MultiLevelGraph::describe(StateId s) const {
  if (!is_valid_state(s))
    return "invalid multilevel state " + (s.valid() ? std::to_string(s.value()) : std::string("(none)"));
  const StateInfo& i = info_[s.value()];
  std::ostringstream os;
  const std::string cell = "(" + std::to_string(i.cell.x) + ", " + std::to_string(i.cell.y) + ")";
  switch (i.rep) {
    case kWalk: os << "walk " << scene_.levels[i.owner].name << " " << cell; break;
    case kStairs:
      os << "stairs " << scene_.stairs[i.owner].name << " step " << i.index << "/"
         << scene_.stairs[i.owner].steps.size() << " " << cell << " z=" << i.z;
      break;
    default:
      os << "ladder " << scene_.ladders[i.owner].name << " rung " << i.index << "/" << scene_.ladders[i.owner].rungs
         << " z=" << i.z;
      break;
  }
  return os.str();
}

StateId MultiLevelGraph::walk_state(std::size_t level, Cell2 cell) const noexcept {
  if (level >= walk_index_.size()) return StateId::invalid();
  if (cell.x < 0 || cell.y < 0 || cell.x >= scene_.width || cell.y >= scene_.height) return StateId::invalid();
  const std::uint32_t id =
      walk_index_[level][static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(scene_.width) +
                         static_cast<std::size_t>(cell.x)];
  return id == kNone ? StateId::invalid() : StateId{id};
}

StateId MultiLevelGraph::stair_state(std::size_t stairs, std::size_t step) const noexcept {
  if (stairs + 1 >= stair_begin_.size()) return StateId::invalid();
  const std::size_t id = stair_begin_[stairs] + step;
  return id < stair_begin_[stairs + 1] ? StateId{static_cast<std::uint32_t>(id)} : StateId::invalid();
}

StateId MultiLevelGraph::ladder_state(std::size_t ladder, std::size_t rung) const noexcept {
  if (ladder + 1 >= ladder_begin_.size()) return StateId::invalid();
  const std::size_t id = ladder_begin_[ladder] + rung;
  return id < ladder_begin_[ladder + 1] ? StateId{static_cast<std::uint32_t>(id)} : StateId::invalid();
}

StateId MultiLevelGraph::point_state(std::string_view name) const {
  const NamedPoint* p = scene_.find_point(name);
  if (p == nullptr) throw std::invalid_argument("scene '" + scene_.file + "' has no point '" + std::string(name) + "'");
  return walk_state(p->at);
}

std::size_t MultiLevelGraph::top_level() const noexcept {
  std::size_t best = 0;
  for (std::size_t l = 1; l < scene_.levels.size(); ++l) {
    if (scene_.levels[l].z > scene_.levels[best].z) best = l;
  }
  return best;
}

StateId MultiLevelGraph::sample_walk_state(SplitMix64& rng, std::size_t level) const {
  if (level + 1 >= level_begin_.size()) return StateId::invalid();
  const std::uint32_t n = level_begin_[level + 1] - level_begin_[level];
  if (n == 0) return StateId::invalid();
  return StateId{level_begin_[level] + static_cast<std::uint32_t>(rng.below(n))};
}

StateId MultiLevelGraph::sample_state(SplitMix64& rng) const {
  if (info_.empty()) return StateId::invalid();
  return StateId{static_cast<std::uint32_t>(rng.below(info_.size()))};
}

}  // namespace mrmha::multilevel
