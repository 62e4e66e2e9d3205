#include "mrmha/robot/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "mrmha/robot/robot_error.h"
#include "mrmha/world/input_text.h"

#include "xml_scan.h"

namespace mrmha::robot {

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

// ---------------------------------------------------------------------------
// Collada pre-scan. assimp builds a Collada file's node hierarchy recursively,
// following <instance_node> references into copies of the instanced subtrees:
// a node that instances itself (directly or through others) recurses until the
// stack overflows, a chain of nodes each instancing the next twice doubles the
// copies per level, and an <instance_node> whose url names no node of the file
// made assimp 5.2.5 dereference a null pointer (found by fuzz_mesh). So before
// assimp sees the file: XML elements nest at most kMaxMeshXmlDepth deep, every
// <instance_node> names the id of a <node> of the file ("#id"), and the node
// hierarchy with every instance expanded is free of cycles, at most
// kMaxMeshNodeDepth deep and at most kMaxMeshNodes big.
// ---------------------------------------------------------------------------

struct ColladaNode {
  std::string id;
  std::string name;
  std::size_t line = 0;
  std::vector<std::size_t> children;   // nested <node> elements
  std::vector<std::string> instances;  // <instance_node url="#..."> targets
  std::vector<std::size_t> instance_lines;
  std::size_t parts = 0;  // instance_geometry / instance_controller elements
};

class ColladaCheck {
 public:
  explicit ColladaCheck(const std::string& file) : file_(file) {}

  void run(std::string_view xml) {
    std::vector<std::size_t> open;  // enclosing <node> elements (indices), kNoNode outside any
    std::vector<bool> is_node;      // per open element: is it a <node>
    detail::for_each_tag(xml, [&](const detail::XmlTag& t) {
      if (t.declaration) return;
      if (t.closing) {
        if (!is_node.empty()) {
          if (is_node.back()) open.pop_back();
          is_node.pop_back();
        }
        return;
      }
      if (!t.self_closing && is_node.size() >= kMaxMeshXmlDepth) {
        throw RobotError(file_, t.line, "XML elements nested more than " + std::to_string(kMaxMeshXmlDepth) + " deep");
      }
      if (!t.self_closing) check_number_list(xml, t);
      check_array_count(t);
      const bool node = t.name == "node";
      if (node) {
        ColladaNode n;
        n.id = std::string(detail::attribute(t.body, "id").value_or(""));
        n.name = std::string(detail::attribute(t.body, "name").value_or(""));
        n.line = t.line;
        nodes_.push_back(std::move(n));
        const std::size_t index = nodes_.size() - 1;
        if (open.empty()) {
          roots_.push_back(index);
        } else {
          nodes_[open.back()].children.push_back(index);
        }
        if (!t.self_closing) open.push_back(index);
      } else if (!open.empty() && t.name == "instance_node") {
        const std::string url(detail::attribute(t.body, "url").value_or(""));
        if (url.size() < 2 || url[0] != '#') {
          throw RobotError(file_, t.line,
                           "<instance_node url=\"" + world::printable(url) +
                               "\">: only a node of this file can be instanced (url=\"#id\")");
        }
        nodes_[open.back()].instances.push_back(url.substr(1));
        nodes_[open.back()].instance_lines.push_back(t.line);
      } else if (!open.empty() && (t.name == "instance_geometry" || t.name == "instance_controller")) {
        ++nodes_[open.back()].parts;
      }
      if (!t.self_closing) is_node.push_back(node);
    });
    std::set<std::string_view> ids;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      if (!nodes_[i].id.empty()) by_key_.emplace(nodes_[i].id, i);
      if (!nodes_[i].name.empty()) by_key_.emplace(nodes_[i].name, i);
      ids.insert(nodes_[i].id);
    }
    for (const ColladaNode& n : nodes_) {
      for (std::size_t k = 0; k < n.instances.size(); ++k) {
        if (ids.count(n.instances[k]) != 0) continue;
        throw RobotError(
            file_, n.instance_lines[k],
            "<instance_node url=\"#" + world::printable(n.instances[k]) + "\"> names no <node id> of the file");
      }
    }
    state_.assign(nodes_.size(), 0);
    size_.assign(nodes_.size(), 0);
    depth_.assign(nodes_.size(), 0);
    std::size_t total = 0;
    for (const std::size_t r : roots_) {
      visit(r, 1);
      total += size_[r];
      if (total > kMaxMeshNodes) too_many(nodes_[r]);
    }
  }

