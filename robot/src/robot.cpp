#include "mrmha/robot/robot.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <fcl/narrowphase/collision.h>

#include "mrmha/robot/robot_error.h"

#include "robot_context.h"

namespace mrmha::robot {

namespace detail {

struct KinematicStep {
  enum Kind : std::uint8_t { kFixed, kRevoluteX, kRevoluteY, kRevoluteZ, kRevolute, kPrismatic };
  Kind kind = kFixed;
  bool rotated = false;  // the origin has a rotation (else it is exactly the identity)
  double sign = 1.0;     // unit axes: +1 or -1
  std::size_t parent = 0;
  std::size_t dof = kNone;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // of the origin
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // of the origin
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  // Unit-axis revolute joints: column offsets (4 per column) of the axis and of the plane it turns.
  std::uint8_t col_x = 0;
  std::uint8_t col_a = 0;
  std::uint8_t col_b = 0;
};

}  // namespace detail

namespace {

/// sin and cos of v for |v| <= 4: a Cody-Waite reduction by pi/2 (fdlibm's split of pi/2, whose
/// first part has 33 bits, so q * part is exact for the |q| <= 3 here) and Taylor polynomials on
/// [-pi/4, pi/4] (the first omitted terms: r^15/15! < 2.1e-14, r^16/16! < 1.1e-15). Branch-free, so
/// that a loop over the joints pipelines. The poses it gives differ from the exact mode's by at
/// most about 1e-13 m per metre of arm, far inside the spheres' 1 nm padding.
inline void sphere_sincos(double v, double& s, double& c) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;
  constexpr double kPio2Lo = 6.07710050650619224932e-11;
  const int t = static_cast<int>(v * kTwoOverPi + 8.5);  // > 0 for |v| <= 4: truncation = floor
  const int quadrant = t - 8;
  const double q = quadrant;
  const double r = (v - q * kPio2Hi) - q * kPio2Lo;
  const double r2 = r * r;
  const double sp =
      r *
      (1.0 + r2 * (-1.0 / 6 +
                   r2 * (1.0 / 120 +
                         r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800)))))));
  const double cp =
      1.0 + r2 * (-0.5 + r2 * (1.0 / 24 +
                               r2 * (-1.0 / 720 +
                                     r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
                                                               r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200)))))));
  const unsigned k = static_cast<unsigned>(quadrant) & 3U;
  const bool swap = (k & 1U) != 0;
  const double s0 = swap ? cp : sp;
  const double c0 = swap ? sp : cp;
  s = (k & 2U) != 0 ? -s0 : s0;
  c = ((k + 1U) & 2U) != 0 ? -c0 : c0;
}

std::vector<detail::KinematicStep> kinematic_steps(const RobotModel& model) {
  std::vector<detail::KinematicStep> out;
  for (const Joint& j : model.joints()) {
    detail::KinematicStep k;
    k.parent = j.parent_link;
    k.dof = j.dof;
    k.rotation = j.origin.linear();
    k.translation = j.origin.translation();
    k.rotated = !k.rotation.isIdentity(0.0);
    k.axis = j.axis;
    switch (j.type) {
      case JointType::Fixed: k.kind = detail::KinematicStep::kFixed; break;
      case JointType::Prismatic: k.kind = detail::KinematicStep::kPrismatic; break;
      case JointType::Revolute:
      case JointType::Continuous: {
        k.kind = detail::KinematicStep::kRevolute;
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
          for (const double sg : {1.0, -1.0}) {
            if (j.axis == sg * e) {
              k.kind = static_cast<detail::KinematicStep::Kind>(detail::KinematicStep::kRevoluteX + a);
              k.sign = sg;
              k.col_x = static_cast<std::uint8_t>(4 * a);
              k.col_a = static_cast<std::uint8_t>(4 * ((a + 1) % 3));
              k.col_b = static_cast<std::uint8_t>(4 * ((a + 2) % 3));
            }
          }
        }
        break;
      }
    }
    out.push_back(k);
  }
  return out;
}

std::atomic<std::uint64_t> g_next_robot_id{1};

Eigen::AlignedBox3d capsule_box(const Capsule& c) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(c.radius);
  return {c.a.cwiseMin(c.b) - r, c.a.cwiseMax(c.b) + r};
}

}  // namespace

