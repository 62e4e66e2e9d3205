#include "mrmha/multirep/validator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mrmha/crawl/lift.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/ladder/lift.h"
#include "mrmha/world/geometry.h"

namespace mrmha::multirep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEps = 1e-9;

std::string num(double v) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.3f", v);
  return buf.data();
}

std::string idx(std::size_t i) { return std::to_string(i); }

/// The parts (strings, string literals) joined.
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(std::string_view(parts)), ...);
  return out;
}

// Own names (no dependence on MultiGraph's to_string()).
const char* rep_name(Rep r) {
  switch (r) {
    case Rep::Bipedal: return "bipedal";
    case Rep::Ladder: return "ladder";
    case Rep::Crawl: return "crawl";
  }
  return "?";
}
const char* kind_name(TransitionKind k) {
  switch (k) {
    case TransitionKind::MountLadder: return "mount_ladder";
    case TransitionKind::DismountLadder: return "dismount_ladder";
    case TransitionKind::KneelDown: return "kneel_down";
    case TransitionKind::StandUp: return "stand_up";
  }
  return "?";
}
bool valid_rep(Rep r) { return r == Rep::Bipedal || r == Rep::Ladder || r == Rep::Crawl; }

/// The transition a pair of representations needs (none for the same one, ladder <-> crawl).
std::optional<TransitionKind> kind_for(Rep a, Rep b) {
  if (a == Rep::Bipedal && b == Rep::Ladder) return TransitionKind::MountLadder;
  if (a == Rep::Ladder && b == Rep::Bipedal) return TransitionKind::DismountLadder;
  if (a == Rep::Bipedal && b == Rep::Crawl) return TransitionKind::KneelDown;
  if (a == Rep::Crawl && b == Rep::Bipedal) return TransitionKind::StandUp;
  return std::nullopt;
}

double wrap(double a) { return footstep::wrap_angle(a); }

Eigen::Vector2d midpoint(const footstep::FootstepState& s) { return 0.5 * (s.left.planar() + s.right.planar()); }

/// Circular mean of the feet's headings.
double stance_heading(const footstep::FootstepState& s) {
  const double sn = std::sin(s.left.yaw) + std::sin(s.right.yaw);
  const double c = std::cos(s.left.yaw) + std::cos(s.right.yaw);
  if (sn * sn + c * c < 1e-18) return wrap(s.left.yaw);
  return std::atan2(sn, c);
}

std::string describe_rep(const JointState& s, const world::Scene& scene) {
  std::string out = rep_name(s.rep);
  if (s.rep == Rep::Ladder)
    out += s.ladder < scene.ladders.size() ? " '" + scene.ladders[s.ladder].name + "'" : " #" + idx(s.ladder);
  return out;
}

/// An end of a low passage: the passage's pose -/+ length / 2 along its yaw.
struct PassageEnd {
  std::size_t passage = 0;
  int end = 1;
  Eigen::Vector2d point{0.0, 0.0};
};
PassageEnd passage_end(const world::Scene& scene, std::size_t p, int end) {
  const world::LowPassage& lp = scene.low_passages[p];
  const Eigen::Vector2d axis(std::cos(lp.pose.yaw), std::sin(lp.pose.yaw));
  return {p, end, Eigen::Vector2d(lp.pose.x, lp.pose.y) + (0.5 * lp.length * end) * axis};
}

/// "<passage> end +1" / "<passage> end -1" (also "end 1"); nullopt when it names no end of the scene.
std::optional<PassageEnd> parse_portal(const world::Scene& scene, const std::string& portal) {
  const std::size_t at = portal.rfind(" end ");
  if (at == std::string::npos) return std::nullopt;
  const std::string name = portal.substr(0, at);
  const std::string e = portal.substr(at + 5);
  int end = 0;
  if (e == "+1" || e == "1") end = 1;
  if (e == "-1") end = -1;
  if (end == 0) return std::nullopt;
  for (std::size_t p = 0; p < scene.low_passages.size(); ++p) {
    if (scene.low_passages[p].name == name) return passage_end(scene, p, end);
  }
  return std::nullopt;
}

}  // namespace

std::string MultiValidationReport::summary() const {
  std::string out;
  for (const MultiViolation& v : violations) out += v.what + "\n";
  return out;
}