 private:
  /// A <float_array>, <int_array>, ... declares how many values it holds: assimp 5.2.5 allocated
  /// nothing for a count of 0 or one that is not a number, and then dereferenced a null pointer
  /// (found by fuzz_mesh). The count must be a whole number >= 1.
  void check_array_count(const detail::XmlTag& t) const {
    if (t.name.size() < 6 || t.name.substr(t.name.size() - 6) != "_array") return;
    const std::string count(detail::attribute(t.body, "count").value_or(""));
    const bool digits =
        !count.empty() && count.size() <= 10 && count.find_first_not_of("0123456789") == std::string::npos;
    if (digits && std::stoull(count) >= 1) return;
    throw RobotError(file_, t.line,
                     "<" + std::string(t.name) + " count=\"" + world::printable(count) +
                         "\">: the count must be a whole number >= 1");
  }

  /// The text of a number list (<p>, <v>, <vcount>, <h>, <int_array>: indices; <float_array>):
  /// only what such a list may hold. assimp 5.2.5 read garbage bytes in a <p> as indices without
  /// end until it ran out of memory (found by fuzz_mesh).
  void check_number_list(std::string_view xml, const detail::XmlTag& t) const {
    const bool ints = t.name == "p" || t.name == "v" || t.name == "vcount" || t.name == "h" || t.name == "int_array";
    if (!ints && t.name != "float_array") return;
    const auto begin = static_cast<std::size_t>(t.body.data() - xml.data()) + t.body.size() + 1;
    if (begin >= xml.size()) return;
    const std::size_t end = std::min(xml.find('<', begin), xml.size());
    std::size_t line = t.line;
    for (std::size_t i = static_cast<std::size_t>(t.body.data() - xml.data()); i < begin; ++i) line += xml[i] == '\n';
    for (std::size_t i = begin; i < end; ++i) {
      const char c = xml[i];
      if (c == '\n') ++line;
      const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
      const bool digit = c >= '0' && c <= '9';
      const bool real = c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E' ||
                        std::string_view("nNaAiIfFtTyY").find(c) != std::string_view::npos;  // nan, inf, infinity
      if (space || digit || (!ints && real)) continue;
      throw RobotError(file_, line,
                       "<" + std::string(t.name) + "> holds '" + world::printable(xml.substr(i, 1)) + "' (a list of " +
                           (ints ? "indices: only digits" : "numbers: only digits, signs, '.', exponents, nan, inf") +
                           " and white space)");
    }
  }

  std::string what(const ColladaNode& n) const {
    return "node '" + world::printable(n.id.empty() ? n.name : n.id) + "'";
  }
  [[noreturn]] void too_many(const ColladaNode& n) const {
    throw RobotError(file_, n.line,
                     what(n) + ": the node hierarchy with every <instance_node> expanded has more than " +
                         std::to_string(kMaxMeshNodes) + " nodes and instances");
  }

