#include "mrmha/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "mrmha/robot/robot_error.h"
#include "mrmha/world/input_text.h"

#include "console_bridge/console.h"
#include "urdf_scan.h"

namespace mrmha::robot {

const char* to_string(JointType t) noexcept {
  switch (t) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "?";
}

Eigen::Isometry3d Joint::transform(double q) const {
  switch (type) {
    case JointType::Revolute:
    case JointType::Continuous: return origin * Eigen::AngleAxisd(q, axis);
    case JointType::Prismatic: return origin * Eigen::Translation3d(q * axis);
    case JointType::Fixed: break;
  }
  return origin;
}

std::vector<std::string> RobotModel::dof_names() const {
  std::vector<std::string> out;
  out.reserve(dof_joints_.size());
  for (const std::size_t j : dof_joints_) out.push_back(joints_[j].name);
  return out;
}

std::optional<std::size_t> RobotModel::find_link(std::string_view link_name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == link_name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> RobotModel::find_joint(std::string_view joint_name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == joint_name) return i;
  }
  return std::nullopt;
}

std::size_t RobotModel::link_index(std::string_view link_name) const {
  if (const auto i = find_link(link_name)) return *i;
  throw std::invalid_argument("robot '" + name_ + "' has no link '" + std::string(link_name) + "'");
}

std::size_t RobotModel::joint_index(std::string_view joint_name) const {
  if (const auto i = find_joint(joint_name)) return *i;
  throw std::invalid_argument("robot '" + name_ + "' has no joint '" + std::string(joint_name) + "'");
}

bool RobotModel::is_ancestor(std::size_t ancestor, std::size_t link) const {
  for (std::size_t l = link; l != kNone; l = links_.at(l).parent_link) {
    if (l == ancestor) return true;
  }
  return false;
}

Configuration RobotModel::zero_configuration() const {
  Configuration q;
  q.joints = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dof_count()));
  clamp_to_limits(q);
  return q;
}

bool RobotModel::within_limits(const Configuration& q, double tolerance) const {
  if (q.joints.size() != lower_.size() || !q.joints.allFinite()) return false;
  return (q.joints.array() >= lower_.array() - tolerance).all() &&
         (q.joints.array() <= upper_.array() + tolerance).all();
}

void RobotModel::clamp_to_limits(Configuration& q) const {
  if (q.joints.size() != lower_.size())
    throw std::invalid_argument("clamp_to_limits: configuration has the wrong size");
  q.joints = q.joints.cwiseMax(lower_).cwiseMin(upper_);
}

void RobotModel::forward_kinematics(const Configuration& q, std::vector<Eigen::Isometry3d>& poses) const {
  if (static_cast<std::size_t>(q.joints.size()) != dof_count()) {
    throw std::invalid_argument("forward_kinematics: configuration has " + std::to_string(q.joints.size()) +
                                " joint values, robot '" + name_ + "' has " + std::to_string(dof_count()));
  }
  poses.resize(links_.size());
  poses[0] = q.base;
  for (std::size_t i = 1; i < links_.size(); ++i) {
    const Joint& j = joints_[i - 1];
    const double v = j.dof == kNone ? 0.0 : q.joints[static_cast<Eigen::Index>(j.dof)];
    poses[i] = poses[j.parent_link] * j.transform(v);
  }
}

Eigen::Vector3d RobotModel::center_of_mass(std::span<const Eigen::Isometry3d> poses) const {
  if (poses.size() != links_.size()) throw std::invalid_argument("center_of_mass: one pose per link expected");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < links_.size(); ++i) sum += links_[i].mass * (poses[i] * links_[i].com);
  return total_mass_ > 0.0 ? Eigen::Vector3d(sum / total_mass_) : Eigen::Vector3d::Zero();
}

