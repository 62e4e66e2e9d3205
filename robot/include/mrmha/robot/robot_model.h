#pragma once
// RobotModel: the kinematic tree of a robot read from URDF (urdfdom), with its
// inertials, joint limits and collision geometry (meshes already loaded and
// validated). Immutable after loading; every const member is thread-safe.
//
// Conventions:
//  * links() is in topological order: links()[0] is the URDF root, every link
//    comes after its parent (depth first, children in joint-name order).
//  * The root link is the floating base: its world pose is Configuration::base.
//  * Active joints (revolute, continuous, prismatic) are numbered in link
//    order; that is the order of Configuration::joints ("the fixed joint
//    order"), see dof_names(). Fixed joints have no number.
//  * A joint's frame is its parent link's frame times origin; at q = 0 the
//    child link's frame is the joint frame; the motion is a rotation about
//    (revolute) or translation along (prismatic) the unit axis in that frame.
//  * Floating and planar joints inside the tree are refused (RobotError), and
//    so are mimic joints: a humanoid's base is floating by construction.
//
// Meshes: a mesh filename relative to nothing is resolved against the URDF's
// directory; "file://" is stripped; "package://PKG/rest" is looked up in
// ROS_PACKAGE_PATH (PKG/rest under each entry) and then in the ancestors of the
// URDF's directory (a directory named PKG). A mesh that cannot be found,
// read, or that has no triangles or non-finite vertices throws RobotError with
// the URDF's file and the line of the <mesh> element.

#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/robot/configuration.h"
#include "mrmha/robot/mesh.h"

namespace mrmha::robot {

inline constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Limits of the URDFs load_urdf() reads (docs/robot.md, "URDF loading"), checked before
// urdfdom sees the text, each refused at its line.
/// XML elements nest at most this deep (a URDF needs 5).
inline constexpr std::size_t kMaxUrdfDepth = 64;
/// At most this many links (Atlas has 34; the self-collision pairs grow with the square).
inline constexpr std::size_t kMaxUrdfLinks = 1000;
/// Origins (|x|, |y|, |z|) and shape sizes are at most this many metres.
inline constexpr double kMaxUrdfLength = 100.0;
/// Origin angles (|roll|, |pitch|, |yaw|) are at most this many radians.
inline constexpr double kMaxUrdfAngle = 100.0;
/// A link's mass is in [0, kMaxUrdfMass] kg, its inertia entries at most kMaxUrdfInertia in magnitude
/// (diagonal entries >= 0).
inline constexpr double kMaxUrdfMass = 1e6;
inline constexpr double kMaxUrdfInertia = 1e6;
/// Mesh scale factors are in [kMinUrdfMeshScale, kMaxUrdfMeshScale] in magnitude.
inline constexpr double kMinUrdfMeshScale = 1e-6;
inline constexpr double kMaxUrdfMeshScale = 1e3;

enum class JointType { Fixed, Revolute, Continuous, Prismatic };
[[nodiscard]] const char* to_string(JointType t) noexcept;

enum class ShapeType { Box, Cylinder, Sphere, Mesh };

/// One <collision> element of a link.
struct CollisionShape {
  ShapeType type = ShapeType::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();        // Box: full side lengths
  double radius = 0.0;                                       // Cylinder (axis = shape z), Sphere
  double length = 0.0;                                       // Cylinder
  std::shared_ptr<const TriangleMesh> mesh;                  // Mesh: scaled, in the shape frame
  std::filesystem::path mesh_file;                           // Mesh: the resolved file
  std::size_t line = 0;                                      // line in the URDF (0: unknown)
};

struct Link {
  std::string name;
  std::size_t parent_joint = kNone;  // kNone for the root
  std::size_t parent_link = kNone;
  std::vector<std::size_t> child_links;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // centre of mass in the link frame
  std::vector<CollisionShape> collision;
  std::size_t body = 0;  // links joined by fixed joints share one rigid body number
  std::size_t line = 0;  // line of <link> in the URDF
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  std::size_t parent_link = kNone;
  std::size_t child_link = kNone;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  std::size_t dof = kNone;  // index into Configuration::joints, kNone when fixed
  std::size_t line = 0;

