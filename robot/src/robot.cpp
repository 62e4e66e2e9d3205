#include "mrmha/robot/robot.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <fcl/narrowphase/collision.h>

#include "mrmha/robot/robot_error.h"

#include "robot_context.h"

namespace mrmha::robot {

namespace {

std::atomic<std::uint64_t> g_next_robot_id{1};

Eigen::AlignedBox3d capsule_box(const Capsule& c) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(c.radius);
  return {c.a.cwiseMin(c.b) - r, c.a.cwiseMax(c.b) + r};
}

}  // namespace

// ---------------------------------------------------------------------------
// RobotContext
// ---------------------------------------------------------------------------

RobotContext::RobotContext(const Robot& robot, const world::CollisionWorld* world)
    : scratch_(std::make_unique<Scratch>()) {
  Scratch& s = *scratch_;
  const RobotCollisionModel& cm = robot.collision_model();
  const std::size_t links = robot.model().links().size();
  s.world = world;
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

// ---------------------------------------------------------------------------
// Robot
// ---------------------------------------------------------------------------

Robot::Robot(RobotModel model, RobotDescription description)
    : model_(std::move(model)),
      description_(std::move(description)),
      collision_(model_, description_),
      id_(g_next_robot_id.fetch_add(1)) {}

std::unique_ptr<RobotContext> Robot::make_context(const world::CollisionWorld* world) const {
  std::unique_ptr<RobotContext> ctx(new RobotContext(*this, world));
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

}  // namespace

bool Robot::collide(const Configuration& q, RobotContext& ctx, const CollisionQuery& query,
                    CollisionReport* report) const {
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
      if (exact && !exact_pair_collides(collision_, s, la, lb)) continue;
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
