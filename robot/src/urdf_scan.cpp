#include "urdf_scan.h"

#include <tinyxml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>

#include "mrmha/engine/text.h"
#include "mrmha/robot/robot_error.h"
#include "mrmha/robot/robot_model.h"
#include "mrmha/world/input_text.h"

#include "xml_scan.h"

namespace mrmha::robot::detail {

namespace {

std::size_t row_of(const TiXmlNode* n) { return n == nullptr ? 0 : static_cast<std::size_t>(std::max(n->Row(), 0)); }

std::string num(double v) { return shortest_text(v); }

bool starts_with_nocase(std::string_view s, std::size_t i, std::string_view prefix) {
  if (s.size() - i < prefix.size()) return false;
  for (std::size_t k = 0; k < prefix.size(); ++k) {
    const char a = s[i + k];
    const char b = prefix[k];
    if ((a >= 'a' && a <= 'z' ? static_cast<char>(a - 'a' + 'A') : a) != b) return false;
  }
  return true;
}

/// Step 1: nesting depth and DOCTYPE, from the text alone (xml_scan.h: no recursion, no allocation).
void prescan(std::string_view xml, const std::string& file) {
  std::size_t depth = 0;
  for_each_tag(xml, [&](const XmlTag& t) {
    if (t.declaration) {
      if (starts_with_nocase(t.name, 0, "!DOCTYPE")) {
        throw RobotError(file, t.line,
                         "a DOCTYPE declaration is not supported in a URDF (document type definitions and entities "
                         "cannot be read; remove the <!DOCTYPE ...> line)");
      }
    } else if (t.closing) {
      if (depth > 0) --depth;
    } else if (!t.self_closing && ++depth > kMaxUrdfDepth) {
      throw RobotError(file, t.line,
                       "XML elements nested more than " + std::to_string(kMaxUrdfDepth) +
                           " deep (a URDF needs 5: robot, link, collision, geometry, mesh)");
    }
  });
}

/// Strict numbers from attributes, range-checked, errors at the element's line.
class Numbers {
 public:
  explicit Numbers(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const TiXmlNode* at, const std::string& message) const {
    throw RobotError(file_, row_of(at), message);
  }

  /// The n numbers of attribute `attr`, nullopt when there is no such attribute.
  std::optional<std::vector<double>> read(const TiXmlElement* e, const char* attr, std::size_t n,
                                          const std::string& what) const {
    const char* text = e->Attribute(attr);
    if (text == nullptr) return std::nullopt;
    std::vector<double> out;
    std::string_view s(text);
    std::size_t i = 0;
    bool ok = true;
    while (ok && i < s.size()) {
      while (i < s.size() && is_space(s[i])) ++i;
      if (i == s.size()) break;
      std::size_t j = i;
      while (j < s.size() && !is_space(s[j])) ++j;
      std::string_view tok = s.substr(i, j - i);
      if (tok.size() > 1 && tok[0] == '+') tok.remove_prefix(1);
      double v = 0.0;
      const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v, std::chars_format::general);
      ok = ec == std::errc{} && p == tok.data() + tok.size();
      out.push_back(v);
      i = j;
    }
    const std::string shown = "'" + world::printable(s) + "'";
    if (!ok || out.size() != n) {
      fail(e, what + ": <" + e->Value() + " " + attr + "> must be " +
                  (n == 1 ? std::string("a number") : std::to_string(n) + " numbers") + ", got " + shown);
    }
    for (const double v : out) {
      if (!std::isfinite(v)) fail(e, what + ": <" + e->Value() + " " + attr + "> must be finite, got " + shown);
    }
    return out;
  }

  /// Every value of attribute `attr` in [lo, hi] (finite, checked by read()).
  void range(const TiXmlElement* e, const char* attr, std::size_t n, const std::string& what, double lo,
             double hi) const {
    const auto v = read(e, attr, n, what);
    if (!v) return;
    for (const double x : *v) {
      if (x < lo || x > hi) {
        fail(e, what + ": <" + e->Value() + " " + attr + "> value " + num(x) + " is out of range [" + num(lo) + ", " +
                    num(hi) + "]");
      }
    }
  }

  void origin(const TiXmlElement* parent, const std::string& what) const {
    const TiXmlElement* o = parent->FirstChildElement("origin");
    if (o == nullptr) return;
    range(o, "xyz", 3, what, -kMaxUrdfLength, kMaxUrdfLength);
    range(o, "rpy", 3, what, -kMaxUrdfAngle, kMaxUrdfAngle);
  }