  [[nodiscard]] bool active() const noexcept { return type != JointType::Fixed; }
  /// The transform parent link frame -> child link frame at joint value q.
  [[nodiscard]] Eigen::Isometry3d transform(double q) const;
};

struct UrdfLoadOptions {
  bool load_meshes = true;  // false: mesh shapes keep only their file names (no I/O)
};

class RobotModel {
 public:
  RobotModel() = default;
  // Movable and copyable: a value (meshes are shared, immutable).

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::filesystem::path& urdf_file() const noexcept { return urdf_file_; }
  [[nodiscard]] std::span<const Link> links() const noexcept { return links_; }
  [[nodiscard]] std::span<const Joint> joints() const noexcept { return joints_; }
  [[nodiscard]] const Link& link(std::size_t i) const { return links_.at(i); }
  [[nodiscard]] const Joint& joint(std::size_t i) const { return joints_.at(i); }
  [[nodiscard]] std::size_t root() const noexcept { return 0; }

  /// Number of active joints (the size of Configuration::joints).
  [[nodiscard]] std::size_t dof_count() const noexcept { return dof_joints_.size(); }
  /// Degrees of freedom with the floating base: 6 + dof_count().
  [[nodiscard]] std::size_t total_dof() const noexcept { return 6 + dof_count(); }
  /// The joint (index into joints()) of configuration entry `dof`.
  [[nodiscard]] std::size_t dof_joint(std::size_t dof) const { return dof_joints_.at(dof); }
  [[nodiscard]] std::vector<std::string> dof_names() const;
  [[nodiscard]] const Eigen::VectorXd& lower_limits() const noexcept { return lower_; }
  [[nodiscard]] const Eigen::VectorXd& upper_limits() const noexcept { return upper_; }

  [[nodiscard]] std::optional<std::size_t> find_link(std::string_view name) const;
  [[nodiscard]] std::optional<std::size_t> find_joint(std::string_view name) const;
  /// Like find_*, throwing std::invalid_argument naming the missing one.
  [[nodiscard]] std::size_t link_index(std::string_view name) const;
  [[nodiscard]] std::size_t joint_index(std::string_view name) const;

  [[nodiscard]] double total_mass() const noexcept { return total_mass_; }
  [[nodiscard]] std::size_t body_count() const noexcept { return body_count_; }
  /// Whether `ancestor` lies on the path from the root to `link` (a link is its own ancestor).
  [[nodiscard]] bool is_ancestor(std::size_t ancestor, std::size_t link) const;

  /// All joints at 0, clamped into their limits; base at the identity.
  [[nodiscard]] Configuration zero_configuration() const;
  /// Whether q has the right size, finite values and every joint within its limits (+ tolerance).
  [[nodiscard]] bool within_limits(const Configuration& q, double tolerance = 0.0) const;
  /// q's joints clamped into their limits.
  void clamp_to_limits(Configuration& q) const;

  /// World pose of every link (poses.size() becomes links().size()).
  /// Throws std::invalid_argument when q.joints has the wrong size.
  void forward_kinematics(const Configuration& q, std::vector<Eigen::Isometry3d>& poses) const;

  /// Centre of mass in the world of the robot whose links are at `poses`
  /// (from forward_kinematics). The origin when the robot has no mass.
  [[nodiscard]] Eigen::Vector3d center_of_mass(std::span<const Eigen::Isometry3d> poses) const;

 private:
  friend RobotModel load_urdf(const std::filesystem::path&, const UrdfLoadOptions&);
  friend RobotModel parse_urdf(const std::string&, const std::filesystem::path&, const UrdfLoadOptions&);

  std::string name_;
  std::filesystem::path urdf_file_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;  // joints_[i] is the parent joint of links_[i + 1]
  std::vector<std::size_t> dof_joints_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  double total_mass_ = 0.0;
  std::size_t body_count_ = 0;
};

/// Reads a URDF file (meshes relative to its directory). Throws RobotError.
[[nodiscard]] RobotModel load_urdf(const std::filesystem::path& urdf_file, const UrdfLoadOptions& options = {});
/// Parses URDF text; `file` names it in errors and anchors relative mesh paths.
[[nodiscard]] RobotModel parse_urdf(const std::string& xml, const std::filesystem::path& file,
                                    const UrdfLoadOptions& options = {});

}  // namespace mrmha::robot
