#include "mrmha/ladder/ladder_graph.h"

#include <algorithm>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace mrmha::ladder {

namespace {

class LadderContext final : public GraphContext {
 public:
  explicit LadderContext(std::unique_ptr<LadderCheckContext> c) : check(std::move(c)) {}
  std::unique_ptr<LadderCheckContext> check;
};

LadderGraph::Packed pack(const LadderState& s) {
  LadderGraph::Packed p{};
  for (const Limb l : kAllLimbs) {
    p[2 * index(l)] = static_cast<std::int16_t>(s[l].rung);
    p[2 * index(l) + 1] = static_cast<std::int16_t>(s[l].slot);
  }
  return p;
}

LadderState unpack(const LadderGraph::Packed& p) {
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

std::size_t LadderGraph::PackedHash::operator()(const Packed& p) const noexcept {
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::int16_t v : p) {
    h ^= static_cast<std::uint16_t>(v);
    h *= 1099511628211ULL;
  }
  return static_cast<std::size_t>(h ^ (h >> 29U));
}

LadderGraph::LadderGraph(const world::Scene& scene, std::string_view ladder, const humanoid::Robot& robot,
                         LadderParams params)
    : space_(scene, ladder, robot, params),
      moves_per_limb_(static_cast<std::size_t>(2 * space_.params().max_rung_step + 1) * 3U) {}

LadderGraph::~LadderGraph() = default;

LadderCheckContext& LadderGraph::check_context(GraphContext& ctx) { return *static_cast<LadderContext&>(ctx).check; }

std::unique_ptr<GraphContext> LadderGraph::make_context() const {
  return std::make_unique<LadderContext>(space_.make_check_context());
}

StateId LadderGraph::intern(const LadderState& s) const {
  const Packed p = pack(s);
  {
    std::shared_lock<std::shared_mutex> lk(registry_mutex_);
    const auto it = index_.find(p);
    if (it != index_.end()) return StateId{it->second};
  }
  std::unique_lock<std::shared_mutex> lk(registry_mutex_);
  if (states_.size() >= UINT32_MAX - 1) throw std::length_error("LadderGraph: too many states");
  const auto [it, inserted] = index_.try_emplace(p, static_cast<std::uint32_t>(states_.size()));
  if (inserted) states_.push_back(p);
  return StateId{it->second};
}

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
  r.id = intern(s);
  return r;
}

LadderState LadderGraph::state(StateId s) const {
  std::shared_lock<std::shared_mutex> lk(registry_mutex_);
  if (!s.valid() || s.value() >= states_.size()) throw std::out_of_range("LadderGraph::state: unknown state");
  return unpack(states_[s.value()]);
}

std::size_t LadderGraph::state_count() const {
  std::shared_lock<std::shared_mutex> lk(registry_mutex_);
  return states_.size();
}

void LadderGraph::clear_states() {
  std::unique_lock<std::shared_mutex> lk(registry_mutex_);
  states_.clear();
  index_.clear();
}

bool LadderGraph::is_valid_state(StateId s) const { return s.valid() && s.value() < state_count(); }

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
  out.to = intern(*to);
  out.cost = space_.move_cost(from, *to);
  return true;
}

void LadderGraph::successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const {
  Edge e;
  const std::size_t n = candidate_count(s);
  for (std::size_t k = 0; k < n; ++k) {
    if (evaluate_candidate(s, k, ctx, e)) out.push_back(e);
  }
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
