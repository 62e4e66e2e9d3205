#include "mrmha/world/collision_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/math/bv/kDOP.h>
#include <fcl/math/bv/kIOS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "fcl_shapes.h"
#include "primitive_pairs.h"
#include "world_util.h"

namespace mrmha::world {

namespace {

using detail::cat;
using Node = fcl::detail::NodeBase<fcl::AABBd>;

std::string size_problem(const char* what, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) return cat(what, " must be finite and > 0, got ", v);
  return {};
}

template <class BV>
std::string mesh_problem(const fcl::CollisionGeometryd& g, bool deep) {
  const auto& m = static_cast<const fcl::BVHModel<BV>&>(g);
  if (m.build_state != fcl::BVH_BUILD_STATE_PROCESSED) return "the mesh is not built (call endModel())";
  if (m.num_vertices <= 0 || m.num_tris <= 0 || m.vertices == nullptr) return "the mesh is empty";
  if (deep) {
    for (int i = 0; i < m.num_vertices; ++i) {
      if (!m.vertices[i].allFinite()) return cat("mesh vertex ", i, " is not finite");
    }
  }
  return {};
}

/// Why the geometry cannot be queried ("" when it can). `deep` also checks every mesh vertex.
std::string geometry_problem(const fcl::CollisionGeometryd& g, bool deep) {
  switch (g.getNodeType()) {
    case fcl::GEOM_BOX: {
      const auto& b = static_cast<const fcl::Boxd&>(g);
      for (int i = 0; i < 3; ++i) {
        if (std::string p = size_problem("box side", b.side[i]); !p.empty()) return p;
      }
      return {};
    }
    case fcl::GEOM_SPHERE: return size_problem("sphere radius", static_cast<const fcl::Sphered&>(g).radius);
    case fcl::GEOM_ELLIPSOID: {
      const auto& e = static_cast<const fcl::Ellipsoidd&>(g);
      for (int i = 0; i < 3; ++i) {
        if (std::string p = size_problem("ellipsoid radius", e.radii[i]); !p.empty()) return p;
      }
      return {};
    }
    case fcl::GEOM_CAPSULE: {
      const auto& c = static_cast<const fcl::Capsuled&>(g);
      if (std::string p = size_problem("capsule radius", c.radius); !p.empty()) return p;
      if (!std::isfinite(c.lz) || c.lz < 0.0) return cat("capsule length must be finite and >= 0, got ", c.lz);
      return {};
    }
    case fcl::GEOM_CONE: {
      const auto& c = static_cast<const fcl::Coned&>(g);
      if (std::string p = size_problem("cone radius", c.radius); !p.empty()) return p;
      return size_problem("cone length", c.lz);
    }
    case fcl::GEOM_CYLINDER: {
      const auto& c = static_cast<const fcl::Cylinderd&>(g);
      if (std::string p = size_problem("cylinder radius", c.radius); !p.empty()) return p;
      return size_problem("cylinder length", c.lz);
    }
    case fcl::GEOM_CONVEX: {
      const auto& c = static_cast<const fcl::Convexd&>(g);
      if (c.getFaceCount() <= 0 || c.getVertices().empty()) return "the convex shape is empty";
      if (deep) {
        for (const auto& v : c.getVertices()) {
          if (!v.allFinite()) return "a convex vertex is not finite";
        }
      }
      return {};
    }
    case fcl::BV_AABB: return mesh_problem<fcl::AABBd>(g, deep);
    case fcl::BV_OBB: return mesh_problem<fcl::OBBd>(g, deep);
    case fcl::BV_RSS: return mesh_problem<fcl::RSSd>(g, deep);
    case fcl::BV_kIOS: return mesh_problem<fcl::kIOSd>(g, deep);
    case fcl::BV_OBBRSS: return mesh_problem<fcl::OBBRSSd>(g, deep);
    case fcl::BV_KDOP16: return mesh_problem<fcl::KDOP<double, 16>>(g, deep);
    case fcl::BV_KDOP18: return mesh_problem<fcl::KDOP<double, 18>>(g, deep);
    case fcl::BV_KDOP24: return mesh_problem<fcl::KDOP<double, 24>>(g, deep);
    default:
      return cat("geometry of FCL node type ", static_cast<int>(g.getNodeType()), " is not supported as a query");
  }
}

/// Cheap checks of a query object; throws std::invalid_argument.
void check_query(const fcl::CollisionObjectd& object) {
  const auto& g = object.collisionGeometry();
  if (!g) throw std::invalid_argument("collision query: the object has no geometry");
  const fcl::Transform3d& t = object.getTransform();
  if (!t.matrix().allFinite()) throw std::invalid_argument("collision query: the object's transform is not finite");
  const Eigen::Matrix3d r = t.linear();
  if (!(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || r.determinant() < 0.0) {
    throw std::invalid_argument("collision query: the object's rotation is not a rotation matrix");
  }
  if (std::string p = geometry_problem(*g, false); !p.empty()) throw std::invalid_argument("collision query: " + p);
  if (!g->aabb_local.min_.allFinite() || !g->aabb_local.max_.allFinite() || !std::isfinite(g->aabb_radius)) {
    throw std::invalid_argument("collision query: the geometry's local bounds are not finite (NaN vertex?)");
  }
}

const Node* root_of(const fcl::DynamicAABBTreeCollisionManagerd& m) { return m.getTree().getRoot(); }

// FCL's NodeBase keeps the children of inner nodes and the object of a leaf
// in one union; isLeaf() says which member is live.
const Node* child(const Node* n, int i) {
  return n->children[i];  // NOLINT(cppcoreguidelines-pro-type-union-access)
}
const fcl::CollisionObjectd* leaf_object(const Node* n) {
  return static_cast<const fcl::CollisionObjectd*>(n->data);  // NOLINT(cppcoreguidelines-pro-type-union-access)
}

std::unique_ptr<fcl::CollisionObjectd> make_query(const std::shared_ptr<fcl::CollisionGeometryd>& g,
                                                  const Eigen::Isometry3d& pose) {
  return std::make_unique<fcl::CollisionObjectd>(g, pose);
}

void check_pose(const Eigen::Isometry3d& pose) {
  if (!pose.matrix().allFinite()) throw std::invalid_argument("collision query: the pose is not finite");
}

}  // namespace

WorldQueryContext::WorldQueryContext() {
  collision_request_.num_max_contacts = 1;
  collision_request_.enable_contact = false;
  // Never FCL's signed distance: its EPA aborts the process on some
  // penetrating pairs (see the header). Depths come from contacts instead.
  distance_request_.enable_signed_distance = false;
  distance_request_.enable_nearest_points = false;
  depth_request_.num_max_contacts = 1;
  depth_request_.enable_contact = true;
  // libccd's default (1e-6) leaves box-cylinder distances 1e-5 off; 1e-8 gets
  // them within 1e-8 for about 0.5 us more per pair (measured with FCL 0.7).
  distance_request_.distance_tolerance = 1e-8;
  stack_.reserve(64);
}

namespace {

/// Half extents of a primitive in its own frame, from its parameters (never
/// stale, unlike aabb_local after a size change); nullopt for other geometries.
std::optional<Eigen::Vector3d> primitive_half_extents(const fcl::CollisionGeometryd& g) {
  switch (g.getNodeType()) {
    case fcl::GEOM_BOX: return 0.5 * static_cast<const fcl::Boxd&>(g).side;
    case fcl::GEOM_SPHERE: return Eigen::Vector3d::Constant(static_cast<const fcl::Sphered&>(g).radius);
    case fcl::GEOM_ELLIPSOID: return static_cast<const fcl::Ellipsoidd&>(g).radii;
    case fcl::GEOM_CAPSULE: {
      const auto& c = static_cast<const fcl::Capsuled&>(g);
      return Eigen::Vector3d(c.radius, c.radius, 0.5 * c.lz + c.radius);
    }
    case fcl::GEOM_CONE: {
      const auto& c = static_cast<const fcl::Coned&>(g);
      return Eigen::Vector3d(c.radius, c.radius, 0.5 * c.lz);
    }
    case fcl::GEOM_CYLINDER: {
      const auto& c = static_cast<const fcl::Cylinderd&>(g);
      return Eigen::Vector3d(c.radius, c.radius, 0.5 * c.lz);
    }
    default: return std::nullopt;
  }
}

}  // namespace

fcl::AABBd query_bounds(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& tf) {
  fcl::AABBd box;
  if (const std::optional<Eigen::Vector3d> h = primitive_half_extents(geometry)) {
    const Eigen::Vector3d e = tf.linear().cwiseAbs() * *h;
    box.min_ = tf.translation() - e;
    box.max_ = tf.translation() + e;
  } else if (tf.linear().isIdentity()) {
    box = fcl::translate(geometry.aabb_local, Eigen::Vector3d(tf.translation()));
  } else {
    const Eigen::Vector3d c = tf * geometry.aabb_center;
    const Eigen::Vector3d d = Eigen::Vector3d::Constant(geometry.aabb_radius);
    box.min_ = c - d;
    box.max_ = c + d;
  }
  return box;
}

void validate_geometry(const fcl::CollisionGeometryd& geometry) {
  if (std::string p = geometry_problem(geometry, true); !p.empty()) throw std::invalid_argument("geometry: " + p);
}

// The interface takes the scene by const reference (it is the robot side's API).
CollisionWorld::CollisionWorld(const Scene& scene)  // NOLINT(modernize-pass-by-value)
    : scene_(scene), manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()) {
  validate_scene(scene_);
  solids_ = scene_solids(scene_);
  bounds_ = solids_bounds(solids_);
  ids_.resize(solids_.size());
  objects_.reserve(solids_.size());
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < solids_.size(); ++i) {
    ids_[i] = i;
    auto o = std::make_unique<fcl::CollisionObjectd>(detail::make_geometry(solids_[i]), solids_[i].pose);
    o->computeAABB();
    o->setUserData(&ids_[i]);
    raw.push_back(o.get());
    objects_.push_back(std::move(o));
  }
  manager_->registerObjects(raw);
  manager_->setup();
  // Initialise FCL's function-local dispatch tables on this thread (FCL #253).
  if (!objects_.empty()) {
    const auto ctx = make_context();
    const auto probe = make_query(std::make_shared<fcl::Boxd>(0.1, 0.1, 0.1), Eigen::Isometry3d::Identity());
    (void)collides(*probe, *ctx);
    (void)distance(*probe, *ctx);
  }
}

