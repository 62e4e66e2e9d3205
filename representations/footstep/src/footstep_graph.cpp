#include "mrmha/footstep/footstep_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "mrmha/robot/robot.h"
#include "mrmha/robot/stability.h"

namespace mrmha::footstep {

const char* to_string(StepCheck c) noexcept {
  switch (c) {
    case StepCheck::Ok: return "ok";
    case StepCheck::Unsupported: return "sole not fully on one horizontal surface";
    case StepCheck::TooLong: return "step longer than max_length";
    case StepCheck::TooNarrow: return "step narrower than min_width";
    case StepCheck::TooWide: return "step wider than max_width";
    case StepCheck::TooMuchRotation: return "step turns more than max_rotation";
    case StepCheck::TooMuchToeIn: return "feet turned towards each other more than max_toe_in";
    case StepCheck::TooHigh: return "step up higher than max_step_up";
    case StepCheck::TooLow: return "step down deeper than max_step_down";
    case StepCheck::FeetOverlap: return "soles closer than foot_gap";
    case StepCheck::LegCollision: return "leg in collision";
    case StepCheck::BodyCollision: return "body in collision";
    case StepCheck::SwingCollision: return "swing foot in collision";
    case StepCheck::Askew: return "sole on a stair tread turned away from the flight";
  }
  return "?";
}

namespace {}  // namespace

class FootstepGraph::Context final : public GraphContext {
 public:
  explicit Context(std::unique_ptr<world::WorldQueryContext> w) : world(std::move(w)) {}
  std::unique_ptr<world::WorldQueryContext> world;
  StanceMemo stance;
};

namespace {

/// Signed area test helpers for convex polygons (counter-clockwise).
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool inside_convex(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (cross(poly[(i + 1) % poly.size()] - poly[i], p - poly[i]) < 0.0) return false;
  }
  return true;
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

}  // namespace

namespace {

/// Distance between two convex polygons (0 when they intersect).
double polygon_distance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  for (const auto& p : a)
    if (inside_convex(b, p)) return 0.0;
  for (const auto& p : b)
    if (inside_convex(a, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector2d& a0 = a[i];
    const Eigen::Vector2d& a1 = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Eigen::Vector2d& b0 = b[j];
      const Eigen::Vector2d& b1 = b[(j + 1) % b.size()];
      if (segments_cross(a0, a1, b0, b1)) return 0.0;
      best = std::min({best, point_segment_distance(a0, b0, b1), point_segment_distance(b0, a0, a1)});
    }
  }
  return best;
}

}  // namespace

std::size_t PackedStanceHash::operator()(const PackedStance& p) const noexcept {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](std::uint64_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6U) + (h >> 2U); };
  mix(static_cast<std::uint32_t>(p.lx));
  mix(static_cast<std::uint32_t>(p.ly));
  mix(static_cast<std::uint32_t>(p.rx));
  mix(static_cast<std::uint32_t>(p.ry));
  mix((static_cast<std::uint64_t>(static_cast<std::uint16_t>(p.lth)) << 16U) | static_cast<std::uint16_t>(p.rth));
  mix((static_cast<std::uint64_t>(p.ls) << 24U) | (static_cast<std::uint64_t>(p.rs) << 8U) | p.next);
  return static_cast<std::size_t>(h);
}

