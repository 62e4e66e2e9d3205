#include "mrmha/fullbody/fullbody_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <fcl/narrowphase/collision_object.h>

#include "mrmha/footstep/lift.h"
#include "mrmha/robot/link_hits.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::fullbody {

using footstep::Foot;
using robot::Configuration;
using robot::Limb;
using robot::RobotContext;

// ---------------------------------------------------------------- primitives

struct FullBodyGraph::Primitive {
  PrimitiveKind kind = PrimitiveKind::Base;
  int axis = 0;         // Base: 0..5 (x, y, z, roll, pitch, yaw); Swing: 0..3 (along, across, up, yaw)
  double delta = 0.0;   // metres or radians
  std::size_t dof = 0;  // Joint: the configuration entry
  int leg = -1;         // Joint: the leg (0 left, 1 right) the dof belongs to, -1 for arms and torso
};

const char* to_string(PrimitiveKind k) noexcept {
  switch (k) {
    case PrimitiveKind::Base: return "base";
    case PrimitiveKind::Swing: return "swing";
    case PrimitiveKind::Joint: return "joint";
    case PrimitiveKind::Break: return "break";
    case PrimitiveKind::Make: return "make";
    case PrimitiveKind::Transfer: return "transfer";
  }
  return "?";
}

namespace {

std::string num(double v) { return world::fixed_text(v, 3); }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("FullBodyParams: " + what);
}

void require_list(const std::vector<double>& v, const char* name) {
  for (const double d : v) require(std::isfinite(d) && d > 0.0, std::string(name) + " must hold finite numbers > 0");
}

/// Z-Y-X Euler angles (roll about x, pitch about y, yaw about z; R = Rz Ry Rx).
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}
Eigen::Matrix3d rotation_of(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double yaw_of(const Eigen::Isometry3d& t) { return std::atan2(t.linear()(1, 0), t.linear()(0, 0)); }

/// x-y distance from p to the segment [a, b], and the segment parameter of the nearest point.
std::pair<double, double> segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 <= 0.0 ? 0.0 : std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return {(p - (a + t * ab)).norm(), t};
}

struct Ctx final : GraphContext {
  std::unique_ptr<RobotContext> rc;
  StateId cached;  // the parent whose data follows
  PackedBody parent;
  Configuration q;  // its configuration
  std::vector<Eigen::Isometry3d> poses;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<std::size_t> exempt;  // scratch
};

}  // namespace

void FullBodyParams::validate() const {
  require(std::isfinite(position_resolution) && position_resolution > 0.0 && position_resolution <= 0.01,
          "position_resolution must be in (0, 0.01] metres");
  require(std::isfinite(angle_resolution) && angle_resolution > 0.0 && angle_resolution <= 0.01,
          "angle_resolution must be in (0, 0.01] radians");
  require_list(base_steps, "base_steps");
  require_list(base_turns, "base_turns");
  require_list(swing_steps, "swing_steps");
  require_list(swing_turns, "swing_turns");
  require_list(joint_steps, "joint_steps");
  for (const double v :
       {lift_height, place_height, place_xy, place_yaw, interpolation.max_translation, interpolation.max_rotation,
        interpolation.max_joint, slide_tolerance, slide_angle, primitive_cost, contact_cost})
    require(std::isfinite(v) && v > 0.0,
            "lift_height, place_height, place_xy, place_yaw, the interpolation steps, slide_tolerance, slide_angle, "
            "primitive_cost and contact_cost must be finite and > 0");
  for (const double v : {stability_margin, swing_clearance, sole_clearance, com_weight})
    require(std::isfinite(v) && v >= 0.0,
            "stability_margin, swing_clearance, sole_clearance, com_weight must be finite and >= 0");
  require(place_height >= lift_height, "place_height must be >= lift_height (a lifted foot can be put back)");
  for (const double v : place_drops)
    require(std::isfinite(v) && v > 0.0 && v <= 0.2, "place_drops must be finite and in (0, 0.2] metres");
}

std::size_t PackedBodyHash::operator()(const PackedBody& p) const noexcept {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  mix(p.stance);
  mix(p.swinging);
  for (const std::int32_t b : p.base) mix(static_cast<std::uint32_t>(b));
  for (std::size_t i = 0; i < p.joints.size(); i += 4) {
    std::uint64_t w = 0;
    for (std::size_t j = 0; j < 4; ++j) w = (w << 16) | static_cast<std::uint16_t>(p.joints[i + j]);
    mix(w);
  }
  return static_cast<std::size_t>(h);
}

namespace {

/// Calls f(object) for each shape of the foot's exact geometry placed with its sole frame at `sole`, raised by
/// `clearance`, until f returns true.
template <class F>
void for_each_foot_shape(const robot::Robot& robot, const robot::EndEffector& ee, const Eigen::Isometry3d& sole,
                         double clearance, F&& f) {
  Eigen::Isometry3d link = sole * ee.frame.inverse();
  link.translation().z() += clearance;
  const robot::RobotCollisionModel& cm = robot.collision_model();
  const auto [first, last] = cm.exact_range(ee.link);
  for (std::size_t i = first; i < last; ++i) {
    const robot::ExactShape& shape = cm.exact_shapes()[i];
    const Eigen::Isometry3d tf = link * shape.origin;
    // A copy of the prototype: constructing an object from the shared geometry would recompute its local AABB,
    // a write into the mesh every thread reads (ThreadSanitizer found it, segments tracked concurrently).
    fcl::CollisionObjectd obj(*shape.prototype);
    obj.setTransform(tf.linear(), tf.translation());
    obj.computeAABB();
    if (f(obj)) return;
  }
}

/// The world solid the foot's exact geometry hits with its sole frame at `sole`, raised by `clearance`
/// ("staircase 'flight' step 3"), or empty.
std::string foot_hits(const world::World& world, const robot::Robot& robot, const robot::EndEffector& ee,
                      const Eigen::Isometry3d& sole, double clearance, world::WorldQueryContext& wctx) {
  std::string hit;
  for_each_foot_shape(robot, ee, sole, clearance, [&](const fcl::CollisionObjectd& obj) {
    if (!world.collision().collides(obj, wctx)) return false;
    const std::vector<std::size_t> solids = world.collision().colliding_solids(obj, wctx);
    hit = solids.empty() ? std::string("the world")
                         : world::describe(world.scene(), world.collision().solids()[solids.front()]);
    return true;
  });
  return hit;
}

/// The smallest distance from the foot's exact geometry, its sole frame at `sole` raised by `clearance`, to
/// the world (FCL's distance; <= 0 in collision).
double foot_distance(const world::World& world, const robot::Robot& robot, const robot::EndEffector& ee,
                     const Eigen::Isometry3d& sole, double clearance, world::WorldQueryContext& wctx) {
  double d = std::numeric_limits<double>::infinity();
  for_each_foot_shape(robot, ee, sole, clearance, [&](const fcl::CollisionObjectd& obj) {
    d = std::min(d, world.collision().distance(obj, wctx));
    return false;
  });
  return d;
}

/// An upper bound of the distance from the sole frame's origin to any point of the foot's exact geometry
/// (each shape's bounding sphere: FCL's aabb_center and aabb_radius in the shape frame).
double reach_of_foot(const robot::Robot& robot, const robot::EndEffector& ee) {
  const robot::RobotCollisionModel& cm = robot.collision_model();
  const auto [first, last] = cm.exact_range(ee.link);
  double r = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    const robot::ExactShape& shape = cm.exact_shapes()[i];
    const Eigen::Vector3d c = ee.frame.inverse() * (shape.origin * shape.geometry->aabb_center);
    r = std::max(r, c.norm() + shape.geometry->aabb_radius);
  }
  return r;
}

