#include "mrmha/multirep/validator.h"

#include <algorithm>
#include <cmath>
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
#include "mrmha/world/text.h"

namespace mrmha::multirep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEps = 1e-9;

std::string num(double v) { return world::fixed_text(v, 3); }

std::string idx(std::size_t i) { return std::to_string(i); }

/// The parts (strings, string literals) joined.
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(std::string_view(parts)), ...);
  return out;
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

std::string describe_rep(const JointState& s, const world::Scene& scene) {
  std::string out = to_string(s.rep);
  if (s.rep == Rep::Ladder)
    out += s.ladder < scene.ladders.size() ? " '" + scene.ladders[s.ladder].name + "'" : " #" + idx(s.ladder);
  return out;
}

/// The ladder's axis in the plane (its yaw).
Eigen::Vector2d axis_of(const world::Ladder& lad) { return {std::cos(lad.pose.yaw), std::sin(lad.pose.yaw)}; }

/// Where `point` is relative to `origin`: along the ladder's axis, and how far from it (unsigned).
struct AxisOffset {
  double along = 0.0;
  double lateral = 0.0;
};
AxisOffset axis_offset(const world::Ladder& lad, const Eigen::Vector2d& origin, const Eigen::Vector2d& point) {
  const Eigen::Vector2d axis = axis_of(lad);
  const Eigen::Vector2d perp(-axis.y(), axis.x());
  const Eigen::Vector2d rel = point - origin;
  return {rel.dot(axis), std::abs(rel.dot(perp))};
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

MultiPlanValidator::MultiPlanValidator(world::WorldHolder world, const robot::Robot& robot, footstep::FootstepSet steps,
                                       MultiValidateOptions options)
    : world_(std::move(world)),
      scene_(world_.get().scene()),
      robot_(robot),
      steps_(std::move(steps)),
      options_(std::move(options)) {
  options_.footstep.lift_options.mode = robot::CollisionMode::Exact;
  options_.ladder.params = options_.params.ladder;
  options_.ladder.lift_options.posture = options_.params.ladder.posture;
  options_.ladder.lift_options.mode = robot::CollisionMode::Exact;
  options_.crawl.lift_options.mode = robot::CollisionMode::Exact;
  for (const double v :
       {options_.cost_tolerance, options_.mount_min, options_.mount_max, options_.mount_lateral, options_.mount_yaw,
        options_.height_tolerance, options_.dismount_along, options_.dismount_lateral, options_.passage_xy,
        options_.passage_end_distance, options_.passage_yaw, options_.start_xy, options_.start_yaw}) {
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument("MultiValidateOptions: every tolerance and distance must be finite and >= 0");
  }
  const world::World& w = world_.get();
  bipedal_ = std::make_unique<footstep::PlanValidator>(w, robot_, steps_, options_.footstep);
  for (const world::Ladder& l : scene_.ladders)
    ladders_.push_back(std::make_unique<ladder::LadderValidator>(w, l.name, robot_, options_.ladder));
  if (!scene_.low_passages.empty()) {
    posture_ = options_.posture ? *options_.posture : crawl::make_crawl_posture(robot_);
    crawl_ =
        std::make_unique<crawl::CrawlPlanValidator>(w, robot_, *posture_, options_.params.crawl.limits, options_.crawl);
  }
  ctx_ = robot_.make_context(&w.collision());
}

MultiPlanValidator::~MultiPlanValidator() = default;

Eigen::Vector3d MultiPlanValidator::anchor_point(const JointState& s) const {
  switch (s.rep) {
    case Rep::Bipedal: return 0.5 * (s.bipedal.left.position() + s.bipedal.right.position());
    case Rep::Ladder: {
      if (s.ladder >= ladders_.size()) return Eigen::Vector3d::Constant(kNaN);
      const ladder::LadderValidator& v = *ladders_[s.ladder];
      return 0.5 * (v.contact_pose(robot::Limb::LeftLeg, s.climb[robot::Limb::LeftLeg]).position() +
                    v.contact_pose(robot::Limb::RightLeg, s.climb[robot::Limb::RightLeg]).position());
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

struct MultiPlanValidator::StateRun {
  std::size_t first = 0;
  std::size_t last = 0;
  bool in_plan = true;  // a segment of the plan (else states in no segment)
  std::size_t segment = 0;
};

/// The working state of one validation: the plan, the report being filled, and what the
/// structure checks found out for the later families (which states are sound, where the
/// transition records and segments are).
struct MultiPlanValidator::Pass {
  Pass(const MultiPlanReport& p, MultiValidationReport& r)
      : plan(p), states(p.states), rep(r), n(p.states.size()), edges(n == 0 ? 0 : n - 1) {}

  void fail(std::size_t i, const std::string& what) {
    rep.ok = false;
    rep.violations.push_back({i, "state " + idx(i) + ": " + what});
  }
  /// Whether edge i changes the representation (or the ladder).
  [[nodiscard]] bool changes(std::size_t i) const {
    return states[i].rep != states[i + 1].rep ||
           (states[i].rep == Rep::Ladder && states[i].ladder != states[i + 1].ladder);
  }
  /// The transition record on edge i, null when none.
  [[nodiscard]] const TransitionRecord* record(std::size_t i) const {
    return record_at[i] >= 0 ? &plan.transitions[static_cast<std::size_t>(record_at[i])] : nullptr;
  }

  const MultiPlanReport& plan;
  const std::vector<JointState>& states;
  MultiValidationReport& rep;
  std::size_t n = 0;      // states
  std::size_t edges = 0;  // n - 1
  bool costs_sized = false;
  std::vector<bool> sound;                 // a representation and (on a ladder) a ladder of the scene
  std::vector<std::ptrdiff_t> record_at;   // [edge]: its transition record, -1 for none
  std::vector<std::ptrdiff_t> segment_of;  // [edge]: its segment, -1 for none
  std::vector<bool> well_formed;           // [segment]
};

MultiValidationReport MultiPlanValidator::run(const MultiPlanReport& plan, const std::string& goal_name,
                                              const std::optional<Start>& start) const {
  const world::Goal* goal = scene_.find_goal(goal_name);
  if (goal == nullptr)
    throw std::invalid_argument("MultiPlanValidator: scene '" + scene_.name + "' has no goal '" + goal_name + "'");
  MultiValidationReport rep;
  Pass p(plan, rep);
  if (plan.status != PlanStatus::Solved)
    p.fail(0, std::string("plan status '") + footstep::to_string(plan.status) + "', not solved");
  if (p.states.empty()) {
    p.fail(0, "the plan has no states");
    return rep;
  }
  check_states(p);
  check_records(p);
  check_segments(p);
  check_representations(p);
  check_transitions(p);
  check_edge_costs(p);
  check_start(p, start);
  check_goal(p, *goal);
  check_totals(p);
  std::stable_sort(rep.violations.begin(), rep.violations.end(),
                   [](const MultiViolation& a, const MultiViolation& b) { return a.state < b.state; });
  return rep;
}

void MultiPlanValidator::check_states(Pass& p) const {
  p.costs_sized = p.plan.edge_costs.size() == p.edges;
  if (!p.costs_sized)
    p.fail(0, "edge_costs has " + idx(p.plan.edge_costs.size()) + " entries for " + idx(p.n) + " states (want " +
                  idx(p.edges) + ")");
  p.sound.assign(p.n, true);
  for (std::size_t i = 0; i < p.n; ++i) {
    const JointState& s = p.states[i];
    if (!valid_rep(s.rep)) {
      p.fail(i, "representation " + idx(static_cast<std::size_t>(s.rep)) + " is none of bipedal, ladder, crawl");
      p.sound[i] = false;
    } else if (s.rep == Rep::Ladder && s.ladder >= scene_.ladders.size()) {
      p.fail(i, "ladder " + idx(s.ladder) + " out of range (the scene has " + idx(scene_.ladders.size()) + " ladders)");
      p.sound[i] = false;
    } else if (s.rep == Rep::Crawl && !crawl_) {
      p.fail(i, "a crawl state, but the scene has no low passage");
      p.sound[i] = false;
    }
  }
}

// Transition records: at most one per edge, in order, exactly at the changes of representation.
void MultiPlanValidator::check_records(Pass& p) const {
  const std::vector<TransitionRecord>& records = p.plan.transitions;
  p.record_at.assign(p.edges, -1);
  for (std::size_t k = 0; k < records.size(); ++k) {
    const TransitionRecord& t = records[k];
    if (t.from >= p.edges) {
      p.fail(std::min(t.from, p.n - 1), "transition record " + idx(k) + " (" + to_string(t.kind) + ") from state " +
                                            idx(t.from) + ": no edge leaves it (" + idx(p.n) + " states)");
      continue;
    }
    if (k > 0 && t.from <= records[k - 1].from)
      p.fail(t.from, "transition record " + idx(k) + " from state " + idx(t.from) + " is not after record " +
                         idx(k - 1) + " (from state " + idx(records[k - 1].from) + ")");
    if (p.record_at[t.from] >= 0) {
      p.fail(t.from, "transition records " + idx(static_cast<std::size_t>(p.record_at[t.from])) + " and " + idx(k) +
                         " on one edge");
      continue;
    }
    p.record_at[t.from] = static_cast<std::ptrdiff_t>(k);
  }
  for (std::size_t i = 0; i < p.edges; ++i) {
    if (!p.sound[i] || !p.sound[i + 1]) continue;
    const std::string pair = describe_rep(p.states[i], scene_) + " -> " + describe_rep(p.states[i + 1], scene_);
    const TransitionRecord* t = p.record(i);
    if (p.changes(i)) {
      const std::optional<TransitionKind> want = kind_for(p.states[i].rep, p.states[i + 1].rep);
      if (!want) {
        p.fail(i, "no transition connects " + pair);
      } else if (t == nullptr) {
        p.fail(i, "representation change " + pair + " without a transition record (want " + to_string(*want) + ")");
      } else if (t->kind != *want) {
        p.fail(i, std::string("transition kind ") + to_string(t->kind) + ", but " + pair + " is " + to_string(*want));
      }
    } else if (t != nullptr) {
      p.fail(i, "transition record " + idx(static_cast<std::size_t>(p.record_at[i])) + " (" + to_string(t->kind) +
                    ") where the representation does not change (" + pair + ")");
    }
  }
}

// Segments: in order, in one representation, covering the non-transition edges once.
void MultiPlanValidator::check_segments(Pass& p) const {
  const std::vector<Segment>& segments = p.plan.segments;
  p.segment_of.assign(p.edges, -1);
  p.well_formed.assign(segments.size(), false);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& sg = segments[k];
    const std::string name = "segment " + idx(k) + " (" + to_string(sg.rep) + ")";
    if (sg.first >= sg.last || sg.last >= p.n) {
      p.fail(std::min(sg.first, p.n - 1), name + ": states " + idx(sg.first) + ".." + idx(sg.last) +
                                              " are no run of edges of the plan (" + idx(p.n) + " states)");
      continue;
    }
    if (k > 0 && sg.first < segments[k - 1].last)
      p.fail(sg.first, name + " starts at state " + idx(sg.first) + ", before segment " + idx(k - 1) + " ends (state " +
                           idx(segments[k - 1].last) + ")");
    bool good = true;
    for (std::size_t j = sg.first; j <= sg.last; ++j) {
      if (p.states[j].rep != sg.rep) {
        p.fail(j, name + " holds a " + describe_rep(p.states[j], scene_) + " state");
        good = false;
      } else if (sg.rep == Rep::Ladder && p.states[j].ladder != p.states[sg.first].ladder) {
        p.fail(j, name + " holds states of two ladders (" + describe_rep(p.states[sg.first], scene_) + " and " +
                      describe_rep(p.states[j], scene_) + ")");
        good = false;
      }
      if (!p.sound[j]) good = false;
    }
    if (good && sg.rep == Rep::Ladder && sg.element != scene_.ladders[p.states[sg.first].ladder].name)
      p.fail(sg.first, name + " element '" + sg.element + "' is not its ladder '" +
                           scene_.ladders[p.states[sg.first].ladder].name + "'");
    double sum = 0.0;
    for (std::size_t e = sg.first; e < sg.last; ++e) {
      if (p.segment_of[e] >= 0)
        p.fail(e, "edge " + idx(e) + " is in segments " + idx(static_cast<std::size_t>(p.segment_of[e])) + " and " +
                      idx(k));
      else
        p.segment_of[e] = static_cast<std::ptrdiff_t>(k);
      if (p.record_at[e] >= 0)
        p.fail(e, "edge " + idx(e) + " is in " + name + " and is transition record " +
                      idx(static_cast<std::size_t>(p.record_at[e])));
      if (p.costs_sized) sum += p.plan.edge_costs[e];
    }
    if (p.costs_sized && std::abs(sum - sg.cost) > options_.cost_tolerance)
      p.fail(sg.first, name + " cost " + num(sg.cost) + " != " + num(sum) + ", the sum of its edge costs");
    p.well_formed[k] = good;
  }
  for (std::size_t e = 0; e < p.edges; ++e) {
    if (p.segment_of[e] < 0 && p.record_at[e] < 0 && !p.changes(e))
      p.fail(e, "edge " + idx(e) + " (" + describe_rep(p.states[e], scene_) +
                    ") is in no segment and no transition record");
  }
}

// Each run by its representation's validator: the well-formed segments, then the states none covers.
void MultiPlanValidator::check_representations(Pass& p) const {
  std::vector<bool> covered(p.n, false);
  std::vector<StateRun> runs;
  for (std::size_t k = 0; k < p.plan.segments.size(); ++k) {
    if (!p.well_formed[k]) continue;
    const Segment& sg = p.plan.segments[k];
    runs.push_back({sg.first, sg.last, true, k});
    for (std::size_t j = sg.first; j <= sg.last; ++j) covered[j] = true;
  }
  for (std::size_t i = 0; i < p.n;) {
    if (covered[i] || !p.sound[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < p.n && !covered[j + 1] && p.sound[j + 1] && !p.changes(j)) ++j;
    runs.push_back({i, j, false, 0});
    i = j + 1;
  }
  std::sort(runs.begin(), runs.end(), [](const StateRun& a, const StateRun& b) {
    return a.first != b.first ? a.first < b.first : a.last < b.last;
  });
  for (const StateRun& r : runs) {
    const SegmentCheck sc = check_run(p, r);
    p.rep.lifted[static_cast<std::size_t>(sc.rep)] += sc.lifted;
    p.rep.segments.push_back(sc);
  }
}

SegmentCheck MultiPlanValidator::check_run(Pass& p, const StateRun& r) const {
  SegmentCheck sc;
  sc.rep = p.states[r.first].rep;
  sc.first = r.first;
  sc.last = r.last;
  sc.in_plan = r.in_plan;
  const std::string prefix = (r.in_plan ? std::string(to_string(sc.rep)) + " segment " + idx(r.segment)
                                        : std::string(to_string(sc.rep)) + " states outside the segments") +
                             " (states " + idx(r.first) + ".." + idx(r.last) + "): ";
  const auto forward = [&](std::size_t local, const std::string& what) { p.fail(r.first + local, prefix + what); };
  const auto take = [&](const auto& v) {
    sc.ok = v.ok;
    sc.violations = v.violations.size();
    sc.lifted = v.lifted;
  };
  switch (sc.rep) {
    case Rep::Bipedal: {
      std::vector<footstep::FootstepState> sub;
      for (std::size_t j = r.first; j <= r.last; ++j) sub.push_back(p.states[j].bipedal);
      const footstep::ValidationReport v = bipedal_->validate(sub);
      for (const footstep::Violation& x : v.violations) forward(x.step, x.what);
      take(v);
      sc.cost = footstep::plan_cost(steps_, sub);
      break;
    }
    case Rep::Ladder: {
      std::vector<ladder::LadderState> sub;
      for (std::size_t j = r.first; j <= r.last; ++j) sub.push_back(p.states[j].climb);
      const ladder::LadderValidator& lv = *ladders_[p.states[r.first].ladder];
      const ladder::LadderValidationReport v = lv.validate(sub);
      for (const ladder::LadderViolation& x : v.violations) forward(x.state, x.what);
      take(v);
      sc.cost = lv.plan_cost(sub);
      break;
    }
    case Rep::Crawl: {
      std::vector<crawl::CrawlState> sub;
      for (std::size_t j = r.first; j <= r.last; ++j) sub.push_back(p.states[j].crawl);
      const crawl::CrawlValidationReport v = crawl_->validate(sub);
      for (const crawl::CrawlViolation& x : v.violations) forward(x.index, x.what);
      take(v);
      sc.cost = crawl::crawl_plan_cost(options_.params.crawl.costs, sub);
      break;
    }
  }
  return sc;
}

// The transitions, from the scene's definitions.
void MultiPlanValidator::check_transitions(Pass& p) const {
  for (std::size_t i = 0; i < p.edges; ++i) {
    if (!p.sound[i] || !p.sound[i + 1] || !p.changes(i)) continue;
    const std::optional<TransitionKind> kind = kind_for(p.states[i].rep, p.states[i + 1].rep);
    if (!kind) continue;  // reported by check_records
    const TransitionRecord* record = p.record(i);
    if (record) ++p.rep.transitions;
    switch (*kind) {
      case TransitionKind::MountLadder: check_mount(p, i, record); break;
      case TransitionKind::DismountLadder: check_dismount(p, i, record); break;
      case TransitionKind::KneelDown:
      case TransitionKind::StandUp: check_passage(p, i, *kind, record); break;
    }
    const std::string kn = to_string(*kind);
    lift_side(p, i, kn);
    lift_side(p, i + 1, kn);
  }
}

void MultiPlanValidator::check_mount(Pass& p, std::size_t i, const TransitionRecord* record) const {
  const MultiValidateOptions& o = options_;
  const std::string kn = to_string(TransitionKind::MountLadder);
  const footstep::FootstepState& st = p.states[i].bipedal;
  const ladder::LadderState& to = p.states[i + 1].climb;
  const world::Ladder& lad = scene_.ladders[p.states[i + 1].ladder];
  const std::string where = "ladder '" + lad.name + "'";
  if (record && record->portal != lad.name)
    p.fail(i, kn + ": portal '" + record->portal + "' is not the ladder mounted ('" + lad.name + "')");
  const AxisOffset off = axis_offset(lad, Eigen::Vector2d(lad.pose.x, lad.pose.y), midpoint(st));
  const double behind = -off.along;
  const double lateral = off.lateral;
  if (behind < o.mount_min - kEps || behind > o.mount_max + kEps)
    p.fail(i, cat(kn, ": stance midpoint ", num(behind), " m behind the foot of ", where, ", outside ",
                  num(o.mount_min), "..", num(o.mount_max)));
  if (lateral > o.mount_lateral + kEps)
    p.fail(i, cat(kn, ": stance midpoint ", num(lateral), " m from the axis of ", where, ", more than ",
                  num(o.mount_lateral)));
  check_feet(p, i, kn, st, lad.pose.z, lad.pose.yaw, "the foot of " + where);
  const int lower = std::min(to[robot::Limb::LeftLeg].rung, to[robot::Limb::RightLeg].rung);
  if (lower != 1)
    p.fail(i + 1, cat(kn, ": the lower foot on rung ", std::to_string(lower), ", not on rung 1 of ", where));
}

void MultiPlanValidator::check_dismount(Pass& p, std::size_t i, const TransitionRecord* record) const {
  const MultiValidateOptions& o = options_;
  const std::string kn = to_string(TransitionKind::DismountLadder);
  const ladder::LadderState& from = p.states[i].climb;
  const footstep::FootstepState& st = p.states[i + 1].bipedal;
  const world::Ladder& lad = scene_.ladders[p.states[i].ladder];
  const std::string where = "ladder '" + lad.name + "'";
  if (record && record->portal != lad.name)
    p.fail(i, kn + ": portal '" + record->portal + "' is not the ladder left ('" + lad.name + "')");
  for (const robot::Limb l : {robot::Limb::LeftArm, robot::Limb::RightArm}) {
    const int r = from[l].rung;
    if (r < lad.rungs - 1 || r > lad.rungs)
      p.fail(i, cat(kn, ": ", robot::to_string(l), " on rung ", std::to_string(r), ", not on the top two rungs (",
                    std::to_string(lad.rungs - 1), "..", std::to_string(lad.rungs), ") of ", where));
  }
  const double th = lad.top_rung_height();
  const Eigen::Vector2d top = Eigen::Vector2d(lad.pose.x, lad.pose.y) + (th * std::tan(lad.incline)) * axis_of(lad);
  const AxisOffset off = axis_offset(lad, top, midpoint(st));
  const double along = off.along;
  const double lateral = off.lateral;
  if (along <= 0.0 || along > o.dismount_along + kEps)
    p.fail(i + 1, cat(kn, ": stance midpoint ", num(along), " m beyond the top rung of ", where, ", outside (0, ",
                      num(o.dismount_along), "]"));
  if (lateral > o.dismount_lateral + kEps)
    p.fail(i + 1, cat(kn, ": stance midpoint ", num(lateral), " m from the axis of ", where, ", more than ",
                      num(o.dismount_lateral)));
  check_feet(p, i + 1, kn, st, lad.pose.z + th, lad.pose.yaw, "the top rung of " + where);
}

void MultiPlanValidator::check_passage(Pass& p, std::size_t i, TransitionKind kind,
                                       const TransitionRecord* record) const {
  const MultiValidateOptions& o = options_;
  const std::string kn = to_string(kind);
  const bool kneel = kind == TransitionKind::KneelDown;
  const footstep::FootstepState& st = p.states[kneel ? i : i + 1].bipedal;  // the stance
  const crawl::CrawlPose& cp = p.states[kneel ? i + 1 : i].crawl.pose;      // the crawl state
  const Eigen::Vector2d mid = midpoint(st);
  const double apart = (mid - cp.planar()).norm();
  if (apart > o.passage_xy + kEps)
    p.fail(i, kn + ": stance midpoint and crawl COM " + num(apart) + " m apart (x-y), more than " + num(o.passage_xy));
  const double dyaw = std::abs(wrap(st.heading() - cp.yaw));
  if (dyaw > o.passage_yaw + kEps)
    p.fail(i, kn + ": stance heading " + num(st.heading()) + " and crawl heading " + num(cp.yaw) + " " + num(dyaw) +
                  " rad apart, more than " + num(o.passage_yaw));
  std::optional<PassageEnd> end;
  if (record) {
    end = parse_portal(scene_, record->portal);
    if (!end) p.fail(i, kn + ": portal '" + record->portal + "' names no end of a low passage of the scene");
  }
  if (!end) {  // the nearest end of any passage
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < scene_.low_passages.size(); ++k) {
      for (const int e : {-1, 1}) {
        const PassageEnd pe = passage_end(scene_, k, e);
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
      p.fail(i, cat(kn, ": ", num(d), " m from the end of ", name, ", more than ", num(o.passage_end_distance)));
  }
}

void MultiPlanValidator::check_feet(Pass& p, std::size_t j, const std::string& kind, const footstep::FootstepState& st,
                                    double height, double yaw, const std::string& where) const {
  const MultiValidateOptions& o = options_;
  for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
    const footstep::FootPose& fp = st.foot(f);
    const double dyaw = std::abs(wrap(fp.yaw - yaw));
    if (dyaw > o.mount_yaw + kEps)
      p.fail(j, cat(kind, ": ", footstep::to_string(f), " foot heading ", num(dyaw), " rad from the yaw ", num(yaw),
                    " of ", where, ", more than ", num(o.mount_yaw)));
    if (std::abs(fp.z - height) > o.height_tolerance + kEps)
      p.fail(j, cat(kind, ": ", footstep::to_string(f), " foot at height ", num(fp.z), ", not at the height ",
                    num(height), " of ", where, " (+- ", num(o.height_tolerance), ")"));
  }
}

void MultiPlanValidator::lift_side(Pass& p, std::size_t j, const std::string& kind) const {
  const MultiValidateOptions& o = options_;
  const JointState& s = p.states[j];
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
      for (const robot::Limb l : robot::kAllLimbs) {
        const ladder::Contact ct = s.climb[l];
        if (ct.rung < 1 || ct.rung > c.ladder.rungs) {
          why = std::string(robot::to_string(l)) + " rung " + std::to_string(ct.rung) + " outside 1.." +
                std::to_string(c.ladder.rungs);
          break;
        }
        c.targets[ladder::index(l)] = ladders_[s.ladder]->contact_pose(l, ct).transform();
        c.touching[ladder::index(l)] = world_.get().rung_solids(s.ladder)[static_cast<std::size_t>(ct.rung - 1)];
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
    ++p.rep.transition_lifts;
  else
    p.fail(j, kind + ": the " + to_string(s.rep) + " side does not lift (" + why + ")");
}

// Costs: every edge from its definition.
void MultiPlanValidator::check_edge_costs(Pass& p) const {
  const MultiValidateOptions& o = options_;
  const TransitionParams& tp = o.params.transitions;
  const std::vector<JointState>& states = p.states;
  p.rep.edge_costs.assign(p.edges, kNaN);
  for (std::size_t i = 0; i < p.edges; ++i) {
    if (!p.sound[i] || !p.sound[i + 1]) continue;
    double c = kNaN;
    std::string what;
    if (!p.changes(i)) {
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
      what = std::string(to_string(*k)) + " transition: base " + num(base) + " + 2 x " + num(dp);
    }
    p.rep.edge_costs[i] = c;
    if (std::isnan(c)) continue;
    if (p.costs_sized && !(std::abs(p.plan.edge_costs[i] - c) <= o.cost_tolerance))
      p.fail(i, "edge cost " + num(p.plan.edge_costs[i]) + " != " + num(c) + " from the definition (" + what + ")");
    if (const TransitionRecord* t = p.record(i); t != nullptr && !(std::abs(t->cost - c) <= o.cost_tolerance))
      p.fail(i, "transition record " + idx(static_cast<std::size_t>(p.record_at[i])) + " cost " + num(t->cost) +
                    " != " + num(c) + " from the definition");
  }
}

void MultiPlanValidator::check_start(Pass& p, const std::optional<Start>& start) const {
  const MultiValidateOptions& o = options_;
  if (p.states.front().rep != Rep::Bipedal) {
    p.fail(0, "the start is a " + describe_rep(p.states.front(), scene_) + " state, not a stance");
    return;
  }
  if (!start) return;
  const footstep::FootstepState& st = p.states.front().bipedal;
  const double d = (midpoint(st) - Eigen::Vector2d(start->x, start->y)).norm();
  if (d > o.start_xy + kEps)
    p.fail(0, "start: stance midpoint " + num(d) + " m from the requested start (" + num(start->x) + ", " +
                  num(start->y) + "), more than " + num(o.start_xy));
  for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
    const double dyaw = std::abs(wrap(st.foot(f).yaw - start->yaw));
    if (dyaw > o.start_yaw + kEps)
      p.fail(0, std::string("start: ") + footstep::to_string(f) + " foot heading " + num(dyaw) +
                    " rad from the requested yaw " + num(start->yaw) + ", more than " + num(o.start_yaw));
  }
}

void MultiPlanValidator::check_goal(Pass& p, const world::Goal& goal) const {
  const std::size_t last = p.n - 1;
  const std::string gname = "goal '" + goal.name + "'";
  if (p.states.back().rep != Rep::Bipedal) {
    p.fail(last, gname + ": the last state is a " + describe_rep(p.states.back(), scene_) + " state, not a stance");
    return;
  }
  const footstep::FootstepState& st = p.states.back().bipedal;
  const double d = (midpoint(st) - Eigen::Vector2d(goal.pose.x, goal.pose.y)).norm();
  if (d > goal.tolerance_xy)
    p.fail(last, gname + ": stance midpoint " + num(d) + " m from the goal, more than tolerance_xy " +
                     num(goal.tolerance_xy));
  for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
    const footstep::FootPose& fp = st.foot(f);
    if (std::abs(fp.z - goal.pose.z) > footstep::kGoalHeightTolerance)
      p.fail(last, gname + ": " + footstep::to_string(f) + " foot at height " + num(fp.z) + ", goal height " +
                       num(goal.pose.z) + " (+- " + num(footstep::kGoalHeightTolerance) + ")");
    const double dyaw = std::abs(wrap(fp.yaw - goal.pose.yaw));
    if (dyaw > goal.tolerance_yaw)
      p.fail(last, gname + ": " + footstep::to_string(f) + " foot heading " + num(dyaw) +
                       " rad from the goal's yaw, more than tolerance_yaw " + num(goal.tolerance_yaw));
  }
}

void MultiPlanValidator::check_totals(Pass& p) const {
  const double tol = options_.cost_tolerance;
  p.rep.cost = 0.0;
  for (const double c : p.rep.edge_costs) p.rep.cost += c;  // NaN when an edge could not be costed
  if (p.costs_sized) {
    double sum = 0.0;
    for (const double c : p.plan.edge_costs) sum += c;
    if (!(std::abs(sum - p.plan.cost) <= tol))
      p.fail(0, "the edge costs sum to " + num(sum) + ", the report's cost is " + num(p.plan.cost));
  }
  if (!std::isnan(p.rep.cost) && !(std::abs(p.rep.cost - p.plan.cost) <= tol))
    p.fail(0, "the cost from the definitions is " + num(p.rep.cost) + ", the report's cost is " + num(p.plan.cost));
}

}  // namespace mrmha::multirep