CollisionWorld::~CollisionWorld() = default;

std::unique_ptr<WorldQueryContext> CollisionWorld::make_context() const {
  return std::unique_ptr<WorldQueryContext>(new WorldQueryContext());
}

const Scene& CollisionWorld::scene() const { return scene_; }
Eigen::AlignedBox3d CollisionWorld::bounds() const { return bounds_; }

template <class Visit>
bool CollisionWorld::for_overlapping_leaves(const fcl::AABBd& query, WorldQueryContext& ctx, Visit&& visit) const {
  const Node* root = objects_.empty() ? nullptr : root_of(*manager_);
  if (root == nullptr) return false;
  ctx.stack_.clear();
  ctx.stack_.push_back(root);
  while (!ctx.stack_.empty()) {
    const Node* n = static_cast<const Node*>(ctx.stack_.back());
    ctx.stack_.pop_back();
    if (!n->bv.overlap(query)) continue;
    if (n->isLeaf()) {
      ++ctx.narrow_tests_;
      if (visit(leaf_object(n))) return true;
    } else {
      ctx.stack_.push_back(child(n, 1));
      ctx.stack_.push_back(child(n, 0));
    }
  }
  return false;
}

namespace {

/// A capsule or sphere query as a segment with a radius (world frame), for the closed-form tests of
/// primitive_pairs.h against box solids; nullopt for other geometries.
struct RoundQuery {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
  double radius = 0.0;
};
std::optional<RoundQuery> round_query(const fcl::CollisionObjectd& object) {
  const fcl::CollisionGeometryd& g = *object.collisionGeometry();
  const fcl::Transform3d& tf = object.getTransform();
  if (g.getNodeType() == fcl::GEOM_CAPSULE) {
    const auto& c = static_cast<const fcl::Capsuled&>(g);
    const Eigen::Vector3d half = tf.linear().col(2) * (0.5 * c.lz);
    return RoundQuery{tf.translation() - half, tf.translation() + half, c.radius};
  }
  if (g.getNodeType() == fcl::GEOM_SPHERE) {
    const auto& s = static_cast<const fcl::Sphered&>(g);
    return RoundQuery{tf.translation(), tf.translation(), s.radius};
  }
  return std::nullopt;
}

/// Squared distance from the round query's segment to the box solid `o` (closed form; primitive_pairs.h).
double round_box_distance_squared(const RoundQuery& q, const fcl::CollisionObjectd& o) {
  const auto& box = static_cast<const fcl::Boxd&>(*o.collisionGeometry());
  const fcl::Transform3d& tf = o.getTransform();
  const Eigen::Matrix3d rt = tf.linear().transpose();
  const Eigen::Vector3d a = rt * (q.a - tf.translation());
  const Eigen::Vector3d b = rt * (q.b - tf.translation());
  return detail::segment_box_distance_squared(a, b, 0.5 * box.side);
}

/// Whether the round query touches or intersects the box solid `o`.
bool round_hits_box(const RoundQuery& q, const fcl::CollisionObjectd& o) {
  return round_box_distance_squared(q, o) <= q.radius * q.radius;
}

}  // namespace