const robot::EndEffector& foot_effector_of(const robot::Robot& robot, Foot foot) {
  return robot.description().end_effector(foot == Foot::Left ? Limb::LeftLeg : Limb::RightLeg);
}

}  // namespace

std::string foothold_problem(const world::World& world, const robot::Robot& robot, Foot foot,
                             const footstep::FootPose& pose, double clearance, world::WorldQueryContext& wctx) {
  const robot::EndEffector& ee = foot_effector_of(robot, foot);
  const std::vector<Eigen::Vector2d> sole = footstep::sole_in_world(pose, ee.contact_polygon);
  if (!world.surfaces().support(sole, pose.z - footstep::kGoalHeightTolerance, pose.z + footstep::kGoalHeightTolerance))
    return "no surface supports the whole sole";
  const std::string hit = foot_hits(world, robot, ee, pose.transform(), clearance, wctx);
  if (!hit.empty()) return "the foot hits " + hit + " (exact geometry, " + num(clearance) + " m above its sole)";
  return {};
}

robot::Configuration with_tracking_posture(const robot::Robot& robot, robot::Configuration q) {
  for (const auto& [dof, v] : robot.description().tracking_joints) q.joints[static_cast<Eigen::Index>(dof)] = v;
  return q;
}

// ---------------------------------------------------------------- construction

FullBodyGraph::FullBodyGraph(const world::World& world, const robot::Robot& robot, Tunnel tunnel, FullBodyParams params)
    : world_(world), robot_(robot), tunnel_(std::move(tunnel)), params_(std::move(params)) {
  params_.validate();
  tunnel_.params.validate();
  if (tunnel_.steps() == 0 || tunnel_.stances.size() != tunnel_.steps() + 1)
    throw std::invalid_argument("FullBodyGraph: the tunnel needs stances 0..n and one moving foot per step, n >= 1");
  if (tunnel_.stances.size() > std::numeric_limits<std::uint16_t>::max())
    throw std::invalid_argument("FullBodyGraph: at most 65535 stances per tunnel");
  const std::size_t dofs = robot_.dof_count();
  if (dofs > kMaxJoints)
    throw std::invalid_argument("FullBodyGraph: the robot has " + std::to_string(dofs) + " joints, at most " +
                                std::to_string(kMaxJoints) + " are supported");
  const robot::RobotDescription& d = robot_.description();
  for (const int f : {0, 1}) {
    const Limb leg = leg_[static_cast<std::size_t>(f)];
    const robot::LimbChain& chain = d.limb(leg);
    if (chain.end_effector == robot::kNone ||
        d.end_effectors.at(chain.end_effector).kind != robot::EndEffectorKind::Foot)
      throw std::invalid_argument(std::string("FullBodyGraph: the robot's ") + robot::to_string(leg) +
                                  " has no foot end effector");
    foot_ee_[static_cast<std::size_t>(f)] = chain.end_effector;
    foot_link_[static_cast<std::size_t>(f)] = d.end_effectors[chain.end_effector].link;
  }
  continuous_.assign(dofs, false);
  for (std::size_t i = 0; i < dofs; ++i)
    continuous_[i] = robot_.model().joints()[robot_.model().dof_joint(i)].type == robot::JointType::Continuous;

  // Polygons of every stance.
  for (std::size_t i = 0; i < tunnel_.stances.size(); ++i) {
    const TunnelStance& st = tunnel_.stances[i];
    std::array<std::vector<Eigen::Vector2d>, 2> soles;
    soles[0] = footstep::sole_in_world(st.left, d.end_effectors[foot_ee_[0]].contact_polygon);
    soles[1] = footstep::sole_in_world(st.right, d.end_effectors[foot_ee_[1]].contact_polygon);
    std::vector<Eigen::Vector2d> all = soles[0];
    all.insert(all.end(), soles[1].begin(), soles[1].end());
    polygons_.push_back(robot::convex_hull(std::move(all)));
    soles_.push_back(std::move(soles));
  }

  // Tight footholds: the foot, moved by the slide tolerances (+ 2 mm) from its foothold, hits the world.
  const auto wctx = world_.collision().make_context();
  const double e = params_.slide_tolerance + 0.002;
  for (std::size_t i = 0; i < tunnel_.stances.size(); ++i) {
    std::array<bool, 2> tight{false, false};
    for (const int f : {0, 1}) {
      const Foot foot = static_cast<Foot>(f);
      const Eigen::Isometry3d hold = tunnel_.stances[i].foot(foot).transform();
      const robot::EndEffector& ee = foot_effector_of(robot_, foot);
      for (const Eigen::Vector3d& shift :
           {Eigen::Vector3d(e, 0, 0), Eigen::Vector3d(-e, 0, 0), Eigen::Vector3d(0, e, 0), Eigen::Vector3d(0, -e, 0)})
        for (const double turn : {-params_.slide_angle, params_.slide_angle}) {
          const Eigen::Isometry3d moved =
              Eigen::Translation3d(shift) * hold * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ());
          if (!tight[static_cast<std::size_t>(f)] &&
              !foot_hits(world_, robot_, ee, moved, params_.sole_clearance, *wctx).empty())
            tight[static_cast<std::size_t>(f)] = true;
        }
    }
    tight_.push_back(tight);
    std::array<double, 2> clear{0.0, 0.0};
    for (const int f : {0, 1}) {
      if (!tight[static_cast<std::size_t>(f)]) continue;
      const Foot foot = static_cast<Foot>(f);
      clear[static_cast<std::size_t>(f)] =
          std::max(0.0, foot_distance(world_, robot_, foot_effector_of(robot_, foot),
                                      tunnel_.stances[i].foot(foot).transform(), params_.sole_clearance, *wctx));
    }
    tight_clearance_.push_back(clear);
  }
  for (const int f : {0, 1})
    foot_reach_[static_cast<std::size_t>(f)] = reach_of_foot(robot_, foot_effector_of(robot_, static_cast<Foot>(f)));

  // The primitive tables.
  auto add_base = [this](std::vector<Primitive>& t) {
    for (int axis = 0; axis < 6; ++axis)
      for (const double m : axis < 3 ? params_.base_steps : params_.base_turns)
        for (const double s : {1.0, -1.0}) t.push_back({PrimitiveKind::Base, axis, s * m, 0, -1});
  };
  auto add_joints = [this](std::vector<Primitive>& t, const std::vector<std::size_t>& dofs_, int leg) {
    for (const std::size_t dof : dofs_)
      for (const double m : params_.joint_steps)
        for (const double s : {1.0, -1.0}) t.push_back({PrimitiveKind::Joint, 0, s * m, dof, leg});
  };
  std::vector<std::size_t> upper;
  if (params_.arm_joint_deltas)
    for (const Limb l : {Limb::LeftArm, Limb::RightArm})
      upper.insert(upper.end(), d.limb(l).dofs.begin(), d.limb(l).dofs.end());
  if (params_.torso_joint_deltas)
    for (const std::size_t j : d.torso_joints)
      for (std::size_t dof = 0; dof < dofs; ++dof)
        if (robot_.model().dof_joint(dof) == j) upper.push_back(dof);
  add_base(double_prims_);
  add_joints(double_prims_, upper, -1);
  double_prims_.push_back({PrimitiveKind::Break, 0, 0.0, 0, -1});
  add_base(swing_prims_);
  for (int axis = 0; axis < 4; ++axis)
    for (const double m : axis < 3 ? params_.swing_steps : params_.swing_turns)
      for (const double s : {1.0, -1.0}) swing_prims_.push_back({PrimitiveKind::Swing, axis, s * m, 0, -1});
  add_joints(swing_prims_, upper, -1);
  if (params_.leg_joint_deltas)
    for (const int f : {0, 1}) add_joints(swing_prims_, d.limb(leg_[static_cast<std::size_t>(f)]).dofs, f);
  swing_prims_.push_back({PrimitiveKind::Make, 0, 0.0, 0, -1});
}