  /// Size and depth of the expanded subtree of node i; `level` is the depth it is reached at.
  void visit(std::size_t i, std::size_t level) {
    const ColladaNode& n = nodes_[i];
    if (level > kMaxMeshNodeDepth) {
      throw RobotError(file_, n.line,
                       what(n) + ": nodes and <instance_node> references nest more than " +
                           std::to_string(kMaxMeshNodeDepth) + " deep");
    }
    if (state_[i] == 2) {
      if (level + depth_[i] - 1 > kMaxMeshNodeDepth) visit_again(i);
      return;
    }
    if (state_[i] == 1) {
      throw RobotError(file_, n.line, what(n) + " instances itself (a cycle of <node> and <instance_node>)");
    }
    state_[i] = 1;
    std::size_t size = 1 + n.parts;
    std::size_t depth = 1;
    const auto add = [&](std::size_t c) {
      visit(c, level + 1);
      size += size_[c];
      depth = std::max(depth, depth_[c] + 1);
      if (size > kMaxMeshNodes) too_many(n);
    };
    for (const std::size_t c : n.children) add(c);
    for (const std::string& url : n.instances) {
      const auto [b, e] = by_key_.equal_range(url);
      for (auto it = b; it != e; ++it) add(it->second);
    }
    state_[i] = 2;
    size_[i] = size;
    depth_[i] = depth;
  }

  /// A finished node reached deep enough that its subtree passes the depth limit.
  [[noreturn]] void visit_again(std::size_t i) const {
    throw RobotError(file_, nodes_[i].line,
                     what(nodes_[i]) + ": nodes and <instance_node> references nest more than " +
                         std::to_string(kMaxMeshNodeDepth) + " deep");
  }

  const std::string& file_;
  std::vector<ColladaNode> nodes_;
  std::vector<std::size_t> roots_;
  std::multimap<std::string, std::size_t> by_key_;
  std::vector<int> state_;
  std::vector<std::size_t> size_;
  std::vector<std::size_t> depth_;
};

/// Whitespace-separated words of a text with the line each starts on.
class WordReader {
 public:
  explicit WordReader(std::string_view text) : text_(text) {}
  /// The next word (empty at the end); line() is then its line.
  std::string_view next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])) != 0) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t b = pos_;
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])) == 0) ++pos_;
    return text_.substr(b, pos_ - b);
  }
  /// Skips the rest of the current line.
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  [[nodiscard]] std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

/// ASCII STL grammar: solids of facets, each `facet normal X Y Z`, `outer loop`, three
/// `vertex X Y Z`, `endloop`, `endfacet`; numbers are anything strtod reads whole (NaN and
/// infinities included: validate_mesh names them later). The first error is thrown as FILE:LINE.
void check_ascii_stl_grammar(std::string_view text, const std::string& file) {
  WordReader r(text);
  const auto fail = [&](std::string_view got, const std::string& expected) {
    throw RobotError(file, r.line(),
                     "ASCII STL: expected " + expected + ", got " +
                         (got.empty() ? std::string("the end of the file") : "'" + world::printable(got) + "'"));
  };
  const auto keyword = [&](const char* k) {
    const std::string_view w = r.next();
    if (w != k) fail(w, std::string("'") + k + "'");
  };
  const auto numbers = [&](const char* what) {
    for (int i = 0; i < 3; ++i) {
      const std::string_view w = r.next();
      const std::string word(w);
      char* end = nullptr;
      (void)std::strtod(word.c_str(), &end);
      if (w.empty() || end != word.c_str() + word.size()) fail(w, std::string("three numbers after '") + what + "'");
    }
  };
  std::string_view w = r.next();
  if (w != "solid") fail(w, "'solid'");
  r.skip_line();  // the solid's name
  for (;;) {
    w = r.next();
    if (w == "endsolid") {
      r.skip_line();
      w = r.next();
      if (w.empty()) return;
      if (w != "solid") fail(w, "'solid' or the end of the file");
      r.skip_line();
      continue;
    }
    if (w != "facet") fail(w, "'facet' or 'endsolid'");
    keyword("normal");
    numbers("normal");
    keyword("outer");
    keyword("loop");
    for (int v = 0; v < 3; ++v) {
      keyword("vertex");
      numbers("vertex");
    }
    keyword("endloop");
    keyword("endfacet");
  }
}

