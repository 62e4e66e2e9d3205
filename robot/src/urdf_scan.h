#pragma once
// Internal: the checks a URDF text passes before urdfdom sees it (robot_model.cpp).
//
//  1. A pre-scan of the text: no element nested deeper than kMaxUrdfDepth (TinyXML
//     parses and frees elements recursively: tens of thousands of nested elements
//     overflow the stack) and no DOCTYPE declaration (TinyXML cannot read one).
//  2. TinyXML: XML errors with their line; the root must be <robot>.
//  3. Every <link> and <joint>: names valid UTF-8 without control characters, unique;
//     every number inside a <link> (inertial, visual and collision origins, mass,
//     inertia, box, cylinder, sphere, mesh scale) and a joint's origin, axis and
//     limits parsed strictly and range-checked at its own line; at most kMaxUrdfLinks.
//  4. The joints form a tree: a child link with a second parent joint, a joint
//     from a link to itself, unknown links and a cycle of joints are refused at the
//     joint's line.
// What it records: the line of every link, joint and collision shape (urdfdom drops them).

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace mrmha::robot::detail {

struct UrdfLines {
  std::map<std::string, std::size_t> links;
  std::map<std::string, std::size_t> joints;
  std::map<std::string, std::vector<std::size_t>> collisions;  // per link, in document order
  std::map<std::string, bool> mimic;                           // joints with a <mimic> child
};

/// Throws RobotError(file, line, ...) for the first problem; see above.
UrdfLines scan_urdf(const std::string& xml, const std::string& file);

}  // namespace mrmha::robot::detail