// ---------------------------------------------------------------------------
// RobotContext
// ---------------------------------------------------------------------------

RobotContext::RobotContext(const Robot& robot, const world::CollisionWorld* world, const world::DistanceField* field)
    : scratch_(std::make_unique<Scratch>()) {
  Scratch& s = *scratch_;
  const RobotCollisionModel& cm = robot.collision_model();
  const std::size_t links = robot.model().links().size();
  s.world = world;
  s.field = field;
  s.bound_centres.assign(links, Eigen::Vector3d::Zero());
  s.sphere_centres.assign(cm.spheres().size(), Eigen::Vector3d::Zero());
  s.sphere_stamp.assign(links, 0);
  const std::size_t padded = (cm.sphere_links().size() + 3) / 4 * 4;
  for (std::vector<float>* v : {&s.gx, &s.gy, &s.gz, &s.gr}) v->assign(padded, 0.0F);
  s.sphere_links = cm.sphere_links();
  for (const std::size_t l : s.sphere_links) s.bound_radii.push_back(cm.link_bound(l).radius);
  if (world != nullptr) s.world_ctx = world->make_context();
  s.poses.assign(links, Eigen::Isometry3d::Identity());
  s.capsules.resize(cm.capsules().size());
  s.capsule_boxes.resize(cm.capsules().size());
  s.exempt.assign(links, 0);
  s.exact_stamp.assign(cm.exact_shapes().size(), 0);
  s.request.num_max_contacts = 1;
  s.request.enable_contact = false;
  // Copies of the model's prototypes: no write to the shared geometries
  // (collision_model.h). The bounding box has its own geometry.
  s.capsule_objects.reserve(cm.capsules().size());
  for (const LinkCapsule& c : cm.capsules())
    s.capsule_objects.push_back(std::make_unique<fcl::CollisionObjectd>(*c.prototype));
  s.exact_objects.reserve(cm.exact_shapes().size());
  for (const ExactShape& e : cm.exact_shapes())
    s.exact_objects.push_back(std::make_unique<fcl::CollisionObjectd>(*e.prototype));
  s.bound_box = std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0);
  s.bound_object = std::make_unique<fcl::CollisionObjectd>(s.bound_box);
}

RobotContext::~RobotContext() = default;

const std::vector<Eigen::Isometry3d>& RobotContext::link_poses() const noexcept { return scratch_->poses; }
const world::CollisionWorld* RobotContext::world() const noexcept { return scratch_->world; }
const world::DistanceField* RobotContext::field() const noexcept { return scratch_->field; }

// ---------------------------------------------------------------------------
// Robot
// ---------------------------------------------------------------------------

Robot::Robot(RobotModel model, RobotDescription description)
    : model_(std::move(model)),
      description_(std::move(description)),
      collision_(model_, description_),
      steps_(std::make_shared<const std::vector<detail::KinematicStep>>(kinematic_steps(model_))),
      id_(g_next_robot_id.fetch_add(1)) {}