  /// <geometry> of a visual or collision element; the value messages are those of parse_urdf.
  void geometry(const TiXmlElement* owner, const std::string& what) const {
    const TiXmlElement* g = owner->FirstChildElement("geometry");
    const TiXmlElement* s = g != nullptr ? g->FirstChildElement() : nullptr;
    if (s == nullptr) return;  // urdfdom refuses it
    const std::string tag = s->Value();
    const auto positive = [&](const char* attr, std::size_t n, const std::string& message) {
      const auto v = read(s, attr, n, what);
      if (!v) return;
      for (const double x : *v) {
        if (!(x > 0.0)) fail(s, what + message);
        if (x > kMaxUrdfLength) {
          fail(s, what + ": <" + tag + " " + attr + "> value " + num(x) + " is out of range (at most " +
                      num(kMaxUrdfLength) + " m)");
        }
      }
    };
    if (tag == "box") {
      positive("size", 3, ": box sizes must be > 0");
    } else if (tag == "cylinder") {
      positive("radius", 1, ": cylinder radius and length must be > 0");
      positive("length", 1, ": cylinder radius and length must be > 0");
    } else if (tag == "sphere") {
      positive("radius", 1, ": sphere radius must be > 0");
    } else if (tag == "mesh") {
      if (const auto v = read(s, "scale", 3, what)) {
        for (const double x : *v) {
          if (!(std::abs(x) >= kMinUrdfMeshScale && std::abs(x) <= kMaxUrdfMeshScale)) {
            fail(s, what + ": <mesh scale> value " + num(x) + " is out of range (magnitude in [" +
                        num(kMinUrdfMeshScale) + ", " + num(kMaxUrdfMeshScale) + "])");
          }
        }
      }
    }
  }

  void inertial(const TiXmlElement* link, const std::string& what) const {
    const TiXmlElement* in = link->FirstChildElement("inertial");
    if (in == nullptr) return;
    origin(in, what + ": inertial");
    if (const TiXmlElement* m = in->FirstChildElement("mass")) {
      if (const auto v = read(m, "value", 1, what)) {
        if ((*v)[0] < 0.0) fail(link, what + ": mass must be finite and >= 0");
        if ((*v)[0] > kMaxUrdfMass) {
          fail(m, what + ": mass " + num((*v)[0]) + " is out of range (at most " + num(kMaxUrdfMass) + " kg)");
        }
      }
    }
    if (const TiXmlElement* i = in->FirstChildElement("inertia")) {
      for (const char* a : {"ixx", "iyy", "izz"}) range(i, a, 1, what, 0.0, kMaxUrdfInertia);
      for (const char* a : {"ixy", "ixz", "iyz"}) range(i, a, 1, what, -kMaxUrdfInertia, kMaxUrdfInertia);
    }
  }

  void link(const TiXmlElement* e, const std::string& name) const {
    const std::string what = "link '" + name + "'";
    inertial(e, what);
    for (const char* kind : {"visual", "collision"}) {
      std::size_t k = 0;
      for (const TiXmlElement* c = e->FirstChildElement(kind); c != nullptr; c = c->NextSiblingElement(kind), ++k) {
        const std::string w = what + ": " + kind + " " + std::to_string(k);
        origin(c, w);
        geometry(c, w);
      }
    }
  }

