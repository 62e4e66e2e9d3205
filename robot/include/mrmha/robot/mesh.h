#pragma once
// Triangle meshes of collision geometry, read with assimp (STL, DAE/Collada,
// OBJ, ... whatever assimp reads), validated before anything reaches FCL.
//
// FCL 0.7 crashes on a BVHModel without triangles and silently misreports
// collisions of meshes with NaN or infinite coordinates, so load_mesh() refuses
// both (and out-of-range indices) with a RobotError naming the file.
//
// Collada files: assimp rotates Z-up scenes into its Y-up convention through the
// root node's transformation. Robot meshes follow the ROS convention (the file's
// coordinates are the link's), so the root's rotation and translation are
// dropped, as RViz and MoveIt's geometric_shapes do; its scale, which carries
// the file's <unit meter="...">, is kept (geometric_shapes drops that too).
// The nested node transformations are kept.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>

namespace mrmha::robot {

// Limits of load_mesh() (docs/robot.md, "URDF loading"); a file past one is a RobotError.
/// Collada: XML elements nest at most this deep.
inline constexpr std::size_t kMaxMeshXmlDepth = 256;
/// Collada: <node> nesting plus <instance_node> references, expanded, at most this deep, without cycles ...
inline constexpr std::size_t kMaxMeshNodeDepth = 128;
/// ... and at most this many nodes and geometry instances with every instance expanded.
inline constexpr std::size_t kMaxMeshNodes = 100000;
/// At most this many triangles per mesh file (Atlas: 20 065 in 29 files).
inline constexpr std::size_t kMaxMeshTriangles = 2000000;

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into vertices

  [[nodiscard]] bool empty() const noexcept { return triangles.empty(); }
};

/// Reads every mesh of the file, with node transformations applied (except
/// the root's, see above), scaled per axis by `scale`. Throws RobotError
/// ("FILE:0: ...") when the file is missing or unreadable, holds no triangles,
/// or has a non-finite coordinate.
[[nodiscard]] TriangleMesh load_mesh(const std::filesystem::path& file,
                                     const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// The checks load_mesh() makes, for meshes built in code: throws RobotError
/// naming `what` when `mesh` has no triangles, an index out of range or a
/// non-finite vertex.
void validate_mesh(const TriangleMesh& mesh, const std::string& what);

/// A coarser copy of `mesh` by vertex clustering (for drawing, never for collision checking): space is cut
/// into cubes of side `cell` (from the origin); the vertices of one cube become one, at their mean; a
/// triangle whose corners fall into fewer than three cubes is dropped, and so is a second triangle on the
/// same three cubes (either orientation). Vertices no triangle uses are dropped. The result may be empty
/// (a mesh smaller than a cell). Throws std::invalid_argument unless cell > 0 and finite.
[[nodiscard]] TriangleMesh decimate_mesh(const TriangleMesh& mesh, double cell);

}  // namespace mrmha::robot