namespace {

std::size_t line_of(const std::map<std::string, std::size_t>& m, const std::string& name) {
  const auto it = m.find(name);
  return it == m.end() ? 0 : it->second;
}

// urdfdom reports through console_bridge; collect its messages for the error
// text instead of letting them go to stderr. The handler is process-global,
// hence the mutex (loading a robot is rare).
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::mutex& console_mutex() {
  static std::mutex m;
  return m;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  Eigen::Quaterniond r(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  if (r.norm() > 0.0) r.normalize();
  t.linear() = r.toRotationMatrix();
  return t;
}

std::vector<std::string> split_path_list(const char* s) {
  std::vector<std::string> out;
  if (s == nullptr) return out;
  std::string cur;
  for (const char* c = s; *c != '\0'; ++c) {
    if (*c == ':') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += *c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

/// Resolves a URDF mesh filename; `tried` lists the candidates on failure.
std::optional<std::filesystem::path> resolve_mesh(const std::string& uri, const std::filesystem::path& urdf_dir,
                                                  std::string& tried) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (uri.starts_with(kPackage)) {
    const std::string rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string pkg = rest.substr(0, slash);
    const std::string inner = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    for (const std::string& dir : split_path_list(std::getenv("ROS_PACKAGE_PATH"))) {
      const fs::path d(dir);
      candidates.push_back(d / pkg / inner);
      if (d.filename() == pkg) candidates.push_back(d / inner);
    }
    for (fs::path a = urdf_dir; !a.empty(); a = a.parent_path()) {
      if (a.filename() == pkg) candidates.push_back(a / inner);
      candidates.push_back(a / pkg / inner);
      if (a == a.parent_path()) break;
    }
  } else {
    fs::path p(uri.starts_with(kFile) ? uri.substr(kFile.size()) : uri);
    candidates.push_back(p.is_absolute() ? p : urdf_dir / p);
  }
  std::error_code ec;
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c.lexically_normal();
  }
  tried.clear();
  for (std::size_t i = 0; i < candidates.size() && i < 4; ++i) {
    if (i > 0) tried += ", ";
    tried += candidates[i].lexically_normal().string();
  }
  if (candidates.size() > 4) tried += ", ...";
  return std::nullopt;
}

/// urdfdom's model of the (already scanned) text; its console_bridge messages become the error text.
urdf::ModelInterfaceSharedPtr run_urdfdom(const std::string& xml, const std::string& fname) {
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    const std::lock_guard<std::mutex> lock(console_mutex());
    CaptureHandler capture;
    console_bridge::useOutputHandler(&capture);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      model.reset();
      messages = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    if (messages.empty()) messages = capture.text();
  }
  if (!model || !model->getRoot()) {
    throw RobotError(fname, 0, "not a valid URDF" + (messages.empty() ? std::string() : ": " + messages));
  }
  return model;
}

/// The joint above a link, as urdfdom read it; its numbers were checked by scan_urdf.
Joint read_joint(const urdf::Joint& uj, const detail::UrdfLines& lines, const std::string& fname) {
  Joint joint;
  joint.name = uj.name;
  joint.line = line_of(lines.joints, uj.name);
  joint.origin = to_isometry(uj.parent_to_joint_origin_transform);
  joint.axis = Eigen::Vector3d(uj.axis.x, uj.axis.y, uj.axis.z);
  switch (uj.type) {
    case urdf::Joint::REVOLUTE: joint.type = JointType::Revolute; break;
    case urdf::Joint::CONTINUOUS: joint.type = JointType::Continuous; break;
    case urdf::Joint::PRISMATIC: joint.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED: joint.type = JointType::Fixed; break;
    default:
      throw RobotError(fname, joint.line,
                       "joint '" + uj.name + "': floating and planar joints inside the tree are not supported");
  }
  if (lines.mimic.contains(uj.name) || uj.mimic) {
    throw RobotError(fname, joint.line, "joint '" + uj.name + "': mimic joints are not supported");
  }
  if (!joint.active()) return joint;
  if (!joint.axis.allFinite() || joint.axis.norm() < 1e-12) {
    throw RobotError(fname, joint.line, "joint '" + uj.name + "': axis must be a non-zero vector");
  }
  joint.axis.normalize();
  if (joint.type != JointType::Continuous) {
    if (!uj.limits) throw RobotError(fname, joint.line, "joint '" + uj.name + "': <limit> is missing");
    joint.lower = uj.limits->lower;
    joint.upper = uj.limits->upper;
    if (!(joint.lower <= joint.upper) || !std::isfinite(joint.lower) || !std::isfinite(joint.upper)) {
      throw RobotError(fname, joint.line, "joint '" + uj.name + "': limits must be finite with lower <= upper");
    }
  }
  return joint;
}

struct ShapeContext {
  const std::string& fname;
  const std::filesystem::path& urdf_dir;
  const UrdfLoadOptions& options;
};

/// One <collision> element of a link (urdfdom's), its mesh loaded when options.load_meshes.
CollisionShape read_collision(const urdf::Collision& uc, const std::string& where, std::size_t line,
                              const ShapeContext& ctx) {
  CollisionShape shape;
  shape.line = line;
  shape.origin = to_isometry(uc.origin);
  if (!uc.geometry) throw RobotError(ctx.fname, shape.line, where + "no geometry");
  switch (uc.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = dynamic_cast<const urdf::Box&>(*uc.geometry);
      shape.type = ShapeType::Box;
      shape.box_size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      if (!shape.box_size.allFinite() || (shape.box_size.array() <= 0.0).any()) {
        throw RobotError(ctx.fname, shape.line, where + "box sizes must be > 0");
      }
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cy = dynamic_cast<const urdf::Cylinder&>(*uc.geometry);
      shape.type = ShapeType::Cylinder;
      shape.radius = cy.radius;
      shape.length = cy.length;
      if (!(shape.radius > 0.0) || !(shape.length > 0.0) || !std::isfinite(shape.radius + shape.length)) {
        throw RobotError(ctx.fname, shape.line, where + "cylinder radius and length must be > 0");
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sp = dynamic_cast<const urdf::Sphere&>(*uc.geometry);
      shape.type = ShapeType::Sphere;
      shape.radius = sp.radius;
      if (!(shape.radius > 0.0) || !std::isfinite(shape.radius)) {
        throw RobotError(ctx.fname, shape.line, where + "sphere radius must be > 0");
      }
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = dynamic_cast<const urdf::Mesh&>(*uc.geometry);
      shape.type = ShapeType::Mesh;
      std::string tried;
      const auto resolved = resolve_mesh(m.filename, ctx.urdf_dir, tried);
      if (!resolved) {
        throw RobotError(
            ctx.fname, shape.line,
            where + "mesh file '" + world::printable(m.filename, 200) + "' not found (looked for " + tried + ")");
      }
      shape.mesh_file = *resolved;
      if (ctx.options.load_meshes) {
        try {
          shape.mesh = std::make_shared<const TriangleMesh>(
              load_mesh(*resolved, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z)));
        } catch (const RobotError& e) {
          throw RobotError(
              ctx.fname, shape.line,
              where + "mesh " + e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " + e.message());
        }
      }
      break;
    }
    default: throw RobotError(ctx.fname, shape.line, where + "unknown geometry type");
  }
  return shape;
}

}  // namespace

