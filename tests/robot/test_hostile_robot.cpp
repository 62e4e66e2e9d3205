// Hostile robot inputs (issue 15): URDFs nested deep enough to overflow the XML reader's stack,
// with a DOCTYPE, cycles or two parents, numbers that are NaN, text or out of range; Collada
// meshes whose nodes instance each other; pose files with absurd values. Each is a RobotError
// "FILE:LINE: what" before any third-party parser could crash or loop.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/robot/mesh.h"
#include "mrmha/robot/pose_file.h"
#include "mrmha/robot/robot.h"

#include "robot_test_support.h"

namespace mrmha::robot {
namespace {

using testing::error_of;
using testing::kRobots;

const std::filesystem::path kHostile = std::filesystem::path(MRMHA_TESTS_DIR) / "robot" / "hostile";

std::string urdf_error(const std::string& xml) {
  return error_of([&] { (void)parse_urdf(xml, "mem.urdf", UrdfLoadOptions{false}); });
}

/// A two-link robot around `link_b` (the second link's body, lines 3...).
std::string two_links(const std::string& link_b) {
  return "<robot name='r'>\n<link name='a'/>\n<link name='b'>" + link_b +
         "</link>\n<joint name='j' type='fixed'><parent link='a'/><child link='b'/></joint>\n</robot>";
}

TEST(HostileUrdf, DeepNestingIsRefusedBeforeTheXmlReader) {
  // 100 000 nested elements overflowed TinyXML's stack (SIGSEGV).
  std::string xml = "<robot name='x'>\n<link name='a'>\n";
  for (int i = 0; i < 100000; ++i) xml += "<a>";
  EXPECT_EQ(urdf_error(xml),
            "mem.urdf:3: XML elements nested more than 64 deep (a URDF needs 5: robot, link, collision, geometry, "
            "mesh)");
  // Comments, CDATA and self-closing elements do not count.
  std::string flat = "<robot name='x'><!-- <a><a><a> --><![CDATA[<b><b>]]>";
  for (int i = 0; i < 100; ++i) flat += "<c/>";
  flat += "<link name='a'/></robot>";
  EXPECT_EQ(urdf_error(flat), "<no error>");
}

TEST(HostileUrdf, DoctypeIsRefused) {
  EXPECT_EQ(urdf_error("<?xml version='1.0'?>\n<!DOCTYPE robot [<!ENTITY x 'y'>]>\n<robot name='x'/>"),
            "mem.urdf:2: a DOCTYPE declaration is not supported in a URDF (document type definitions and entities "
            "cannot be read; remove the <!DOCTYPE ...> line)");
}

TEST(HostileUrdf, TheModelIsATree) {
  // A link with two parents was silently duplicated (45 DOF for 33).
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='a'/><link name='b'/><link name='c'/>\n"
                       "<joint name='j1' type='fixed'><parent link='a'/><child link='c'/></joint>\n"
                       "<joint name='j2' type='fixed'><parent link='b'/><child link='c'/></joint>\n</robot>"),
            "mem.urdf:4: joint 'j2': link 'c' already has the parent joint 'j1' (line 3); a robot model is a tree, "
            "every link has at most one parent");
  // A cycle below the root made the loader allocate without bound.
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='root'/><link name='a'/><link name='b'/>\n"
                       "<joint name='j0' type='fixed'><parent link='root'/><child link='a'/></joint>\n"
                       "<joint name='j1' type='fixed'><parent link='b'/><child link='a'/></joint>\n</robot>"),
            "mem.urdf:4: joint 'j1': link 'a' already has the parent joint 'j0' (line 3); a robot model is a tree, "
            "every link has at most one parent");
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='root'/><link name='a'/><link name='b'/>\n"
                       "<joint name='j1' type='fixed'><parent link='a'/><child link='b'/></joint>\n"
                       "<joint name='j2' type='fixed'><parent link='b'/><child link='a'/></joint>\n</robot>"),
            "mem.urdf:4: joint 'j2' closes a cycle of joints (child to parent: a -> b -> a); a robot model is a tree");
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='a'/>\n"
                       "<joint name='j' type='fixed'><parent link='a'/><child link='a'/></joint>\n</robot>"),
            "mem.urdf:3: joint 'j' connects link 'a' to itself");
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='a'/>\n<link name='a'/>\n</robot>"),
            "mem.urdf:3: duplicate link name 'a' (first at line 2)");
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='a'/>\n"
                       "<joint name='j' type='fixed'><parent link='a'/><child link='zz'/></joint>\n</robot>"),
            "mem.urdf:3: joint 'j': unknown child link 'zz'");
}