/// ASCII STL: only text, in the grammar above. assimp's ASCII STL reader leaks the mesh it was
/// building when it gives up on a line (found by fuzz_mesh: bytes that are not text, then a
/// misspelt keyword), so a file that is not well formed never reaches it.
void check_ascii_stl(std::string_view text, const std::string& file) {
  if (text.size() >= 84) {
    std::uint32_t count = 0;
    for (std::size_t k = 0; k < 4; ++k)
      count |= static_cast<std::uint32_t>(static_cast<unsigned char>(text[80 + k])) << (8 * k);
    if (text.size() == 84 + 50 * static_cast<std::uint64_t>(count)) return;  // binary STL
  }
  std::size_t b = text.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos || text.compare(b, 5, "solid") != 0) return;  // binary STL
  std::size_t line = 1;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') ++line;
    if ((u < 0x20 && c != '\n' && c != '\r' && c != '\t') || u >= 0x7F) {
      std::string byte = "\\x";
      static constexpr char kHex[] = "0123456789abcdef";
      byte += kHex[u >> 4];
      byte += kHex[u & 0xF];
      throw RobotError(file, line, "ASCII STL holds the byte " + byte + " (only text may follow 'solid')");
    }
  }
  check_ascii_stl_grammar(text, file);
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  return ext;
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
  // Regular files of at most world::kMaxInputFileBytes only; then the formats robot meshes come in.
  const std::string text = world::read_input_file(file, "mesh file");
  const std::string ext = lower_extension(file);
  if (ext != ".stl" && ext != ".dae" && ext != ".obj" && ext != ".ply") {
    throw RobotError(
        name, 0, "mesh format '" + world::printable(ext) + "' is not supported (expected .stl, .dae, .obj or .ply)");
  }
  if (ext == ".dae") ColladaCheck(name).run(text);
  if (ext == ".stl") check_ascii_stl(text, name);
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
  if (mesh.triangles.size() > kMaxMeshTriangles) {
    throw RobotError(name, 0,
                     "mesh has " + std::to_string(mesh.triangles.size()) + " triangles (at most " +
                         std::to_string(kMaxMeshTriangles) + ")");
  }
  return mesh;
}

TriangleMesh decimate_mesh(const TriangleMesh& mesh, double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) throw std::invalid_argument("decimate_mesh: cell must be > 0");
  using Key = std::array<long long, 3>;
  std::map<Key, std::uint32_t> cluster_of;  // cube -> cluster
  std::vector<Eigen::Vector3d> sums;
  std::vector<std::size_t> counts;
  std::vector<std::uint32_t> vertex_cluster(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const Key key = {static_cast<long long>(std::floor(v.x() / cell)), static_cast<long long>(std::floor(v.y() / cell)),
                     static_cast<long long>(std::floor(v.z() / cell))};
    const auto [it, added] = cluster_of.try_emplace(key, static_cast<std::uint32_t>(sums.size()));
    if (added) {
      sums.emplace_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    sums[it->second] += v;
    ++counts[it->second];
    vertex_cluster[i] = it->second;
  }
  TriangleMesh out;
  std::vector<std::uint32_t> new_index(sums.size(), std::numeric_limits<std::uint32_t>::max());
  std::set<std::array<std::uint32_t, 3>> seen;
  for (const std::array<std::uint32_t, 3>& t : mesh.triangles) {
    std::array<std::uint32_t, 3> c = {vertex_cluster.at(t[0]), vertex_cluster.at(t[1]), vertex_cluster.at(t[2])};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    std::array<std::uint32_t, 3> sorted = c;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) continue;
    for (std::uint32_t& k : c) {
      if (new_index[k] == std::numeric_limits<std::uint32_t>::max()) {
        new_index[k] = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.emplace_back(sums[k] / static_cast<double>(counts[k]));
      }
      k = new_index[k];
    }
    out.triangles.push_back(c);
  }
  return out;
}

}  // namespace mrmha::robot
