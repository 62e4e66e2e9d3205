// Loading robots: Atlas v3 with its real joint counts and limits, meshes
// (relative paths, scale, package://, file://, STL and Collada), and every kind
// of malformed URDF, mesh or description: a RobotError "FILE:LINE: what", never a crash.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/mesh.h"
#include "mrmha/robot/robot.h"
#include "mrmha/robot/robot_description.h"

#include "robot_test_support.h"

namespace mrmha::robot {
namespace {

using testing::error_of;
using testing::kAtlasUrdf;
using testing::kRobots;

// ---------------------------------------------------------------------------
// Atlas v3 (dart-doc)
// ---------------------------------------------------------------------------

TEST(AtlasModel, JointAndLinkCounts) {
  const RobotModel& m = testing::atlas().model();
  EXPECT_EQ(m.name(), "drc_skeleton");
  EXPECT_EQ(m.link(m.root()).name, "pelvis");
  EXPECT_EQ(m.links().size(), 34u);
  EXPECT_EQ(m.joints().size(), 33u);
  int revolute = 0;
  int fixed = 0;
  for (const Joint& j : m.joints()) {
    if (j.type == JointType::Revolute) ++revolute;
    if (j.type == JointType::Fixed) ++fixed;
  }
  EXPECT_EQ(revolute, 27);  // the 27 revolute joints
  EXPECT_EQ(fixed, 6);      // three situational-awareness cameras and their optical frames
  EXPECT_EQ(m.dof_count(), 27u);
  EXPECT_EQ(m.total_dof(), 33u);  // with the floating base
  EXPECT_NEAR(m.total_mass(), 146.554, 1e-9);
  EXPECT_EQ(m.body_count(), 28u);  // pelvis + 27 moving bodies (cameras are fixed to utorso)
}

TEST(AtlasModel, JointLimitsFromTheUrdf) {
  const RobotModel& m = testing::atlas().model();
  struct Expect {
    const char* name;
    double lower, upper;
  };
  for (const Expect& e :
       {Expect{"l_leg_kny", 0.0, 2.38569}, Expect{"r_leg_hpz", -1.22173, 0.174533},
        Expect{"l_leg_hpz", -0.174533, 1.22173}, Expect{"back_bky", -0.610691, 0.438427},
        Expect{"l_arm_shy", -1.5708, 0.785398}, Expect{"r_arm_elx", -2.35619, 0.0}, Expect{"l_leg_aky", -1.0, 0.7}}) {
    const Joint& j = m.joint(m.joint_index(e.name));
    EXPECT_EQ(j.type, JointType::Revolute) << e.name;
    EXPECT_DOUBLE_EQ(j.lower, e.lower) << e.name;
    EXPECT_DOUBLE_EQ(j.upper, e.upper) << e.name;
    EXPECT_DOUBLE_EQ(m.lower_limits()[static_cast<Eigen::Index>(j.dof)], e.lower) << e.name;
  }
  // l_arm_shy turns about a tilted axis (0, 0.5, 0.866), normalised.
  EXPECT_TRUE(m.joint(m.joint_index("l_arm_shy")).axis.isApprox(Eigen::Vector3d(0, 0.5, 0.866025).normalized(), 1e-9));
}

TEST(AtlasModel, CollisionMeshesLoaded) {
  const Robot& r = testing::atlas();
  const RobotModel& m = r.model();
  std::size_t shapes = 0;
  for (const Link& l : m.links()) {
    for (const CollisionShape& s : l.collision) {
      ++shapes;
      EXPECT_EQ(s.type, ShapeType::Mesh) << l.name;
      ASSERT_TRUE(s.mesh) << l.name;
      EXPECT_FALSE(s.mesh->empty()) << l.name;
      EXPECT_EQ(s.mesh_file.extension(), ".stl") << l.name;
    }
  }
  EXPECT_EQ(shapes, 29u);  // 28 links with a mesh, utorso with two (torso and backpack)
  EXPECT_EQ(m.link(m.link_index("utorso")).collision.size(), 2u);
  EXPECT_EQ(m.link(m.link_index("l_foot")).collision.front().mesh->triangles.size(), 248u);
  EXPECT_EQ(r.collision_model().exact_shapes().size(), 29u);
  // The camera links have no collision geometry.
  EXPECT_FALSE(r.collision_model().has_geometry(m.link_index("rear_situational_awareness_camera_link")));
}

TEST(AtlasModel, DescriptionResolved) {
  const Robot& r = testing::atlas();
  const RobotDescription& d = r.description();
  EXPECT_EQ(d.name, "atlas_v3");
  EXPECT_EQ(d.urdf, kAtlasUrdf);
  for (const Limb l : kAllLimbs) EXPECT_EQ(d.limb(l).joints.size(), 6u) << to_string(l);
  EXPECT_EQ(d.torso_joints.size(), 3u);
  EXPECT_EQ(r.model().link(d.limb(Limb::LeftLeg).root_link).name, "pelvis");
  EXPECT_EQ(r.model().link(d.limb(Limb::RightArm).root_link).name, "utorso");
  EXPECT_EQ(r.model().link(d.end_effector(Limb::LeftArm).link).name, "l_hand");
  EXPECT_EQ(d.end_effector(Limb::RightLeg).contact_polygon.size(), 4u);
  EXPECT_EQ(d.disabled_collisions.size(), 18u);
  // 27 + 6 + 6 + 4 + ... limb and torso joints cover all 27 revolute joints.
  std::size_t joints = d.torso_joints.size();
  for (const Limb l : kAllLimbs) joints += d.limb(l).joints.size();
  EXPECT_EQ(joints, 27u);
}

// ---------------------------------------------------------------------------
// Meshes
// ---------------------------------------------------------------------------

Eigen::AlignedBox3d bounds(const TriangleMesh& m) {
  Eigen::AlignedBox3d b;
  for (const Eigen::Vector3d& v : m.vertices) b.extend(v);
  return b;
}

TEST(Meshes, RelativeScaledAndPackagePaths) {
  const RobotModel m = load_urdf(kRobots / "test_mesh.urdf");
  const CollisionShape& scaled = m.link(m.link_index("base")).collision.at(0);
  ASSERT_TRUE(scaled.mesh);
  EXPECT_EQ(scaled.mesh->triangles.size(), 12u);
  EXPECT_TRUE(bounds(*scaled.mesh).min().isApprox(Eigen::Vector3d(-0.05, -0.1, -0.15), 1e-12));
  EXPECT_TRUE(bounds(*scaled.mesh).max().isApprox(Eigen::Vector3d(0.05, 0.1, 0.15), 1e-12));
  EXPECT_EQ(std::filesystem::weakly_canonical(scaled.mesh_file),
            std::filesystem::weakly_canonical(kRobots / "meshes" / "unit_cube.stl"));
  // package://robots/meshes/unit_cube.dae: the ancestor directory named "robots".
  // Collada: Z_UP kept as is (root transformation dropped), node translation (0, 0, 0.5) applied.
  const CollisionShape& dae = m.link(m.link_index("top")).collision.at(0);
  ASSERT_TRUE(dae.mesh);
  EXPECT_EQ(dae.mesh->triangles.size(), 12u);
  EXPECT_TRUE(bounds(*dae.mesh).min().isApprox(Eigen::Vector3d(-0.5, -0.5, 0.0), 1e-9));
  EXPECT_TRUE(bounds(*dae.mesh).max().isApprox(Eigen::Vector3d(0.5, 0.5, 1.0), 1e-9));
  EXPECT_EQ(dae.mesh_file.filename(), "unit_cube.dae");
}

TEST(Meshes, ColladaUnitIsKept) {
  // The same cube in units of 0.5 m: half the size, the node translation halved too.
  const TriangleMesh m = load_mesh(kRobots / "meshes" / "unit_cube_half_unit.dae");
  EXPECT_TRUE(bounds(m).min().isApprox(Eigen::Vector3d(-0.25, -0.25, 0.0), 1e-9));
  EXPECT_TRUE(bounds(m).max().isApprox(Eigen::Vector3d(0.25, 0.25, 0.5), 1e-9));
  // A per-axis URDF scale multiplies on top.
  const TriangleMesh s = load_mesh(kRobots / "meshes" / "unit_cube_half_unit.dae", Eigen::Vector3d(2, 1, 1));
  EXPECT_NEAR(bounds(s).max().x(), 0.5, 1e-9);
}

TEST(Meshes, AtlasColladaMatchesStl) {
  const std::filesystem::path dir = kAtlasUrdf.parent_path();
  for (const char* name : {"l_foot", "utorso", "r_hand", "pelvis"}) {
    const TriangleMesh stl = load_mesh(dir / (std::string(name) + ".stl"));
    const TriangleMesh dae = load_mesh(dir / (std::string(name) + ".dae"));
    EXPECT_TRUE(bounds(stl).min().isApprox(bounds(dae).min(), 1e-3)) << name;
    EXPECT_TRUE(bounds(stl).max().isApprox(bounds(dae).max(), 1e-3)) << name;
    // The two exports triangulate alike, up to a few degenerate faces (pelvis: 1869 vs 1871).
    EXPECT_NEAR(static_cast<double>(stl.triangles.size()), static_cast<double>(dae.triangles.size()),
                0.01 * static_cast<double>(stl.triangles.size()))
        << name;
  }
}

std::string one_mesh_urdf(const std::string& filename) {
  return "<robot name='m'><link name='base'><collision><geometry>\n<mesh filename='" + filename +
         "'/></geometry></collision></link></robot>";
}

TEST(Meshes, FileUriAndRosPackagePath) {
  const std::filesystem::path cube = std::filesystem::absolute(kRobots / "meshes" / "unit_cube.stl");
  const std::filesystem::path elsewhere = std::filesystem::temp_directory_path() / "nowhere" / "x.urdf";
  EXPECT_NO_THROW((void)parse_urdf(one_mesh_urdf("file://" + cube.string()), elsewhere));
  // package:// with no ancestor of that name: only ROS_PACKAGE_PATH can find it.
  const std::string uri = "package://robots/meshes/unit_cube.stl";
  const char* saved = std::getenv("ROS_PACKAGE_PATH");
  const std::string saved_value = saved != nullptr ? saved : "";
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_NE(error_of([&] { (void)parse_urdf(one_mesh_urdf(uri), elsewhere); }).find("not found"), std::string::npos);
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + std::filesystem::absolute(kRobots).parent_path().string()).c_str(),
           1);
  EXPECT_NO_THROW((void)parse_urdf(one_mesh_urdf(uri), elsewhere));
  if (saved != nullptr) {
    ::setenv("ROS_PACKAGE_PATH", saved_value.c_str(), 1);
  } else {
    ::unsetenv("ROS_PACKAGE_PATH");
  }
}

