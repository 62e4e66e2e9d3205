#include "mrmha/footstep/validator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/robot/robot_description.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::footstep {

namespace {

/// A number for messages: fixed with 6 decimals, trailing zeros dropped ("0.081", "0.14", "2").
std::string trimmed(double v) { return world::trimmed_text(v); }
using world::pose_text;

/// "step 7 (right foot)" / "start stance (left foot)".
std::string where(std::size_t step, Foot f) {
  return (step == 0 ? std::string("start stance") : "step " + std::to_string(step)) + " (" + to_string(f) + " foot)";
}

std::string where(std::size_t step) { return step == 0 ? std::string("start stance") : "step " + std::to_string(step); }

void add(ValidationReport& rep, std::size_t step, std::string what) {
  rep.ok = false;
  rep.violations.push_back(Violation{step, std::move(what)});
}

bool finite(const FootPose& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.yaw);
}

/// Distance from p to the segment ab.
double point_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

std::string ValidationReport::summary() const {
  std::string out;
  for (const Violation& v : violations) out += v.what + "\n";
  return out;
}

double convex_polygon_distance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector2d> ha = world::convex_hull(a);
  const std::vector<Eigen::Vector2d> hb = world::convex_hull(b);
  if (world::convex_polygons_overlap(ha, hb, 0.0)) return 0.0;
  // Disjoint convex polygons: the closest pair involves a vertex of one and an edge of the other.
  double best = std::numeric_limits<double>::infinity();
  const auto scan = [&best](const std::vector<Eigen::Vector2d>& pts, const std::vector<Eigen::Vector2d>& poly) {
    for (const Eigen::Vector2d& p : pts) {
      if (poly.size() == 1) {
        best = std::min(best, (p - poly[0]).norm());
        continue;
      }
      for (std::size_t j = 0; j < poly.size(); ++j)
        best = std::min(best, point_segment(p, poly[j], poly[(j + 1) % poly.size()]));
    }
  };
  scan(ha, hb);
  scan(hb, ha);
  return best;
}

PlanValidator::PlanValidator(world::WorldHolder world, const robot::Robot& robot, FootstepSet steps,
                             ValidateOptions options)
    : world_(std::move(world)), robot_(robot), steps_(std::move(steps)), options_(std::move(options)) {
  steps_.validate();
  if (!(options_.tolerance >= 0.0) || !(options_.height_tolerance >= 0.0) || !std::isfinite(options_.tolerance) ||
      !std::isfinite(options_.height_tolerance))
    throw std::invalid_argument("ValidateOptions: tolerance and height_tolerance must be finite and >= 0");
  sole_left_ = robot_.description().end_effector(robot::Limb::LeftLeg).contact_polygon;
  sole_right_ = robot_.description().end_effector(robot::Limb::RightLeg).contact_polygon;
  if (sole_left_.size() < 3 || sole_right_.size() < 3)
    throw std::invalid_argument("PlanValidator: the robot's feet have no sole polygons");
  ctx_ = robot_.make_context(&world_.get().collision());
}

PlanValidator::~PlanValidator() = default;

void PlanValidator::check_support(const FootstepState& st, Foot f, std::size_t step, ValidationReport& rep) const {
  const FootPose& p = st.foot(f);
  const std::size_t idx = f == Foot::Left ? st.left_surface : st.right_surface;
  const std::vector<Eigen::Vector2d> sole = sole_in_world(p, f == Foot::Left ? sole_left_ : sole_right_);
  const auto& all = surfaces().surfaces();
  const double ht = options_.height_tolerance;
  if (idx >= all.size()) {
    add(rep, step,
        where(step, f) + ": surface index " + std::to_string(idx) + " out of range (" + std::to_string(all.size()) +
            " surfaces)");
  } else {
    const world::SupportSurface& s = all[idx];
    if (std::abs(s.height - p.z) > ht)
      add(rep, step,
          where(step, f) + ": z " + trimmed(p.z) + " is not the height " + trimmed(s.height) + " of its surface " +
              s.name);
    std::size_t outside = 0;
    double worst = 0.0;
    for (const Eigen::Vector2d& v : sole) {
      if (!s.contains(v, world::SupportSurfaces::kEdgeTolerance)) {
        ++outside;
        // How far outside the rectangle (in its own axes).
        const Eigen::Vector2d d = Eigen::Rotation2Dd(-s.yaw) * (v - s.centre);
        const Eigen::Vector2d over = (d.cwiseAbs() - s.half_size).cwiseMax(0.0);
        worst = std::max(worst, over.norm());
      }
    }
    if (outside > 0)
      add(rep, step,
          where(step, f) + ": sole at " + pose_text(p) + " not fully on " + s.name + ": " + std::to_string(outside) +
              " of " + std::to_string(sole.size()) + " corners outside, up to " + trimmed(worst) + " m");
  }
  const auto hit = surfaces().support(sole, p.z - ht, p.z + ht);
  if (!hit) {
    add(rep, step,
        where(step, f) + ": unsupported: no horizontal surface at z " + trimmed(p.z) + " holds the whole sole at " +
            pose_text(p));
  } else if (hit->surface != idx && idx < all.size()) {
    add(rep, step,
        where(step, f) + ": the sole stands on " + all[hit->surface].name + ", the state names " + all[idx].name);
  }
}