TEST(HostileUrdf, EveryNumberInALinkIsChecked) {
  // Text and NaN: urdfdom dropped the inertial or the collision element silently.
  EXPECT_EQ(urdf_error(two_links("<inertial>\n<mass value='heavy'/></inertial>")),
            "mem.urdf:4: link 'b': <mass value> must be a number, got 'heavy'");
  EXPECT_EQ(urdf_error(two_links("<inertial>\n<mass value='nan'/></inertial>")),
            "mem.urdf:4: link 'b': <mass value> must be finite, got 'nan'");
  EXPECT_EQ(urdf_error(two_links("<inertial>\n<mass value='1e9'/></inertial>")),
            "mem.urdf:4: link 'b': mass 1e+09 is out of range (at most 1e+06 kg)");
  EXPECT_EQ(urdf_error(two_links("<inertial>\n<inertia ixx='-1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial>")),
            "mem.urdf:4: link 'b': <inertia ixx> value -1 is out of range [0, 1e+06]");
  EXPECT_EQ(urdf_error(two_links("<inertial>\n<origin xyz='0 0 x'/></inertial>")),
            "mem.urdf:4: link 'b': inertial: <origin xyz> must be 3 numbers, got '0 0 x'");
  EXPECT_EQ(urdf_error(two_links("<collision><geometry>\n<sphere radius='inf'/></geometry></collision>")),
            "mem.urdf:4: link 'b': collision 0: <sphere radius> must be finite, got 'inf'");
  EXPECT_EQ(urdf_error(two_links("<collision><geometry>\n<box size='1 1'/></geometry></collision>")),
            "mem.urdf:4: link 'b': collision 0: <box size> must be 3 numbers, got '1 1'");
  EXPECT_EQ(
      urdf_error(two_links("<collision><geometry>\n<cylinder radius='0.1' length='1e5'/></geometry></collision>")),
      "mem.urdf:4: link 'b': collision 0: <cylinder length> value 1e+05 is out of range (at most 100 m)");
  EXPECT_EQ(urdf_error(two_links("<visual><geometry>\n<box size='1 -1 1'/></geometry></visual>")),
            "mem.urdf:4: link 'b': visual 0: box sizes must be > 0");
  EXPECT_EQ(urdf_error(two_links("<collision>\n<origin rpy='0 0 1e300'/><geometry><sphere radius='1'/></geometry>"
                                 "</collision>")),
            "mem.urdf:4: link 'b': collision 0: <origin rpy> value 1e+300 is out of range [-100, 100]");
  EXPECT_EQ(
      urdf_error(two_links("<collision><geometry>\n<mesh filename='m.stl' scale='1 0 1'/></geometry></collision>")),
      "mem.urdf:4: link 'b': collision 0: <mesh scale> value 0 is out of range (magnitude in [1e-06, 1000])");
  EXPECT_EQ(urdf_error(two_links("<collision><geometry>\n<sphere radius='0.1'/></geometry></collision>")),
            "<no error>");
}

TEST(HostileUrdf, NamesAreValidUtf8WithoutControlCharacters) {
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='a&#27;[2J'/>\n</robot>"),
            "mem.urdf:2: link name 'a\\x1b[2J' holds the control character \\x1b at offset 1");
  EXPECT_EQ(urdf_error("<robot name='r'>\n<link name='\xc3'/>\n</robot>"),
            "mem.urdf:2: link name '\\xc3' is not valid UTF-8 (byte \\xc3 at offset 0)");
}

TEST(HostileUrdf, NonRegularFilesAreRefused) {
  EXPECT_EQ(error_of([] { (void)load_urdf("/dev/zero"); }),
            "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as URDF file)");
  EXPECT_EQ(error_of([] { (void)load_mesh("/dev/zero"); }),
            "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as mesh file)");
  EXPECT_EQ(error_of([] { (void)load_robot_description("/dev/zero", testing::biped().model()); }),
            "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as robot description)");
}

