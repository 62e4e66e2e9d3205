#include "mrmha/multirep/multi_graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "mrmha/crawl/lift.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/ladder/lift.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/text.h"

namespace mrmha::multirep {

namespace {

constexpr double kHeightTolerance = 0.05;

struct MultiContext final : GraphContext {
  std::unique_ptr<GraphContext> bipedal;
  std::unique_ptr<GraphContext> crawl;
  std::vector<std::unique_ptr<GraphContext>> ladders;
  std::unique_ptr<robot::RobotContext> robot;
  std::unique_ptr<GraphContext> edge_check;  // BipedalEdgeCheck's, when set
};

MultiContext& as_multi(GraphContext& ctx) { return context_cast<MultiContext>(ctx); }

double angle_diff(double a, double b) { return std::abs(footstep::wrap_angle(a - b)); }

Eigen::Vector3d midpoint(const footstep::FootPose& l, const footstep::FootPose& r) {
  return 0.5 * (l.position() + r.position());
}

std::string fmt(double v) { return world::fixed_text(v, 3); }

}  // namespace

const char* to_string(Rep r) noexcept {
  switch (r) {
    case Rep::Bipedal: return "bipedal";
    case Rep::Ladder: return "ladder";
    case Rep::Crawl: return "crawl";
  }
  return "?";
}

const char* to_string(TransitionKind k) noexcept {
  switch (k) {
    case TransitionKind::MountLadder: return "mount_ladder";
    case TransitionKind::DismountLadder: return "dismount_ladder";
    case TransitionKind::KneelDown: return "kneel_down";
    case TransitionKind::StandUp: return "stand_up";
  }
  return "?";
}

crawl::CrawlParams MultiGraphParams::default_multirep_crawl_params() {
  crawl::CrawlParams p;
  p.costs.distance = 2.0;
  return p;
}

MultiGraph::MultiGraph(const world::World& world, const robot::Robot& robot, footstep::FootstepSet steps,
                       MultiGraphParams params)
    : world_(world), robot_(robot), params_(std::move(params)) {
  const TransitionParams& tp = params_.transitions;
  for (const double c : {tp.mount_cost, tp.dismount_cost, tp.kneel_cost, tp.stand_cost})
    if (!(c > 0.0) || !std::isfinite(c))
      throw std::invalid_argument("multi graph: transition costs must be finite and > 0");
  if (!(tp.region_xy > 0.0) || !(tp.region_yaw > 0.0))
    throw std::invalid_argument("multi graph: region_xy and region_yaw must be > 0");
  if (!(params_.crawl.costs.distance >= 2.0))
    throw std::invalid_argument(
        "multi graph: crawl costs.distance must be >= 2 (the joint anchor's consistency needs every crawl move to "
        "cost at least twice the distance its COM travels)");
  const world::Scene& scene = world.scene();
  bipedal_ = std::make_unique<footstep::FootstepGraph>(world, robot, std::move(steps), params_.footstep);
  if (!scene.low_passages.empty()) {
    posture_ = crawl::make_crawl_posture(robot);
    crawl_ = std::make_unique<crawl::CrawlGraph>(world, robot, posture_, params_.crawl);
  }
  for (const world::Ladder& l : scene.ladders)
    ladders_.push_back(std::make_unique<ladder::LadderGraph>(world, l.name, robot, params_.ladder));
  for (std::size_t i = 0; i < ladders_.size(); ++i) build_ladder_portal(i);
  if (crawl_)
    for (std::size_t i = 0; i < scene.low_passages.size(); ++i) build_passage_portals(i);
  clear_states();
}

MultiGraph::~MultiGraph() = default;

std::optional<footstep::FootstepState> MultiGraph::level_stance(const Eigen::Vector3d& at, double yaw,
                                                                robot::RobotContext& ctx, std::string& why,
                                                                const std::string& what) {
  const footstep::StartResult st = bipedal_->add_start(at.x(), at.y(), at.z(), yaw);
  if (st.status != footstep::StartStatus::Ok) {
    why = what + ": " + st.message;
    return std::nullopt;
  }
  if (std::abs(st.state.left.z - at.z()) > kHeightTolerance || std::abs(st.state.right.z - at.z()) > kHeightTolerance) {
    why = what + " is not on a surface at height " + fmt(at.z());
    return std::nullopt;
  }
  const footstep::LiftResult lr = footstep::lift_stance(robot_, st.state.left, st.state.right, ctx);
  if (!lr.ok()) {
    why = what + " does not lift: " + lr.message;
    return std::nullopt;
  }
  return st.state;
}

std::optional<footstep::FootstepState> MultiGraph::first_level_stance(
    const std::vector<double>& distances, const std::function<Eigen::Vector3d(double)>& point, double yaw,
    robot::RobotContext& ctx, std::string& why, const std::string& where) {
  for (const double d : distances) {
    std::optional<footstep::FootstepState> st =
        level_stance(point(d), yaw, ctx, why, "standing point " + fmt(d) + where);
    if (st) return st;
  }
  return std::nullopt;
}

std::vector<ladder::LadderState> MultiGraph::find_mount_states(const LadderPortal& p) const {
  // The lower foot on rung 1, the feet at most one rung apart, the hands as low as valid.
  const ladder::LadderSpace& sp = ladders_[p.ladder]->space();
  auto lctx = sp.make_check_context();
  std::vector<std::pair<double, ladder::LadderState>> found;
  const int n = sp.rungs();
  for (int fl = 1; fl <= std::min(2, n); ++fl)
    for (int fr = 1; fr <= std::min(2, n); ++fr) {
      if (std::min(fl, fr) != 1) continue;
      for (int sl = ladder::kMinSlot; sl <= ladder::kMaxSlot; ++sl)
        for (int sr = ladder::kMinSlot; sr <= ladder::kMaxSlot; ++sr)
          for (int hl = 3; hl <= n; ++hl)
            for (int hr = 3; hr <= n; ++hr)
              for (int al = ladder::kMinSlot; al <= ladder::kMaxSlot; ++al)
                for (int ar = ladder::kMinSlot; ar <= ladder::kMaxSlot; ++ar) {
                  ladder::LadderState s;
                  s[ladder::Limb::LeftLeg] = {fl, sl};
                  s[ladder::Limb::RightLeg] = {fr, sr};
                  s[ladder::Limb::LeftArm] = {hl, al};
                  s[ladder::Limb::RightArm] = {hr, ar};
                  if (sp.check_limits(s) != ladder::LadderCheck::Ok) continue;
                  if (sp.check_state(s, *lctx) != ladder::LadderCheck::Ok) continue;
                  JointState a;
                  a.rep = Rep::Bipedal;
                  a.bipedal.left = p.approach_left;
                  a.bipedal.right = p.approach_right;
                  JointState b;
                  b.rep = Rep::Ladder;
                  b.ladder = p.ladder;
                  b.climb = s;
                  found.emplace_back(transition_cost(a, b, TransitionKind::MountLadder), s);
                }
    }
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  constexpr std::size_t kMaxMountStates = 4;
  std::vector<ladder::LadderState> out;
  for (std::size_t k = 0; k < found.size() && k < kMaxMountStates; ++k) out.push_back(found[k].second);
  return out;
}

void MultiGraph::build_ladder_portal(std::size_t i) {
  const world::Ladder& l = scene().ladders[i];
  LadderPortal p;
  p.ladder = i;
  p.name = l.name;
  p.yaw = l.pose.yaw;
  const Eigen::Vector3d u(std::cos(l.pose.yaw), std::sin(l.pose.yaw), 0.0);
  const Eigen::Vector3d foot = l.pose.position();
  auto rctx = robot_.make_context(&world_.collision());
  // The foot side: a stance in front of the ladder that lifts, and the ladder states to mount to.
  std::string why = "no standing point in front of the foot passes the footstep checks";
  if (const std::optional<footstep::FootstepState> st = first_level_stance(
          params_.transitions.approach_distances, [&](double d) -> Eigen::Vector3d { return foot - d * u; }, l.pose.yaw,
          *rctx, why, " m in front")) {
    p.approach_left = st->left;
    p.approach_right = st->right;
    p.approach = midpoint(p.approach_left, p.approach_right);
    p.mount = true;
    p.mount_states = find_mount_states(p);
    if (p.mount_states.empty()) {
      p.mount = false;
      why = "no valid ladder state with the lower foot on rung 1";
    }
  }
  portal_log_.push_back(p.name + " foot: " +
                        (p.mount
                             ? "built, approach (" + fmt(p.approach.x()) + ", " + fmt(p.approach.y()) + ", " +
                                   fmt(p.approach.z()) + "), " + std::to_string(p.mount_states.size()) + " mount states"
                             : "not built: " + why));
  // The top side: a stance on the platform beyond the top rung.
  // Step off only from high up: hands on the top two rungs and both feet on
  // the two highest rungs the hand-above-foot limit leaves (n - 3, n - 2).
  p.top_region = ladder::LadderGoal::hands_on_top(l.rungs);
  for (const ladder::Limb limb : {ladder::Limb::LeftLeg, ladder::Limb::RightLeg})
    p.top_region.min_rung[ladder::index(limb)] = std::max(1, l.rungs - 3);
  const double h = l.top_rung_height();
  why = "no standing point beyond the top passes the footstep checks";
  if (const std::optional<footstep::FootstepState> st = first_level_stance(
          params_.transitions.top_distances,
          [&](double d) -> Eigen::Vector3d {
            return foot + (h * std::tan(l.incline) + d) * u + Eigen::Vector3d(0.0, 0.0, h);
          },
          l.pose.yaw, *rctx, why, " m beyond the top")) {
    p.top_left = st->left;
    p.top_right = st->right;
    p.top = midpoint(p.top_left, p.top_right);
    p.dismount = true;
  }
  portal_log_.push_back(p.name + " top: " +
                        (p.dismount
                             ? "built, stance (" + fmt(p.top.x()) + ", " + fmt(p.top.y()) + ", " + fmt(p.top.z()) + ")"
                             : "not built: " + why));
  ladder_portals_.push_back(std::move(p));
}

void MultiGraph::build_passage_portals(std::size_t i) {
  const world::LowPassage& lp = scene().low_passages[i];
  const Eigen::Vector3d u(std::cos(lp.pose.yaw), std::sin(lp.pose.yaw), 0.0);
  auto rctx = robot_.make_context(&world_.collision());
  for (const int end : {-1, 1}) {
    PassagePortal p;
    p.passage = i;
    p.end = end;
    p.name = lp.name + " end " + (end < 0 ? "-1" : "+1");
    p.inward_yaw = footstep::wrap_angle(lp.pose.yaw + (end > 0 ? std::numbers::pi : 0.0));
    const double out_yaw = footstep::wrap_angle(p.inward_yaw + std::numbers::pi);
    const Eigen::Vector3d end_point = lp.pose.position() + end * 0.5 * lp.length * u;
    bool built = false;
    std::string why = "no point outside the end passes";
    for (const double d : params_.transitions.passage_distances) {
      const Eigen::Vector3d at = end_point + end * d * u;
      const std::optional<footstep::FootstepState> in =
          level_stance(at, p.inward_yaw, *rctx, why, fmt(d) + " m outside, facing in");
      if (!in) continue;
      const std::optional<footstep::FootstepState> out =
          level_stance(at, out_yaw, *rctx, why, fmt(d) + " m outside, facing out");
      if (!out) continue;
      const crawl::CrawlStartResult ci = crawl_->add_start(at.x(), at.y(), at.z(), p.inward_yaw);
      const crawl::CrawlStartResult co = crawl_->add_start(at.x(), at.y(), at.z(), out_yaw);
      if (ci.status != crawl::CrawlStartStatus::Ok || co.status != crawl::CrawlStartStatus::Ok) {
        why = fmt(d) + " m outside: crawling: " + (ci.status != crawl::CrawlStartStatus::Ok ? ci.message : co.message);
        continue;
      }
      const crawl::CrawlLiftResult cli = crawl::lift_crawl_state(robot_, posture_, ci.state.pose, *rctx);
      const crawl::CrawlLiftResult clo = crawl::lift_crawl_state(robot_, posture_, co.state.pose, *rctx);
      if (!cli.ok() || !clo.ok()) {
        why = fmt(d) + " m outside: the crawl posture does not lift: " + (cli.ok() ? clo.message : cli.message);
        continue;
      }
      p.in_left = in->left;
      p.in_right = in->right;
      p.out_left = out->left;
      p.out_right = out->right;
      p.crawl_in = ci.state.pose;
      p.crawl_out = co.state.pose;
      p.point = midpoint(p.in_left, p.in_right);
      built = true;
      break;
    }
    portal_log_.push_back(
        p.name + ": " +
        (built ? "built, point (" + fmt(p.point.x()) + ", " + fmt(p.point.y()) + ", " + fmt(p.point.z()) + ")"
               : "not built: " + why));
    if (built) passage_portals_.push_back(std::move(p));
  }
}

void MultiGraph::register_targets() {
  mount_ids_.assign(ladder_portals_.size(), {});
  top_ids_.assign(ladder_portals_.size(), StateId{});
  for (std::size_t i = 0; i < ladder_portals_.size(); ++i) {
    const LadderPortal& p = ladder_portals_[i];
    for (const ladder::LadderState& s : p.mount_states) {
      const ladder::LadderGraph::AddResult r = ladders_[p.ladder]->add_state(s);
      if (!r.ok()) throw std::logic_error("MultiGraph: a mount state no longer registers: " + r.message);
      mount_ids_[i].push_back(joint_ladder(p.ladder, r.id));
    }
    if (p.dismount) {
      const footstep::StartResult r = bipedal_->add_stance(p.top_left, p.top_right, footstep::Foot::Left);
      if (r.status != footstep::StartStatus::Ok)
        throw std::logic_error("MultiGraph: the dismount stance no longer registers: " + r.message);
      top_ids_[i] = joint_bipedal(r.id);
    }
  }
  crawl_in_ids_.assign(passage_portals_.size(), StateId{});
  stand_out_ids_.assign(passage_portals_.size(), StateId{});
  for (std::size_t i = 0; i < passage_portals_.size(); ++i) {
    const PassagePortal& p = passage_portals_[i];
    const crawl::CrawlStartResult c = crawl_->add_start(p.crawl_in.x, p.crawl_in.y, p.crawl_in.z, p.crawl_in.yaw);
    if (c.status != crawl::CrawlStartStatus::Ok)
      throw std::logic_error("MultiGraph: a crawl portal state no longer registers: " + c.message);
    crawl_in_ids_[i] = joint_crawl(c.id);
    const footstep::StartResult r = bipedal_->add_stance(p.out_left, p.out_right, footstep::Foot::Left);
    if (r.status != footstep::StartStatus::Ok)
      throw std::logic_error("MultiGraph: a stand-up stance no longer registers: " + r.message);
    stand_out_ids_[i] = joint_bipedal(r.id);
  }
}

void MultiGraph::clear_states() {
  bipedal_->clear_states();
  if (crawl_) crawl_->clear_states();
  for (auto& l : ladders_) l->clear_states();
  register_targets();
}

footstep::StartResult MultiGraph::add_start(double x, double y, double z, double yaw) {
  footstep::StartResult r = bipedal_->add_start_movable(x, y, z, yaw);
  if (r.status == footstep::StartStatus::Ok) r.id = joint_bipedal(r.id);
  return r;
}

StateId MultiGraph::join(std::size_t slot, StateId local) const {
  if (!local.valid()) return StateId{};
  const std::uint64_t v = static_cast<std::uint64_t>(local.value()) * slots() + slot;
  if (v >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("MultiGraph: too many states");
  return StateId{static_cast<std::uint32_t>(v)};
}

Rep MultiGraph::rep(StateId s) const noexcept {
  const std::size_t k = slot_of(s);
  return k == 0 ? Rep::Bipedal : (k == 1 ? Rep::Crawl : Rep::Ladder);
}

StateId MultiGraph::local(StateId s) const noexcept { return StateId{static_cast<std::uint32_t>(s.value() / slots())}; }

std::size_t MultiGraph::ladder_of(StateId s) const noexcept {
  const std::size_t k = slot_of(s);
  return k >= 2 ? k - 2 : 0;
}

JointState MultiGraph::state(StateId s) const {
  JointState j;
  j.rep = rep(s);
  const StateId l = local(s);
  switch (j.rep) {
    case Rep::Bipedal: j.bipedal = bipedal_->state(l); break;
    case Rep::Crawl: j.crawl = crawl_->state(l); break;
    case Rep::Ladder:
      j.ladder = ladder_of(s);
      j.climb = ladders_.at(j.ladder)->state(l);
      break;
  }
  return j;
}

Eigen::Vector3d MultiGraph::anchor_point(const JointState& s) const {
  switch (s.rep) {
    case Rep::Bipedal: return midpoint(s.bipedal.left, s.bipedal.right);
    case Rep::Crawl: return s.crawl.pose.position();
    case Rep::Ladder: {
      const ladder::LadderSpace& sp = ladders_.at(s.ladder)->space();
      return 0.5 * (sp.contact_point(ladder::Limb::LeftLeg, s.climb[ladder::Limb::LeftLeg]) +
                    sp.contact_point(ladder::Limb::RightLeg, s.climb[ladder::Limb::RightLeg]));
    }
  }
  return Eigen::Vector3d::Zero();
}

double MultiGraph::transition_base_cost(TransitionKind k) const {
  const TransitionParams& t = params_.transitions;
  switch (k) {
    case TransitionKind::MountLadder: return t.mount_cost;
    case TransitionKind::DismountLadder: return t.dismount_cost;
    case TransitionKind::KneelDown: return t.kneel_cost;
    case TransitionKind::StandUp: return t.stand_cost;
  }
  return t.mount_cost;
}

double MultiGraph::transition_cost(const JointState& from, const JointState& to, TransitionKind k) const {
  return transition_base_cost(k) + 2.0 * (anchor_point(from) - anchor_point(to)).norm();
}

std::vector<MultiGraph::Transition> MultiGraph::transitions_from(const JointState& s) const {
  std::vector<Transition> out;
  switch (s.rep) {
    case Rep::Bipedal:
      for (std::size_t i = 0; i < ladder_portals_.size(); ++i)
        for (std::size_t k = 0; k < mount_ids_[i].size(); ++k) out.push_back({TransitionKind::MountLadder, i, k});
      for (std::size_t i = 0; i < passage_portals_.size(); ++i) out.push_back({TransitionKind::KneelDown, i, 0});
      break;
    case Rep::Ladder:
      for (std::size_t i = 0; i < ladder_portals_.size(); ++i)
        if (ladder_portals_[i].ladder == s.ladder && ladder_portals_[i].dismount)
          out.push_back({TransitionKind::DismountLadder, i, 0});
      break;
    case Rep::Crawl:
      for (std::size_t i = 0; i < passage_portals_.size(); ++i) out.push_back({TransitionKind::StandUp, i, 0});
      break;
  }
  return out;
}

StateId MultiGraph::transition_target(const Transition& t) const {
  switch (t.kind) {
    case TransitionKind::MountLadder: return mount_ids_.at(t.portal).at(t.target);
    case TransitionKind::DismountLadder: return top_ids_.at(t.portal);
    case TransitionKind::KneelDown: return crawl_in_ids_.at(t.portal);
    case TransitionKind::StandUp: return stand_out_ids_.at(t.portal);
  }
  return StateId{};
}

std::string MultiGraph::check_transition(const JointState& s, const Transition& t, GraphContext& gctx) const {
  const TransitionParams& tp = params_.transitions;
  const auto stance_in_region = [&](const Eigen::Vector3d& point, double yaw) -> std::string {
    const Eigen::Vector3d mid = midpoint(s.bipedal.left, s.bipedal.right);
    if ((mid.head<2>() - point.head<2>()).norm() > tp.region_xy)
      return "the stance midpoint is " + fmt((mid.head<2>() - point.head<2>()).norm()) + " m from the portal point";
    if (std::abs(s.bipedal.left.z - point.z()) > kHeightTolerance ||
        std::abs(s.bipedal.right.z - point.z()) > kHeightTolerance)
      return "a foot is not at the portal's height";
    if (angle_diff(s.bipedal.left.yaw, yaw) > tp.region_yaw || angle_diff(s.bipedal.right.yaw, yaw) > tp.region_yaw)
      return "a foot's heading is more than region_yaw from the portal's";
    return "";
  };
  MultiContext& ctx = as_multi(gctx);
  switch (t.kind) {
    case TransitionKind::MountLadder:
    case TransitionKind::KneelDown: {
      if (s.rep != Rep::Bipedal) return "not a bipedal state";
      std::string why;
      if (t.kind == TransitionKind::MountLadder) {
        const LadderPortal& p = ladder_portals_.at(t.portal);
        if (!p.mount) return "the ladder's foot side has no portal";
        why = stance_in_region(p.approach, p.yaw);
      } else {
        const PassagePortal& p = passage_portals_.at(t.portal);
        why = stance_in_region(p.point, p.inward_yaw);
      }
      if (!why.empty()) return why;
      const footstep::LiftResult lr = footstep::lift_stance(robot_, s.bipedal.left, s.bipedal.right, *ctx.robot);
      if (!lr.ok()) return "the stance does not lift: " + lr.message;
      return "";
    }
    case TransitionKind::DismountLadder: {
      if (s.rep != Rep::Ladder) return "not a ladder state";
      const LadderPortal& p = ladder_portals_.at(t.portal);
      if (!p.dismount || p.ladder != s.ladder) return "no dismount portal on this ladder";
      if (!p.top_region.contains(s.climb)) return "the hands are not on the top rungs";
      // The ladder state passed the graph's kinematic check (a lift at its placement) when it was generated.
      return "";
    }
    case TransitionKind::StandUp: {
      if (s.rep != Rep::Crawl) return "not a crawl state";
      const PassagePortal& p = passage_portals_.at(t.portal);
      const double d = (s.crawl.pose.planar() - p.crawl_out.planar()).norm();
      if (d > tp.region_xy) return "the COM is " + fmt(d) + " m from the portal point";
      if (std::abs(s.crawl.pose.z - p.crawl_out.z) > kHeightTolerance) return "not at the portal's height";
      if (angle_diff(s.crawl.pose.yaw, p.crawl_out.yaw) > tp.region_yaw) return "not heading out of the passage";
      const crawl::CrawlLiftResult lr = crawl::lift_crawl_state(robot_, posture_, s.crawl.pose, *ctx.robot);
      if (!lr.ok()) return "the crawl state does not lift: " + lr.message;
      return "";
    }
  }
  return "unknown transition";
}

std::unique_ptr<GraphContext> MultiGraph::make_context() const {
  auto c = std::make_unique<MultiContext>();
  c->bipedal = bipedal_->make_context();
  if (crawl_) c->crawl = crawl_->make_context();
  for (const auto& l : ladders_) c->ladders.push_back(l->make_context());
  c->robot = robot_.make_context(&world_.collision());
  if (edge_check_) c->edge_check = edge_check_->make_context();
  return c;
}

std::size_t MultiGraph::state_capacity() const {
  std::size_t cap = 0;
  const auto take = [&](std::size_t slot, std::size_t sub) {
    if (sub > 0) cap = std::max(cap, (sub - 1) * slots() + slot + 1);
  };
  take(0, bipedal_->state_capacity());
  if (crawl_) take(1, crawl_->state_capacity());
  for (std::size_t i = 0; i < ladders_.size(); ++i) take(2 + i, ladders_[i]->state_capacity());
  return cap;
}

bool MultiGraph::is_valid_state(StateId s) const {
  if (!s.valid()) return false;
  const StateId l = local(s);
  switch (rep(s)) {
    case Rep::Bipedal: return bipedal_->is_valid_state(l);
    case Rep::Crawl: return crawl_ && crawl_->is_valid_state(l);
    case Rep::Ladder: return ladder_of(s) < ladders_.size() && ladders_[ladder_of(s)]->is_valid_state(l);
  }
  return false;
}

double MultiGraph::min_edge_cost() const {
  const TransitionParams& t = params_.transitions;
  double m = std::min({bipedal_->min_edge_cost(), t.mount_cost, t.dismount_cost, t.kneel_cost, t.stand_cost});
  if (crawl_) m = std::min(m, crawl_->min_edge_cost());
  for (const auto& l : ladders_) m = std::min(m, l->min_edge_cost());
  return m;
}

std::size_t MultiGraph::candidate_count(StateId s) const {
  const StateId l = local(s);
  std::size_t sub = 0;
  std::size_t trans = 0;
  switch (rep(s)) {
    case Rep::Bipedal:
      sub = bipedal_->candidate_count(l);
      for (const auto& m : mount_ids_) trans += m.size();
      trans += passage_portals_.size();
      break;
    case Rep::Crawl:
      sub = crawl_->candidate_count(l);
      trans = passage_portals_.size();
      break;
    case Rep::Ladder:
      sub = ladders_.at(ladder_of(s))->candidate_count(l);
      for (const LadderPortal& p : ladder_portals_) trans += (p.ladder == ladder_of(s) && p.dismount) ? 1U : 0U;
      break;
  }
  return sub + trans;
}

bool MultiGraph::evaluate_candidate(StateId s, std::size_t k, GraphContext& gctx, Edge& out) const {
  MultiContext& ctx = as_multi(gctx);
  const StateId l = local(s);
  const std::size_t slot = slot_of(s);
  const Graph* sub = nullptr;
  GraphContext* sub_ctx = nullptr;
  switch (rep(s)) {
    case Rep::Bipedal:
      sub = bipedal_.get();
      sub_ctx = ctx.bipedal.get();
      break;
    case Rep::Crawl:
      sub = crawl_.get();
      sub_ctx = ctx.crawl.get();
      break;
    case Rep::Ladder:
      sub = ladders_.at(ladder_of(s)).get();
      sub_ctx = ctx.ladders.at(ladder_of(s)).get();
      break;
  }
  const std::size_t n = sub->candidate_count(l);
  if (k < n) {
    Edge e;
    if (!sub->evaluate_candidate(l, k, *sub_ctx, e)) return false;
    if (edge_check_ && rep(s) == Rep::Bipedal) {
      if (!ctx.edge_check) throw std::logic_error("MultiGraph: the bipedal edge check was set after this context");
      if (!edge_check_->keep(bipedal_->state(l), bipedal_->state(e.to), *ctx.edge_check)) return false;
    }
    out.to = join(slot, e.to);
    out.cost = e.cost;
    return true;
  }
  const JointState js = state(s);
  const std::vector<Transition> ts = transitions_from(js);
  if (k - n >= ts.size()) return false;
  const Transition& t = ts[k - n];
  if (!check_transition(js, t, gctx).empty()) return false;
  const StateId to = transition_target(t);
  out.to = to;
  out.cost = transition_cost(js, state(to), t.kind);
  return true;
}

void MultiGraph::successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const {
  const std::size_t n = candidate_count(s);
  Edge e;
  for (std::size_t k = 0; k < n; ++k)
    if (evaluate_candidate(s, k, ctx, e)) out.push_back(e);
}

std::string MultiGraph::representation_name(RepresentationId r) const {
  return r < kRepCount ? to_string(static_cast<Rep>(r)) : "rep" + std::to_string(r);
}

std::string MultiGraph::describe(StateId s) const {
  const StateId l = local(s);
  switch (rep(s)) {
    case Rep::Bipedal: return "bipedal " + bipedal_->describe(l);
    case Rep::Crawl: return "crawl " + crawl_->describe(l);
    case Rep::Ladder: return "ladder " + ladders_.at(ladder_of(s))->describe(l);
  }
  return "?";
}

}  // namespace mrmha::multirep