void PlanValidator::check_relative(const FootPose& stance, Foot moving, const FootPose& to, std::size_t step,
                                   ValidationReport& rep) const {
  const StepLimits& lim = steps_.limits;
  const double eps = options_.tolerance;
  const double c = std::cos(stance.yaw);
  const double s = std::sin(stance.yaw);
  const Eigen::Vector2d d = to.planar() - stance.planar();
  const double dx = c * d.x() + s * d.y();
  const double side = moving == Foot::Left ? 1.0 : -1.0;
  const double dy = side * (-s * d.x() + c * d.y());
  const double dth = wrap_angle(to.yaw - stance.yaw);
  const std::string w = where(step, moving);
  const double dz = to.z - stance.z;
  if (std::abs(dx) > lim.max_length + eps)
    add(rep, step, w + ": |dx| " + trimmed(std::abs(dx)) + " > max_length " + trimmed(lim.max_length));
  else if (std::sqrt(dx * dx + dz * dz) > lim.max_length + eps)
    add(rep, step,
        w + ": stride sqrt(dx^2 + dz^2) " + trimmed(std::sqrt(dx * dx + dz * dz)) + " > max_length " +
            trimmed(lim.max_length));
  if (dy < lim.min_width - eps) add(rep, step, w + ": dy " + trimmed(dy) + " < min_width " + trimmed(lim.min_width));
  if (dy > lim.max_width + eps) add(rep, step, w + ": dy " + trimmed(dy) + " > max_width " + trimmed(lim.max_width));
  if (std::abs(dth) > lim.max_rotation + eps)
    add(rep, step, w + ": |dtheta| " + trimmed(std::abs(dth)) + " > max_rotation " + trimmed(lim.max_rotation));
  // Toe-in: the moving foot turned towards the stance foot (clockwise for the left foot).
  const double toe_in = moving == Foot::Left ? -dth : dth;
  if (toe_in > lim.max_toe_in + eps)
    add(rep, step, w + ": toe-in " + trimmed(toe_in) + " > max_toe_in " + trimmed(lim.max_toe_in));
  const double up = to.z - stance.z;
  if (up > lim.max_step_up + eps)
    add(rep, step, w + ": step up " + trimmed(up) + " > max_step_up " + trimmed(lim.max_step_up));
  if (-up > lim.max_step_down + eps)
    add(rep, step, w + ": step down " + trimmed(-up) + " > max_step_down " + trimmed(lim.max_step_down));
  // On a stair tread the sole faces up or down the flight, within max_rotation.
  const double ht = options_.height_tolerance;
  const std::vector<Eigen::Vector2d> sole = sole_in_world(to, moving == Foot::Left ? sole_left_ : sole_right_);
  if (const auto hit = surfaces().support(sole, to.z - ht, to.z + ht)) {
    const world::SupportSurface& sf = surfaces().surfaces()[hit->surface];
    if (sf.element.kind == world::ElementKind::Staircase) {
      const double flight = world_.get().scene().staircases.at(sf.element.index).pose.yaw;
      const double off = std::abs(wrap_angle(to.yaw - flight));
      const double askew = std::min(off, std::numbers::pi - off);
      if (askew > lim.max_rotation + eps)
        add(rep, step,
            w + ": on " + sf.name + " the sole is turned " + trimmed(askew) +
                " rad from the flight's direction > max_rotation " + trimmed(lim.max_rotation));
    }
  }
}

void PlanValidator::check_gap(const FootstepState& st, Foot moving, std::size_t step, ValidationReport& rep) const {
  const double gap = convex_polygon_distance(sole_in_world(st.left, sole_left_), sole_in_world(st.right, sole_right_));
  if (gap < steps_.limits.foot_gap - options_.tolerance)
    add(rep, step,
        where(step, moving) + ": soles " + trimmed(gap) + " m apart < foot_gap " + trimmed(steps_.limits.foot_gap) +
            (gap == 0.0 ? " (they overlap)" : ""));
}

void PlanValidator::lift(const FootstepState& st, std::size_t step, ValidationReport& rep) const {
  const LiftResult r = lift_stance(robot_, st.left, st.right, *ctx_, options_.lift_options);
  if (!r.ok()) {
    add(rep, step,
        where(step) + ": the stance L" + pose_text(st.left) + " R" + pose_text(st.right) +
            " does not lift to a whole-body configuration: " + to_string(r.failure) + ": " + r.message);
    return;
  }
  ++rep.lifted;
  rep.min_stability_margin = std::min(rep.min_stability_margin, r.stability_margin);
}

