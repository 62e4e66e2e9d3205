#include "mrmha/robot/collision_model.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include "mrmha/robot/robot_error.h"

namespace mrmha::robot {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> make_mesh_geometry(const TriangleMesh& mesh, const std::string& what) {
  validate_mesh(mesh, what);  // never hand FCL an empty or non-finite mesh
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  if (model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size())) != fcl::BVH_OK ||
      model->addSubModel(vertices, triangles) != fcl::BVH_OK || model->endModel() != fcl::BVH_OK) {
    throw RobotError(what, 0, "FCL could not build a BVH of the mesh");
  }
  model->computeLocalAABB();
  return model;
}

std::shared_ptr<fcl::CollisionGeometryd> make_exact(const CollisionShape& s, const std::string& what) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  switch (s.type) {
    case ShapeType::Box: g = std::make_shared<fcl::Boxd>(s.box_size); break;
    case ShapeType::Cylinder: g = std::make_shared<fcl::Cylinderd>(s.radius, s.length); break;
    case ShapeType::Sphere: g = std::make_shared<fcl::Sphered>(s.radius); break;
    case ShapeType::Mesh:
      if (!s.mesh) throw RobotError(what, s.line, "mesh not loaded");
      return make_mesh_geometry(*s.mesh, what);
  }
  g->computeLocalAABB();
  return g;
}

/// The fast capsules of one shape, in the link frame.
std::vector<Capsule> fit_shape(const CollisionShape& s, const CapsuleFitOptions& fit) {
  const Eigen::Isometry3d& o = s.origin;
  const std::array<Eigen::Vector3d, 3> axes = {o.linear().col(0), o.linear().col(1), o.linear().col(2)};
  switch (s.type) {
    case ShapeType::Sphere: return {Capsule{o.translation(), o.translation(), s.radius + fit.padding}};
    case ShapeType::Cylinder: {
      const Eigen::Vector3d h(0.0, 0.0, s.length / 2);
      return {Capsule{o * (-h), o * h, s.radius + fit.padding + 1e-9}};
    }
    case ShapeType::Box: {
      std::vector<Eigen::Vector3d> corners;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d sign((i & 1) != 0 ? 1.0 : -1.0, (i & 2) != 0 ? 1.0 : -1.0, (i & 4) != 0 ? 1.0 : -1.0);
        corners.push_back(o * (0.5 * s.box_size.cwiseProduct(sign)));
      }
      return {fit_capsule(corners, axes, fit.padding)};
    }
    case ShapeType::Mesh: {
      TriangleMesh m = *s.mesh;
      for (Eigen::Vector3d& v : m.vertices) v = o * v;
      return fit_capsules(m, axes, fit);
    }
  }
  return {};
}

LinkCapsule make_link_capsule(std::size_t link, const Capsule& c) {
  LinkCapsule lc;
  lc.link = link;
  lc.capsule = c;
  const Eigen::Vector3d d = c.b - c.a;
  const double len = d.norm();
  lc.frame.translation() = 0.5 * (c.a + c.b);
  if (len > 1e-12) {
    lc.frame.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / len).toRotationMatrix();
    lc.geometry = std::make_shared<fcl::Capsuled>(c.radius, len);
  } else {
    lc.geometry = std::make_shared<fcl::Sphered>(c.radius);
  }
  lc.geometry->computeLocalAABB();
  lc.prototype = std::make_shared<const fcl::CollisionObjectd>(lc.geometry);
  return lc;
}

}  // namespace