void Robot::sphere_kinematics(const Configuration& q, RobotContext& ctx) const {
  RobotContext::Scratch& scratch = ctx.scratch();
  std::vector<Eigen::Isometry3d>& poses = scratch.poses;
  const auto dofs = static_cast<Eigen::Index>(model_.dof_count());
  if (q.joints.size() != dofs || poses.size() != model_.links().size() || !(q.joints.cwiseAbs().maxCoeff() <= 4.0)) {
    model_.forward_kinematics(q, poses);  // the usual error for a wrong size; exact trigonometry beyond 4 rad
    return;
  }
  // Every joint's sine and cosine first: independent, they pipeline.
  std::vector<double>& sc = scratch.sincos;
  sc.resize(2 * static_cast<std::size_t>(dofs));
  for (Eigen::Index d = 0; d < dofs; ++d) {
    sphere_sincos(q.joints[d], sc[static_cast<std::size_t>(2 * d)], sc[static_cast<std::size_t>(2 * d + 1)]);
  }
  poses[0] = q.base;
  const std::vector<detail::KinematicStep>& steps = *steps_;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const detail::KinematicStep& k = steps[i];
    // Column-major 4x4 storage: R(r, c) = P[r + 4 c], t = P[12 .. 14]; the last row stays (0 0 0 1).
    const double* p = poses[k.parent].data();
    double* o = poses[i + 1].data();
    const bool unit_axis = k.kind >= detail::KinematicStep::kRevoluteX && k.kind <= detail::KinematicStep::kRevoluteZ;
    if (unit_axis && !k.rotated) {  // the common case (every joint of Atlas), unrolled
      const double tx = k.translation[0];
      const double ty = k.translation[1];
      const double tz = k.translation[2];
      o[12] = p[0] * tx + p[4] * ty + p[8] * tz + p[12];
      o[13] = p[1] * tx + p[5] * ty + p[9] * tz + p[13];
      o[14] = p[2] * tx + p[6] * ty + p[10] * tz + p[14];
      const double sn = k.sign * sc[2 * k.dof];
      const double c = sc[2 * k.dof + 1];
      const double* ma = p + k.col_a;
      const double* mb = p + k.col_b;
      const double* mx = p + k.col_x;
      double* oa = o + k.col_a;
      double* ob = o + k.col_b;
      double* ox = o + k.col_x;
      ox[0] = mx[0];
      ox[1] = mx[1];
      ox[2] = mx[2];
      oa[0] = c * ma[0] + sn * mb[0];
      oa[1] = c * ma[1] + sn * mb[1];
      oa[2] = c * ma[2] + sn * mb[2];
      ob[0] = c * mb[0] - sn * ma[0];
      ob[1] = c * mb[1] - sn * ma[1];
      ob[2] = c * mb[2] - sn * ma[2];
      continue;
    }
    for (int r = 0; r < 3; ++r) {
      o[12 + r] = p[r] * k.translation[0] + p[4 + r] * k.translation[1] + p[8 + r] * k.translation[2] + p[12 + r];
    }
    double rot[12];
    const double* m = p;  // R_parent * R_origin, same layout
    if (k.rotated) {
      for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
          rot[r + 4 * c] = p[r] * k.rotation(0, c) + p[4 + r] * k.rotation(1, c) + p[8 + r] * k.rotation(2, c);
        }
      }
      m = rot;
    }
    switch (k.kind) {
      case detail::KinematicStep::kFixed:
        for (int c = 0; c < 3; ++c) {
          for (int r = 0; r < 3; ++r) o[r + 4 * c] = m[r + 4 * c];
        }
        break;
      case detail::KinematicStep::kPrismatic: {
        const double v = q.joints[static_cast<Eigen::Index>(k.dof)];
        for (int c = 0; c < 3; ++c) {
          for (int r = 0; r < 3; ++r) o[r + 4 * c] = m[r + 4 * c];
        }
        for (int r = 0; r < 3; ++r) o[12 + r] += v * (m[r] * k.axis[0] + m[4 + r] * k.axis[1] + m[8 + r] * k.axis[2]);
        break;
      }
      case detail::KinematicStep::kRevolute: {
        const Eigen::Matrix3d turn =
            Eigen::AngleAxisd(q.joints[static_cast<Eigen::Index>(k.dof)], k.axis).toRotationMatrix();
        for (int c = 0; c < 3; ++c) {
          for (int r = 0; r < 3; ++r) {
            o[r + 4 * c] = m[r] * turn(0, c) + m[4 + r] * turn(1, c) + m[8 + r] * turn(2, c);
          }
        }
        break;
      }
      case detail::KinematicStep::kRevoluteX:
      case detail::KinematicStep::kRevoluteY:
      case detail::KinematicStep::kRevoluteZ: {
        const double sn = k.sign * sc[2 * k.dof];
        const double c = sc[2 * k.dof + 1];
        // The plane the joint turns in, columns (a, b): R e_a = c e_a + s e_b, R e_b = -s e_a + c e_b.
        const int axis = k.kind - detail::KinematicStep::kRevoluteX;
        const int a = 4 * ((axis + 1) % 3);
        const int b = 4 * ((axis + 2) % 3);
        const int x = 4 * axis;
        for (int r = 0; r < 3; ++r) {
          const double ma = m[a + r];
          const double mb = m[b + r];
          o[x + r] = m[x + r];
          o[a + r] = c * ma + sn * mb;
          o[b + r] = c * mb - sn * ma;
        }
        break;
      }
    }
  }
}

