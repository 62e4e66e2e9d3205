#include "mrmha/humanoid/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <system_error>

#include "mrmha/humanoid/robot_error.h"

namespace mrmha::humanoid {

RobotError::RobotError(std::string file, std::size_t line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

namespace {

std::string vertex_text(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, bool is_root,
                 const Eigen::Vector3d& scale, TriangleMesh& out) {
  aiMatrix4x4 own = node.mTransformation;
  if (is_root) {
    // Keep the root's scale (a Collada file's unit), drop its rotation and
    // translation (assimp's Z-up to Y-up conversion).
    aiVector3D scaling;
    aiQuaternion rotation;
    aiVector3D position;
    own.Decompose(scaling, rotation, position);
    aiMatrix4x4::Scaling(scaling, own);
  }
  const aiMatrix4x4 transform = parent * own;
  for (unsigned int m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned int v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(static_cast<double>(p.x) * scale.x(), static_cast<double>(p.y) * scale.y(),
                                static_cast<double>(p.z) * scale.z());
    }
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not collision geometry
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c) {
    append_node(scene, *node.mChildren[c], transform, false, scale, out);
  }
}

}  // namespace

void validate_mesh(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.triangles.empty()) throw RobotError(what, 0, "mesh has no triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      throw RobotError(what, 0, "vertex " + std::to_string(i) + " is not finite " + vertex_text(mesh.vertices[i]));
    }
  }
  const std::size_t n = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const std::uint32_t idx : mesh.triangles[t]) {
      if (idx >= n) {
        throw RobotError(
            what, 0,
            "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(idx) + " of " + std::to_string(n));
      }
    }
  }
}

TriangleMesh load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw RobotError(name, 0, std::filesystem::exists(file, ec) ? "not a regular file" : "mesh file not found");
  }
  if (!scale.allFinite() || (scale.array() == 0.0).any()) {
    throw RobotError(name, 0, "mesh scale " + vertex_text(scale) + " is not finite and non-zero");
  }
  Assimp::Importer importer;
  // Triangulate polygons; drop points and lines; keep the file's own vertices
  // (no smoothing, no merging: the hull is what matters).
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(name, aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    const std::string why = importer.GetErrorString();
    throw RobotError(name, 0, "cannot read mesh" + (why.empty() ? std::string() : ": " + why));
  }
  TriangleMesh mesh;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), true, scale, mesh);
  validate_mesh(mesh, name);
  return mesh;
}

}  // namespace mrmha::humanoid
