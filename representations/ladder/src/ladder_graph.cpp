#include "mrmha/ladder/ladder_graph.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace mrmha::ladder {

namespace {

class LadderContext final : public GraphContext {
 public:
  explicit LadderContext(std::unique_ptr<LadderCheckContext> c) : check(std::move(c)) {}
  std::unique_ptr<LadderCheckContext> check;
};

PackedLadderState pack(const LadderState& s) {
  PackedLadderState p{};
  for (const Limb l : kAllLimbs) {
    p[2 * index(l)] = static_cast<std::int16_t>(s[l].rung);
    p[2 * index(l) + 1] = static_cast<std::int16_t>(s[l].slot);
  }
  return p;
}

LadderState unpack(const PackedLadderState& p) {
  LadderState s;
  for (const Limb l : kAllLimbs) {
    s[l].rung = p[2 * index(l)];
    s[l].slot = p[2 * index(l) + 1];
  }
  return s;
}

}  // namespace

LadderGoal LadderGoal::hands_on_top(int rungs, int count) {
  LadderGoal g;
  for (const Limb l : kAllLimbs) {
    g.min_rung[index(l)] = is_arm(l) ? std::max(1, rungs - count + 1) : 1;
    g.max_rung[index(l)] = rungs;
  }
  return g;
}

bool LadderGoal::contains(const LadderState& s) const {
  for (const Limb l : kAllLimbs) {
    if (s[l].rung < min_rung[index(l)] || s[l].rung > max_rung[index(l)]) return false;
  }
  return true;
}

std::string LadderGoal::describe() const {
  std::ostringstream o;
  o << "rungs";
  for (const Limb l : kAllLimbs) o << ' ' << short_name(l) << ' ' << min_rung[index(l)] << ".." << max_rung[index(l)];
  return o.str();
}

std::size_t PackedLadderStateHash::operator()(const PackedLadderState& p) const noexcept {
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::int16_t v : p) {
    h ^= static_cast<std::uint16_t>(v);
    h *= 1099511628211ULL;
  }
  return static_cast<std::size_t>(h ^ (h >> 29U));
}

LadderGraph::LadderGraph(const world::World& world, std::string_view ladder, const robot::Robot& robot,
                         LadderParams params)
    : space_(world, ladder, robot, params),
      moves_per_limb_(static_cast<std::size_t>(2 * space_.params().max_rung_step + 1) * 3U) {}

LadderGraph::~LadderGraph() = default;

LadderCheckContext& LadderGraph::check_context(GraphContext& ctx) { return *context_cast<LadderContext>(ctx).check; }

std::unique_ptr<GraphContext> LadderGraph::make_context() const {
  return std::make_unique<LadderContext>(space_.make_check_context());
}

StateId LadderGraph::intern_state(const LadderState& s) const { return intern(pack(s)); }

LadderGraph::AddResult LadderGraph::add_state(const LadderState& s) {
  AddResult r;
  const auto ctx = space_.make_check_context();
  r.check = space_.check_state(s, *ctx);
  if (r.check != LadderCheck::Ok) {
    r.message = "ladder state " + to_string(s) + " is invalid: " + ladder::to_string(r.check);
    if (r.check == LadderCheck::IkFailure || r.check == LadderCheck::SelfCollision ||
        r.check == LadderCheck::WorldCollision || r.check == LadderCheck::Unstable)
      r.message += " (" + space_.kinematic_lift(s, *ctx).message + ")";
    return r;
  }
  r.id = intern_state(s);
  return r;
}

LadderState LadderGraph::state(StateId s) const { return unpack(packed(s)); }

std::size_t LadderGraph::candidate_count(StateId /*s*/) const { return kAllLimbs.size() * moves_per_limb_; }

std::optional<LadderState> LadderGraph::candidate_state(const LadderState& s, std::size_t k) const {
  if (k >= kAllLimbs.size() * moves_per_limb_) return std::nullopt;
  const Limb limb = kAllLimbs[k / moves_per_limb_];
  const std::size_t j = k % moves_per_limb_;
  LadderState to = s;
  to[limb].rung = s[limb].rung + static_cast<int>(j / 3) - space_.params().max_rung_step;
  to[limb].slot = static_cast<int>(j % 3) + kMinSlot;
  return to;
}

bool LadderGraph::evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const {
  const LadderState from = state(s);
  const std::optional<LadderState> to = candidate_state(from, k);
  if (!to || space_.check_move(from, *to, check_context(ctx)) != LadderCheck::Ok) return false;
  out.to = intern_state(*to);
  out.cost = space_.move_cost(from, *to);
  return true;
}

std::string LadderGraph::representation_name(RepresentationId /*r*/) const { return "ladder"; }

std::string LadderGraph::describe(StateId s) const {
  return "ladder '" + space_.ladder().name + "' " + to_string(state(s));
}

std::vector<LadderMove> LadderGraph::moves(const std::vector<StateId>& path) const {
  std::vector<LadderMove> out;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const LadderState a = state(path[i - 1]);
    const LadderState b = state(path[i]);
    for (const Limb l : kAllLimbs) {
      if (a[l] == b[l]) continue;
      LadderMove m;
      m.limb = l;
      m.from = a[l];
      m.to = b[l];
      m.from_pose = space_.contact_pose(l, a[l]);
      m.to_pose = space_.contact_pose(l, b[l]);
      m.cost = space_.move_cost(a, b);
      m.executable = true;
      out.push_back(m);
      break;
    }
  }
  return out;
}

}  // namespace mrmha::ladder