std::unique_ptr<RobotContext> Robot::make_context(const world::CollisionWorld* world) const {
  return make_context(world, nullptr);
}

std::unique_ptr<RobotContext> Robot::make_context(const world::CollisionWorld* world,
                                                  const world::DistanceField* field) const {
  std::unique_ptr<RobotContext> ctx(new RobotContext(*this, world, field));
  ctx->scratch().robot_id = id_;
  return ctx;
}

void Robot::check_context(const RobotContext& ctx) const {
  if (ctx.scratch_->robot_id != id_) {
    throw std::invalid_argument("RobotContext belongs to another robot than '" + description_.name + "'");
  }
}

Configuration Robot::nominal_configuration() const {
  Configuration q = model_.zero_configuration();
  for (const auto& [dof, v] : description_.nominal_joints) q.joints[static_cast<Eigen::Index>(dof)] = v;
  std::vector<Eigen::Isometry3d> poses;
  model_.forward_kinematics(q, poses);
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < description_.end_effectors.size(); ++e) {
    const EndEffector& ee = description_.end_effectors[e];
    if (ee.kind != EndEffectorKind::Foot) continue;
    const Eigen::Isometry3d pose = end_effector_pose(poses, e);
    for (const Eigen::Vector2d& c : ee.contact_polygon)
      lowest = std::min(lowest, (pose * Eigen::Vector3d(c.x(), c.y(), 0.0)).z());
  }
  if (std::isfinite(lowest)) q.base.translation().z() = -lowest;
  return q;
}

const std::vector<Eigen::Isometry3d>& Robot::forward_kinematics(const Configuration& q, RobotContext& ctx) const {
  check_context(ctx);
  model_.forward_kinematics(q, ctx.scratch().poses);
  return ctx.scratch().poses;
}

Eigen::Isometry3d Robot::end_effector_pose(std::span<const Eigen::Isometry3d> poses, std::size_t ee) const {
  const EndEffector& e = description_.end_effectors.at(ee);
  if (poses.size() != model_.links().size())
    throw std::invalid_argument("end_effector_pose: one pose per link expected");
  return poses[e.link] * e.frame;
}

Eigen::Isometry3d Robot::end_effector_pose(const Configuration& q, std::size_t ee, RobotContext& ctx) const {
  return end_effector_pose(forward_kinematics(q, ctx), ee);
}

Eigen::Vector3d Robot::center_of_mass(const Configuration& q, RobotContext& ctx) const {
  return model_.center_of_mass(forward_kinematics(q, ctx));
}

bool Robot::in_collision(const Configuration& q, RobotContext& ctx, const CollisionQuery& query) const {
  return collide(q, ctx, query, nullptr);
}

CollisionReport Robot::check_collision(const Configuration& q, RobotContext& ctx, const CollisionQuery& query) const {
  CollisionReport report;
  report.collision = collide(q, ctx, query, &report);
  return report;
}

namespace {

/// Sets the exact objects of `link` to its current pose (once per check).
void place_exact(const RobotCollisionModel& cm, RobotContext::Scratch& s, std::size_t link) {
  const auto [first, last] = cm.exact_range(link);
  for (std::size_t i = first; i < last; ++i) {
    if (s.exact_stamp[i] == s.stamp) continue;
    s.exact_stamp[i] = s.stamp;
    fcl::CollisionObjectd& o = *s.exact_objects[i];
    o.setTransform(s.poses[link] * cm.exact_shapes()[i].origin);
    o.computeAABB();
  }
}

bool exact_pair_collides(const RobotCollisionModel& cm, RobotContext::Scratch& s, std::size_t a, std::size_t b) {
  place_exact(cm, s, a);
  place_exact(cm, s, b);
  const auto [a0, a1] = cm.exact_range(a);
  const auto [b0, b1] = cm.exact_range(b);
  for (std::size_t i = a0; i < a1; ++i) {
    for (std::size_t j = b0; j < b1; ++j) {
      if (!s.exact_objects[i]->getAABB().overlap(s.exact_objects[j]->getAABB())) continue;
      s.result.clear();
      if (fcl::collide(s.exact_objects[i].get(), s.exact_objects[j].get(), s.request, s.result) > 0) return true;
    }
  }
  return false;
}

/// Capsules of every link in the world, with their boxes.
void place_capsules(const RobotCollisionModel& cm, RobotContext::Scratch& s) {
  const auto& caps = cm.capsules();
  for (std::size_t i = 0; i < caps.size(); ++i) {
    s.capsules[i] = transformed(caps[i].capsule, s.poses[caps[i].link]);
    s.capsule_boxes[i] = capsule_box(s.capsules[i]);
  }
}

void place_spheres(const RobotCollisionModel& cm, RobotContext::Scratch& s, std::size_t l);
bool sphere_sets_touch(const RobotCollisionModel& cm, RobotContext::Scratch& s, std::size_t a, std::size_t b);
bool link_spheres_free(const RobotCollisionModel& cm, RobotContext::Scratch& s, const world::DistanceField& f,
                       std::size_t l);

}  // namespace