TEST(Meshes, ValidationRefusesEmptyNonFiniteAndBadIndices) {
  TriangleMesh m;
  EXPECT_NE(error_of([&] { validate_mesh(m, "code"); }).find("code:0: mesh has no triangles"), std::string::npos);
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 3}};
  EXPECT_NE(error_of([&] { validate_mesh(m, "code"); }).find("refers to vertex 3 of 3"), std::string::npos);
  m.triangles = {{0, 1, 2}};
  EXPECT_NO_THROW(validate_mesh(m, "code"));
  m.vertices[1].y() = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of([&] { validate_mesh(m, "code"); }).find("vertex 1 is not finite"), std::string::npos);
  m.vertices[1].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of([&] { validate_mesh(m, "code"); }).find("vertex 1 is not finite"), std::string::npos);
}

// ---------------------------------------------------------------------------
// Malformed URDFs
// ---------------------------------------------------------------------------

const std::filesystem::path kBad = kRobots / "test_malformed";

TEST(MalformedUrdf, NonexistentFile) {
  const std::string e = error_of([] { (void)load_urdf(kBad / "does_not_exist.urdf"); });
  EXPECT_EQ(e, (kBad / "does_not_exist.urdf").string() + ":0: URDF file not found");
  EXPECT_EQ(error_of([] { (void)load_urdf(kBad); }), kBad.string() + ":0: is a directory, not a file");
}