FullBodyGraph::~FullBodyGraph() = default;

bool FullBodyGraph::tight_foothold(std::size_t i, Foot f) const { return tight_.at(i)[static_cast<std::size_t>(f)]; }
double FullBodyGraph::tight_clearance(std::size_t i, Foot f) const {
  return tight_clearance_.at(i)[static_cast<std::size_t>(f)];
}

const std::vector<Eigen::Vector2d>& FullBodyGraph::sole_polygon(std::size_t i, Foot f) const {
  return soles_.at(i)[static_cast<std::size_t>(f)];
}

std::unique_ptr<GraphContext> FullBodyGraph::make_context() const {
  auto c = std::make_unique<Ctx>();
  c->rc = robot_.make_context(&world_.collision(), params_.field);
  return c;
}

robot::RobotContext& FullBodyGraph::robot_context(GraphContext& ctx) { return *context_cast<Ctx>(ctx).rc; }

std::size_t FullBodyGraph::candidate_count(StateId s) const {
  return packed(s).swinging != 0 ? swing_prims_.size() : double_prims_.size();
}

PrimitiveKind FullBodyGraph::candidate_kind(bool swinging, std::size_t k) const {
  return (swinging ? swing_prims_ : double_prims_).at(k).kind;
}

std::string FullBodyGraph::representation_name(RepresentationId /*r*/) const { return "fullbody"; }

// ---------------------------------------------------------------- lattice

Configuration FullBodyGraph::decode(const PackedBody& p) const {
  Configuration q;
  const double pr = params_.position_resolution;
  const double ar = params_.angle_resolution;
  q.base = Eigen::Isometry3d::Identity();
  q.base.translation() = Eigen::Vector3d(p.base[0] * pr, p.base[1] * pr, p.base[2] * pr);
  q.base.linear() = rotation_of(p.base[3] * ar, p.base[4] * ar, p.base[5] * ar);
  const std::size_t n = robot_.dof_count();
  q.joints.resize(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) q.joints[static_cast<Eigen::Index>(i)] = p.joints[i] * ar;
  return q;
}