bool Robot::collide(const Configuration& q, RobotContext& ctx, const CollisionQuery& query,
                    CollisionReport* report) const {
  if (query.mode == CollisionMode::Spheres) return collide_spheres(q, ctx, query, report);
  check_context(ctx);
  RobotContext::Scratch& s = ctx.scratch();
  model_.forward_kinematics(q, s.poses);
  ++s.stamp;
  place_capsules(collision_, s);
  const bool exact = query.mode == CollisionMode::Exact;
  bool any = false;
  // Records a colliding pair; true when the check may stop.
  auto hit = [&](std::size_t a, std::size_t b) {
    any = true;
    if (report != nullptr) report->pairs.push_back({a, b});
    return !query.all;
  };

  if (query.self) {
    const auto& pairs = collision_.checked_pairs();
    const auto& cps = collision_.capsule_pairs();
    std::size_t done_pair = std::numeric_limits<std::size_t>::max();  // link pair already decided
    for (const CapsulePair& cp : cps) {
      if (cp.pair == done_pair) continue;
      if (!s.capsule_boxes[cp.a].intersects(s.capsule_boxes[cp.b])) continue;
      if (!capsules_overlap(s.capsules[cp.a], s.capsules[cp.b])) continue;
      done_pair = cp.pair;  // the capsules touch: decide this link pair once
      const auto [la, lb] = pairs[cp.pair];
      if (exact) {
        // The sphere sets first (they contain the meshes): apart there is apart in exact geometry.
        s.bound_centres[la] = s.poses[la] * collision_.link_bound(la).centre;
        s.bound_centres[lb] = s.poses[lb] * collision_.link_bound(lb).centre;
        const bool spheres = collision_.link_bound(la).radius >= 0.0 && collision_.link_bound(lb).radius >= 0.0;
        if ((spheres && !sphere_sets_touch(collision_, s, la, lb)) || !exact_pair_collides(collision_, s, la, lb))
          continue;
      }
      if (hit(la, lb)) return true;
    }
  }

  if (query.world && s.world != nullptr) {
    const world::CollisionWorld& w = *s.world;
    world::WorldQueryContext& wctx = *s.world_ctx;
    std::fill(s.exempt.begin(), s.exempt.end(), 0);
    for (const std::size_t l : query.world_exempt_links) s.exempt.at(l) = 1;
    const auto& caps = collision_.capsules();
    Eigen::AlignedBox3d all;  // empty
    for (std::size_t i = 0; i < caps.size(); ++i) {
      if (s.exempt[caps[i].link] == 0) all.extend(s.capsule_boxes[i]);
    }
    if (!all.isEmpty()) {
      s.bound_box->side = all.sizes().cwiseMax(1e-9);
      s.bound_box->computeLocalAABB();
      s.bound_object->setTransform(Eigen::Isometry3d(Eigen::Translation3d(all.center())));
      s.bound_object->computeAABB();
      if (w.collides(*s.bound_object, wctx)) {
        std::size_t done_link = kNone;
        for (std::size_t i = 0; i < caps.size(); ++i) {
          const std::size_t l = caps[i].link;
          if (s.exempt[l] != 0 || l == done_link) continue;
          fcl::CollisionObjectd& o = *s.capsule_objects[i];
          o.setTransform(s.poses[l] * caps[i].frame);
          o.computeAABB();
          if (!w.collides(o, wctx)) continue;
          done_link = l;
          if (exact) {
            // With a field: the link's spheres shown free there are free in exact geometry (spheres.h,
            // distance_field.h); else, and when it cannot show them free, the meshes.
            if (s.field != nullptr && collision_.link_bound(l).radius >= 0.0) {
              s.bound_centres[l] = s.poses[l] * collision_.link_bound(l).centre;
              if (link_spheres_free(collision_, s, *s.field, l)) continue;
            }
            place_exact(collision_, s, l);
            bool hit_world = false;
            const auto [first, last] = collision_.exact_range(l);
            for (std::size_t e = first; e < last && !hit_world; ++e) hit_world = w.collides(*s.exact_objects[e], wctx);
            if (!hit_world) continue;
          }
          if (hit(l, kNone)) return true;
        }
      }
    }
  }
  return any;
}