TEST(MalformedUrdf, InvalidXmlWithItsLine) {
  const std::string e = error_of([] { (void)load_urdf(kBad / "invalid_xml.urdf"); });
  EXPECT_EQ(e, (kBad / "invalid_xml.urdf").string() + ":6: invalid XML: Error reading end tag.");
  EXPECT_EQ(error_of([] { (void)parse_urdf("", "mem.urdf"); }), "mem.urdf:0: invalid XML: Error document empty.");
  EXPECT_EQ(error_of([] { (void)parse_urdf("<robt name='x'/>", "mem.urdf"); }),
            "mem.urdf:1: not a URDF: the root element is not <robot>");
}

TEST(MalformedUrdf, MissingMesh) {
  const std::string e = error_of([] { (void)load_urdf(kBad / "missing_mesh.urdf"); });
  EXPECT_EQ(e, (kBad / "missing_mesh.urdf").string() +
                   ":8: link 'base': collision 0: mesh file 'meshes/no_such_mesh.stl' not found (looked for " +
                   (kBad / "meshes" / "no_such_mesh.stl").lexically_normal().string() + ")");
}

TEST(MalformedUrdf, EmptyMeshes) {
  // A zero-byte STL and an ASCII STL without facets: refused before FCL sees them.
  for (const char* f : {"empty_mesh.urdf", "no_facets.urdf"}) {
    const std::string e = error_of([&] { (void)load_urdf(kBad / f); });
    EXPECT_EQ(e.rfind((kBad / f).string() + ":8: link 'base': collision 0: mesh ", 0), 0u) << e;
    EXPECT_NE(e.find("cannot read mesh"), std::string::npos) << e;
  }
}