bool MultiValidationReport::has(std::size_t state, const std::string& text) const {
  return std::any_of(violations.begin(), violations.end(), [&](const MultiViolation& v) {
    return v.state == state && v.what.find(text) != std::string::npos;
  });
}

MultiPlanValidator::MultiPlanValidator(world::Scene scene, const humanoid::Robot& robot, footstep::FootstepSet steps,
                                       MultiValidateOptions options)
    : scene_(std::move(scene)), robot_(robot), steps_(std::move(steps)), options_(std::move(options)) {
  options_.footstep.lift_options.mode = humanoid::CollisionMode::Exact;
  options_.ladder.params = options_.params.ladder;
  options_.ladder.lift_options.posture = options_.params.ladder.posture;
  options_.ladder.lift_options.mode = humanoid::CollisionMode::Exact;
  options_.crawl.lift_options.mode = humanoid::CollisionMode::Exact;
  for (const double v :
       {options_.cost_tolerance, options_.mount_min, options_.mount_max, options_.mount_lateral, options_.mount_yaw,
        options_.height_tolerance, options_.dismount_along, options_.dismount_lateral, options_.passage_xy,
        options_.passage_end_distance, options_.passage_yaw, options_.start_xy, options_.start_yaw}) {
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument("MultiValidateOptions: every tolerance and distance must be finite and >= 0");
  }
  bipedal_ = std::make_unique<footstep::PlanValidator>(scene_, robot_, steps_, options_.footstep);
  for (const world::Ladder& l : scene_.ladders)
    ladders_.push_back(std::make_unique<ladder::LadderValidator>(scene_, l.name, robot_, options_.ladder));
  if (!scene_.low_passages.empty()) {
    posture_ = options_.posture ? *options_.posture : crawl::make_crawl_posture(robot_);
    crawl_ = std::make_unique<crawl::CrawlPlanValidator>(scene_, robot_, *posture_, options_.params.crawl.limits,
                                                         options_.crawl);
  }
  world_ = std::make_unique<world::CollisionWorld>(scene_);
  rung_solids_.resize(scene_.ladders.size());
  for (std::size_t i = 0; i < scene_.ladders.size(); ++i)
    rung_solids_[i].assign(static_cast<std::size_t>(std::max(0, scene_.ladders[i].rungs)), humanoid::kNone);
  for (std::size_t i = 0; i < world_->solids().size(); ++i) {
    const world::Solid& s = world_->solids()[i];
    if (s.element.kind == world::ElementKind::Ladder && s.role == world::SolidRole::Rung &&
        s.element.index < rung_solids_.size() && s.part < rung_solids_[s.element.index].size())
      rung_solids_[s.element.index][s.part] = i;
  }
  ctx_ = robot_.make_context(world_.get());
}

MultiPlanValidator::~MultiPlanValidator() = default;

Eigen::Vector3d MultiPlanValidator::anchor_point(const JointState& s) const {
  switch (s.rep) {
    case Rep::Bipedal: return 0.5 * (s.bipedal.left.position() + s.bipedal.right.position());
    case Rep::Ladder: {
      if (s.ladder >= ladders_.size()) return Eigen::Vector3d::Constant(kNaN);
      const ladder::LadderValidator& v = *ladders_[s.ladder];
      return 0.5 * (v.contact_pose(humanoid::Limb::LeftLeg, s.climb[humanoid::Limb::LeftLeg]).position() +
                    v.contact_pose(humanoid::Limb::RightLeg, s.climb[humanoid::Limb::RightLeg]).position());
    }
    case Rep::Crawl: return s.crawl.pose.position();
  }
  return Eigen::Vector3d::Constant(kNaN);
}

MultiValidationReport MultiPlanValidator::validate(const MultiPlanReport& plan, const std::string& goal) const {
  return run(plan, goal, std::nullopt);
}

MultiValidationReport MultiPlanValidator::validate(const MultiPlanReport& plan, const MultiPlanRequest& request) const {
  return run(plan, request.goal, Start{request.x, request.y, request.yaw});
}