bool CollisionWorld::collides(const fcl::CollisionObjectd& object, WorldQueryContext& ctx) const {
  check_query(object);
  const fcl::AABBd q = query_bounds(*object.collisionGeometry(), object.getTransform());
  const std::optional<RoundQuery> round = round_query(object);
  return for_overlapping_leaves(q, ctx, [&](const fcl::CollisionObjectd* o) {
    if (round && o->collisionGeometry()->getNodeType() == fcl::GEOM_BOX) return round_hits_box(*round, *o);
    ctx.collision_result_.clear();
    fcl::collide(o, &object, ctx.collision_request_, ctx.collision_result_);
    return ctx.collision_result_.isCollision();
  });
}

std::vector<std::size_t> CollisionWorld::colliding_solids(const fcl::CollisionObjectd& object,
                                                          WorldQueryContext& ctx) const {
  check_query(object);
  const fcl::AABBd q = query_bounds(*object.collisionGeometry(), object.getTransform());
  const std::optional<RoundQuery> round = round_query(object);
  std::vector<std::size_t> out;
  (void)for_overlapping_leaves(q, ctx, [&](const fcl::CollisionObjectd* o) {
    bool hit = false;
    if (round && o->collisionGeometry()->getNodeType() == fcl::GEOM_BOX) {
      hit = round_hits_box(*round, *o);
    } else {
      ctx.collision_result_.clear();
      fcl::collide(o, &object, ctx.collision_request_, ctx.collision_result_);
      hit = ctx.collision_result_.isCollision();
    }
    if (hit) out.push_back(*static_cast<const std::size_t*>(o->getUserData()));
    return false;
  });
  std::sort(out.begin(), out.end());
  return out;
}