RobotCollisionModel::RobotCollisionModel(const RobotModel& model, const RobotDescription& description)
    : link_count_(model.links().size()) {
  const std::size_t n = link_count_;
  exact_begin_.assign(n + 1, 0);
  capsule_begin_.assign(n + 1, 0);
  sphere_begin_.assign(n + 1, 0);
  link_bounds_.assign(n, Sphere{Eigen::Vector3d::Zero(), -1.0});
  SphereFitOptions sphere_fit;
  sphere_fit.padding = description.capsule_fit.padding;
  for (std::size_t l = 0; l < n; ++l) {
    const Link& link = model.link(l);
    exact_begin_[l] = exact_.size();
    capsule_begin_[l] = capsules_.size();
    sphere_begin_[l] = spheres_.size();
    for (const CollisionShape& shape : link.collision) {
      const std::string what = shape.type == ShapeType::Mesh ? shape.mesh_file.string() : model.urdf_file().string();
      auto geometry = make_exact(shape, what);
      auto prototype = std::make_shared<const fcl::CollisionObjectd>(geometry);
      exact_.push_back(ExactShape{l, std::move(geometry), shape.origin, std::move(prototype)});
      const std::vector<Capsule> caps = fit_shape(shape, description.capsule_fit);
      for (const Capsule& c : caps) capsules_.push_back(make_link_capsule(l, c));
      std::vector<Sphere> cover;
      if (shape.type == ShapeType::Mesh) {
        TriangleMesh m = *shape.mesh;
        for (Eigen::Vector3d& v : m.vertices) v = shape.origin * v;
        cover = cover_mesh(m, caps, sphere_fit);
      } else {
        for (const Capsule& c : caps) {
          for (const Sphere& x : cover_capsule(c, sphere_fit)) cover.push_back(x);
        }
      }
      for (const Sphere& x : cover) spheres_.push_back({l, x});
    }
    std::vector<Sphere> own;
    for (std::size_t i = sphere_begin_[l]; i < spheres_.size(); ++i) own.push_back(spheres_[i].sphere);
    link_bounds_[l] = bounding_sphere(own);
  }
  sphere_begin_[n] = spheres_.size();
  exact_begin_[n] = exact_.size();
  capsule_begin_[n] = capsules_.size();
  if (capsules_.size() >= (std::size_t{1} << 31)) throw std::length_error("too many capsules");

  // Which link pairs are checked.
  std::vector<bool> disabled(n * n, false);
  auto disable = [&](std::size_t a, std::size_t b) {
    disabled[a * n + b] = true;
    disabled[b * n + a] = true;
  };
  // Rigid bodies (links joined by fixed joints) and the body each hangs from.
  std::vector<std::size_t> body_parent(model.body_count(), kNone);
  for (std::size_t l = 1; l < n; ++l) {
    const Link& link = model.link(l);
    if (model.joint(link.parent_joint).active()) body_parent[link.body] = model.link(link.parent_link).body;
  }
  std::vector<bool> adjacent(n * n, false);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::size_t ba = model.link(a).body;
      const std::size_t bb = model.link(b).body;
      if (ba == bb || body_parent[ba] == bb || body_parent[bb] == ba) {
        adjacent[a * n + b] = true;
        disable(a, b);
      }
    }
  }
  for (const auto& [a, b] : description.disabled_collisions) {
    if (!disabled[a * n + b]) ++listed_count_;
    disable(a, b);
  }
  checked_.assign(n * n, false);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (!has_geometry(a) || !has_geometry(b)) continue;
      if (adjacent[a * n + b]) ++adjacent_count_;
      if (disabled[a * n + b]) continue;
      checked_[a * n + b] = checked_[b * n + a] = true;
      const auto pair = static_cast<std::uint32_t>(pairs_.size());
      pairs_.emplace_back(a, b);
      sphere_pairs_.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b),
                               link_bounds_[a].radius + link_bounds_[b].radius});
      const auto [a0, a1] = capsule_range(a);
      const auto [b0, b1] = capsule_range(b);
      for (std::size_t i = a0; i < a1; ++i) {
        for (std::size_t j = b0; j < b1; ++j) {
          capsule_pairs_.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), pair});
        }
      }
    }
  }
  index_sphere_links();
}

void RobotCollisionModel::index_sphere_links() {
  std::vector<std::size_t> index(link_count_, kNone);
  for (std::size_t l = 0; l < link_count_; ++l) {
    if (sphere_begin_[l] == sphere_begin_[l + 1]) continue;
    index[l] = sphere_links_.size();
    sphere_links_.push_back(l);
  }
  if (sphere_links_.size() > 64) return;  // the pair list only
  partner_masks_.assign(sphere_links_.size(), 0);
  for (const SpherePair& p : sphere_pairs_) {
    if (index[p.a] == kNone || index[p.b] == kNone) continue;
    partner_masks_[index[p.a]] |= std::uint64_t{1} << index[p.b];
  }
}

std::pair<std::size_t, std::size_t> RobotCollisionModel::exact_range(std::size_t link) const {
  if (link >= link_count_) throw std::out_of_range("exact_range: no such link");
  return {exact_begin_[link], exact_begin_[link + 1]};
}

std::pair<std::size_t, std::size_t> RobotCollisionModel::capsule_range(std::size_t link) const {
  if (link >= link_count_) throw std::out_of_range("capsule_range: no such link");
  return {capsule_begin_[link], capsule_begin_[link + 1]};
}

std::pair<std::size_t, std::size_t> RobotCollisionModel::sphere_range(std::size_t link) const {
  if (link >= link_count_) throw std::out_of_range("sphere_range: no such link");
  return {sphere_begin_[link], sphere_begin_[link + 1]};
}

bool RobotCollisionModel::pair_checked(std::size_t a, std::size_t b) const {
  if (a >= link_count_ || b >= link_count_) throw std::out_of_range("pair_checked: no such link");
  return checked_[a * link_count_ + b];
}

}  // namespace mrmha::robot