RobotModel parse_urdf(const std::string& xml, const std::filesystem::path& file, const UrdfLoadOptions& options) {
  const std::string fname = file.string();
  // Depth, DOCTYPE, names, numbers and the tree are checked before urdfdom sees the text.
  const detail::UrdfLines lines = detail::scan_urdf(xml, fname);
  const urdf::ModelInterfaceSharedPtr model = run_urdfdom(xml, fname);

  RobotModel out;
  out.name_ = model->getName();
  out.urdf_file_ = file;
  const std::filesystem::path urdf_dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  const ShapeContext shapes{fname, urdf_dir, options};

  // Depth-first, children in joint-name order. scan_urdf made sure the links form a tree, so
  // every link is visited once.
  struct Item {
    urdf::LinkConstSharedPtr link;
    urdf::JointConstSharedPtr joint;  // parent joint (null for the root)
    std::size_t parent;
  };
  std::vector<Item> stack{{model->getRoot(), nullptr, kNone}};
  while (!stack.empty()) {
    Item item = stack.back();
    stack.pop_back();
    const urdf::Link& ul = *item.link;
    const std::size_t index = out.links_.size();
    Link link;
    link.name = ul.name;
    link.parent_link = item.parent;
    link.line = line_of(lines.links, ul.name);
    if (ul.inertial) {
      link.mass = ul.inertial->mass;
      if (!std::isfinite(link.mass) || link.mass < 0.0) {
        throw RobotError(fname, link.line, "link '" + ul.name + "': mass must be finite and >= 0");
      }
      const auto& p = ul.inertial->origin.position;
      link.com = Eigen::Vector3d(p.x, p.y, p.z);
    }
    if (item.joint) {
      Joint joint = read_joint(*item.joint, lines, fname);
      joint.parent_link = item.parent;
      joint.child_link = index;
      if (joint.active()) {
        joint.dof = out.dof_joints_.size();
        out.dof_joints_.push_back(out.joints_.size());
      }
      link.parent_joint = out.joints_.size();
      out.links_.at(item.parent).child_links.push_back(index);
      link.body = joint.active() ? out.body_count_++ : out.links_.at(item.parent).body;
      out.joints_.push_back(std::move(joint));
    } else {
      link.body = out.body_count_++;
    }

    const auto line_it = lines.collisions.find(ul.name);
    for (std::size_t c = 0; c < ul.collision_array.size(); ++c) {
      const std::size_t line =
          line_it != lines.collisions.end() && c < line_it->second.size() ? line_it->second[c] : link.line;
      const std::string where = "link '" + ul.name + "': collision " + std::to_string(c) + ": ";
      link.collision.push_back(read_collision(*ul.collision_array[c], where, line, shapes));
    }

    out.total_mass_ += link.mass;
    out.links_.push_back(std::move(link));
    // Children in reverse name order on the stack, so they pop in name order.
    std::vector<urdf::JointConstSharedPtr> children(ul.child_joints.begin(), ul.child_joints.end());
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name > b->name; });
    for (const auto& j : children) {
      const auto child = model->getLink(j->child_link_name);
      if (!child)
        throw RobotError(fname, line_of(lines.joints, j->name), "joint '" + j->name + "': child link missing");
      stack.push_back({child, j, index});
    }
  }

  const auto n = static_cast<Eigen::Index>(out.dof_joints_.size());
  out.lower_.resize(n);
  out.upper_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Joint& j = out.joints_[out.dof_joints_[static_cast<std::size_t>(i)]];
    out.lower_[i] = j.lower;
    out.upper_[i] = j.upper;
  }
  return out;
}

RobotModel load_urdf(const std::filesystem::path& urdf_file, const UrdfLoadOptions& options) {
  // Regular files of at most world::kMaxInputFileBytes only (not /dev/zero, a directory, a FIFO).
  return parse_urdf(world::read_input_file(urdf_file, "URDF file"), urdf_file, options);
}

}  // namespace mrmha::robot