bool FullBodyGraph::pack(const Configuration& q, std::size_t stance, bool swinging, PackedBody& out) const {
  const double pr = params_.position_resolution;
  const double ar = params_.angle_resolution;
  out = PackedBody{};
  out.stance = static_cast<std::uint16_t>(stance);
  out.swinging = swinging ? 1 : 0;
  const Eigen::Vector3d t = q.base.translation();
  const Eigen::Vector3d rpy = rpy_of(q.base.linear());
  constexpr double kMax32 = 2.0e9;
  for (int i = 0; i < 3; ++i) {
    const double v = std::round(t[i] / pr);
    if (!std::isfinite(v) || std::abs(v) > kMax32) return false;
    out.base[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(v);
    out.base[static_cast<std::size_t>(i + 3)] = static_cast<std::int32_t>(std::round(rpy[i] / ar));
  }
  const Eigen::VectorXd& lo = robot_.model().lower_limits();
  const Eigen::VectorXd& hi = robot_.model().upper_limits();
  const std::size_t n = robot_.dof_count();
  if (static_cast<std::size_t>(q.joints.size()) != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    double v = q.joints[e];
    if (!std::isfinite(v)) return false;
    if (continuous_[i]) v = world::wrap_angle(v);
    double k = std::round(v / ar);
    if (!continuous_[i]) {  // snap inwards: the lattice point stays within the limits
      if (k * ar < lo[e]) k = std::ceil(lo[e] / ar - 1e-9);
      if (k * ar > hi[e]) k = std::floor(hi[e] / ar + 1e-9);
      if (k * ar < lo[e] - 1e-12 || k * ar > hi[e] + 1e-12) return false;
    }
    if (std::abs(k) > 32767.0) return false;
    out.joints[i] = static_cast<std::int16_t>(k);
  }
  return true;
}

FullBodyState FullBodyGraph::state(StateId s) const {
  const PackedBody p = packed(s);
  return {p.stance, p.swinging != 0, decode(p), p.features};
}

bool FullBodyGraph::is_goal(StateId s) const {
  const PackedBody p = packed(s);
  return p.swinging == 0 && p.stance + 1u == tunnel_.stances.size();
}

std::string FullBodyGraph::describe(StateId s) const {
  const PackedBody p = packed(s);
  const StateFeatures& f = p.features;
  std::string text = "stance " + std::to_string(p.stance);
  if (p.swinging != 0) text += ", " + std::string(footstep::to_string(tunnel_.moving.at(p.stance))) + " foot swinging";
  text += ", base (" + num(f.base.x()) + ", " + num(f.base.y()) + ", " + num(f.base.z()) + ") yaw " + num(f.base_yaw) +
          ", COM (" + num(f.com.x()) + ", " + num(f.com.y()) + ", " + num(f.com.z()) + ")";
  return text;
}

// ---------------------------------------------------------------- checks

namespace {

/// What one configuration of an edge must satisfy.
struct Phase {
  std::size_t stance = 0;
  bool contact[2] = {true, true};  // feet in contact (held at stance's footholds)
  /// Feet checked alone in exact mode, raised by sole_clearance, instead of with the body: a swinging foot
  /// leaving or reaching its foothold, a contact foot on a tight foothold (FullBodyGraph::tight_foothold()).
  bool raised[2] = {false, false};
};

}  // namespace

namespace detail_fb {

// Checks one configuration (its FK is computed here); on success `poses` of rc hold its link poses.
bool check_configuration(const FullBodyGraph& g, const Configuration& q, const Phase& ph, RobotContext& rc,
                         std::vector<std::size_t>& exempt, std::string* why) {
  const robot::Robot& robot = g.robot();
  const FullBodyParams& P = g.params();
  const std::vector<Eigen::Isometry3d>& poses = robot.forward_kinematics(q, rc);
  // Feet checked raised in exact mode; a contact foot on a tight foothold is left out where it cannot hit:
  // moved from its foothold by e (its sole frame's origin) and turned by a, no point of it moves more than
  // e + a x foot_reach, and at the foothold (raised) it is tight_clearance from the world.
  bool raised[2] = {ph.raised[0], ph.raised[1]};
  // Contacts: do not slide.
  for (const int f : {0, 1}) {
    if (!ph.contact[f]) continue;
    const Foot foot = static_cast<Foot>(f);
    const Eigen::Isometry3d sole = robot.end_effector_pose(poses, g.foot_effector(foot));
    const Eigen::Isometry3d hold = g.tunnel().stances[ph.stance].foot(foot).transform();
    const double e = (sole.translation() - hold.translation()).norm();
    const double a = Eigen::AngleAxisd(hold.linear().transpose() * sole.linear()).angle();
    // Nor sink: every sole corner at most sole_clearance - 0.5 mm below the foothold (the foot mesh's lowest
    // vertices lie in the sole plane), so the foot, raised by sole_clearance, is clear of its surface.
    for (const Eigen::Vector2d& corner : robot.description().end_effectors[g.foot_effector(foot)].contact_polygon) {
      const double z = (sole * Eigen::Vector3d(corner.x(), corner.y(), 0.0)).z();
      if (z < hold.translation().z() - P.sole_clearance + 0.0005) {
        if (why != nullptr)
          *why = std::string("the ") + footstep::to_string(foot) + " sole sinks " + num(hold.translation().z() - z) +
                 " m below its foothold";
        return false;
      }
    }
    if (e > P.slide_tolerance || a > P.slide_angle) {
      if (why != nullptr)
        *why = std::string("the ") + footstep::to_string(foot) + " sole slides " + num(e) + " m, " + num(a) +
               " rad from its foothold";
      return false;
    }
    if (raised[f] && e + a * g.foot_reach(foot) + 1e-5 < g.tight_clearance(ph.stance, foot)) raised[f] = false;
  }
  // Stability.
  const Eigen::Vector3d com = robot.model().center_of_mass(poses);
  const std::vector<Eigen::Vector2d>& poly = ph.contact[0] && ph.contact[1]
                                                 ? g.stance_polygon(ph.stance)
                                                 : g.sole_polygon(ph.stance, ph.contact[0] ? Foot::Left : Foot::Right);
  const double margin = robot::signed_distance_to_polygon(poly, com.head<2>());
  // Against the footholds' polygons with the slide tolerance added, so that the COM is stability_margin inside
  // the polygon of the soles where they really are (they are within slide_tolerance of their footholds).
  if (margin < P.stability_margin + P.slide_tolerance) {
    if (why != nullptr) *why = "unstable: the COM is " + num(margin) + " m inside the support polygon";
    return false;
  }
  // Collision: fast mode, contact feet and feet checked raised exempt from the world.
  exempt.clear();
  int swing = -1;
  for (const int f : {0, 1}) {
    if (ph.contact[f] || ph.raised[f])
      exempt.push_back(g.foot_link(static_cast<Foot>(f)));
    else
      swing = f;
  }
  if (swing >= 0) exempt.push_back(g.foot_link(static_cast<Foot>(swing)));  // checked by distance below
  robot::CollisionQuery query;
  query.world_exempt_links = exempt;
  // The sphere sets on the field first (when the graph has one: CollisionMode::Spheres, conservative), then
  // exact mode, which decides each link and pair by its capsules, then its sphere sets, then its meshes
  // (robot.h): free in any of them is free in exact geometry, so the answer is exact mode's.
  query.mode = robot::CollisionMode::Spheres;
  if (rc.field() == nullptr || robot.in_collision(q, rc, query)) {
    query.mode = robot::CollisionMode::Exact;
    const robot::CollisionReport rep = robot.check_collision(q, rc, query);
    if (rep.collision) {
      if (why != nullptr)
        *why = robot::describe_collision(robot, q, rc, rep, robot::CollisionMode::Exact).message + " (exact mode)";
      return false;
    }
  }
  const std::size_t links = robot.model().links().size();
  if (swing >= 0) {
    exempt.clear();
    const std::size_t link = g.foot_link(static_cast<Foot>(swing));
    for (std::size_t l = 0; l < links; ++l)
      if (l != link) exempt.push_back(l);
    // The field's lower bound when it shows the clearance, else the capsules' distance.
    const double d =
        rc.field() != nullptr && robot.world_distance(q, rc, robot::CollisionMode::Spheres, exempt) >= P.swing_clearance
            ? P.swing_clearance
            : robot.world_distance(q, rc, robot::CollisionMode::Fast, exempt);
    if (d < P.swing_clearance) {
      if (why != nullptr) *why = "the swinging foot is " + num(d) + " m from the world";
      return false;
    }
  }
  if (raised[0] || raised[1]) {  // exact, raised by the sole clearance, those feet alone
    Configuration lifted = q;
    lifted.base.translation().z() += P.sole_clearance;
    exempt.clear();
    for (std::size_t l = 0; l < links; ++l)
      if (!(raised[0] && l == g.foot_link(Foot::Left)) && !(raised[1] && l == g.foot_link(Foot::Right)))
        exempt.push_back(l);
    robot::CollisionQuery feet;
    feet.mode = robot::CollisionMode::Exact;
    feet.self = false;
    feet.world_exempt_links = exempt;
    if (robot.in_collision(lifted, rc, feet)) {
      if (why != nullptr) *why = "a foot at or near its foothold hits the world (exact, raised by the sole clearance)";
      return false;
    }
    robot.forward_kinematics(q, rc);  // the raised query wrote its poses into rc: put q's back
  }
  return true;  // rc holds q's link poses (every query above computed them for q)
}

}  // namespace detail_fb

namespace {

/// Whether the end state's projection is inside the tunnel (tunnel.h).
bool in_tunnel(const FullBodyGraph& g, const Configuration& q, const std::vector<Eigen::Isometry3d>& poses,
               std::size_t stance, bool swinging, std::string* why) {
  const Tunnel& t = g.tunnel();
  const TunnelParams& T = t.params;
  if (swinging) {
    const Foot f = t.moving[stance];
    const footstep::FootPose& a = t.stances[stance].foot(f);
    const footstep::FootPose& b = t.stances[stance + 1].foot(f);
    const Eigen::Isometry3d sole = g.robot().end_effector_pose(poses, g.foot_effector(f));
    const auto [d, u] = segment_distance(sole.translation().head<2>(), a.planar(), b.planar());
    if (d > T.radius) {
      if (why != nullptr) *why = "the swinging foot is " + num(d) + " m from its step";
      return false;
    }
    if (swing_yaw_offset(a, b, yaw_of(sole)) > T.heading) {
      if (why != nullptr) *why = "the swinging foot turns out of the tunnel";
      return false;
    }
    if (sole.translation().z() > std::max(a.z, b.z) + T.swing_height) {
      if (why != nullptr) *why = "the swinging foot is above the tunnel";
      return false;
    }
  }
  // The base: near the polyline through the stance midpoints stance - 1, stance, stance + 1 (those that exist).
  const Eigen::Vector3d base = q.base.translation();
  const double d = t.base_path_distance(base.head<2>(), stance);
  if (d > T.base_radius) {
    if (why != nullptr) *why = "the base is " + num(d) + " m from the tunnel's path";
    return false;
  }
  const TunnelStance& st = t.stances[stance];
  const Eigen::Vector3d rpy = rpy_of(q.base.linear());
  if (std::abs(world::wrap_angle(rpy.z() - world::mean_heading(st.left.yaw, st.right.yaw))) > T.heading ||
      std::abs(rpy.x()) > T.base_tilt || std::abs(rpy.y()) > T.base_tilt) {
    if (why != nullptr) *why = "the base turns or tilts out of the tunnel";
    return false;
  }
  const double h = base.z() - std::min(st.left.z, st.right.z);
  if (h < T.base_height_min || h > T.base_height_max) {
    if (why != nullptr) *why = "the base is " + num(h) + " m above the lower foothold, outside the tunnel";
    return false;
  }
  return true;
}

StateFeatures features_from(const FullBodyGraph& g, const Configuration& q, const std::vector<Eigen::Isometry3d>& poses,
                            const Eigen::Vector3d& com) {
  StateFeatures f;
  f.com = com;
  f.base = q.base.translation();
  f.base_yaw = rpy_of(q.base.linear()).z();
  for (const int i : {0, 1}) {
    const Eigen::Isometry3d s = g.robot().end_effector_pose(poses, g.foot_effector(static_cast<Foot>(i)));
    f.soles[static_cast<std::size_t>(i)] =
        Eigen::Vector4d(s.translation().x(), s.translation().y(), s.translation().z(), yaw_of(s));
  }
  return f;
}

/// Whether a foot's sole frame is near (leaving or reaching) a foothold: its x-y inside the foothold's sole
/// polygon `sole` (world x-y), at most 0.01 m below and 0.12 m above it (the validator's rule, validator.h).
bool near_foothold(const Eigen::Isometry3d& frame, const footstep::FootPose& hold,
                   const std::vector<Eigen::Vector2d>& sole) {
  const double dz = frame.translation().z() - hold.z;
  return dz >= -0.01 && dz <= 0.12 && robot::signed_distance_to_polygon(sole, frame.translation().head<2>()) >= 0.0;
}

}  // namespace

bool FullBodyGraph::check_end(const Configuration& q, std::size_t stance, bool swinging, RobotContext& rc,
                              std::string* why) const {
  Phase ph;
  ph.stance = stance;
  std::vector<std::size_t> exempt;
  if (swinging) {
    const Foot f = tunnel_.moving[stance];
    ph.contact[static_cast<int>(f)] = false;
    const Eigen::Isometry3d sole = robot_.end_effector_pose(q, foot_ee_[static_cast<std::size_t>(f)], rc);
    ph.raised[static_cast<int>(f)] =
        near_foothold(sole, tunnel_.stances[stance].foot(f), sole_polygon(stance, f)) ||
        near_foothold(sole, tunnel_.stances[stance + 1].foot(f), sole_polygon(stance + 1, f));
  }
  for (const int f : {0, 1})
    if (ph.contact[f] && tight_foothold(stance, static_cast<Foot>(f))) ph.raised[f] = true;
  if (!detail_fb::check_configuration(*this, q, ph, rc, exempt, why)) return false;
  return in_tunnel(*this, q, rc.link_poses(), stance, swinging, why);
}

FullBodyStart FullBodyGraph::add_start(const Configuration& q) {
  FullBodyStart r;
  PackedBody p;
  if (!pack(q, 0, false, p)) {
    r.message = "the start configuration does not fit the lattice (non-finite or out of range)";
    return r;
  }
  r.q = decode(p);
  auto rc = robot_.make_context(&world_.collision(), params_.field);
  std::string why;
  if (!check_end(r.q, 0, false, *rc, &why)) {
    r.message = "the start configuration on the lattice fails: " + why;
    return r;
  }
  const std::vector<Eigen::Isometry3d> poses = robot_.forward_kinematics(r.q, *rc);
  p.features = features_from(*this, r.q, poses, robot_.center_of_mass(r.q, *rc));
  r.id = intern(p);
  r.ok = true;
  return r;
}

namespace {

/// A motion from `from` to `to` with the feet held by IK (docs/fullbody.md, "Windows" and "The controller
/// model"): waypoints every 0.02 m of base travel, 0.05 rad of base rotation or arm/torso joint change and
/// 0.02 m of the free foot's travel; at each, the base and the non-leg joints interpolated, the legs of the
/// feet in contact in `ph` by IK at their stance footholds, the free foot's leg (not in contact in `ph`) by IK
/// at its sole pose interpolated between `from`'s and `to`'s; `to` itself last. Every edge between waypoints
/// is checked as the graph's edges are: its interpolated configurations in phase `ph` (the last one of the
/// motion in `end`) and each waypoint inside the tunnel (the last at end_stance / end_swinging). Returns false
/// (why in *why) at the first failure; appends the waypoints after `from` and their edge costs (cost_base +
/// com_weight x COM travel) to `out_q` / `out_cost`.
bool held_motion(const FullBodyGraph& g, const Configuration& from, const Configuration& to, const Phase& ph,
                 const Phase& end, std::size_t end_stance, bool end_swinging, double cost_base,
                 std::vector<Configuration>& out_q, std::vector<double>& out_cost, std::string* why) {
  constexpr double kStepTranslation = 0.02;  // metres of base travel between waypoints (a base primitive's)
  constexpr double kStepAngle = 0.05;        // radians of base rotation or of any non-leg joint
  constexpr double kStepFoot = 0.02;         // metres of the free foot's travel
  auto fail = [why](const std::string& w) {
    if (why != nullptr) *why = w;
    return false;
  };
  if (from.joints.size() != to.joints.size()) return fail("configurations of different robots");
  const robot::Robot& robot = g.robot();
  const FullBodyParams& P = g.params();
  auto rc = robot.make_context(&g.world().collision(), g.params().field);
  const Eigen::Quaterniond ra(from.base.linear());
  const Eigen::Quaterniond rb(to.base.linear());
  double angle = ra.angularDistance(rb);
  std::vector<bool> leg_dof(static_cast<std::size_t>(from.joints.size()), false);
  for (const Limb l : {Limb::LeftLeg, Limb::RightLeg})
    for (const std::size_t d : robot.description().limb(l).dofs) leg_dof.at(d) = true;
  for (Eigen::Index j = 0; j < from.joints.size(); ++j)
    if (!leg_dof[static_cast<std::size_t>(j)]) angle = std::max(angle, std::abs(to.joints[j] - from.joints[j]));
  double travel = (to.base.translation() - from.base.translation()).norm() / kStepTranslation;
  int free = -1;
  std::array<Eigen::Isometry3d, 2> free_end{};
  for (const int f : {0, 1})
    if (!ph.contact[f]) free = f;
  if (free >= 0) {
    const std::size_t ee = g.foot_effector(static_cast<Foot>(free));
    free_end = {robot.end_effector_pose(from, ee, *rc), robot.end_effector_pose(to, ee, *rc)};
    travel = std::max(travel, (free_end[1].translation() - free_end[0].translation()).norm() / kStepFoot);
  }
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(std::max(travel, angle / kStepAngle) - 1e-9)));
  Configuration prev = from;
  Eigen::Vector3d prev_com = robot.center_of_mass(from, *rc);
  std::vector<std::size_t> exempt;
  const std::string of = "/" + std::to_string(n);
  for (std::size_t k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    Configuration q = to;
    if (k < n) {
      q = interpolate(from, to, t);  // base and joints; the legs then by IK, seeded there
      for (const int f : {0, 1}) {
        Eigen::Isometry3d target = g.tunnel().stances[ph.stance].foot(static_cast<Foot>(f)).transform();
        if (f == free) {
          target = Eigen::Isometry3d::Identity();
          target.translation() = (1.0 - t) * free_end[0].translation() + t * free_end[1].translation();
          target.linear() = Eigen::Quaterniond(free_end[0].linear())
                                .slerp(t, Eigen::Quaterniond(free_end[1].linear()))
                                .toRotationMatrix();
        }
        const robot::IkResult r =
            robot::solve_limb_ik(robot, f == 0 ? Limb::LeftLeg : Limb::RightLeg, target, q, *rc, P.ik);
        if (!r.success) return fail("waypoint " + std::to_string(k) + of + ": leg IK fails");
      }
    }
    const bool last = k == n;
    const std::size_t m = substeps(prev, q, P.interpolation);
    for (std::size_t i = 1; i <= m; ++i) {
      const Configuration qi = i == m ? q : interpolate(prev, q, static_cast<double>(i) / static_cast<double>(m));
      std::string w;
      if (!detail_fb::check_configuration(g, qi, last && i == m ? end : ph, *rc, exempt, why != nullptr ? &w : nullptr))
        return fail("waypoint " + std::to_string(k) + of + ", sub-step " + std::to_string(i) + "/" + std::to_string(m) +
                    ": " + w);
    }
    std::string tw;
    if (!in_tunnel(g, q, rc->link_poses(), last ? end_stance : ph.stance, last ? end_swinging : free >= 0,
                   why != nullptr ? &tw : nullptr))
      return fail("waypoint " + std::to_string(k) + of + ": tunnel: " + tw);
    const Eigen::Vector3d com = robot.model().center_of_mass(rc->link_poses());
    out_cost.push_back(cost_base + P.com_weight * (com - prev_com).norm());
    out_q.push_back(q);
    prev = q;
    prev_com = com;
  }
  return true;
}

}  // namespace