namespace {

BodyVolumes measure_volumes(const robot::Robot& robot) {
  using robot::Limb;
  const robot::RobotDescription& d = robot.description();
  auto ctx = robot.make_context();
  const robot::Configuration q = robot.nominal_configuration();
  const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(q, *ctx);
  const Eigen::Isometry3d left = robot.end_effector_pose(poses, d.limb(Limb::LeftLeg).end_effector);
  const Eigen::Isometry3d right = robot.end_effector_pose(poses, d.limb(Limb::RightLeg).end_effector);
  BodyVolumes v;
  v.sole = d.end_effector(Limb::LeftLeg).contact_polygon;
  v.sole_min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  v.sole_max = -v.sole_min;
  for (const Eigen::Vector2d& c : v.sole) {
    v.sole_min = v.sole_min.cwiseMin(c);
    v.sole_max = v.sole_max.cwiseMax(c);
  }
  v.nominal_width = std::abs((right.inverse() * left).translation().y());
  const double sole_z = std::min(left.translation().z(), right.translation().z());
  // Lower legs: the knee joint's child link and everything below it, on both legs.
  const auto& model = robot.model();
  std::vector<bool> lower(model.links().size(), false);
  double knee_z = sole_z + 0.5;
  for (const Limb leg : {Limb::LeftLeg, Limb::RightLeg}) {
    const auto& joints = d.limb(leg).joints;
    if (joints.size() < 4) continue;
    const std::size_t knee_link = model.joints()[joints[3]].child_link;
    knee_z = std::min(knee_z, poses[knee_link].translation().z());
    std::vector<std::size_t> todo{knee_link};
    while (!todo.empty()) {
      const std::size_t l = todo.back();
      todo.pop_back();
      lower[l] = true;
      for (const std::size_t c : model.links()[l].child_links) todo.push_back(c);
    }
  }
  v.knee_height = knee_z - sole_z;
  // The feet's top above the sole: the highest point of the foot links' capsules (which contain the meshes).
  v.foot_top = kFootLift;
  for (const robot::LinkCapsule& c : robot.collision_model().capsules()) {
    if (c.link != d.end_effector(Limb::LeftLeg).link && c.link != d.end_effector(Limb::RightLeg).link) continue;
    for (const Eigen::Vector3d& p : {c.capsule.a, c.capsule.b})
      v.foot_top = std::max(v.foot_top, (poses[c.link] * p).z() + c.capsule.radius - sole_z);
  }
  v.foot_top = std::min(v.foot_top, v.knee_height);
  // The body's parts: each capsule of the other links as its box in the mid-sole frame (yaw of the base; its ends'
  // bounds plus its radius and the margin), cut at the knees; the body box is their bounds, so their union holds
  // every capsule point above the knees as the box does, without the room between the forearms, the shoulders
  // and the hips.
  const Eigen::Vector3d mid(0.5 * (left.translation().x() + right.translation().x()),
                            0.5 * (left.translation().y() + right.translation().y()), sole_z);
  constexpr double kMargin = 0.03;  // the body sways between stances; the lifted poses are checked exactly
  v.body_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  v.body_max = -v.body_min;
  for (const robot::LinkCapsule& c : robot.collision_model().capsules()) {
    if (lower[c.link]) continue;
    const Eigen::Vector3d a = poses[c.link] * c.capsule.a - mid;
    const Eigen::Vector3d b = poses[c.link] * c.capsule.b - mid;
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(c.capsule.radius + kMargin);
    BodyVolumes::Part part;
    part.min = a.cwiseMin(b) - r;
    part.max = a.cwiseMax(b) + r;
    part.min.z() = std::max(part.min.z(), v.knee_height);
    if (part.min.z() >= part.max.z()) continue;  // wholly below the knees
    v.body_parts.push_back(part);
    v.body_min = v.body_min.cwiseMin(part.min);
    v.body_max = v.body_max.cwiseMax(part.max);
  }
  if (v.body_parts.empty()) {  // nothing above the knees: an empty box (it never hits)
    v.body_min = Eigen::Vector3d(0.0, 0.0, v.knee_height);
    v.body_max = v.body_min;
  }
  return v;
}

}  // namespace

FootstepGraph::FootstepGraph(const world::World& world, const robot::Robot& robot, FootstepSet steps,
                             FootstepParams params)
    : world_(world), robot_(robot), steps_(std::move(steps)), params_(params), volumes_(measure_volumes(robot)) {
  steps_.validate();
  if (!std::isfinite(params_.resolution) || params_.resolution <= 0.0 || params_.resolution > 0.2)
    throw std::invalid_argument("FootstepParams: resolution must be in (0, 0.2] m");
  if (params_.headings < 4 || params_.headings > 360 || params_.headings % 4 != 0)
    throw std::invalid_argument("FootstepParams: headings must be a multiple of 4 in [4, 360]");
  if (surfaces().surfaces().size() > UINT16_MAX)
    throw std::invalid_argument("FootstepGraph: too many support surfaces");
  if (params_.volume_checks == VolumeChecks::Field) {
    try {
      field_ = &world_.field();  // built here once per World (every later graph shares it)
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("FootstepParams: volume_checks 'field': the scene's distance field "
                                              "cannot be built (") +
                                  e.what() + "); use volume_checks 'fcl'");
    }
  } else if (params_.volume_checks != VolumeChecks::Fcl) {
    throw std::invalid_argument("FootstepParams: volume_checks is neither Field nor Fcl");
  }
  for (const auto& s : surfaces().surfaces()) surface_heights_.push_back(s.height);
  for (const Eigen::Vector2d& v : volumes_.sole) sole_centre_ += v / static_cast<double>(volumes_.sole.size());
  for (const Eigen::Vector2d& v : volumes_.sole) sole_radius_ = std::max(sole_radius_, (v - sole_centre_).norm());
  sole_radius_ += 1e-9;
}