MultiValidationReport MultiPlanValidator::run(const MultiPlanReport& plan, const std::string& goal_name,
                                              const std::optional<Start>& start) const {
  const world::Goal* goal = scene_.find_goal(goal_name);
  if (goal == nullptr)
    throw std::invalid_argument("MultiPlanValidator: scene '" + scene_.name + "' has no goal '" + goal_name + "'");
  const MultiValidateOptions& o = options_;
  const TransitionParams& tp = o.params.transitions;
  MultiValidationReport rep;
  const auto fail = [&rep](std::size_t i, const std::string& what) {
    rep.ok = false;
    rep.violations.push_back({i, "state " + idx(i) + ": " + what});
  };

  const std::vector<JointState>& states = plan.states;
  if (plan.status != PlanStatus::Solved)
    fail(0, std::string("plan status '") + footstep::to_string(plan.status) + "', not solved");
  if (states.empty()) {
    fail(0, "the plan has no states");
    return rep;
  }
  const std::size_t n = states.size();
  const std::size_t edges = n - 1;
  const bool costs_sized = plan.edge_costs.size() == edges;
  if (!costs_sized)
    fail(0, "edge_costs has " + idx(plan.edge_costs.size()) + " entries for " + idx(n) + " states (want " + idx(edges) +
                ")");

  // --- the states themselves
  std::vector<bool> sound(n, true);  // a representation and (on a ladder) a ladder of the scene
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid_rep(states[i].rep)) {
      fail(i, "representation " + idx(static_cast<std::size_t>(states[i].rep)) + " is none of bipedal, ladder, crawl");
      sound[i] = false;
    } else if (states[i].rep == Rep::Ladder && states[i].ladder >= scene_.ladders.size()) {
      fail(i, "ladder " + idx(states[i].ladder) + " out of range (the scene has " + idx(scene_.ladders.size()) +
                  " ladders)");
      sound[i] = false;
    } else if (states[i].rep == Rep::Crawl && !crawl_) {
      fail(i, "a crawl state, but the scene has no low passage");
      sound[i] = false;
    }
  }
  // Whether edge i changes the representation (or the ladder).
  const auto changes = [&states](std::size_t i) {
    return states[i].rep != states[i + 1].rep ||
           (states[i].rep == Rep::Ladder && states[i].ladder != states[i + 1].ladder);
  };

  // --- transition records: at most one per edge, in order, exactly at the changes
  std::vector<std::ptrdiff_t> record_at(edges, -1);
  for (std::size_t k = 0; k < plan.transitions.size(); ++k) {
    const TransitionRecord& t = plan.transitions[k];
    if (t.from >= edges) {
      fail(std::min(t.from, n - 1), "transition record " + idx(k) + " (" + kind_name(t.kind) + ") from state " +
                                        idx(t.from) + ": no edge leaves it (" + idx(n) + " states)");
      continue;
    }
    if (k > 0 && t.from <= plan.transitions[k - 1].from)
      fail(t.from, "transition record " + idx(k) + " from state " + idx(t.from) + " is not after record " + idx(k - 1) +
                       " (from state " + idx(plan.transitions[k - 1].from) + ")");
    if (record_at[t.from] >= 0) {
      fail(t.from, "transition records " + idx(static_cast<std::size_t>(record_at[t.from])) + " and " + idx(k) +
                       " on one edge");
      continue;
    }
    record_at[t.from] = static_cast<std::ptrdiff_t>(k);
  }
  for (std::size_t i = 0; i < edges; ++i) {
    if (!sound[i] || !sound[i + 1]) continue;
    const std::string pair = describe_rep(states[i], scene_) + " -> " + describe_rep(states[i + 1], scene_);
    if (changes(i)) {
      const std::optional<TransitionKind> want = kind_for(states[i].rep, states[i + 1].rep);
      if (!want) {
        fail(i, "no transition connects " + pair);
        continue;
      }
      if (record_at[i] < 0) {
        fail(i, "representation change " + pair + " without a transition record (want " + kind_name(*want) + ")");
        continue;
      }
      const TransitionRecord& t = plan.transitions[static_cast<std::size_t>(record_at[i])];
      if (t.kind != *want)
        fail(i, std::string("transition kind ") + kind_name(t.kind) + ", but " + pair + " is " + kind_name(*want));
    } else if (record_at[i] >= 0) {
      const TransitionRecord& t = plan.transitions[static_cast<std::size_t>(record_at[i])];
      fail(i, "transition record " + idx(static_cast<std::size_t>(record_at[i])) + " (" + kind_name(t.kind) +
                  ") where the representation does not change (" + pair + ")");
    }
  }

  // --- segments: in order, in one representation, covering the non-transition edges once
  std::vector<std::ptrdiff_t> segment_of(edges, -1);
  std::vector<bool> well_formed(plan.segments.size(), false);
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& sg = plan.segments[k];
    const std::string name = "segment " + idx(k) + " (" + rep_name(sg.rep) + ")";
    if (sg.first >= sg.last || sg.last >= n) {
      fail(std::min(sg.first, n - 1), name + ": states " + idx(sg.first) + ".." + idx(sg.last) +
                                          " are no run of edges of the plan (" + idx(n) + " states)");
      continue;
    }
    if (k > 0 && sg.first < plan.segments[k - 1].last)
      fail(sg.first, name + " starts at state " + idx(sg.first) + ", before segment " + idx(k - 1) + " ends (state " +
                         idx(plan.segments[k - 1].last) + ")");
    bool good = true;
    for (std::size_t j = sg.first; j <= sg.last; ++j) {
      if (states[j].rep != sg.rep) {
        fail(j, name + " holds a " + describe_rep(states[j], scene_) + " state");
        good = false;
      } else if (sg.rep == Rep::Ladder && states[j].ladder != states[sg.first].ladder) {
        fail(j, name + " holds states of two ladders (" + describe_rep(states[sg.first], scene_) + " and " +
                    describe_rep(states[j], scene_) + ")");
        good = false;
      }
      if (!sound[j]) good = false;
    }
    if (good && sg.rep == Rep::Ladder && sg.element != scene_.ladders[states[sg.first].ladder].name)
      fail(sg.first, name + " element '" + sg.element + "' is not its ladder '" +
                         scene_.ladders[states[sg.first].ladder].name + "'");
    double sum = 0.0;
    for (std::size_t e = sg.first; e < sg.last; ++e) {
      if (segment_of[e] >= 0)
        fail(e,
             "edge " + idx(e) + " is in segments " + idx(static_cast<std::size_t>(segment_of[e])) + " and " + idx(k));
      else
        segment_of[e] = static_cast<std::ptrdiff_t>(k);
      if (record_at[e] >= 0)
        fail(e, "edge " + idx(e) + " is in " + name + " and is transition record " +
                    idx(static_cast<std::size_t>(record_at[e])));
      if (costs_sized) sum += plan.edge_costs[e];
    }
    if (costs_sized && std::abs(sum - sg.cost) > o.cost_tolerance)
      fail(sg.first, name + " cost " + num(sg.cost) + " != " + num(sum) + ", the sum of its edge costs");
    well_formed[k] = good;
  }
  for (std::size_t e = 0; e < edges; ++e) {
    if (segment_of[e] < 0 && record_at[e] < 0 && !changes(e))
      fail(e,
           "edge " + idx(e) + " (" + describe_rep(states[e], scene_) + ") is in no segment and no transition record");
  }

  // --- each run by its representation's validator: the well-formed segments, then the states none covers
  std::vector<bool> covered(n, false);
  struct Run {
    std::size_t first, last;
    bool in_plan;
    std::size_t segment;
  };
  std::vector<Run> runs;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    if (!well_formed[k]) continue;
    runs.push_back({plan.segments[k].first, plan.segments[k].last, true, k});
    for (std::size_t j = plan.segments[k].first; j <= plan.segments[k].last; ++j) covered[j] = true;
  }
  for (std::size_t i = 0; i < n;) {
    if (covered[i] || !sound[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < n && !covered[j + 1] && sound[j + 1] && !changes(j)) ++j;
    runs.push_back({i, j, false, 0});
    i = j + 1;
  }
  std::sort(runs.begin(), runs.end(),
            [](const Run& a, const Run& b) { return a.first != b.first ? a.first < b.first : a.last < b.last; });
  for (const Run& r : runs) {
    SegmentCheck sc;
    sc.rep = states[r.first].rep;
    sc.first = r.first;
    sc.last = r.last;
    sc.in_plan = r.in_plan;
    const std::string prefix = (r.in_plan ? std::string(rep_name(sc.rep)) + " segment " + idx(r.segment)
                                          : std::string(rep_name(sc.rep)) + " states outside the segments") +
                               " (states " + idx(r.first) + ".." + idx(r.last) + "): ";
    const auto forward = [&](std::size_t local, const std::string& what) { fail(r.first + local, prefix + what); };
    switch (sc.rep) {
      case Rep::Bipedal: {
        std::vector<footstep::FootstepState> sub;
        for (std::size_t j = r.first; j <= r.last; ++j) sub.push_back(states[j].bipedal);
        const footstep::ValidationReport v = bipedal_->validate(sub);
        for (const footstep::Violation& x : v.violations) forward(x.step, x.what);
        sc.ok = v.ok;
        sc.violations = v.violations.size();
        sc.lifted = v.lifted;
        sc.cost = footstep::plan_cost(steps_, sub);
        break;
      }
      case Rep::Ladder: {
        std::vector<ladder::LadderState> sub;
        for (std::size_t j = r.first; j <= r.last; ++j) sub.push_back(states[j].climb);
        const ladder::LadderValidator& lv = *ladders_[states[r.first].ladder];
        const ladder::LadderValidationReport v = lv.validate(sub);
        for (const ladder::LadderViolation& x : v.violations) forward(x.state, x.what);
        sc.ok = v.ok;
        sc.violations = v.violations.size();
        sc.lifted = v.lifted;
        sc.cost = lv.plan_cost(sub);
        break;
      }
      case Rep::Crawl: {
        std::vector<crawl::CrawlState> sub;
        for (std::size_t j = r.first; j <= r.last; ++j) sub.push_back(states[j].crawl);
        const crawl::CrawlValidationReport v = crawl_->validate(sub);
        for (const crawl::CrawlViolation& x : v.violations) forward(x.index, x.what);
        sc.ok = v.ok;
        sc.violations = v.violations.size();
        sc.lifted = v.lifted;
        sc.cost = crawl::crawl_plan_cost(o.params.crawl.costs, sub);
        break;
      }
    }
    rep.lifted[static_cast<std::size_t>(sc.rep)] += sc.lifted;
    rep.segments.push_back(sc);
  }

  // --- the transitions, from the scene's definitions
  const auto lift_side = [&](std::size_t j, const std::string& kind) {
    const JointState& s = states[j];
    std::string why;
    switch (s.rep) {
      case Rep::Bipedal: {
        const footstep::LiftResult r =
            footstep::lift_stance(robot_, s.bipedal.left, s.bipedal.right, *ctx_, o.footstep.lift_options);
        if (!r.ok()) why = std::string(footstep::to_string(r.failure)) + ": " + r.message;
        break;
      }
      case Rep::Ladder: {
        ladder::LadderContacts c;
        c.ladder = scene_.ladders[s.ladder];
        for (const humanoid::Limb l : humanoid::kAllLimbs) {
          const ladder::Contact ct = s.climb[l];
          if (ct.rung < 1 || ct.rung > c.ladder.rungs) {
            why = std::string(humanoid::to_string(l)) + " rung " + std::to_string(ct.rung) + " outside 1.." +
                  std::to_string(c.ladder.rungs);
            break;
          }
          c.targets[ladder::index(l)] = ladders_[s.ladder]->contact_pose(l, ct).transform();
          c.touching[ladder::index(l)] = rung_solids_[s.ladder][static_cast<std::size_t>(ct.rung - 1)];
        }
        if (!why.empty()) break;
        const ladder::LadderLiftResult r = ladder::lift_ladder_state(robot_, c, *ctx_, o.ladder.lift_options);
        if (!r.ok()) why = std::string(ladder::to_string(r.failure)) + ": " + r.message;
        break;
      }
      case Rep::Crawl: {
        const crawl::CrawlLiftResult r =
            crawl::lift_crawl_state(robot_, *posture_, s.crawl.pose, *ctx_, o.crawl.lift_options);
        if (!r.ok()) why = std::string(crawl::to_string(r.failure)) + ": " + r.message;
        break;
      }
    }
    if (why.empty())
      ++rep.transition_lifts;
    else
      fail(j, kind + ": the " + rep_name(s.rep) + " side does not lift (" + why + ")");
  };

  const auto feet_checks = [&](std::size_t j, const std::string& kind, const footstep::FootstepState& st, double height,
                               double yaw, const std::string& where) {
    for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
      const footstep::FootPose& p = st.foot(f);
      const double dyaw = std::abs(wrap(p.yaw - yaw));
      if (dyaw > o.mount_yaw + kEps)
        fail(j, cat(kind, ": ", footstep::to_string(f), " foot heading ", num(dyaw), " rad from the yaw ", num(yaw),
                    " of ", where, ", more than ", num(o.mount_yaw)));
      if (std::abs(p.z - height) > o.height_tolerance + kEps)
        fail(j, cat(kind, ": ", footstep::to_string(f), " foot at height ", num(p.z), ", not at the height ",
                    num(height), " of ", where, " (+- ", num(o.height_tolerance), ")"));
    }
  };

  for (std::size_t i = 0; i < edges; ++i) {
    if (!sound[i] || !sound[i + 1] || !changes(i)) continue;
    const std::optional<TransitionKind> kind = kind_for(states[i].rep, states[i + 1].rep);
    if (!kind) continue;  // reported above
    const TransitionRecord* record =
        record_at[i] >= 0 ? &plan.transitions[static_cast<std::size_t>(record_at[i])] : nullptr;
    if (record) ++rep.transitions;
    const std::string kn = kind_name(*kind);
    switch (*kind) {
      case TransitionKind::MountLadder: {
        const footstep::FootstepState& st = states[i].bipedal;
        const ladder::LadderState& to = states[i + 1].climb;
        const world::Ladder& lad = scene_.ladders[states[i + 1].ladder];
        const std::string where = "ladder '" + lad.name + "'";
        if (record && record->portal != lad.name)
          fail(i, kn + ": portal '" + record->portal + "' is not the ladder mounted ('" + lad.name + "')");
        const Eigen::Vector2d axis(std::cos(lad.pose.yaw), std::sin(lad.pose.yaw));
        const Eigen::Vector2d perp(-axis.y(), axis.x());
        const Eigen::Vector2d rel = midpoint(st) - Eigen::Vector2d(lad.pose.x, lad.pose.y);
        const double behind = -rel.dot(axis);
        const double lateral = std::abs(rel.dot(perp));
        if (behind < o.mount_min - kEps || behind > o.mount_max + kEps)
          fail(i, cat(kn, ": stance midpoint ", num(behind), " m behind the foot of ", where, ", outside ",
                      num(o.mount_min), "..", num(o.mount_max)));
        if (lateral > o.mount_lateral + kEps)
          fail(i, cat(kn, ": stance midpoint ", num(lateral), " m from the axis of ", where, ", more than ",
                      num(o.mount_lateral)));
        feet_checks(i, kn, st, lad.pose.z, lad.pose.yaw, "the foot of " + where);
        const int lower = std::min(to[humanoid::Limb::LeftLeg].rung, to[humanoid::Limb::RightLeg].rung);
        if (lower != 1)
          fail(i + 1, cat(kn, ": the lower foot on rung ", std::to_string(lower), ", not on rung 1 of ", where));
        break;
      }
      case TransitionKind::DismountLadder: {
        const ladder::LadderState& from = states[i].climb;
        const footstep::FootstepState& st = states[i + 1].bipedal;
        const world::Ladder& lad = scene_.ladders[states[i].ladder];
        const std::string where = "ladder '" + lad.name + "'";
        if (record && record->portal != lad.name)
          fail(i, kn + ": portal '" + record->portal + "' is not the ladder left ('" + lad.name + "')");
        for (const humanoid::Limb l : {humanoid::Limb::LeftArm, humanoid::Limb::RightArm}) {
          const int r = from[l].rung;
          if (r < lad.rungs - 1 || r > lad.rungs)
            fail(i,
                 cat(kn, ": ", humanoid::to_string(l), " on rung ", std::to_string(r), ", not on the top two rungs (",
                     std::to_string(lad.rungs - 1), "..", std::to_string(lad.rungs), ") of ", where));
        }
        const Eigen::Vector2d axis(std::cos(lad.pose.yaw), std::sin(lad.pose.yaw));
        const Eigen::Vector2d perp(-axis.y(), axis.x());
        const double th = lad.top_rung_height();
        const Eigen::Vector2d top = Eigen::Vector2d(lad.pose.x, lad.pose.y) + (th * std::tan(lad.incline)) * axis;
        const Eigen::Vector2d rel = midpoint(st) - top;
        const double along = rel.dot(axis);
        const double lateral = std::abs(rel.dot(perp));
        if (along <= 0.0 || along > o.dismount_along + kEps)
          fail(i + 1, cat(kn, ": stance midpoint ", num(along), " m beyond the top rung of ", where, ", outside (0, ",
                          num(o.dismount_along), "]"));
        if (lateral > o.dismount_lateral + kEps)
          fail(i + 1, cat(kn, ": stance midpoint ", num(lateral), " m from the axis of ", where, ", more than ",
                          num(o.dismount_lateral)));
        feet_checks(i + 1, kn, st, lad.pose.z + th, lad.pose.yaw, "the top rung of " + where);
        break;
      }
      case TransitionKind::KneelDown:
      case TransitionKind::StandUp: {
        const bool kneel = *kind == TransitionKind::KneelDown;
        const std::size_t si = kneel ? i : i + 1;  // the stance
        const std::size_t ci = kneel ? i + 1 : i;  // the crawl state
        const footstep::FootstepState& st = states[si].bipedal;
        const crawl::CrawlPose& cp = states[ci].crawl.pose;
        const Eigen::Vector2d mid = midpoint(st);
        const double apart = (mid - cp.planar()).norm();
        if (apart > o.passage_xy + kEps)
          fail(i,
               kn + ": stance midpoint and crawl COM " + num(apart) + " m apart (x-y), more than " + num(o.passage_xy));
        const double dyaw = std::abs(wrap(stance_heading(st) - cp.yaw));
        if (dyaw > o.passage_yaw + kEps)
          fail(i, kn + ": stance heading " + num(stance_heading(st)) + " and crawl heading " + num(cp.yaw) + " " +
                      num(dyaw) + " rad apart, more than " + num(o.passage_yaw));
        std::optional<PassageEnd> end;
        if (record) {
          end = parse_portal(scene_, record->portal);
          if (!end) fail(i, kn + ": portal '" + record->portal + "' names no end of a low passage of the scene");
        }
        if (!end) {  // the nearest end of any passage
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t p = 0; p < scene_.low_passages.size(); ++p) {
            for (const int e : {-1, 1}) {
              const PassageEnd pe = passage_end(scene_, p, e);
              const double d = (pe.point - mid).norm();
              if (d < best) {
                best = d;
                end = pe;
              }
            }
          }
        }
        if (end) {
          const double d = std::max((end->point - mid).norm(), (end->point - cp.planar()).norm());
          const std::string name =
              "low passage '" + scene_.low_passages[end->passage].name + "' end " + (end->end > 0 ? "+1" : "-1");
          if (d > o.passage_end_distance + kEps)
            fail(i, cat(kn, ": ", num(d), " m from the end of ", name, ", more than ", num(o.passage_end_distance)));
        }
        break;
      }
    }
    lift_side(i, kn);
    lift_side(i + 1, kn);
  }

  // --- costs: every edge from its definition
  rep.edge_costs.assign(edges, kNaN);
  for (std::size_t i = 0; i < edges; ++i) {
    if (!sound[i] || !sound[i + 1]) continue;
    double c = kNaN;
    std::string what;
    if (!changes(i)) {
      switch (states[i].rep) {
        case Rep::Bipedal:
          c = footstep::plan_cost(steps_, {states[i].bipedal, states[i + 1].bipedal});
          what = "bipedal step";
          break;
        case Rep::Ladder:
          c = ladders_[states[i].ladder]->plan_cost({states[i].climb, states[i + 1].climb});
          what = "ladder move";
          break;
        case Rep::Crawl:
          c = crawl::crawl_plan_cost(o.params.crawl.costs, {states[i].crawl, states[i + 1].crawl});
          what = "crawl move";
          break;
      }
    } else if (const std::optional<TransitionKind> k = kind_for(states[i].rep, states[i + 1].rep)) {
      double base = 0.0;
      switch (*k) {
        case TransitionKind::MountLadder: base = tp.mount_cost; break;
        case TransitionKind::DismountLadder: base = tp.dismount_cost; break;
        case TransitionKind::KneelDown: base = tp.kneel_cost; break;
        case TransitionKind::StandUp: base = tp.stand_cost; break;
      }
      const double dp = (anchor_point(states[i]) - anchor_point(states[i + 1])).norm();
      c = base + 2.0 * dp;
      what = std::string(kind_name(*k)) + " transition: base " + num(base) + " + 2 x " + num(dp);
    }
    rep.edge_costs[i] = c;
    if (std::isnan(c)) continue;
    if (costs_sized && !(std::abs(plan.edge_costs[i] - c) <= o.cost_tolerance))
      fail(i, "edge cost " + num(plan.edge_costs[i]) + " != " + num(c) + " from the definition (" + what + ")");
    if (record_at[i] >= 0) {
      const TransitionRecord& t = plan.transitions[static_cast<std::size_t>(record_at[i])];
      if (!(std::abs(t.cost - c) <= o.cost_tolerance))
        fail(i, "transition record " + idx(static_cast<std::size_t>(record_at[i])) + " cost " + num(t.cost) +
                    " != " + num(c) + " from the definition");
    }
  }

  // --- start and goal
  if (states.front().rep != Rep::Bipedal) {
    fail(0, "the start is a " + describe_rep(states.front(), scene_) + " state, not a stance");
  } else if (start) {
    const footstep::FootstepState& st = states.front().bipedal;
    const double d = (midpoint(st) - Eigen::Vector2d(start->x, start->y)).norm();
    if (d > o.start_xy + kEps)
      fail(0, "start: stance midpoint " + num(d) + " m from the requested start (" + num(start->x) + ", " +
                  num(start->y) + "), more than " + num(o.start_xy));
    for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
      const double dyaw = std::abs(wrap(st.foot(f).yaw - start->yaw));
      if (dyaw > o.start_yaw + kEps)
        fail(0, std::string("start: ") + footstep::to_string(f) + " foot heading " + num(dyaw) +
                    " rad from the requested yaw " + num(start->yaw) + ", more than " + num(o.start_yaw));
    }
  }
  const std::string gname = "goal '" + goal->name + "'";
  if (states.back().rep != Rep::Bipedal) {
    fail(n - 1, gname + ": the last state is a " + describe_rep(states.back(), scene_) + " state, not a stance");
  } else {
    const footstep::FootstepState& st = states.back().bipedal;
    const double d = (midpoint(st) - Eigen::Vector2d(goal->pose.x, goal->pose.y)).norm();
    if (d > goal->tolerance_xy)
      fail(n - 1, gname + ": stance midpoint " + num(d) + " m from the goal, more than tolerance_xy " +
                      num(goal->tolerance_xy));
    for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
      const footstep::FootPose& p = st.foot(f);
      if (std::abs(p.z - goal->pose.z) > footstep::kGoalHeightTolerance)
        fail(n - 1, gname + ": " + footstep::to_string(f) + " foot at height " + num(p.z) + ", goal height " +
                        num(goal->pose.z) + " (+- " + num(footstep::kGoalHeightTolerance) + ")");
      const double dyaw = std::abs(wrap(p.yaw - goal->pose.yaw));
      if (dyaw > goal->tolerance_yaw)
        fail(n - 1, gname + ": " + footstep::to_string(f) + " foot heading " + num(dyaw) +
                        " rad from the goal's yaw, more than tolerance_yaw " + num(goal->tolerance_yaw));
    }
  }

  // --- the totals
  rep.cost = 0.0;
  for (const double c : rep.edge_costs) rep.cost += c;  // NaN when an edge could not be costed
  if (costs_sized) {
    double sum = 0.0;
    for (const double c : plan.edge_costs) sum += c;
    if (!(std::abs(sum - plan.cost) <= o.cost_tolerance))
      fail(0, "the edge costs sum to " + num(sum) + ", the report's cost is " + num(plan.cost));
  }
  if (!std::isnan(rep.cost) && !(std::abs(rep.cost - plan.cost) <= o.cost_tolerance))
    fail(0, "the cost from the definitions is " + num(rep.cost) + ", the report's cost is " + num(plan.cost));
  std::stable_sort(rep.violations.begin(), rep.violations.end(),
                   [](const MultiViolation& a, const MultiViolation& b) { return a.state < b.state; });
  return rep;
}

}  // namespace mrmha::multirep