  void joint(const TiXmlElement* e, const std::string& name) const {
    const std::string what = "joint '" + name + "'";
    origin(e, what);
    if (const TiXmlElement* a = e->FirstChildElement("axis")) (void)read(a, "xyz", 3, what);
    if (const TiXmlElement* l = e->FirstChildElement("limit")) {
      for (const char* a : {"lower", "upper", "effort", "velocity"}) (void)read(l, a, 1, what);
    }
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  const std::string& file_;
};

struct JointEdge {
  std::string name;
  std::string parent;
  std::string child;
  std::size_t line;
};

/// Step 4: one parent per link, known links, no cycle.
void check_tree(const std::vector<JointEdge>& joints, const UrdfLines& lines, const std::string& file) {
  std::map<std::string, const JointEdge*> parent_of;
  for (const JointEdge& j : joints) {
    const std::string what = "joint '" + j.name + "'";
    for (const std::string* l : {&j.parent, &j.child}) {
      if (!lines.links.contains(*l)) {
        throw RobotError(
            file, j.line,
            what + ": unknown " + (l == &j.parent ? "parent" : "child") + " link '" + world::printable(*l) + "'");
      }
    }
    if (j.parent == j.child) throw RobotError(file, j.line, what + " connects link '" + j.child + "' to itself");
    const auto [it, fresh] = parent_of.emplace(j.child, &j);
    if (!fresh) {
      throw RobotError(file, j.line,
                       what + ": link '" + j.child + "' already has the parent joint '" + it->second->name +
                           "' (line " + std::to_string(it->second->line) +
                           "); a robot model is a tree, every link has at most one parent");
    }
  }
  // Cycles: following parents from any link must end at a root. Each cycle is reported at
  // its joint that comes last in the file (the one that closes it).
  std::map<std::string, int> state;  // 1: on the current path, 2: known to reach a root
  for (const auto& entry : parent_of) {
    std::vector<const JointEdge*> path;
    std::string l = entry.first;
    while (state[l] == 0) {
      state[l] = 1;
      const auto p = parent_of.find(l);
      if (p == parent_of.end()) break;
      path.push_back(p->second);
      l = p->second->parent;
    }
    if (state[l] == 1 && parent_of.contains(l)) {
      // l is on the current path: the cycle is the part of the path from l on.
      auto first = std::find_if(path.begin(), path.end(), [&](const JointEdge* e) { return e->child == l; });
      const JointEdge* last = *std::max_element(
          first, path.end(), [](const JointEdge* a, const JointEdge* b) { return a->line < b->line; });
      std::string ring;
      for (auto it = first; it != path.end(); ++it) ring += (*it)->child + " -> ";
      ring += l;
      throw RobotError(file, last->line,
                       "joint '" + last->name + "' closes a cycle of joints (child to parent: " + ring +
                           "); a robot model is a tree");
    }
    for (const JointEdge* e : path) state[e->child] = 2;
    state[l] = 2;
  }
}

std::string checked_name(const TiXmlElement* e, const char* kind, const std::string& file) {
  const char* name = e->Attribute("name");
  if (name == nullptr) return {};
  if (const auto p = world::name_problem(name)) {
    throw RobotError(file, row_of(e), std::string(kind) + " name '" + world::printable(name) + "' " + *p);
  }
  return name;
}

}  // namespace

UrdfLines scan_urdf(const std::string& xml, const std::string& file) {
  prescan(xml, file);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw RobotError(file, static_cast<std::size_t>(std::max(doc.ErrorRow(), 0)),
                     std::string("invalid XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw RobotError(file, row_of(robot), "not a URDF: the root element is not <robot>");
  }
  (void)checked_name(robot, "robot", file);
  const Numbers numbers(file);
  UrdfLines lines;
  std::vector<JointEdge> joints;
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Value();
    if (tag != "link" && tag != "joint") continue;
    const std::string name = checked_name(e, tag.c_str(), file);
    if (e->Attribute("name") == nullptr) continue;  // urdfdom refuses it
    auto& seen = tag == "link" ? lines.links : lines.joints;
    if (const auto [it, fresh] = seen.emplace(name, row_of(e)); !fresh) {
      throw RobotError(file, row_of(e),
                       "duplicate " + tag + " name '" + name + "' (first at line " + std::to_string(it->second) + ")");
    }
    if (tag == "link") {
      if (lines.links.size() > kMaxUrdfLinks) {
        throw RobotError(file, row_of(e), "more than " + std::to_string(kMaxUrdfLinks) + " links");
      }
      numbers.link(e, name);
      auto& col = lines.collisions[name];
      for (const TiXmlElement* c = e->FirstChildElement("collision"); c != nullptr;
           c = c->NextSiblingElement("collision")) {
        const TiXmlElement* g = c->FirstChildElement("geometry");
        const TiXmlElement* shape = g != nullptr ? g->FirstChildElement() : nullptr;
        col.push_back(row_of(shape != nullptr ? shape : (g != nullptr ? g : c)));
      }
    } else {
      numbers.joint(e, name);
      if (e->FirstChildElement("mimic") != nullptr) lines.mimic[name] = true;
      const TiXmlElement* p = e->FirstChildElement("parent");
      const TiXmlElement* c = e->FirstChildElement("child");
      const char* pl = p != nullptr ? p->Attribute("link") : nullptr;
      const char* cl = c != nullptr ? c->Attribute("link") : nullptr;
      if (pl != nullptr && cl != nullptr) joints.push_back(JointEdge{name, pl, cl, row_of(e)});
    }
  }
  check_tree(joints, lines, file);
  return lines;
}

}  // namespace mrmha::robot::detail