TEST(HostileMesh, ColladaInstanceCyclesAndExplosionsAreRefused) {
  struct Case {
    const char* file;     // under tests/robot/hostile
    const char* message;  // after "FILE"
  };
  const Case cases[] = {
      // assimp recursed through loop-a -> loop-b -> loop-a until the stack overflowed.
      {"collada_cycle.dae", ":24: node 'loop-a' instances itself (a cycle of <node> and <instance_node>)"},
      // 40 levels, each instancing the next twice: 2^40 copies.
      {"collada_doubling.dae",
       ":46: node 'n23': the node hierarchy with every <instance_node> expanded has more than 100000 nodes and "
       "instances"},
      {"../../../robots/test_biped.urdf",
       ":0: mesh format '.urdf' is not supported (expected .stl, .dae, .obj or .ply)"},
      // fuzz_mesh: a vertex line with non-text bytes; assimp's ASCII STL reader leaked its mesh.
      {"garbage_vertex.stl", ":69: ASCII STL holds the byte \\x9e (only text may follow 'solid')"},
      // fuzz_mesh: text, but a misspelt keyword ('fac%t'); assimp's reader leaked its mesh there too, so
      // the whole ASCII grammar is checked before assimp runs.
      {"misspelt_keyword.stl", ":2: ASCII STL: expected 'facet' or 'endsolid', got 'fac%t'"},
      // fuzz_mesh: bytes that are not digits in a <p> index list; assimp read indices without end until
      // it ran out of memory.
      {"collada_garbage_indices.dae", ":17: <p> holds '\\xff' (a list of indices: only digits and white space)"},
      // fuzz_mesh, a long run: plain assimp took more than 20 s on these 2 kB (0xff bytes inside a <p>, a
      // <float_array> count one short); the number-list check refuses it at once.
      {"collada_slow_indices.dae", ":17: <p> holds '\\xff' (a list of indices: only digits and white space)"},
      // fuzz_mesh: an <instance_node> naming a node the file does not have; assimp dereferenced null.
      {"collada_unresolved_instance.dae", ":24: <instance_node url=\"#loop-c\"> names no <node id> of the file"},
      // fuzz_mesh: a <float_array> with a count of 0 (or not a number); assimp dereferenced null.
      {"collada_zero_count.dae", ":10: <float_array count=\"0\">: the count must be a whole number >= 1"},
  };
  for (const Case& c : cases) {
    const std::filesystem::path file = kHostile / c.file;
    EXPECT_EQ(error_of([&] { (void)load_mesh(file); }), file.string() + c.message);
  }
  // Still fine: the shipped meshes.
  EXPECT_EQ(error_of([] { (void)load_mesh(kRobots / "meshes" / "unit_cube.stl"); }), "<no error>");
  EXPECT_EQ(error_of([] { (void)load_mesh(kRobots / "meshes" / "unit_cube.dae"); }), "<no error>");
}

std::string pose_error(const std::string& text) {
  return error_of([&] { (void)parse_pose_text(text, "p.pose", testing::biped()); });
}

TEST(PoseFile, ParsesAndRefusesAtTheLine) {
  const Robot& r = testing::biped();
  const Configuration q = parse_pose_text("# standing\nbase 1 2 0.1 0.5\njoint l_knee 0.3  # bent\n", "p.pose", r);
  EXPECT_DOUBLE_EQ(q.base.translation().x(), 1.0);
  EXPECT_DOUBLE_EQ(q.joints[testing::dof(r.model(), "l_knee")], 0.3);
  EXPECT_EQ(pose_error("base 1 2 0\n"), "p.pose:1: expected 'base X Y Z YAW' with four finite numbers");
  EXPECT_EQ(pose_error("joint l_knee 0.3\n"), "p.pose:0: no 'base X Y Z YAW' line");
  EXPECT_EQ(pose_error("base 0 0 0 0\nbase 1 1 0 0\n"), "p.pose:2: a second 'base' line (the first is line 1)");
  EXPECT_EQ(pose_error("base 1e17 0 0 0\n"), "p.pose:1: base X 1e+17 is out of range (at most 1000 m in magnitude)");
  EXPECT_EQ(pose_error("base 0 0 0 1e17\n"),
            "p.pose:1: base YAW 1e+17 is out of range (at most 2 pi = 6.283185307179586 in magnitude)");
  EXPECT_EQ(pose_error("base 0 0 0 0\njoint l_knee 0.1\njoint l_knee 0.2\n"),
            "p.pose:3: joint 'l_knee' is set twice (first at line 2)");
  EXPECT_EQ(pose_error("base 0 0 0 0\njoint l_knee 99\n"),
            "p.pose:2: joint 'l_knee' = 99 is outside its limits [0, 2]");
  EXPECT_EQ(pose_error("base 0 0 0 0\njoint nope 0\n"), "p.pose:2: the robot has no joint 'nope'");
  EXPECT_EQ(pose_error("base 0 0 0 0\njoint a\x01 0\n"),
            "p.pose:2: the joint name 'a\\x01' holds the control character \\x01 at offset 1");
  EXPECT_EQ(pose_error("base 0 0 0 nan\n"), "p.pose:1: expected 'base X Y Z YAW' with four finite numbers");
  EXPECT_EQ(pose_error("base 0 0 0 0\rjoint l_knee 0\r"),
            "p.pose:1: a carriage return inside the line (CR-only line endings are not supported; use LF or CR LF)");
  EXPECT_EQ(pose_error("base 0 0 0 0 extra\n"), "p.pose:1: unexpected 'extra' at the end of the line");
  EXPECT_EQ(error_of([] { (void)load_pose_file("/dev/zero", testing::biped()); }),
            "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as pose file)");
  EXPECT_EQ(error_of([] { (void)load_pose_file("/nonexistent.pose", testing::biped()); }),
            "/nonexistent.pose:0: cannot open the pose file");
}

}  // namespace
}  // namespace mrmha::robot