FullBodyGraph::Transfer FullBodyGraph::transfer(const Configuration& from, const Configuration& to, std::size_t stance,
                                                std::string* why) const {
  Phase ph;
  ph.stance = stance;
  for (const int f : {0, 1}) ph.raised[f] = tight_foothold(stance, static_cast<Foot>(f));
  Transfer out;
  if (!held_motion(*this, from, to, ph, ph, stance, false, params_.primitive_cost, out.waypoints, out.costs, why))
    return Transfer{};
  return out;
}

FullBodyGraph::Scripted FullBodyGraph::controller_step(const Configuration& from, std::size_t i,
                                                       std::string* why) const {
  constexpr double kSwingApex = 0.10;     // metres above the higher foothold (the guiding curve's apex)
  constexpr double kSwingSpacing = 0.05;  // metres between swing keyframes
  auto fail = [why](const std::string& w) {
    if (why != nullptr) *why = w;
    return Scripted{};
  };
  if (i >= tunnel_.steps()) return fail("no step " + std::to_string(i));
  const Foot mover = tunnel_.moving[i];
  const Foot stay = footstep::other(mover);
  const int mv = static_cast<int>(mover);
  const footstep::FootPose& hold = tunnel_.stances[i].foot(stay);
  const footstep::FootPose& a = tunnel_.stances[i].foot(mover);
  const footstep::FootPose& b = tunnel_.stances[i + 1].foot(mover);
  auto rc = robot_.make_context(&world_.collision(), params_.field);
  footstep::LiftOptions lo;
  lo.mode = robot::CollisionMode::Exact;
  lo.stability_margin = params_.stability_margin + params_.slide_tolerance + 0.002;
  lo.pelvis_height_offsets = {0.0, -0.04, -0.08, -0.12, -0.16, -0.20, -0.24};
  // A keyframe: single support on the stance foot, the moving sole at `sole`, the tracking posture.
  auto keyframe = [&](const Eigen::Isometry3d& sole, std::string& w) -> std::optional<Configuration> {
    const footstep::LiftResult r = footstep::lift_single_support(robot_, stay, hold, sole, *rc, lo);
    if (!r.ok()) {
      w = r.message;
      return std::nullopt;
    }
    return r.q;  // the walking posture the lift checked (the tracking posture bent the hands into a handrail)
  };
  auto sole_at = [](const footstep::FootPose& p, double dz) {
    Eigen::Isometry3d t = p.transform();
    t.translation().z() += dz;
    return t;
  };
  Scripted out;
  Configuration prev = from;
  // One motion prev -> q (interior phase ph, its end in `end`), checked like the graph's edges.
  auto edge = [&](const Configuration& q, const Phase& ph, const Phase& end, std::size_t end_stance, bool end_swinging,
                  PrimitiveKind kind, const std::string& what) -> bool {
    const bool contact = kind == PrimitiveKind::Break || kind == PrimitiveKind::Make;
    const std::size_t before = out.waypoints.size();
    std::string w;
    if (!held_motion(*this, prev, q, ph, end, end_stance, end_swinging,
                     contact ? params_.contact_cost : params_.primitive_cost, out.waypoints, out.costs, &w)) {
      if (why != nullptr) *why = what + ", " + w;
      return false;
    }
    for (std::size_t k = before; k < out.waypoints.size(); ++k) {
      const bool at_end = k + 1 == out.waypoints.size();
      out.kinds.push_back(kind);
      out.stances.push_back(at_end ? end_stance : ph.stance);
      out.swinging.push_back(at_end ? end_swinging : !(ph.contact[0] && ph.contact[1]));
    }
    prev = q;
    return true;
  };
  std::string w;
  // 1. The weight over the stance foot, both feet down (a double-support transfer): the lifted keyframe of 2.
  // with the moving foot put down by its leg's IK (the base and the COM barely move), else a lift of its own.
  const std::optional<Configuration> lifted = keyframe(sole_at(a, params_.lift_height), w);
  if (!lifted) return fail("step " + std::to_string(i) + ": the lifted foot does not lift: " + w);
  std::optional<Configuration> shifted = *lifted;
  if (!robot::solve_limb_ik(robot_, leg_[static_cast<std::size_t>(mv)], a.transform(), *shifted, *rc, params_.ik)
           .success)
    shifted = keyframe(sole_at(a, 0.0), w);
  if (!shifted) return fail("step " + std::to_string(i) + ": the weight shift does not lift: " + w);
  Phase both;
  both.stance = i;
  for (const int f : {0, 1}) both.raised[f] = tight_foothold(i, static_cast<Foot>(f));
  if (!edge(*shifted, both, both, i, false, PrimitiveKind::Transfer, "step " + std::to_string(i) + ", weight shift"))
    return {};
  // 2. Break: the moving foot lifted straight up.
  Phase single;
  single.stance = i;
  single.contact[mv] = false;
  single.raised[static_cast<int>(stay)] = tight_foothold(i, stay);
  Phase near = single;
  near.raised[mv] = true;
  if (!edge(*lifted, near, near, i, true, PrimitiveKind::Break, "step " + std::to_string(i) + ", break")) return {};
  // 3. The swing along the parabola, lift_height above both footholds at its ends.
  const Eigen::Vector3d pa = sole_at(a, params_.lift_height).translation();
  const Eigen::Vector3d pb = sole_at(b, params_.lift_height).translation();
  const double top = std::max(a.z, b.z) + kSwingApex;
  const auto n = static_cast<std::size_t>(std::max(2.0, std::ceil((pb - pa).head<2>().norm() / kSwingSpacing - 1e-9)));
  for (std::size_t k = 1; k <= n; ++k) {
    const double u = static_cast<double>(k) / static_cast<double>(n);
    Eigen::Vector3d p = pa + u * (pb - pa);
    p.z() = std::max(p.z(), pa.z() + u * (pb.z() - pa.z()) + 4.0 * u * (1.0 - u) * (top - std::max(pa.z(), pb.z())));
    const double yaw = a.yaw + u * world::wrap_angle(b.yaw - a.yaw);
    Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
    sole.translation() = p;
    sole.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const std::optional<Configuration> q = keyframe(sole, w);
    if (!q)
      return fail("step " + std::to_string(i) + ": swing keyframe " + std::to_string(k) + "/" + std::to_string(n) +
                  " does not lift: " + w);
    // Near a foothold at either end, the foot is checked alone in exact mode raised (as the graph's swings).
    const Eigen::Isometry3d was = robot_.end_effector_pose(prev, foot_ee_[static_cast<std::size_t>(mv)], *rc);
    bool by_hold = false;
    for (const Eigen::Isometry3d* f : {&was, static_cast<const Eigen::Isometry3d*>(&sole)})
      by_hold =
          by_hold || near_foothold(*f, a, sole_polygon(i, mover)) || near_foothold(*f, b, sole_polygon(i + 1, mover));
    const Phase& ph = by_hold ? near : single;
    if (!edge(*q, ph, ph, i, true, PrimitiveKind::Swing,
              "step " + std::to_string(i) + ", swing keyframe " + std::to_string(k) + "/" + std::to_string(n)))
      return {};
  }
  // 4. Make: the foot put down on its new foothold (double support at stance i + 1).
  const std::optional<Configuration> placed = keyframe(sole_at(b, 0.0), w);
  if (!placed) return fail("step " + std::to_string(i) + ": the placed foot does not lift: " + w);
  Phase down;
  down.stance = i + 1;
  for (const int f : {0, 1}) down.raised[f] = tight_foothold(i + 1, static_cast<Foot>(f));
  if (!edge(*placed, near, down, i + 1, false, PrimitiveKind::Make, "step " + std::to_string(i) + ", make")) return {};
  return out;
}