FootstepGraph::~FootstepGraph() = default;

world::WorldQueryContext& FootstepGraph::world_context(GraphContext& ctx) { return *context_cast<Context>(ctx).world; }

std::unique_ptr<GraphContext> FootstepGraph::make_context() const {
  return std::make_unique<Context>(world_.collision().make_context());
}

FootPose FootstepGraph::unpack(std::int32_t ix, std::int32_t iy, std::int16_t th, std::uint16_t surface) const {
  FootPose p;
  p.x = ix * params_.resolution;
  p.y = iy * params_.resolution;
  p.yaw = wrap_angle(th * 2.0 * std::numbers::pi / params_.headings);
  p.z = surface_heights_.at(surface);
  return p;
}

FootstepState FootstepGraph::state(StateId s) const {
  const PackedStance p = packed(s);
  FootstepState st;
  st.left = unpack(p.lx, p.ly, p.lth, p.ls);
  st.right = unpack(p.rx, p.ry, p.rth, p.rs);
  st.left_surface = p.ls;
  st.right_surface = p.rs;
  st.next = p.next == 0 ? Foot::Left : Foot::Right;
  return st;
}

std::string FootstepGraph::representation_name(RepresentationId /*r*/) const { return "bipedal"; }

std::string FootstepGraph::describe(StateId s) const {
  const FootstepState st = state(s);
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "L(" << st.left.x << ", " << st.left.y << ", " << st.left.z << ", " << st.left.yaw << ") R(" << st.right.x
    << ", " << st.right.y << ", " << st.right.z << ", " << st.right.yaw << ") next " << to_string(st.next);
  return o.str();
}

bool FootstepGraph::askew_on_tread(const FootPose& pose, std::size_t surface) const {
  if (!on_stairs(surface)) return false;
  const world::SupportSurface& sf = surfaces().surfaces().at(surface);
  // Up or down the flight: the sole's heading within max_rotation of the climbing direction, either way.
  const double off = std::abs(wrap_angle(pose.yaw - world_.scene().staircases.at(sf.element.index).pose.yaw));
  return std::min(off, std::numbers::pi - off) > steps_.limits.max_rotation + 1e-9;
}

bool FootstepGraph::on_stairs(std::size_t surface) const {
  return surfaces().surfaces().at(surface).element.kind == world::ElementKind::Staircase;
}

std::optional<world::SupportHit> FootstepGraph::support_of(const FootPose& at, double z_min, double z_max) const {
  const std::vector<Eigen::Vector2d> poly = sole_in_world(at, volumes_.sole);
  return surfaces().support(poly, z_min, z_max);
}

double FootstepGraph::step_cost(const FootPose& from, const FootPose& to) const {
  const double dz = to.z - from.z;
  return steps_.costs.step + (to.position() - from.position()).norm() + steps_.costs.up * std::max(0.0, dz) +
         steps_.costs.down * std::max(0.0, -dz);
}

namespace {

Eigen::Isometry3d planar_frame(const Eigen::Vector2d& xy, double z, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(xy.x(), xy.y(), z));
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

}  // namespace

bool FootstepGraph::box_hits(const Eigen::Isometry3d& frame, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                             world::WorldQueryContext& ctx) const {
  return world::box_collides(world_.collision(), field_, frame, lo, hi, ctx);
}

bool FootstepGraph::body_parts_hit(const Eigen::Isometry3d& frame, world::WorldQueryContext& ctx) const {
  const BodyVolumes& v = volumes_;
  if (!box_hits(frame, v.body_min, v.body_max, ctx)) return false;
  for (const BodyVolumes::Part& p : v.body_parts)
    if (box_hits(frame, p.min, p.max, ctx)) return true;
  return false;
}

