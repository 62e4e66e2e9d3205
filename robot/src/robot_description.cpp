#include "mrmha/robot/robot_description.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

#include <yaml-cpp/yaml.h>

#include "mrmha/robot/robot_error.h"
#include "mrmha/world/input_text.h"
#include "mrmha/world/yaml_reader.h"

namespace mrmha::robot {

const char* to_string(Limb l) noexcept {
  switch (l) {
    case Limb::LeftLeg: return "left_leg";
    case Limb::RightLeg: return "right_leg";
    case Limb::LeftArm: return "left_arm";
    case Limb::RightArm: return "right_arm";
  }
  return "?";
}

std::optional<std::size_t> RobotDescription::find_end_effector(std::string_view ee_name) const {
  for (std::size_t i = 0; i < end_effectors.size(); ++i) {
    if (end_effectors[i].name == ee_name) return i;
  }
  return std::nullopt;
}

namespace {

using Reader = world::YamlReader;

YAML::Node parse_yaml(const std::string& text, const std::string& file) { return world::parse_yaml(text, file); }

std::string read_file(const std::filesystem::path& file) {
  return world::read_input_file(file, "robot description", {}, kMaxDescriptionFileBytes);
}

std::filesystem::path urdf_of(const YAML::Node& root, const Reader& r, const std::filesystem::path& file) {
  const YAML::Node u = root["urdf"];
  if (!u) return {};
  std::filesystem::path p(r.scalar(u, "urdf"));
  if (p.is_relative()) p = (file.has_parent_path() ? file.parent_path() : std::filesystem::path(".")) / p;
  return p.lexically_normal();
}

Eigen::Isometry3d read_origin(const YAML::Node& n, const Reader& r, const std::string& what) {
  r.expect_map(n, what);
  r.only_keys(n, {"xyz", "rpy"}, what);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (n["xyz"]) t.translation() = r.vec3(n["xyz"], what + ".xyz");
  if (n["rpy"]) {
    const Eigen::Vector3d rpy = r.vec3(n["rpy"], what + ".rpy");
    // URDF convention: fixed axes roll (x), pitch (y), yaw (z): R = Rz * Ry * Rx.
    t.linear() =
        (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  }
  return t;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Eigen::Vector2d> read_sole(const YAML::Node& n, const Reader& r, const std::string& what) {
  r.expect_map(n, what);
  r.only_keys(n, {"length", "width", "polygon"}, what);
  std::vector<Eigen::Vector2d> poly;
  if (n["polygon"]) {
    if (n["length"] || n["width"]) r.fail(n, what + ": give either polygon or length and width");
    const YAML::Node p = n["polygon"];
    if (!p.IsSequence() || p.size() < 3) r.fail(p, what + ".polygon must list at least 3 points [x, y]");
    for (const YAML::Node& v : p) {
      if (!v.IsSequence() || v.size() != 2) r.fail(v, what + ".polygon: a point must be [x, y]");
      poly.emplace_back(r.number(v[0], what + ".polygon"), r.number(v[1], what + ".polygon"));
    }
    // Counter-clockwise, convex.
    double area = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i) area += cross2(poly[i], poly[(i + 1) % poly.size()]);
    if (area < 0.0) std::reverse(poly.begin(), poly.end());
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
      const Eigen::Vector2d& c = poly[(i + 2) % poly.size()];
      if (cross2(b - a, c - b) <= 0.0) r.fail(p, what + ".polygon must be convex with distinct corners");
    }
  } else {
    const double length = r.number(r.required(n, "length", what), what + ".length");
    const double width = r.number(r.required(n, "width", what), what + ".width");
    if (!(length > 0.0) || !(width > 0.0)) r.fail(n, what + ": length and width must be > 0");
    poly = {{-length / 2, -width / 2}, {length / 2, -width / 2}, {length / 2, width / 2}, {-length / 2, width / 2}};
  }
  return poly;
}

/// A scalar that names something: valid UTF-8 without control characters (world::name_problem).
std::string checked_name(const YAML::Node& n, const Reader& r, const std::string& what) {
  std::string name = r.scalar(n, what);
  if (const auto bad = world::name_problem(name)) r.fail(n, what + " '" + world::printable(name) + "' " + *bad);
  return name;
}

std::size_t find_link(const RobotModel& model, const YAML::Node& n, const Reader& r, const std::string& what) {
  const std::string name = r.scalar(n, what);
  if (const auto i = model.find_link(name)) return *i;
  r.fail(n, what + ": unknown link '" + world::printable(name) + "' (not in " + model.urdf_file().filename().string() +
                ")");
}

std::size_t find_joint(const RobotModel& model, const YAML::Node& n, const Reader& r, const std::string& what) {
  const std::string name = r.scalar(n, what);
  if (const auto i = model.find_joint(name)) return *i;
  r.fail(n, what + ": unknown joint '" + world::printable(name) + "' (not in " + model.urdf_file().filename().string() +
                ")");
}

/// One entry of end_effectors:.
EndEffector read_end_effector(const YAML::Node& key, const YAML::Node& n, const Reader& r, const RobotModel& model) {
  EndEffector ee;
  ee.name = checked_name(key, r, "end effector name");
  const std::string what = "end effector '" + ee.name + "'";
  r.expect_map(n, what);
  r.only_keys(n, {"link", "kind", "origin", "sole"}, what);
  ee.link = find_link(model, r.required(n, "link", what), r, what);
  const std::string kind = r.scalar(r.required(n, "kind", what), what + ".kind");
  if (kind == "foot") {
    ee.kind = EndEffectorKind::Foot;
  } else if (kind == "hand") {
    ee.kind = EndEffectorKind::Hand;
  } else {
    r.fail(n["kind"], what + ": kind must be foot or hand, not '" + world::printable(kind) + "'");
  }
  if (n["origin"]) ee.frame = read_origin(n["origin"], r, what + ".origin");
  if (ee.kind == EndEffectorKind::Foot) {
    ee.contact_polygon = read_sole(r.required(n, "sole", what), r, what + ".sole");
  } else {
    if (n["sole"]) r.fail(n["sole"], what + ": only feet have a sole");
    ee.contact_polygon = {Eigen::Vector2d::Zero()};
  }
  return ee;
}

void read_end_effectors(const YAML::Node& root, const Reader& r, const RobotModel& model, RobotDescription& d) {
  const YAML::Node ees = r.required(root, "end_effectors", "robot description");
  r.expect_map(ees, "end_effectors");
  for (auto it = ees.begin(); it != ees.end(); ++it) {
    EndEffector ee = read_end_effector(it->first, it->second, r, model);  // copies: it-> is a temporary proxy
    if (d.find_end_effector(ee.name)) r.fail(it->first, "end effector '" + ee.name + "' is defined twice");
    d.end_effectors.push_back(std::move(ee));
  }
}

/// The chain of limb `l` (limbs: refer to end effectors, read first).
void read_limb(Limb l, const YAML::Node& limbs, const Reader& r, const RobotModel& model, RobotDescription& d,
               std::set<std::size_t>& used_joints) {
  const char* lname = to_string(l);
  const std::string what = std::string("limb '") + lname + "'";
  const YAML::Node n = limbs[lname];
  if (!n)
    r.fail(limbs,
           std::string("limbs: '") + lname + "' is missing (a humanoid has left_leg, right_leg, left_arm, right_arm)");
  r.expect_map(n, what);
  r.only_keys(n, {"joints", "end_effector"}, what);
  LimbChain& chain = d.limbs[static_cast<std::size_t>(l)];
  chain.name = lname;
  const YAML::Node jn = r.required(n, "joints", what);
  if (!jn.IsSequence() || jn.size() == 0) r.fail(jn, what + ": joints must be a non-empty list");
  if (jn.size() > 16) r.fail(jn, what + ": at most 16 joints per limb");
  for (const YAML::Node& e : jn) {
    const std::size_t j = find_joint(model, e, r, what);
    const Joint& joint = model.joint(j);
    if (!joint.active()) r.fail(e, what + ": joint '" + joint.name + "' is fixed");
    if (!used_joints.insert(j).second)
      r.fail(e, what + ": joint '" + joint.name + "' belongs to another limb or is listed twice");
    if (!chain.joints.empty()) {
      const Joint& prev = model.joint(chain.joints.back());
      if (!model.is_ancestor(prev.child_link, joint.parent_link)) {
        r.fail(e, what + ": joint '" + joint.name + "' is not below joint '" + prev.name +
                      "' in the tree (list the joints root to tip)");
      }
    }
    chain.joints.push_back(j);
    chain.dofs.push_back(joint.dof);
  }
  const YAML::Node een = r.required(n, "end_effector", what);
  const std::string ee_name = r.scalar(een, what + ".end_effector");
  const auto ee = d.find_end_effector(ee_name);
  if (!ee) r.fail(een, what + ": unknown end effector '" + ee_name + "'");
  const EndEffectorKind want =
      (l == Limb::LeftLeg || l == Limb::RightLeg) ? EndEffectorKind::Foot : EndEffectorKind::Hand;
  if (d.end_effectors[*ee].kind != want) {
    r.fail(een,
           what + ": end effector '" + ee_name + "' must be a " + (want == EndEffectorKind::Foot ? "foot" : "hand"));
  }
  chain.end_effector = *ee;
  const Joint& last = model.joint(chain.joints.back());
  const std::size_t ee_link = d.end_effectors[*ee].link;
  if (!model.is_ancestor(last.child_link, ee_link)) {
    r.fail(een, what + ": end effector link '" + model.link(ee_link).name + "' is not below joint '" + last.name + "'");
  }
  chain.root_link = model.joint(chain.joints.front()).parent_link;
  // The whole path root_link -> end effector link; every active joint on it must be listed.
  for (std::size_t k = ee_link; k != chain.root_link; k = model.link(k).parent_link) {
    const std::size_t j = model.link(k).parent_joint;
    const Joint& joint = model.joint(j);
    if (joint.active() && std::find(chain.joints.begin(), chain.joints.end(), j) == chain.joints.end()) {
      r.fail(jn, what + ": joint '" + joint.name + "' lies on the limb but is not listed");
    }
    chain.path.push_back(j);
  }
  std::reverse(chain.path.begin(), chain.path.end());
}

void read_limbs(const YAML::Node& root, const Reader& r, const RobotModel& model, RobotDescription& d,
                std::set<std::size_t>& used_joints) {
  const YAML::Node limbs = r.required(root, "limbs", "robot description");
  r.expect_map(limbs, "limbs");
  r.only_keys(limbs, {"left_leg", "right_leg", "left_arm", "right_arm"}, "limbs");
  for (const Limb l : kAllLimbs) read_limb(l, limbs, r, model, d, used_joints);
}

void read_torso(const YAML::Node& root, const Reader& r, const RobotModel& model, RobotDescription& d,
                std::set<std::size_t>& used_joints) {
  const YAML::Node torso = r.required(root, "torso_joints", "robot description");
  if (!torso.IsSequence() || torso.size() == 0) r.fail(torso, "torso_joints must be a non-empty list");
  for (const YAML::Node& e : torso) {
    const std::size_t j = find_joint(model, e, r, "torso_joints");
    if (!model.joint(j).active()) r.fail(e, "torso_joints: joint '" + model.joint(j).name + "' is fixed");
    if (!used_joints.insert(j).second) {
      r.fail(e, "torso_joints: joint '" + model.joint(j).name + "' belongs to a limb or is listed twice");
    }
    d.torso_joints.push_back(j);
  }
}

/// disabled_collisions, nominal_joints, tracking_joints and collision.
void read_options(const YAML::Node& root, const Reader& r, const RobotModel& model, RobotDescription& d) {
  // Disabled collision pairs.
  if (const YAML::Node dc = root["disabled_collisions"]) {
    if (!dc.IsSequence()) r.fail(dc, "disabled_collisions must be a list of [link, link] pairs");
    for (const YAML::Node& p : dc) {
      if (!p.IsSequence() || p.size() != 2) r.fail(p, "disabled_collisions: an entry must be [link, link]");
      const std::size_t a = find_link(model, p[0], r, "disabled_collisions");
      const std::size_t b = find_link(model, p[1], r, "disabled_collisions");
      if (a == b) r.fail(p, "disabled_collisions: a link paired with itself");
      d.disabled_collisions.emplace_back(std::min(a, b), std::max(a, b));
    }
  }

  // Nominal pose, and the tracking phase's changes to it (both: joint -> value within the limits).
  auto read_joints = [&](const char* key, std::vector<std::pair<std::size_t, double>>& out) {
    const YAML::Node nj = root[key];
    if (!nj) return;
    r.expect_map(nj, key);
    for (auto it = nj.begin(); it != nj.end(); ++it) {
      const std::size_t j = find_joint(model, it->first, r, key);
      const Joint& joint = model.joint(j);
      if (!joint.active()) r.fail(it->first, std::string(key) + ": joint '" + joint.name + "' is fixed");
      const double v = r.number(it->second, std::string(key) + "." + joint.name);
      if (v < joint.lower || v > joint.upper) {
        r.fail(it->second, std::string(key) + ": " + joint.name + " = " + it->second.Scalar() +
                               " is outside its limits [" + std::to_string(joint.lower) + ", " +
                               std::to_string(joint.upper) + "]");
      }
      out.emplace_back(joint.dof, v);
    }
  };
  read_joints("nominal_joints", d.nominal_joints);
  read_joints("tracking_joints", d.tracking_joints);

  // Fast collision geometry.
  if (const YAML::Node c = root["collision"]) {
    r.expect_map(c, "collision");
    r.only_keys(c, {"max_capsules_per_mesh", "capsule_padding"}, "collision");
    if (c["max_capsules_per_mesh"]) {
      const double k = r.number(c["max_capsules_per_mesh"], "collision.max_capsules_per_mesh");
      if (k != std::floor(k) || k < 1 || k > 8)
        r.fail(c["max_capsules_per_mesh"], "collision.max_capsules_per_mesh must be 1..8");
      d.capsule_fit.max_capsules = static_cast<int>(k);
    }
    if (c["capsule_padding"]) {
      const double pad = r.number(c["capsule_padding"], "collision.capsule_padding");
      if (pad < 0.0) r.fail(c["capsule_padding"], "collision.capsule_padding must be >= 0");
      d.capsule_fit.padding = pad;
    }
  }
}

}  // namespace

std::filesystem::path description_urdf(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  const Reader r(file.string());
  const YAML::Node root = parse_yaml(text, file.string());
  if (!root.IsMap()) r.fail(root, "a robot description must be a mapping");
  return urdf_of(root, r, file);
}

RobotDescription load_robot_description(const std::filesystem::path& file, const RobotModel& model) {
  return parse_robot_description(read_file(file), file, model);
}

RobotDescription parse_robot_description(const std::string& yaml, const std::filesystem::path& file,
                                         const RobotModel& model) {
  const Reader r(file.string());
  const YAML::Node root = parse_yaml(yaml, file.string());
  if (!root.IsMap()) r.fail(root, "a robot description must be a mapping");
  r.only_keys(root,
              {"name", "urdf", "torso_joints", "limbs", "end_effectors", "disabled_collisions", "nominal_joints",
               "tracking_joints", "collision"},
              "robot description");

  RobotDescription d;
  d.file = file;
  d.urdf = urdf_of(root, r, file);
  d.name = root["name"] ? checked_name(root["name"], r, "name") : model.name();

  read_end_effectors(root, r, model, d);
  std::set<std::size_t> used_joints;
  read_limbs(root, r, model, d, used_joints);
  read_torso(root, r, model, d, used_joints);
  read_options(root, r, model, d);
  return d;
}

}  // namespace mrmha::robot