TEST(MalformedUrdf, NonFiniteVertex) {
  const std::string e = error_of([] { (void)load_urdf(kBad / "nan_mesh.urdf"); });
  EXPECT_EQ(e.rfind((kBad / "nan_mesh.urdf").string() + ":8: ", 0), 0u) << e;
  EXPECT_NE(e.find("nan_vertex.stl: vertex"), std::string::npos) << e;
  EXPECT_NE(e.find("is not finite"), std::string::npos) << e;
}

TEST(MalformedUrdf, SemanticErrors) {
  // urdfdom's own complaints are captured into the message.
  EXPECT_EQ(error_of([] {
              (void)parse_urdf(
                  "<robot name='x'><link name='a'/><link name='b'/>\n<joint name='j' type='revolute'>"
                  "<parent link='a'/><child link='b'/></joint></robot>",
                  "mem.urdf");
            }),
            "mem.urdf:0: not a valid URDF: Joint [j] is of type REVOLUTE but it does not specify limits; joint xml is "
            "not initialized correctly");
  EXPECT_NE(error_of([] {
              (void)parse_urdf("<robot name='x'><link name='a'/><link name='b'/></robot>", "mem.urdf");
            }).find("Two root links found"),
            std::string::npos);
  EXPECT_EQ(error_of([] {
              (void)parse_urdf(
                  "<robot name='x'><link name='a'/><link name='b'/>\n\n<joint name='j' type='floating'>"
                  "<parent link='a'/><child link='b'/></joint></robot>",
                  "mem.urdf");
            }),
            "mem.urdf:3: joint 'j': floating and planar joints inside the tree are not supported");
  EXPECT_EQ(error_of([] {
              (void)parse_urdf(
                  "<robot name='x'><link name='a'>\n<collision><geometry><box size='1 0 1'/></geometry>"
                  "</collision></link></robot>",
                  "mem.urdf");
            }),
            "mem.urdf:2: link 'a': collision 0: box sizes must be > 0");
}

// ---------------------------------------------------------------------------
// Robot descriptions
// ---------------------------------------------------------------------------

TEST(Description, UnknownLinkFile) {
  const std::string e = error_of([] { (void)load_robot(kBad / "unknown_link.yaml"); });
  EXPECT_EQ(e, (kBad / "unknown_link.yaml").string() +
                   ":14: end effector 'left_foot': unknown link 'l_fot' (not in test_biped.urdf)");
}

TEST(Description, MissingFiles) {
  EXPECT_EQ(error_of([] { (void)load_robot(kBad / "nope.yaml"); }),
            (kBad / "nope.yaml").string() + ":0: robot description not found");
  // The description names a URDF that does not exist.
  EXPECT_EQ(error_of([] { (void)load_robot(kBad / "nope.urdf", kRobots / "test_biped.yaml"); }),
            (kBad / "nope.urdf").string() + ":0: URDF file not found");
}