bool FootstepGraph::volumes_clear(const FootPose& a, const FootPose& b, world::WorldQueryContext& ctx, StepCheck& why,
                                  int* a_column) const {
  const BodyVolumes& v = volumes_;
  const double cc = v.column_clearance;
  const double in = v.column_inset;
  const Eigen::Vector3d lo(v.sole_min.x() + in, v.sole_min.y() + in, cc);
  const Eigen::Vector3d hi(v.sole_max.x() - in, v.sole_max.y() - in, v.knee_height);
  const Eigen::Vector3d foot_lo(v.sole_min.x() - kFootOverhang, v.sole_min.y() - kFootOverhang, kFootLift);
  const Eigen::Vector3d foot_hi(v.sole_max.x() + kFootOverhang, v.sole_max.y() + kFootOverhang, v.foot_top);
  // The leg above a sole: its column, and the foot itself (the sole's outline, from just above the sole up to
  // the foot's top), which the column's inset leaves out.
  const auto leg_hits = [&](const FootPose& f) {
    return box_hits(f.transform(), lo, hi, ctx) || box_hits(f.transform(), foot_lo, foot_hi, ctx);
  };
  bool a_hit = false;
  if (a_column != nullptr && *a_column >= 0) {
    a_hit = *a_column == 1;
  } else {
    a_hit = leg_hits(a);
    if (a_column != nullptr) *a_column = a_hit ? 1 : 0;
  }
  if (a_hit || leg_hits(b)) {
    why = StepCheck::LegCollision;
    return false;
  }
  const Eigen::Vector2d mid = 0.5 * (a.planar() + b.planar());
  const double yaw = std::atan2(std::sin(a.yaw) + std::sin(b.yaw), std::cos(a.yaw) + std::cos(b.yaw));
  if (box_hits(planar_frame(mid, std::max(a.z, b.z), yaw), v.body_min, v.body_max, ctx)) {
    why = StepCheck::BodyCollision;
    return false;
  }
  return true;
}

namespace {

constexpr double kEps = 1e-9;

bool same_pose(const FootPose& a, const FootPose& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.yaw == b.yaw;
}

/// The planar constraints of Q on a foot at `to` relative to the other foot at `stance`, for the foot on `side`
/// (+1 left, -1 right) in the stance foot's frame: length (with the height change), width, rotation, toe-in.
StepCheck planar_limits(const StepLimits& lim, const FootPose& stance, const FootPose& to, double side) {
  const double c = std::cos(stance.yaw);
  const double s = std::sin(stance.yaw);
  const Eigen::Vector2d d = to.planar() - stance.planar();
  const double dx = c * d.x() + s * d.y();
  const double dy = side * (-s * d.x() + c * d.y());
  const double dth = side * wrap_angle(to.yaw - stance.yaw);
  // Length in the sagittal plane, rise included: a step onto a higher (lower) surface is a stride of
  // the legs too (the trailing leg reaches back and down from the stance foot before its swing).
  if (std::hypot(dx, to.z - stance.z) > lim.max_length + kEps) return StepCheck::TooLong;
  if (dy < lim.min_width - kEps) return StepCheck::TooNarrow;
  if (dy > lim.max_width + kEps) return StepCheck::TooWide;
  if (std::abs(dth) > lim.max_rotation + kEps) return StepCheck::TooMuchRotation;
  if (-dth > lim.max_toe_in + kEps) return StepCheck::TooMuchToeIn;
  return StepCheck::Ok;
}

}  // namespace

bool FootstepGraph::soles_too_close(const FootPose& a, const FootPose& b) const {
  const double gap = steps_.limits.foot_gap - kEps;
  // Each sole lies in the disk of sole_radius_ about its centre, so the soles are at least the centres'
  // distance minus both radii apart; 1e-9 more than the gap leaves the polygon distance's rounding no say.
  const auto centre = [this](const FootPose& p) {
    const double c = std::cos(p.yaw);
    const double s = std::sin(p.yaw);
    return Eigen::Vector2d(p.x + c * sole_centre_.x() - s * sole_centre_.y(),
                           p.y + s * sole_centre_.x() + c * sole_centre_.y());
  };
  if ((centre(a) - centre(b)).norm() - 2.0 * sole_radius_ >= gap + 1e-9) return false;
  return polygon_distance(sole_in_world(a, volumes_.sole), sole_in_world(b, volumes_.sole)) < gap;
}

StepCheck FootstepGraph::check_step(const FootPose& stance, Foot moving, const FootPose& from, const FootPose& to,
                                    world::WorldQueryContext& ctx) const {
  return check_step_impl(stance, moving, from, to, nullptr, nullptr, ctx);
}