double Robot::world_distance(const Configuration& q, RobotContext& ctx, CollisionMode mode,
                             std::span<const std::size_t> exempt_links) const {
  check_context(ctx);
  RobotContext::Scratch& s = ctx.scratch();
  double best = std::numeric_limits<double>::infinity();
  if (s.world == nullptr) return best;
  model_.forward_kinematics(q, s.poses);
  ++s.stamp;
  std::fill(s.exempt.begin(), s.exempt.end(), 0);
  for (const std::size_t l : exempt_links) s.exempt.at(l) = 1;
  if (mode == CollisionMode::Spheres) {
    if (s.field == nullptr)
      throw std::invalid_argument("world_distance: CollisionMode::Spheres needs a distance field");
    for (std::size_t l = 0; l < model_.links().size(); ++l) {
      if (s.exempt[l] != 0) continue;
      const auto [first, last] = collision_.sphere_range(l);
      for (std::size_t i = first; i < last; ++i) {
        const Sphere& sp = collision_.spheres()[i].sphere;
        const double d = s.field->distance_lower_bound(s.poses[l] * sp.centre) - sp.radius;
        if (d <= 0.0) return 0.0;
        best = std::min(best, d);
      }
    }
    return best;
  }
  const world::CollisionWorld& w = *s.world;
  if (mode == CollisionMode::Fast) {
    const auto& caps = collision_.capsules();
    for (std::size_t i = 0; i < caps.size(); ++i) {
      if (s.exempt[caps[i].link] != 0) continue;
      fcl::CollisionObjectd& o = *s.capsule_objects[i];
      o.setTransform(s.poses[caps[i].link] * caps[i].frame);
      o.computeAABB();
      // In contact: 0. FCL 0.7's penetration depth is unreliable, and its EPA
      // (gjk_libccd-inl.h:1327) asserts on some capsule-box penetrations.
      if (w.collides(o, *s.world_ctx)) return 0.0;
      best = std::min(best, w.distance(o, *s.world_ctx));
    }
  } else {
    for (std::size_t l = 0; l < model_.links().size(); ++l) {
      if (s.exempt[l] != 0) continue;
      place_exact(collision_, s, l);
      const auto [first, last] = collision_.exact_range(l);
      for (std::size_t e = first; e < last; ++e) {
        if (w.collides(*s.exact_objects[e], *s.world_ctx)) return 0.0;
        best = std::min(best, w.distance(*s.exact_objects[e], *s.world_ctx));
      }
    }
  }
  return best;
}