// ---------------------------------------------------------------- successors

bool FullBodyGraph::evaluate_candidate(StateId s, std::size_t k, GraphContext& gctx, Edge& out) const {
  return evaluate(s, k, gctx, out, nullptr);
}

std::string FullBodyGraph::explain_candidate(StateId s, std::size_t k) const {
  const auto ctx = make_context();
  Edge e;
  std::string why;
  if (evaluate(s, k, *ctx, e, &why)) return "valid: to state " + std::to_string(e.to.value()) + ", cost " + num(e.cost);
  return why;
}

bool FullBodyGraph::evaluate(StateId s, std::size_t k, GraphContext& gctx, Edge& out, std::string* why) const {
  auto fail = [why](const std::string& w) {
    if (why != nullptr) *why += w;
    return false;
  };
  Ctx& c = context_cast<Ctx>(gctx);
  RobotContext& rc = *c.rc;
  if (c.cached != s) {
    c.parent = packed(s);
    c.q = decode(c.parent);
    c.poses = robot_.forward_kinematics(c.q, rc);
    c.com = c.parent.features.com;
    c.cached = s;
  }
  const PackedBody& par = c.parent;
  const bool swinging = par.swinging != 0;
  const std::size_t stance = par.stance;
  const std::vector<Primitive>& table = swinging ? swing_prims_ : double_prims_;
  if (k >= table.size()) return fail("no such candidate");
  const Primitive& pr = table[k];
  const Foot mover = stance < tunnel_.steps() ? tunnel_.moving[stance] : Foot::Left;
  const int mv = static_cast<int>(mover);

  Configuration q = c.q;
  std::size_t end_stance = stance;
  bool end_swinging = swinging;
  double prim_cost = params_.primitive_cost;
  auto sole_of = [&](int f) { return robot_.end_effector_pose(c.poses, foot_ee_[static_cast<std::size_t>(f)]); };
  auto ik = [&](int f, const Eigen::Isometry3d& target) {
    const robot::IkResult r =
        robot::solve_limb_ik(robot_, leg_[static_cast<std::size_t>(f)], target, q, rc, params_.ik);
    if (!r.success && why != nullptr)
      *why = "IK " + std::to_string(f) + ": " + num(r.position_error) + " m, " + num(r.orientation_error) +
             " rad after " + std::to_string(r.iterations) + " iterations; ";
    return r.success;
  };
  auto hold_contacts = [&](bool hold_swing) {
    for (const int f : {0, 1}) {
      const bool in_contact = !swinging || f != mv;
      if (in_contact) {
        if (!ik(f, tunnel_.stances[stance].foot(static_cast<Foot>(f)).transform())) return false;
      } else if (hold_swing) {
        if (!ik(f, sole_of(f))) return false;
      }
    }
    return true;
  };

  switch (pr.kind) {
    case PrimitiveKind::Base: {
      PackedBody np = par;
      const double res = pr.axis < 3 ? params_.position_resolution : params_.angle_resolution;
      np.base[static_cast<std::size_t>(pr.axis)] += static_cast<std::int32_t>(std::lround(pr.delta / res));
      q.base = decode(np).base;
      if (!hold_contacts(true)) return fail("leg IK fails");
      break;
    }
    case PrimitiveKind::Swing: {
      if (!swinging) return fail("no foot swings");
      const footstep::FootPose& a = tunnel_.stances[stance].foot(mover);
      const footstep::FootPose& b = tunnel_.stances[stance + 1].foot(mover);
      Eigen::Vector2d along = b.planar() - a.planar();
      along = along.norm() > 1e-9 ? along.normalized() : Eigen::Vector2d(std::cos(a.yaw), std::sin(a.yaw));
      const Eigen::Vector2d across(-along.y(), along.x());
      const Eigen::Isometry3d cur = sole_of(mv);
      Eigen::Isometry3d target = cur;  // the sole's orientation kept (yaw deltas turn it about world z)
      if (pr.axis == 0) target.translation().head<2>() += pr.delta * along;
      if (pr.axis == 1) target.translation().head<2>() += pr.delta * across;
      if (pr.axis == 2) target.translation().z() += pr.delta;
      if (pr.axis == 3) target.linear() = Eigen::AngleAxisd(pr.delta, Eigen::Vector3d::UnitZ()) * cur.linear();
      if (!ik(mv, target)) return fail("swing leg IK fails");
      break;
    }
    case PrimitiveKind::Joint: {
      if (pr.leg >= 0 && (!swinging || pr.leg != mv)) return fail("not the swinging leg");
      const auto e = static_cast<Eigen::Index>(pr.dof);
      q.joints[e] += pr.delta;
      if (!continuous_[pr.dof] &&
          (q.joints[e] < robot_.model().lower_limits()[e] || q.joints[e] > robot_.model().upper_limits()[e]))
        return fail("joint limit");
      break;
    }
    case PrimitiveKind::Break: {
      if (swinging || stance >= tunnel_.steps()) return fail("no step left to take");
      Eigen::Isometry3d target = tunnel_.stances[stance].foot(mover).transform();
      target.translation().z() += params_.lift_height;
      if (!ik(mv, target)) return fail("lifting leg IK fails");
      end_swinging = true;
      prim_cost = params_.contact_cost;
      break;
    }
    case PrimitiveKind::Make: {
      if (!swinging) return fail("no foot swings");
      const footstep::FootPose& b = tunnel_.stances[stance + 1].foot(mover);
      const Eigen::Isometry3d cur = sole_of(mv);
      const double dz = cur.translation().z() - b.z;
      // From at most sole_clearance - 0.5 mm below the foothold (a contact foot's own allowance, which the
      // lattice's rounding can leave a swinging sole at) up to place_height above it.
      if ((cur.translation().head<2>() - b.planar()).norm() > params_.place_xy ||
          dz < -std::max(0.0, params_.sole_clearance - 0.0005) || dz > params_.place_height ||
          std::abs(world::wrap_angle(yaw_of(cur) - b.yaw)) > params_.place_yaw)
        return fail("the swinging sole is not in the place window: " +
                    num((cur.translation().head<2>() - b.planar()).norm()) + " m away in x-y, " + num(dz) + " m above");
      if (!ik(mv, b.transform())) {
        // Out of the leg's reach from here (a long step up onto a landing): the base lowered, the stance leg held.
        bool placed = false;
        const int st = 1 - mv;
        for (const double drop : params_.place_drops) {
          q = c.q;
          q.base.translation().z() -= drop;
          if (ik(st, tunnel_.stances[stance].foot(static_cast<Foot>(st)).transform()) && ik(mv, b.transform())) {
            placed = true;
            break;
          }
        }
        if (!placed) return fail("placing leg IK fails");
      }
      end_stance = stance + 1;
      end_swinging = false;
      prim_cost = params_.contact_cost;
      break;
    }
    case PrimitiveKind::Transfer: return fail("not a primitive");
  }

  PackedBody np;
  if (!pack(q, end_stance, end_swinging, np)) return fail("off the lattice");
  if (np == par) return fail("no move on the lattice");
  const Configuration qe = decode(np);

  // The interpolated configurations, the end state last.
  Phase ph;
  ph.stance = stance;  // footholds of the contacts held through the edge (make: the stance foot only)
  if (swinging || end_swinging) ph.contact[mv] = false;
  if (pr.kind == PrimitiveKind::Break || pr.kind == PrimitiveKind::Make) {
    ph.raised[mv] = true;
  } else if (swinging) {
    const Eigen::Isometry3d a = sole_of(mv);
    const Eigen::Isometry3d b = robot_.end_effector_pose(qe, foot_ee_[static_cast<std::size_t>(mv)], rc);
    for (const Eigen::Isometry3d* t : {&a, &b})
      if (near_foothold(*t, tunnel_.stances[stance].foot(mover), sole_polygon(stance, mover)) ||
          near_foothold(*t, tunnel_.stances[stance + 1].foot(mover), sole_polygon(stance + 1, mover)))
        ph.raised[mv] = true;
  }
  for (const int f : {0, 1})
    if (ph.contact[f] && tight_foothold(stance, static_cast<Foot>(f))) ph.raised[f] = true;
  const std::size_t n = substeps(c.q, qe, params_.interpolation);
  for (std::size_t i = 1; i <= n; ++i) {
    const Configuration qi = i == n ? qe : interpolate(c.q, qe, static_cast<double>(i) / static_cast<double>(n));
    Phase phi = ph;
    if (i == n && pr.kind == PrimitiveKind::Make) {  // placed: both feet at the new stance
      phi.stance = end_stance;
      phi.contact[0] = phi.contact[1] = true;
      for (const int f : {0, 1}) phi.raised[f] = tight_foothold(end_stance, static_cast<Foot>(f));
    }
    std::string w;
    if (!detail_fb::check_configuration(*this, qi, phi, rc, c.exempt, why != nullptr ? &w : nullptr))
      return fail("sub-step " + std::to_string(i) + "/" + std::to_string(n) + ": " + w);
  }
  const std::vector<Eigen::Isometry3d>& poses = rc.link_poses();  // qe's: the last configuration checked
  std::string tw;
  if (!in_tunnel(*this, qe, poses, end_stance, end_swinging, why != nullptr ? &tw : nullptr))
    return fail("tunnel: " + tw);
  const Eigen::Vector3d com = robot_.model().center_of_mass(poses);
  np.features = features_from(*this, qe, poses, com);
  out.to = intern(np);
  out.cost = prim_cost + params_.com_weight * (com - c.com).norm();
  return true;
}

}  // namespace mrmha::fullbody