StepCheck FootstepGraph::check_step_impl(const FootPose& stance, Foot moving, const FootPose& from, const FootPose& to,
                                         const world::SupportHit* to_hit, StanceMemo* memo,
                                         world::WorldQueryContext& ctx) const {
  const StepLimits& lim = steps_.limits;
  if (const StepCheck q = planar_limits(lim, stance, to, moving == Foot::Left ? 1.0 : -1.0); q != StepCheck::Ok)
    return q;
  if (to.z - stance.z > lim.max_step_up + kEps) return StepCheck::TooHigh;
  if (stance.z - to.z > lim.max_step_down + kEps) return StepCheck::TooLow;
  // The caller's hit is the highest supporting surface of a wider height range with height to.z: the query
  // below would return the same one (same order of the surfaces, the same tests).
  const std::optional<world::SupportHit> hit =
      to_hit != nullptr ? std::optional<world::SupportHit>(*to_hit) : support_of(to, to.z - 1e-6, to.z + 1e-6);
  if (!hit || std::abs(hit->height - to.z) > 1e-6) return StepCheck::Unsupported;
  if (askew_on_tread(to, hit->surface)) return StepCheck::Askew;
  if (soles_too_close(to, stance)) return StepCheck::FeetOverlap;
  if (memo != nullptr && !(memo->valid && same_pose(memo->stance, stance) && same_pose(memo->from, from))) {
    *memo = StanceMemo{};
    memo->valid = true;
    memo->stance = stance;
    memo->from = from;
  }
  StepCheck why = StepCheck::Ok;
  if (!volumes_clear(stance, to, ctx, why, memo != nullptr ? &memo->column : nullptr)) return why;
  // The weight over the stance foot: before the swing the walking controller moves the COM over the stance
  // sole (fullbody::execute_segment's weight shift), so the body moves sideways from the middle of the stance
  // by about d/2 - kSwayInset. On flat surfaces (ground, platforms) the body box is checked there too: plans
  // beside stair flights, handrails and platform legs put an arm or a shoulder into them otherwise, and the
  // tracking phase could not execute 8 of 10 seeded goal2 plans (docs/footsteps.md, "The body's sway"). Not
  // on stair treads, where the 1.4 m flights leave too little play for it.
  if (!on_stairs(hit->surface)) {
    std::optional<world::SupportHit> stance_hit;
    if (memo != nullptr && memo->support_known) {
      stance_hit = memo->support;
    } else {
      stance_hit = support_of(stance, stance.z - 1e-6, stance.z + 1e-6);
      if (memo != nullptr) {
        memo->support_known = true;
        memo->support = stance_hit;
      }
    }
    if (stance_hit && !on_stairs(stance_hit->surface)) {
      const Eigen::Vector2d mid = 0.5 * (stance.planar() + from.planar());
      const Eigen::Vector2d toward = stance.planar() - mid;
      const double half = toward.norm();
      if (half > kSwayInset) {
        const Eigen::Vector2d centre = mid + toward * ((half - kSwayInset) / half);
        const double yaw =
            std::atan2(std::sin(stance.yaw) + std::sin(from.yaw), std::cos(stance.yaw) + std::cos(from.yaw));
        bool sway_hit = false;
        if (memo != nullptr && memo->sway >= 0) {
          sway_hit = memo->sway == 1;
        } else {
          sway_hit = body_parts_hit(planar_frame(centre, std::max(stance.z, from.z), yaw), ctx);
          if (memo != nullptr) memo->sway = sway_hit ? 1 : 0;
        }
        if (sway_hit) return StepCheck::BodyCollision;
      }
    }
  }
  // Swing volume: the rectangle (in the stance heading) around both soles of
  // the moving foot, from the higher surface + clearance up by the swing height.
  {
    const double c = std::cos(stance.yaw);
    const double s = std::sin(stance.yaw);
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const FootPose* f : {&from, &to}) {
      for (const Eigen::Vector2d& p : sole_in_world(*f, volumes_.sole)) {
        const Eigen::Vector2d q = p - stance.planar();
        const Eigen::Vector2d local(c * q.x() + s * q.y(), -s * q.x() + c * q.y());
        lo = lo.cwiseMin(local);
        hi = hi.cwiseMax(local);
      }
    }
    const double top = std::max(from.z, to.z);
    const double cc = volumes_.column_clearance;
    const Eigen::Vector3d blo(lo.x() + cc, lo.y() + cc, top - stance.z + cc);
    const Eigen::Vector3d bhi(hi.x() - cc, hi.y() - cc, top - stance.z + steps_.swing_height);
    if (box_hits(planar_frame(stance.planar(), stance.z, stance.yaw), blo, bhi, ctx)) return StepCheck::SwingCollision;
  }
  return StepCheck::Ok;
}

