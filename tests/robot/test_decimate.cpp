// decimate_mesh (robot/mesh.h): vertex clustering for the 3D viewer's robot meshes, on a mesh built in code
// (exact counts) and on every Atlas collision mesh (fewer triangles, every vertex near the original surface).
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/mesh.h"
#include "mrmha/robot/robot_model.h"

namespace mrmha::robot {
namespace {

/// A flat n x n grid of squares of side 1 cm (two triangles each) in the plane z = 0, from (0, 0).
TriangleMesh grid_mesh(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.emplace_back(0.01 * i, 0.01 * j, 0.0);
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

TEST(DecimateMesh, FineCellKeepsEveryTriangle) {
  const TriangleMesh m = grid_mesh(4);
  const TriangleMesh d = decimate_mesh(m, 0.001);  // 1 mm cells: every vertex its own cluster
  EXPECT_EQ(d.triangles.size(), m.triangles.size());
  EXPECT_EQ(d.vertices.size(), m.vertices.size());
  validate_mesh(d, "decimated grid");
}

TEST(DecimateMesh, CoarseCellMergesVertices) {
  // 0.0201 m cells: vertices 0, 1, 2 of a row fall into cube 0 (0.00, 0.01, 0.02 < 0.0201), 3, 4 into cube 1:
  // 2 x 2 clusters. Only the square between vertices 2 and 3 in both x and y keeps its two triangles (each on
  // three clusters); every other triangle has two corners in one cube and is dropped.
  const TriangleMesh m = grid_mesh(4);
  const TriangleMesh d = decimate_mesh(m, 0.0201);
  EXPECT_EQ(d.vertices.size(), 4U);
  EXPECT_EQ(d.triangles.size(), 2U);
  validate_mesh(d, "decimated grid");
  for (const Eigen::Vector3d& v : d.vertices) {  // cluster means: (0 + 1 + 2) / 3 cm or (3 + 4) / 2 cm
    EXPECT_TRUE(std::abs(v.x() - 0.01) < 1e-12 || std::abs(v.x() - 0.035) < 1e-12) << v.transpose();
    EXPECT_TRUE(std::abs(v.y() - 0.01) < 1e-12 || std::abs(v.y() - 0.035) < 1e-12) << v.transpose();
  }
}

TEST(DecimateMesh, HugeCellLeavesNothing) { EXPECT_TRUE(decimate_mesh(grid_mesh(3), 10.0).empty()); }

TEST(DecimateMesh, RefusesBadCell) {
  EXPECT_THROW((void)decimate_mesh(grid_mesh(1), 0.0), std::invalid_argument);
  EXPECT_THROW((void)decimate_mesh(grid_mesh(1), -1.0), std::invalid_argument);
  EXPECT_THROW((void)decimate_mesh(grid_mesh(1), std::nan("")), std::invalid_argument);
}

TEST(DecimateMesh, AtlasMeshesShrinkAndStayClose) {
  const RobotModel model = load_urdf(MRMHA_ATLAS_URDF);
  std::size_t before = 0;
  std::size_t after = 0;
  constexpr double kCell = 0.025;
  for (const Link& link : model.links()) {
    for (const CollisionShape& shape : link.collision) {
      if (shape.type != ShapeType::Mesh || !shape.mesh) continue;
      const TriangleMesh d = decimate_mesh(*shape.mesh, kCell);
      before += shape.mesh->triangles.size();
      after += d.triangles.size();
      EXPECT_LE(d.triangles.size(), shape.mesh->triangles.size()) << link.name;
      if (!d.empty()) validate_mesh(d, link.name);
      // A cluster's mean lies in its cube: within a cube's diagonal of some original vertex.
      for (const Eigen::Vector3d& v : d.vertices) {
        double best = 1e9;
        for (const Eigen::Vector3d& o : shape.mesh->vertices) best = std::min(best, (o - v).norm());
        EXPECT_LE(best, kCell * std::sqrt(3.0)) << link.name;
      }
    }
  }
  EXPECT_GT(before, 10000U);
  EXPECT_LT(after, before / 2);
  EXPECT_GT(after, before / 50);
}

}  // namespace
}  // namespace mrmha::robot