TEST(Description, BipedLoads) {
  const Robot& r = testing::biped();
  const RobotDescription& d = r.description();
  EXPECT_EQ(d.name, "test_biped");
  EXPECT_EQ(r.model().dof_count(), 15u);
  EXPECT_EQ(d.limb(Limb::LeftArm).joints.size(), 4u);
  // The arm's path crosses the geometry-less l_shoulder link: 4 joints, all listed.
  EXPECT_EQ(d.limb(Limb::LeftArm).path.size(), 4u);
  // Both ways of writing the sole give the same polygon.
  const auto& left = d.end_effector(Limb::LeftLeg).contact_polygon;
  const auto& right = d.end_effector(Limb::RightLeg).contact_polygon;
  ASSERT_EQ(left.size(), 4u);
  ASSERT_EQ(right.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(left[i].isApprox(right[i])) << i;
}

// The biped's description as lines, so each error test can break one line.
const std::vector<std::string> kDescription = {
    "urdf: ../robots/test_biped.urdf",                                                                         // 1
    "torso_joints: [torso_yaw]",                                                                               // 2
    "limbs:",                                                                                                  // 3
    "  left_leg: {joints: [l_hip_pitch, l_knee, l_ankle], end_effector: left_foot}",                           // 4
    "  right_leg: {joints: [r_hip_pitch, r_knee, r_ankle], end_effector: right_foot}",                         // 5
    "  left_arm: {joints: [l_shoulder_pitch, l_shoulder_roll, l_elbow, l_wrist], end_effector: left_hand}",    // 6
    "  right_arm: {joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow, r_wrist], end_effector: right_hand}",  // 7
    "end_effectors:",                                                                                          // 8
    "  left_foot: {link: l_foot, kind: foot, sole: {length: 0.2, width: 0.1}}",                                // 9
    "  right_foot: {link: r_foot, kind: foot, sole: {length: 0.2, width: 0.1}}",                               // 10
    "  left_hand: {link: l_hand, kind: hand}",                                                                 // 11
    "  right_hand: {link: r_hand, kind: hand}",                                                                // 12
    "disabled_collisions:",                                                                                    // 13
    "  - [l_thigh, r_thigh]",                                                                                  // 14
    "nominal_joints: {l_knee: 0.2}",                                                                           // 15
};

std::string description_with(std::size_t line, const std::string& text) {
  std::string s;
  for (std::size_t i = 0; i < kDescription.size(); ++i) s += (i + 1 == line ? text : kDescription[i]) + "\n";
  return s;
}

std::string description_error(std::size_t line, const std::string& text) {
  return error_of(
      [&] { (void)parse_robot_description(description_with(line, text), "d.yaml", testing::biped().model()); });
}

TEST(Description, BaseTextParses) {
  const RobotDescription d = parse_robot_description(description_with(0, ""), "sub/d.yaml", testing::biped().model());
  EXPECT_EQ(d.urdf, std::filesystem::path("robots/test_biped.urdf"));  // relative to sub/
  ASSERT_EQ(d.nominal_joints.size(), 1u);
  EXPECT_DOUBLE_EQ(d.nominal_joints[0].second, 0.2);
  EXPECT_EQ(d.disabled_collisions.size(), 1u);
}

TEST(Description, ErrorsNameFileAndLine) {
  struct Case {
    std::size_t line;
    const char* text;
    const char* error;
  };
  const Case cases[] = {
      {4, "  left_leg: {joints: [l_hip_pitch, l_kne, l_ankle], end_effector: left_foot}",
       "d.yaml:4: limb 'left_leg': unknown joint 'l_kne' (not in test_biped.urdf)"},
      {4, "  left_leg: {joints: [l_knee, l_hip_pitch, l_ankle], end_effector: left_foot}",
       "d.yaml:4: limb 'left_leg': joint 'l_hip_pitch' is not below joint 'l_knee' in the tree (list the joints root "
       "to tip)"},
      {4, "  left_leg: {joints: [l_hip_pitch, l_ankle], end_effector: left_foot}",
       "d.yaml:4: limb 'left_leg': joint 'l_knee' lies on the limb but is not listed"},
      {4, "  left_leg: {joints: [l_hip_pitch, l_knee, l_ankle], end_effector: left_hand}",
       "d.yaml:4: limb 'left_leg': end effector 'left_hand' must be a foot"},
      {4, "  left_leg: {joints: [l_hip_pitch, l_knee, l_ankle], end_effector: left_sock}",
       "d.yaml:4: limb 'left_leg': unknown end effector 'left_sock'"},
      {4, "  left_leg: {joints: [r_hip_pitch, r_knee, r_ankle], end_effector: right_foot}",
       "d.yaml:5: limb 'right_leg': joint 'r_hip_pitch' belongs to another limb or is listed twice"},
      {4, "  left_leg: {joints: [r_hip_pitch, r_knee, r_ankle], end_effector: left_foot}",
       "d.yaml:4: limb 'left_leg': end effector link 'l_foot' is not below joint 'r_ankle'"},
      {4, "  left_legs: {joints: [l_hip_pitch, l_knee, l_ankle], end_effector: left_foot}",
       "d.yaml:4: limbs: unknown key 'left_legs' (allowed: left_leg, right_leg, left_arm, right_arm)"},
      {5, "  # no right leg",
       "d.yaml:4: limbs: 'right_leg' is missing (a humanoid has left_leg, right_leg, left_arm, "
       "right_arm)"},
      {6, "  left_arm: {joints: [l_shoulder_pitch, l_shoulder_roll, l_elbow, l_wrist], end_effector: left_hand, x: 1}",
       "d.yaml:6: limb 'left_arm': unknown key 'x' (allowed: joints, end_effector)"},
      {9, "  left_foot: {link: l_foot, kind: foot}", "d.yaml:9: end effector 'left_foot': 'sole' is missing"},
      {9, "  left_foot: {link: l_foot, kind: paw, sole: {length: 0.2, width: 0.1}}",
       "d.yaml:9: end effector 'left_foot': kind must be foot or hand, not 'paw'"},
      {9, "  left_foot: {link: l_foot, kind: foot, sole: {length: wide, width: 0.1}}",
       "d.yaml:9: end effector 'left_foot'.sole.length must be a number, not 'wide'"},
      {9, "  left_foot: {link: l_foot, kind: foot, sole: {length: -0.2, width: 0.1}}",
       "d.yaml:9: end effector 'left_foot'.sole: length and width must be > 0"},
      {9, "  left_foot: {link: l_foot, kind: foot, sole: {polygon: [[0, 0], [1, 0], [1, 1], [0.9, 0.1]]}}",
       "d.yaml:9: end effector 'left_foot'.sole.polygon must be convex with distinct corners"},
      {2, "torso_joints: [l_knee]", "d.yaml:2: torso_joints: joint 'l_knee' belongs to a limb or is listed twice"},
      {2, "torso_joints: []", "d.yaml:2: torso_joints must be a non-empty list"},
      {2, "torso_joint: [torso_yaw]",
       "d.yaml:2: robot description: unknown key 'torso_joint' (allowed: name, urdf, torso_joints, limbs, "
       "end_effectors, "
       "disabled_collisions, nominal_joints, tracking_joints, collision)"},
      {14, "  - [l_thigh, r_thig]", "d.yaml:14: disabled_collisions: unknown link 'r_thig' (not in test_biped.urdf)"},
      {14, "  - [l_thigh]", "d.yaml:14: disabled_collisions: an entry must be [link, link]"},
      {15, "nominal_joints: {l_knee: 3.0}",
       "d.yaml:15: nominal_joints: l_knee = 3.0 is outside its limits [0.000000, 2.000000]"},
      {15, "nominal_joints: {l_knee: [0.2}", "d.yaml:15: invalid YAML: illegal flow end"},
  };
  for (const Case& c : cases)
    EXPECT_EQ(description_error(c.line, c.text), c.error) << "line " << c.line << ": " << c.text;
}

TEST(Description, TorsoJointInALimbIsRefused) {
  // torso_joints are parsed after the limbs: a limb joint listed there is named with the torso's line.
  const std::string e = error_of([] {
    (void)parse_robot_description(description_with(2, "torso_joints: [torso_yaw, l_wrist]"), "d.yaml",
                                  testing::biped().model());
  });
  EXPECT_EQ(e, "d.yaml:2: torso_joints: joint 'l_wrist' belongs to a limb or is listed twice");
}

TEST(Description, NoUrdfAnywhere) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mrmha_humanoid_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "no_urdf.yaml";
  {
    std::ofstream out(file);
    out << "torso_joints: [torso_yaw]\n";
  }
  EXPECT_EQ(error_of([&] { (void)load_robot(file); }),
            file.string() + ":0: the description names no urdf, and none was given");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace mrmha::robot