StepCheck FootstepGraph::check_stance(const FootPose& left, const FootPose& right,
                                      world::WorldQueryContext& ctx) const {
  for (const FootPose* f : {&left, &right}) {
    const auto hit = support_of(*f, f->z - 1e-6, f->z + 1e-6);
    if (!hit || std::abs(hit->height - f->z) > 1e-6) return StepCheck::Unsupported;
  }
  // Widths and turn as if the left foot had just stepped next to the right one.
  const StepLimits& lim = steps_.limits;
  if (const StepCheck q = planar_limits(lim, right, left, 1.0); q != StepCheck::Ok) return q;
  if (std::abs(left.z - right.z) > std::max(lim.max_step_up, lim.max_step_down) + kEps) return StepCheck::TooHigh;
  if (soles_too_close(left, right)) return StepCheck::FeetOverlap;
  StepCheck why = StepCheck::Ok;
  if (!volumes_clear(left, right, ctx, why)) return why;
  return StepCheck::Ok;
}

StartResult FootstepGraph::add_stance(const FootPose& left_in, const FootPose& right_in, Foot next) {
  StartResult r;
  const double res = params_.resolution;
  const double hstep = 2.0 * std::numbers::pi / params_.headings;
  const auto snap = [&](const FootPose& f, std::int32_t& ix, std::int32_t& iy, std::int16_t& th) {
    ix = static_cast<std::int32_t>(std::lround(f.x / res));
    iy = static_cast<std::int32_t>(std::lround(f.y / res));
    long t = std::lround(wrap_angle(f.yaw) / hstep) % params_.headings;
    if (t < 0) t += params_.headings;
    th = static_cast<std::int16_t>(t);
  };
  PackedStance p;
  snap(left_in, p.lx, p.ly, p.lth);
  snap(right_in, p.rx, p.ry, p.rth);
  p.next = next == Foot::Left ? 0 : 1;
  FootPose l = unpack(p.lx, p.ly, p.lth, 0);
  FootPose rr = unpack(p.rx, p.ry, p.rth, 0);
  const auto hl = support_of(l, left_in.z - 0.3, left_in.z + 0.3);
  const auto hr = support_of(rr, right_in.z - 0.3, right_in.z + 0.3);
  l.z = hl ? hl->height : left_in.z;
  rr.z = hr ? hr->height : right_in.z;
  r.state.left = l;
  r.state.right = rr;
  r.state.next = next;
  if (!hl || !hr) {
    // Nothing to stand on there: in collision when the robot's volumes at the
    // asked height hit the world (a start inside a crate), else unsupported.
    auto qctx = world_.collision().make_context();
    StepCheck why = StepCheck::Ok;
    if (!volumes_clear(l, rr, *qctx, why)) {
      r.status = StartStatus::InCollision;
      r.message = std::string("the start stance is in collision: ") + to_string(why) + " (and the " +
                  (!hl ? "left" : "right") + " sole has no free horizontal surface under it)";
      return r;
    }
    r.status = StartStatus::Unsupported;
    r.message = std::string("the ") + (!hl ? "left" : "right") + " sole is not fully on one horizontal surface";
    return r;
  }
  p.ls = static_cast<std::uint16_t>(hl->surface);
  p.rs = static_cast<std::uint16_t>(hr->surface);
  r.state.left_surface = hl->surface;
  r.state.right_surface = hr->surface;
  auto ctx = world_.collision().make_context();
  const StepCheck c = check_stance(l, rr, *ctx);
  if (c != StepCheck::Ok) {
    r.status = (c == StepCheck::LegCollision || c == StepCheck::BodyCollision) ? StartStatus::InCollision
                                                                               : StartStatus::Unsupported;
    r.message = std::string("the start stance is invalid: ") + to_string(c);
    return r;
  }
  r.id = intern(p);
  return r;
}

StartResult FootstepGraph::add_start(double x, double y, double z, double yaw, Foot first) {
  const double half = 0.5 * volumes_.nominal_width;
  const Eigen::Vector2d lateral(-std::sin(yaw), std::cos(yaw));
  FootPose l;
  l.x = x + half * lateral.x();
  l.y = y + half * lateral.y();
  l.z = z;
  l.yaw = yaw;
  FootPose r = l;
  r.x = x - half * lateral.x();
  r.y = y - half * lateral.y();
  return add_stance(l, r, first);
}