namespace {

/// World centres of link l's spheres (once per check).
void place_spheres(const RobotCollisionModel& cm, RobotContext::Scratch& s, std::size_t l) {
  if (s.sphere_stamp[l] == s.stamp) return;
  s.sphere_stamp[l] = s.stamp;
  const auto [first, last] = cm.sphere_range(l);
  const Eigen::Isometry3d& pose = s.poses[l];
  for (std::size_t i = first; i < last; ++i) s.sphere_centres[i] = pose * cm.spheres()[i].sphere.centre;
}

/// Whether any sphere of link a meets any sphere of link b (s.poses placed; bounding-sphere centres of both
/// set): the spheres of each link that meet the other's bounding sphere, then those pairs. The sphere sets
/// contain the meshes (spheres.h), so false means the meshes are apart.
bool sphere_sets_touch(const RobotCollisionModel& cm, RobotContext::Scratch& s, std::size_t a, std::size_t b) {
  place_spheres(cm, s, a);
  place_spheres(cm, s, b);
  const auto& spheres = cm.spheres();
  const auto [a0, a1] = cm.sphere_range(a);
  const auto [b0, b1] = cm.sphere_range(b);
  const Eigen::Vector3d& ca = s.bound_centres[a];
  const double ra = cm.link_bound(a).radius;
  const Eigen::Vector3d& cb = s.bound_centres[b];
  const double rb = cm.link_bound(b).radius;
  std::uint64_t near_b = ~std::uint64_t{0};  // b's spheres meeting a's bound (all when more than 64)
  if (b1 - b0 <= 64) {
    near_b = 0;
    for (std::size_t j = b0; j < b1; ++j) {
      const double r = ra + spheres[j].sphere.radius;
      if ((s.sphere_centres[j] - ca).squaredNorm() <= r * r) near_b |= std::uint64_t{1} << (j - b0);
    }
    if (near_b == 0) return false;
  }
  for (std::size_t i = a0; i < a1; ++i) {
    const Eigen::Vector3d& ci = s.sphere_centres[i];
    const double ri = spheres[i].sphere.radius;
    if ((ci - cb).squaredNorm() > (ri + rb) * (ri + rb)) continue;
    for (std::size_t j = b0; j < b1; ++j) {
      if (j - b0 < 64 && ((near_b >> (j - b0)) & 1U) == 0) continue;
      const double r = ri + spheres[j].sphere.radius;
      if ((ci - s.sphere_centres[j]).squaredNorm() <= r * r) return true;
    }
  }
  return false;
}

/// Whether the field shows every sphere of link l free (s.poses placed, l's bounding-sphere centre set).
bool link_spheres_free(const RobotCollisionModel& cm, RobotContext::Scratch& s, const world::DistanceField& f,
                       std::size_t l) {
  const Sphere& b = cm.link_bound(l);
  if (b.radius < 0.0 || f.sphere_free(s.bound_centres[l], b.radius)) return true;
  place_spheres(cm, s, l);
  const auto [first, last] = cm.sphere_range(l);
  for (std::size_t i = first; i < last; ++i)
    if (!f.sphere_free(s.sphere_centres[i], cm.spheres()[i].sphere.radius)) return false;
  return true;
}

}  // namespace

namespace {

/// The self-collision of the sphere mode with per-link partner masks: the bounding spheres, as
/// floats relative to the base, four at a time; every checked pair whose bounding spheres may
/// meet goes to `touch` (exact, in double), hits to `hit` (true: stop). Conservative: the float
/// coordinates are within |x| 2^-24 of the exact ones, and the test radius is padded by
/// 1e-5 m + 1e-6 |x|max, more than the rounding of the coordinates and of the squared distance.
template <class Touch, class Hit>
bool self_spheres_filtered(const std::vector<std::uint64_t>& masks, RobotContext::Scratch& s, Touch&& touch,
                           Hit&& hit) {
  const std::vector<std::size_t>& links = s.sphere_links;
  const Eigen::Vector3d base = s.poses[0].translation();
  double extent = 0.0;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Eigen::Vector3d c = s.bound_centres[links[i]] - base;
    s.gx[i] = static_cast<float>(c.x());
    s.gy[i] = static_cast<float>(c.y());
    s.gz[i] = static_cast<float>(c.z());
    s.gr[i] = static_cast<float>(s.bound_radii[i]);
    extent = std::max(extent, c.cwiseAbs().maxCoeff() + s.bound_radii[i]);
  }
  const auto pad = static_cast<float>(1e-5 + 1e-6 * extent);
  const std::size_t n = s.gx.size();
  for (std::size_t i = 0; i < links.size(); ++i) {
    std::uint64_t m = masks[i];
    if (m == 0) continue;
    const std::size_t first = (i + 1) / 4 * 4;
    std::uint64_t bits = 0;
#if defined(__SSE2__)
    const __m128 xi = _mm_set1_ps(s.gx[i]);
    const __m128 yi = _mm_set1_ps(s.gy[i]);
    const __m128 zi = _mm_set1_ps(s.gz[i]);
    const __m128 ri = _mm_set1_ps(s.gr[i] + pad);
    for (std::size_t j = first; j < n; j += 4) {
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(&s.gx[j]), xi);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(&s.gy[j]), yi);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(&s.gz[j]), zi);
      const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const __m128 r = _mm_add_ps(_mm_loadu_ps(&s.gr[j]), ri);
      bits |= static_cast<std::uint64_t>(_mm_movemask_ps(_mm_cmple_ps(d2, _mm_mul_ps(r, r)))) << j;
    }