void PlanValidator::lift_swing(const FootstepState& before, const FootstepState& after, std::size_t step,
                               ValidationReport& rep) const {
  const Foot moving = before.next;
  const Foot stance = other(moving);
  const FootPose& from = before.foot(moving);
  const FootPose& to = after.foot(moving);
  FootPose mid;
  mid.x = 0.5 * (from.x + to.x);
  mid.y = 0.5 * (from.y + to.y);
  mid.z = std::max(from.z, to.z) + 0.5 * steps_.swing_height;
  mid.yaw = world::mean_heading(from.yaw, to.yaw);
  const LiftResult r =
      lift_single_support(robot_, stance, before.foot(stance), mid.transform(), *ctx_, options_.lift_options);
  if (!r.ok()) {
    add(rep, step,
        where(step, moving) + ": mid-swing at " + pose_text(mid) + " on the " + to_string(stance) +
            " foot does not lift: " + to_string(r.failure) + ": " + r.message);
    return;
  }
  ++rep.swing_lifted;
}

ValidationReport PlanValidator::validate(const std::vector<FootstepState>& states) const {
  ValidationReport rep;
  rep.min_stability_margin = std::numeric_limits<double>::infinity();
  if (states.empty()) {
    add(rep, 0, "empty plan: no start stance");
    return rep;
  }
  rep.steps = states.size() - 1;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const FootstepState& st = states[i];
    if (!finite(st.left) || !finite(st.right)) {
      add(rep, i, where(i) + ": non-finite foot pose L" + pose_text(st.left) + " R" + pose_text(st.right));
      continue;
    }
    if (i == 0) {
      // The start stance: both soles supported; the foot that does not move
      // next is placed within the limits relative to the one that does.
      check_support(st, Foot::Left, 0, rep);
      check_support(st, Foot::Right, 0, rep);
      const Foot placed = other(st.next);
      check_relative(st.foot(st.next), placed, st.foot(placed), 0, rep);
      check_gap(st, placed, 0, rep);
      if (options_.lift) lift(st, 0, rep);
      continue;
    }
    const FootstepState& prev = states[i - 1];
    const Foot moving = prev.next;
    const Foot stance = other(moving);
    // Sequence: only the announced foot moves; `next` alternates.
    const FootPose& s0 = prev.foot(stance);
    const FootPose& s1 = st.foot(stance);
    const std::size_t surf0 = stance == Foot::Left ? prev.left_surface : prev.right_surface;
    const std::size_t surf1 = stance == Foot::Left ? st.left_surface : st.right_surface;
    const double moved = (s1.position() - s0.position()).norm();
    const double turned = std::abs(wrap_angle(s1.yaw - s0.yaw));
    if (moved > options_.tolerance || turned > options_.tolerance || surf0 != surf1)
      add(rep, i,
          where(i, stance) + ": the " + to_string(stance) + " foot moved (by " + trimmed(moved) + " m, " +
              trimmed(turned) + " rad" + (surf0 != surf1 ? ", surface changed" : "") + ") but state " +
              std::to_string(i - 1) + " names the " + to_string(moving) + " foot as the next to move");
    // (A step may put the foot back where it was: a step in place passes the turn.)
    const FootPose& to = st.foot(moving);
    if (st.next != stance)
      add(rep, i, where(i, moving) + ": next is the " + to_string(st.next) + " foot again; the feet must alternate");
    check_support(st, moving, i, rep);
    check_relative(st.foot(stance), moving, to, i, rep);
    check_gap(st, moving, i, rep);
    if (options_.lift) lift(st, i, rep);
    if (options_.swing) lift_swing(prev, st, i, rep);
  }
  rep.ok = rep.violations.empty();
  return rep;
}

ValidationReport validate_plan(const world::Scene& scene, const robot::Robot& robot, const FootstepSet& steps,
                               const std::vector<FootstepState>& states, const ValidateOptions& options) {
  const PlanValidator v(scene, robot, steps, options);
  return v.validate(states);
}

double plan_cost(const FootstepSet& steps, const std::vector<FootstepState>& states) {
  double cost = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    const Foot moving = states[i - 1].next;
    const FootPose& from = states[i - 1].foot(moving);
    const FootPose& to = states[i].foot(moving);
    const double dz = to.z - from.z;
    cost += steps.costs.step + (to.position() - from.position()).norm() + steps.costs.up * std::max(0.0, dz) +
            steps.costs.down * std::max(0.0, -dz);
  }
  return cost;
}

}  // namespace mrmha::footstep