double CollisionWorld::distance(const fcl::CollisionObjectd& object, WorldQueryContext& ctx) const {
  check_query(object);
  double best = std::numeric_limits<double>::infinity();
  const Node* root = objects_.empty() ? nullptr : root_of(*manager_);
  if (root == nullptr) return best;
  const fcl::AABBd q = query_bounds(*object.collisionGeometry(), object.getTransform());
  const std::optional<RoundQuery> round = round_query(object);
  // Branch and bound: the distance between bounding boxes is a lower bound.
  ctx.stack_.clear();
  ctx.stack_.push_back(root);
  while (!ctx.stack_.empty()) {
    const Node* n = static_cast<const Node*>(ctx.stack_.back());
    ctx.stack_.pop_back();
    if (n->bv.distance(q) >= best) continue;
    if (n->isLeaf()) {
      ++ctx.narrow_tests_;
      const fcl::CollisionObjectd* o = leaf_object(n);
      if (round && o->collisionGeometry()->getNodeType() == fcl::GEOM_BOX) {
        // Apart: the closed form is exact. Touching or deeper: FCL's depth below.
        const double d2 = round_box_distance_squared(*round, *o);
        if (d2 > round->radius * round->radius) {
          best = std::min(best, std::sqrt(d2) - round->radius);
          continue;
        }
      }
      ctx.distance_result_.clear();
      double d = fcl::distance(o, &object, ctx.distance_request_, ctx.distance_result_);
      if (d <= 0.0) {
        // In contact or colliding (FCL says -1): the negated penetration depth.
        ctx.depth_result_.clear();
        fcl::collide(o, &object, ctx.depth_request_, ctx.depth_result_);
        double depth = 0.0;
        for (std::size_t k = 0; k < ctx.depth_result_.numContacts(); ++k) {
          depth = std::max(depth, ctx.depth_result_.getContact(k).penetration_depth);
        }
        d = -depth;
      }
      best = std::min(best, d);
      continue;
    }
    const Node* a = child(n, 0);
    const Node* b = child(n, 1);
    if (a->bv.distance(q) < b->bv.distance(q)) std::swap(a, b);
    ctx.stack_.push_back(a);  // the farther one first: the nearer is visited next
    ctx.stack_.push_back(b);
  }
  return best;
}

bool CollisionWorld::box_collides(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
                                  WorldQueryContext& ctx) const {
  check_pose(pose);
  return collides(*make_query(std::make_shared<fcl::Boxd>(size), pose), ctx);
}

double CollisionWorld::box_distance(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
                                    WorldQueryContext& ctx) const {
  check_pose(pose);
  return distance(*make_query(std::make_shared<fcl::Boxd>(size), pose), ctx);
}

bool CollisionWorld::capsule_collides(double radius, double length, const Eigen::Isometry3d& pose,
                                      WorldQueryContext& ctx) const {
  check_pose(pose);
  return collides(*make_query(std::make_shared<fcl::Capsuled>(radius, length), pose), ctx);
}

double CollisionWorld::capsule_distance(double radius, double length, const Eigen::Isometry3d& pose,
                                        WorldQueryContext& ctx) const {
  check_pose(pose);
  return distance(*make_query(std::make_shared<fcl::Capsuled>(radius, length), pose), ctx);
}

}  // namespace mrmha::world