StartResult FootstepGraph::add_start_movable(double x, double y, double z, double yaw) {
  StartResult left = add_start(x, y, z, yaw, Foot::Left);
  if (left.status != StartStatus::Ok || has_step(left.id)) return left;
  StartResult right = add_start(x, y, z, yaw, Foot::Right);
  return right.status == StartStatus::Ok && has_step(right.id) ? right : left;
}

bool FootstepGraph::has_step(StateId s) const {
  const std::unique_ptr<GraphContext> ctx = make_context();
  Edge e;
  for (std::size_t k = 0; k < candidate_count(s); ++k) {
    if (evaluate_candidate(s, k, *ctx, e)) return true;
  }
  return false;
}

std::size_t FootstepGraph::candidate_count(StateId /*s*/) const { return steps_.steps.size(); }

bool FootstepGraph::evaluate_candidate(StateId s, std::size_t k, GraphContext& gctx, Edge& out) const {
  const FootstepState st = state(s);
  const Foot moving = st.next;
  const FootPose& stance = st.foot(other(moving));
  const FootPose& from = st.foot(moving);
  const StepPrimitive& prim = steps_.steps.at(k);
  const double side = moving == Foot::Left ? 1.0 : -1.0;
  const double c = std::cos(stance.yaw);
  const double sn = std::sin(stance.yaw);
  const double res = params_.resolution;
  const double hstep = 2.0 * std::numbers::pi / params_.headings;
  const double tx = stance.x + c * prim.dx - sn * side * prim.dy;
  const double ty = stance.y + sn * prim.dx + c * side * prim.dy;
  long t = std::lround(wrap_angle(stance.yaw + side * prim.dtheta) / hstep) % params_.headings;
  if (t < 0) t += params_.headings;
  const auto th = static_cast<std::int16_t>(t);
  const int window = static_cast<int>(std::floor(steps_.snap_window / res + 1e-9));
  const double z_min = stance.z - steps_.limits.max_step_down;
  const double z_max = stance.z + steps_.limits.max_step_up;
  for (int i = 0; i <= 2 * window; ++i) {
    const int o = (i % 2 == 1) ? (i + 1) / 2 : -(i / 2);  // 0, +1, -1, +2, -2, ...
    const auto ix = static_cast<std::int32_t>(std::lround((tx + o * res * c) / res));
    const auto iy = static_cast<std::int32_t>(std::lround((ty + o * res * sn) / res));
    FootPose to = unpack(ix, iy, th, 0);
    const auto hit = support_of(to, z_min, z_max);
    if (!hit) continue;
    to.z = hit->height;
    auto& fctx = context_cast<Context>(gctx);
    if (check_step_impl(stance, moving, from, to, &*hit, &fctx.stance, *fctx.world) != StepCheck::Ok) return false;
    PackedStance p;
    const auto put = [&](Foot f, std::int32_t x, std::int32_t y, std::int16_t h, std::size_t surf) {
      if (f == Foot::Left) {
        p.lx = x;
        p.ly = y;
        p.lth = h;
        p.ls = static_cast<std::uint16_t>(surf);
      } else {
        p.rx = x;
        p.ry = y;
        p.rth = h;
        p.rs = static_cast<std::uint16_t>(surf);
      }
    };
    const FootPose& sp = stance;
    const Foot sf = other(moving);
    put(sf, static_cast<std::int32_t>(std::lround(sp.x / res)), static_cast<std::int32_t>(std::lround(sp.y / res)), 0,
        sf == Foot::Left ? st.left_surface : st.right_surface);
    // The stance heading index: recover from the stored state exactly.
    {
      long h = std::lround(wrap_angle(sp.yaw) / hstep) % params_.headings;
      if (h < 0) h += params_.headings;
      if (sf == Foot::Left)
        p.lth = static_cast<std::int16_t>(h);
      else
        p.rth = static_cast<std::int16_t>(h);
    }
    put(moving, ix, iy, th, hit->surface);
    p.next = moving == Foot::Left ? 1 : 0;
    out.to = intern(p);
    out.cost = step_cost(from, to);
    return true;
  }
  return false;
}

}  // namespace mrmha::footstep