#else
    const float ri = s.gr[i] + pad;
    for (std::size_t j = first; j < n; ++j) {
      const float dx = s.gx[j] - s.gx[i];
      const float dy = s.gy[j] - s.gy[i];
      const float dz = s.gz[j] - s.gz[i];
      const float r = s.gr[j] + ri;
      if (dx * dx + dy * dy + dz * dz <= r * r) bits |= std::uint64_t{1} << j;
    }
#endif
    m &= bits;
    while (m != 0) {
      const auto j = static_cast<std::size_t>(std::countr_zero(m));
      m &= m - 1;
      if (touch(links[i], links[j]) && hit(links[i], links[j])) return true;
    }
  }
  return false;
}

}  // namespace

bool Robot::collide_spheres(const Configuration& q, RobotContext& ctx, const CollisionQuery& query,
                            CollisionReport* report) const {
  check_context(ctx);
  RobotContext::Scratch& s = ctx.scratch();
  const bool use_world = query.world && s.world != nullptr;
  if (use_world && s.field == nullptr) {
    throw std::invalid_argument("CollisionMode::Spheres: the context has a world but no distance field");
  }
  sphere_kinematics(q, ctx);
  ++s.stamp;
  const std::size_t links = s.poses.size();
  for (std::size_t l = 0; l < links; ++l) {
    const Sphere& b = collision_.link_bound(l);
    if (b.radius >= 0.0) s.bound_centres[l] = s.poses[l] * b.centre;
  }
  bool any = false;
  auto hit = [&](std::size_t a, std::size_t b) {
    any = true;
    if (report != nullptr) report->pairs.push_back({a, b});
    return !query.all;
  };

  if (query.self) {
    // Leaf test of a checked pair whose bounding spheres meet: the spheres of each link that
    // meet the other's bounding sphere, then those pairs.
    auto spheres_touch = [&](std::size_t a, std::size_t b) { return sphere_sets_touch(collision_, s, a, b); };
    const std::vector<std::uint64_t>& masks = collision_.partner_masks();
    if (masks.empty()) {
      for (const SpherePair& p : collision_.sphere_pairs()) {
        if ((s.bound_centres[p.a] - s.bound_centres[p.b]).squaredNorm() > p.reach * p.reach) continue;
        if (spheres_touch(p.a, p.b) && hit(p.a, p.b)) return true;
      }
    } else if (self_spheres_filtered(masks, s, spheres_touch, hit)) {
      return true;
    }
  }

  if (use_world) {
    const world::DistanceField& f = *s.field;
    std::fill(s.exempt.begin(), s.exempt.end(), 0);
    for (const std::size_t l : query.world_exempt_links) s.exempt.at(l) = 1;
    for (std::size_t l = 0; l < links; ++l) {
      if (s.exempt[l] != 0) continue;
      if (!link_spheres_free(collision_, s, f, l) && hit(l, kNone)) return true;
    }
  }
  return any;
}

double Robot::self_distance_fast(const Configuration& q, RobotContext& ctx) const {
  check_context(ctx);
  RobotContext::Scratch& s = ctx.scratch();
  model_.forward_kinematics(q, s.poses);
  place_capsules(collision_, s);
  double best = std::numeric_limits<double>::infinity();
  for (const CapsulePair& cp : collision_.capsule_pairs()) {
    best = std::min(best, capsule_distance(s.capsules[cp.a], s.capsules[cp.b]));
  }
  return best;
}

Robot load_robot(const std::filesystem::path& urdf_file, const std::filesystem::path& description_file) {
  std::filesystem::path urdf = urdf_file.empty() ? description_urdf(description_file) : urdf_file;
  if (urdf.empty()) throw RobotError(description_file, 0, "the description names no urdf, and none was given");
  RobotModel model = load_urdf(urdf);
  RobotDescription description = load_robot_description(description_file, model);
  description.urdf = urdf;
  return Robot(std::move(model), std::move(description));
}

Robot load_robot(const std::filesystem::path& description_file) { return load_robot({}, description_file); }

}  // namespace mrmha::robot
