#include "mrmha/fullbody/validator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/footstep/types.h"
#include "mrmha/robot/link_hits.h"
#include "mrmha/robot/robot_description.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/support.h"
#include "mrmha/world/surface_pose.h"
#include "mrmha/world/text.h"

namespace mrmha::fullbody {

namespace {
// A named namespace inside the anonymous one: the library is compiled as a
// unity build, so these names must not meet the other sources' helpers.
namespace trajectory_check {

using footstep::Foot;
using footstep::FootPose;
using robot::CollisionMode;
using robot::CollisionQuery;
using robot::CollisionReport;
using robot::Configuration;

constexpr std::array<Foot, 2> kBothFeet = {Foot::Left, Foot::Right};
constexpr std::size_t index_of(Foot f) noexcept { return static_cast<std::size_t>(f); }

/// Numbers in messages: 4 decimals.
std::string num(double v) { return world::fixed_text(v, 4); }

/// "joint 'l_leg_kny' = 2.4100 rad is outside its limits [0.0000, 2.3500]" for every joint of q out of them.
std::vector<std::string> limit_violations(const robot::Robot& robot, const Configuration& q, double tolerance) {
  std::vector<std::string> out;
  const robot::RobotModel& m = robot.model();
  for (std::size_t d = 0; d < m.dof_count(); ++d) {
    const robot::Joint& j = m.joint(m.dof_joint(d));
    if (j.type == robot::JointType::Continuous) continue;
    const auto i = static_cast<Eigen::Index>(d);
    const double v = q.joints[i];
    const double lo = m.lower_limits()[i];
    const double hi = m.upper_limits()[i];
    if (v < lo - tolerance || v > hi + tolerance) {
      const char* unit = j.type == robot::JointType::Prismatic ? " m" : " rad";
      out.push_back("joint '" + j.name + "' = " + num(v) + unit + " is outside its limits [" + num(lo) + ", " +
                    num(hi) + "]");
    }
  }
  return out;
}
std::string pose_text(const FootPose& p) { return world::pose_text(p); }

bool finite_pose(const FootPose& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.yaw);
}

/// Heading of a frame's x axis (the yaw of Z-Y-X Euler angles).
double yaw_of(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

/// Parameter in [0, 1] of the point of segment ab closest to p, and the distance.
std::pair<double, double> segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {t, (a + t * ab - p).norm()};
}

/// The same foothold (bit for bit, up to rounding of a copy).
bool same_foothold(const FootPose& a, const FootPose& b) {
  return (a.position() - b.position()).norm() <= 1e-9 && std::abs(world::wrap_angle(a.yaw - b.yaw)) <= 1e-9;
}

/// Linear base translation and joints, slerp of the base rotation (trajectory.h).
struct Motion {
  Eigen::Vector3d pa, pb;
  Eigen::Quaterniond ra, rb;
  const Eigen::VectorXd* ja = nullptr;
  const Eigen::VectorXd* jb = nullptr;

  Motion(const Configuration& a, const Configuration& b)
      : pa(a.base.translation()),
        pb(b.base.translation()),
        ra(Eigen::Quaterniond(a.base.linear()).normalized()),
        rb(Eigen::Quaterniond(b.base.linear()).normalized()),
        ja(&a.joints),
        jb(&b.joints) {}

  [[nodiscard]] Configuration at(double t) const {
    Configuration q;
    q.base = Eigen::Isometry3d::Identity();
    q.base.linear() = ra.slerp(t, rb).toRotationMatrix();
    q.base.translation() = (1.0 - t) * pa + t * pb;
    q.joints = (1.0 - t) * *ja + t * *jb;
    return q;
  }
};

/// What the validator knows of one foot of the robot.
struct FootModel {
  std::size_t ee = robot::kNone;
  std::size_t link = robot::kNone;
  std::vector<Eigen::Vector2d> sole;  // contact polygon, sole frame
};

/// The contact pattern of a waypoint: the stance and which feet touch.
struct ContactState {
  std::size_t stance = 0;
  std::array<bool, 2> contact{};
  [[nodiscard]] bool both() const noexcept { return contact[0] && contact[1]; }
  [[nodiscard]] bool swinging() const noexcept { return contact[0] != contact[1]; }
  /// The foot in the air when swinging.
  [[nodiscard]] Foot air() const noexcept { return contact[0] ? Foot::Right : Foot::Left; }
  /// Position in the tunnel's sequence of contact events: 2 stance + swinging.
  [[nodiscard]] std::size_t phase() const noexcept { return 2 * stance + (swinging() ? 1 : 0); }
};

std::string describe(const ContactState& c) {
  const std::string at = " at stance " + std::to_string(c.stance);
  if (c.both()) return "double support" + at;
  if (c.swinging())
    return std::string("the ") + footstep::to_string(c.air()) + " foot swinging from stance " +
           std::to_string(c.stance);
  return "no contact" + at;
}

/// The contacts of a configuration to check, and the foot in the air (if any) with its footholds.
struct BodyContacts {
  std::array<bool, 2> contact{};
  std::array<const FootPose*, 2> foothold{};  // of each contact foot (null: not checked for sliding)
  std::optional<Foot> swing;                  // the swinging foot
  const FootPose* swing_from = nullptr;       // its old and new footholds
  const FootPose* swing_to = nullptr;
};

/// One check kind of an interpolated motion: only its first failing sub-step is reported.
enum Kind : std::size_t { kSlideLeft, kSlideRight, kTurnLeft, kTurnRight, kStable, kBody, kFeet, kKinds };

class Checker {
 public:
  Checker(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel,
          const FullBodyTrajectory& trajectory, const TrajectoryValidatorOptions& options)
      : world_(world), robot_(robot), tunnel_(tunnel), trajectory_(trajectory), o_(options) {
    o_.validate();
    if (tunnel_.stances.size() < 2 || tunnel_.moving.size() != tunnel_.stances.size() - 1)
      throw std::invalid_argument("validate_trajectory: the tunnel has " + std::to_string(tunnel_.stances.size()) +
                                  " stances and " + std::to_string(tunnel_.moving.size()) +
                                  " moving feet (at least 2 stances and one moving foot per step required)");
    const TunnelParams& p = tunnel_.params;
    for (const double v :
         {p.radius, p.heading, p.swing_height, p.base_radius, p.base_tilt, p.base_height_min, p.base_height_max}) {
      if (!std::isfinite(v)) throw std::invalid_argument("validate_trajectory: the tunnel's params are not finite");
    }
    for (std::size_t i = 0; i < tunnel_.stances.size(); ++i) {
      for (const Foot f : kBothFeet) {
        if (!finite_pose(tunnel_.stances[i].foot(f)))
          throw std::invalid_argument("validate_trajectory: the tunnel's stance " + std::to_string(i) + " has a " +
                                      footstep::to_string(f) + " foothold that is not finite");
      }
    }
    const robot::RobotDescription& d = robot_.description();
    for (const Foot f : kBothFeet) {
      const robot::Limb limb = f == Foot::Left ? robot::Limb::LeftLeg : robot::Limb::RightLeg;
      const std::size_t ee = d.limb(limb).end_effector;
      if (ee >= d.end_effectors.size() || d.end_effectors[ee].kind != robot::EndEffectorKind::Foot ||
          d.end_effectors[ee].contact_polygon.size() < 3)
        throw std::invalid_argument("validate_trajectory: robot '" + d.name + "' has no " + robot::to_string(limb) +
                                    " with a foot end effector and a sole polygon");
      feet_[index_of(f)] = FootModel{ee, d.end_effectors[ee].link, d.end_effectors[ee].contact_polygon};
    }
    ctx_ = robot_.make_context(&world_.collision());
    const std::size_t n = trajectory_.waypoints.size();
    good_.assign(n, 0);
    legal_.assign(n, 0);
    states_.resize(n);
    support_checked_.assign(tunnel_.stances.size(), {0, 0});
  }

  TrajectoryReport run() {
    const std::vector<Waypoint>& w = trajectory_.waypoints;
    if (w.empty()) {
      add(0, 0, "the trajectory has no waypoints");
      return finish();
    }
    const Interpolation& in = trajectory_.interpolation;
    interpolation_ok_ = std::isfinite(in.max_translation) && std::isfinite(in.max_rotation) &&
                        std::isfinite(in.max_joint) && in.max_translation > 0.0 && in.max_rotation > 0.0 &&
                        in.max_joint > 0.0;
    if (!interpolation_ok_ && o_.check_interpolated)
      add(0, 0,
          "the trajectory's interpolation (max_translation " + num(in.max_translation) + " m, max_rotation " +
              num(in.max_rotation) + " rad, max_joint " + num(in.max_joint) +
              " rad) is not finite and > 0: no interpolated configuration is checked");
    for (std::size_t k = 0; k < w.size(); ++k) {
      check_structure(k);
      if (good_[k] != 0) check_limits(k);
      check_contacts(k);
    }
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (good_[k] != 0 && legal_[k] != 0) check_waypoint(k);
      if (k + 1 < w.size() && o_.check_interpolated && interpolation_ok_) check_motion(k);
    }
    return finish();
  }

 private:
  // ---- bookkeeping

  static std::string label(std::size_t k) { return "waypoint " + std::to_string(k); }
  static std::string label(std::size_t k, std::size_t j, std::size_t steps) {
    return "waypoint " + std::to_string(k) + " -> " + std::to_string(k + 1) + ", sub-step " + std::to_string(j) +
           " of " + std::to_string(steps);
  }
  void add(std::size_t k, std::size_t j, std::string message) {
    report_.violations.push_back(TrajectoryViolation{k, j, std::move(message)});
  }
  TrajectoryReport finish() {
    std::stable_sort(report_.violations.begin(), report_.violations.end(),
                     [](const TrajectoryViolation& a, const TrajectoryViolation& b) {
                       return a.waypoint != b.waypoint ? a.waypoint < b.waypoint : a.substep < b.substep;
                     });
    return std::move(report_);
  }
  [[nodiscard]] std::size_t last_stance() const noexcept { return tunnel_.stances.size() - 1; }

  // ---- rule 1: structure

  void check_structure(std::size_t k) {
    const Waypoint& wp = trajectory_.waypoints[k];
    const std::string at = label(k);
    if (!std::isfinite(wp.time)) {
      add(k, 0, at + ": time " + num(wp.time) + " s is not finite");
    } else if (k == 0) {
      if (std::abs(wp.time) > o_.time_epsilon)
        add(k, 0, at + ": time " + num(wp.time) + " s, the trajectory must start at 0 s");
    } else if (const double prev = trajectory_.waypoints[k - 1].time; std::isfinite(prev) && !(wp.time > prev)) {
      add(k, 0,
          at + ": time " + num(wp.time) + " s is not after waypoint " + std::to_string(k - 1) + "'s " + num(prev) +
              " s");
    }
    const std::size_t dof = robot_.dof_count();
    if (static_cast<std::size_t>(wp.q.joints.size()) != dof) {
      add(k, 0,
          at + ": " + std::to_string(wp.q.joints.size()) + " joint values, the robot has " + std::to_string(dof) +
              " joints");
      return;
    }
    if (!wp.q.base.matrix().allFinite()) {
      add(k, 0, at + ": the base pose is not finite");
      return;
    }
    for (std::size_t d = 0; d < dof; ++d) {
      const double v = wp.q.joints[static_cast<Eigen::Index>(d)];
      if (!std::isfinite(v)) {
        add(k, 0, at + ": joint '" + joint_name(d) + "' = " + num(v) + " is not finite");
        return;
      }
    }
    const Eigen::Matrix3d r = wp.q.base.linear();
    const double off = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
    if (off > 1e-6 || r.determinant() < 0.0) {
      add(k, 0,
          at + ": the base orientation is not a rotation (|R^T R - I| = " + num(off) +
              ", det R = " + num(r.determinant()) + ")");
      return;
    }
    good_[k] = 1;
  }

  [[nodiscard]] std::string joint_name(std::size_t dof) const {
    return robot_.model().joint(robot_.model().dof_joint(dof)).name;
  }

  // ---- rule 2: joint limits

  void check_limits(std::size_t k) {
    for (const std::string& m : limit_violations(robot_, trajectory_.waypoints[k].q, o_.tolerance))
      add(k, 0, label(k) + ": " + m);
  }

  // ---- rule 3: contacts

  void check_contacts(std::size_t k) {
    const Waypoint& wp = trajectory_.waypoints[k];
    ContactState c;
    c.stance = wp.stance;
    c.contact = {wp.left_contact, wp.right_contact};
    states_[k] = c;
    const std::string at = label(k);
    const std::size_t n = last_stance();
    bool legal = true;
    if (c.stance > n) {
      add(k, 0,
          at + ": stance " + std::to_string(c.stance) + " is out of range: the tunnel has stances 0.." +
              std::to_string(n));
      legal = false;
    } else if (!c.contact[0] && !c.contact[1]) {
      add(k, 0, at + ": no foot is in contact (stance " + std::to_string(c.stance) + ")");
      legal = false;
    } else if (c.swinging()) {
      const Foot air = c.air();
      if (c.stance == n) {
        add(k, 0,
            at + ": the " + footstep::to_string(air) + " foot is not in contact at the last stance " +
                std::to_string(n) + ": the tunnel has no step left");
        legal = false;
      } else if (tunnel_.moving[c.stance] != air) {
        add(k, 0,
            at + ": the " + footstep::to_string(air) + " foot is not in contact at stance " + std::to_string(c.stance) +
                ", but step " + std::to_string(c.stance) + " moves the " +
                footstep::to_string(tunnel_.moving[c.stance]) + " foot (the " + footstep::to_string(air) +
                " foot stays)");
        legal = false;
      }
    }
    legal_[k] = legal ? 1 : 0;
    const std::size_t last = trajectory_.waypoints.size() - 1;
    if (k == 0 && !(c.both() && c.stance == 0))
      add(k, 0, at + ": the trajectory starts in " + describe(c) + ", not in double support at stance 0");
    if (k == last && !(c.both() && c.stance == n))
      add(k, 0,
          at + ": the trajectory ends in " + describe(c) + ", not in double support at the last stance " +
              std::to_string(n));
    if (k > 0 && legal && legal_[k - 1] != 0 && !legal_change(k - 1)) {
      const ContactState& p = states_[k - 1];
      add(k, 0, at + ": contacts change from " + describe(p) + " to " + describe(c) + ", " + next_event(p));
    }
  }

  /// Whether the contacts of waypoints k and k + 1 (both legal) differ by at most the tunnel's next event.
  [[nodiscard]] bool legal_change(std::size_t k) const {
    const std::size_t a = states_[k].phase();
    const std::size_t b = states_[k + 1].phase();
    return b == a || b == a + 1;
  }

  [[nodiscard]] std::string next_event(const ContactState& p) const {
    if (p.swinging())
      return std::string("not by the tunnel's next event: making the ") + footstep::to_string(p.air()) +
             " contact at stance " + std::to_string(p.stance + 1);
    if (p.stance == last_stance()) return "but the last stance has no contact event left";
    return std::string("not by the tunnel's next event: breaking the ") +
           footstep::to_string(tunnel_.moving[p.stance]) + " contact at stance " + std::to_string(p.stance);
  }

  // ---- one configuration: rules 4, 6, 7 (and 8 at waypoints)

  /// The contacts of a legal waypoint.
  [[nodiscard]] BodyContacts contacts_of(std::size_t k) const {
    const ContactState& c = states_[k];
    BodyContacts b;
    const TunnelStance& st = tunnel_.stances[c.stance];
    for (const Foot f : kBothFeet) {
      b.contact[index_of(f)] = c.contact[index_of(f)];
      if (c.contact[index_of(f)]) b.foothold[index_of(f)] = &st.foot(f);
    }
    if (c.swinging()) set_swing(b, c.air(), c.stance);
    return b;
  }

  void set_swing(BodyContacts& b, Foot f, std::size_t step) const {
    b.swing = f;
    b.swing_from = &tunnel_.stances[step].foot(f);
    b.swing_to = &tunnel_.stances[step + 1].foot(f);
  }

  /// The messages of one configuration, by kind (empty: passed).
  struct ConfigResult {
    std::array<std::string, kKinds> message;
  };

  ConfigResult check_configuration(const Configuration& q, const BodyContacts& b, const std::string& at) {
    ConfigResult r;
    const std::vector<Eigen::Isometry3d> poses = robot_.forward_kinematics(q, *ctx_);
    std::array<Eigen::Isometry3d, 2> soles;
    for (const Foot f : kBothFeet) soles[index_of(f)] = robot_.end_effector_pose(poses, feet_[index_of(f)].ee);
    // Rule 4: contact feet at their footholds.
    for (const Foot f : kBothFeet) {
      if (b.foothold[index_of(f)] != nullptr) check_slide(f, *b.foothold[index_of(f)], soles[index_of(f)], at, r);
    }
    // Rule 6: stability over the contacts.
    std::vector<std::size_t> ees;
    std::string names;
    for (const Foot f : kBothFeet) {
      if (!b.contact[index_of(f)]) continue;
      ees.push_back(feet_[index_of(f)].ee);
      names += names.empty() ? std::string("the ") + footstep::to_string(f) : std::string(" and right");
    }
    if (!ees.empty()) {
      names += ees.size() == 2 ? " feet" : " foot";
      const robot::StabilityReport st = robot::static_stability(robot_, q, ees, o_.stability_margin, *ctx_);
      report_.min_stability_margin = std::min(report_.min_stability_margin, st.margin);
      if (!(st.margin >= o_.stability_margin - o_.tolerance)) {
        const std::string com = "the centre of mass at (" + num(st.com.x()) + ", " + num(st.com.y()) + ") is ";
        r.message[kStable] = at + ": " + com +
                             (st.margin >= 0.0 ? num(st.margin) + " m inside" : num(-st.margin) + " m outside") +
                             " the support polygon of " + names + ", less than stability_margin " +
                             num(o_.stability_margin) + " m inside";
      }
    }
    // Rule 7: exact collision.
    std::vector<std::size_t> raised_links;
    for (const Foot f : kBothFeet) {
      if (b.contact[index_of(f)]) raised_links.push_back(feet_[index_of(f)].link);
    }
    if (b.swing && near_foothold(*b.swing, soles[index_of(*b.swing)], b))
      raised_links.push_back(feet_[index_of(*b.swing)].link);
    std::sort(raised_links.begin(), raised_links.end());
    raised_links.erase(std::unique(raised_links.begin(), raised_links.end()), raised_links.end());
    CollisionQuery body;
    body.mode = CollisionMode::Exact;
    body.world_exempt_links = raised_links;
    const CollisionReport rep = robot_.check_collision(q, *ctx_, body);
    if (rep.collision)
      r.message[kBody] = at + ": " + robot::describe_collision(robot_, q, *ctx_, rep, CollisionMode::Exact).message;
    if (!raised_links.empty()) r.message[kFeet] = check_raised_feet(q, raised_links, at);
    return r;
  }

  /// Rule 4 for one contact foot.
  void check_slide(Foot f, const FootPose& hold, const Eigen::Isometry3d& sole, const std::string& at,
                   ConfigResult& r) const {
    const Eigen::Isometry3d target = hold.transform();
    const double d = (sole.translation() - target.translation()).norm();
    const double a = Eigen::AngleAxisd(sole.linear() * target.linear().transpose()).angle();
    const std::string what = at + ": the " + footstep::to_string(f) + " sole is ";
    const std::string where = " its foothold at " + pose_text(hold);
    if (d > o_.slide_tolerance + o_.tolerance)
      r.message[f == Foot::Left ? kSlideLeft : kSlideRight] =
          what + num(d) + " m from" + where + ", more than slide_tolerance " + num(o_.slide_tolerance) + " m";
    if (a > o_.slide_angle + o_.tolerance)
      r.message[f == Foot::Left ? kTurnLeft : kTurnRight] =
          what + "turned " + num(a) + " rad from" + where + ", more than slide_angle " + num(o_.slide_angle) + " rad";
  }

  /// Whether the swinging foot's sole frame is at most near_foothold_height above its old or new foothold's sole.
  [[nodiscard]] bool near_foothold(Foot f, const Eigen::Isometry3d& sole, const BodyContacts& b) const {
    const Eigen::Vector3d p = sole.translation();
    for (const FootPose* hold : {b.swing_from, b.swing_to}) {
      if (hold == nullptr) continue;
      if (p.z() > hold->z + o_.near_foothold_height + o_.tolerance) continue;
      const std::vector<Eigen::Vector2d> print =
          robot::convex_hull(footstep::sole_in_world(*hold, feet_[index_of(f)].sole));
      if (robot::signed_distance_to_polygon(print, p.head<2>()) >= -o_.tolerance) return true;
    }
    return false;
  }

  /// The feet resting on (or next to) their footholds alone against the world, raised by sole_clearance.
  std::string check_raised_feet(const Configuration& q, const std::vector<std::size_t>& links, const std::string& at) {
    Configuration raised = q;
    raised.base.translation().z() += o_.sole_clearance;
    CollisionQuery feet;
    feet.mode = CollisionMode::Exact;
    feet.self = false;
    const std::size_t count = robot_.model().links().size();
    for (std::size_t l = 0; l < count; ++l) {
      if (!std::binary_search(links.begin(), links.end(), l)) feet.world_exempt_links.push_back(l);
    }
    const CollisionReport rep = robot_.check_collision(raised, *ctx_, feet);
    if (!rep.collision) return {};
    const std::string checked = " (checked " + num(o_.sole_clearance) + " m above its sole)";
    if (rep.pairs.empty()) return at + ": a foot intersects the world" + checked;
    const std::size_t link = rep.pairs.front().link_a;
    const std::vector<Eigen::Isometry3d> poses = robot_.forward_kinematics(raised, *ctx_);
    return at + ": foot link " + robot::quoted_link_name(robot_, link) + " intersects " +
           robot::link_hit_names(robot_, poses, link, CollisionMode::Exact, world_.collision()) + checked;
  }

  // ---- a waypoint: rules 4-8

  void check_waypoint(std::size_t k) {
    const Waypoint& wp = trajectory_.waypoints[k];
    const BodyContacts b = contacts_of(k);
    const std::string at = label(k);
    ++report_.configurations_checked;
    ConfigResult r = check_configuration(wp.q, b, at);
    for (std::size_t kind = kSlideLeft; kind <= kTurnRight; ++kind) {
      if (!r.message[kind].empty()) add(k, 0, std::move(r.message[kind]));
    }
    check_support(k);
    for (std::size_t kind = kStable; kind < kKinds; ++kind) {
      if (!r.message[kind].empty()) add(k, 0, std::move(r.message[kind]));
    }
    check_tunnel(k);
  }

  // ---- rule 5: footholds on support surfaces, each checked at the first waypoint that stands on it

  void check_support(std::size_t k) {
    const ContactState& c = states_[k];
    const TunnelStance& st = tunnel_.stances[c.stance];
    const world::SupportSurfaces& surfaces = world_.surfaces();
    for (const Foot f : kBothFeet) {
      if (!c.contact[index_of(f)] || support_checked_[c.stance][index_of(f)] != 0) continue;
      support_checked_[c.stance][index_of(f)] = 1;
      const FootPose& hold = st.foot(f);
      const std::string what = label(k) + ": the " + footstep::to_string(f) + " foothold of stance " +
                               std::to_string(c.stance) + " at " + pose_text(hold);
      const std::vector<Eigen::Vector2d> sole = footstep::sole_in_world(hold, feet_[index_of(f)].sole);
      const std::optional<world::SupportHit> hit =
          surfaces.support(sole, hold.z - o_.surface_tolerance, hold.z + o_.surface_tolerance);
      if (!hit) {
        add(k, 0, what + " stands on no support surface within " + num(o_.surface_tolerance) + " m of its height");
        continue;
      }
      const std::size_t named = st.surface(f);
      if (named >= surfaces.surfaces().size()) {
        add(k, 0,
            what + " stands on " + surfaces.surfaces()[hit->surface].name + ", the tunnel names surface " +
                std::to_string(named) + " of " + std::to_string(surfaces.surfaces().size()));
      } else if (named != hit->surface) {
        add(k, 0,
            what + " stands on " + surfaces.surfaces()[hit->surface].name + ", the tunnel names " +
                surfaces.surfaces()[named].name);
      }
    }
  }

  // ---- rule 8: the projection inside the tunnel

  void check_tunnel(std::size_t k) {
    const Waypoint& wp = trajectory_.waypoints[k];
    const ContactState& c = states_[k];
    const TunnelParams& p = tunnel_.params;
    const double eps = o_.tolerance;
    const std::string at = label(k);
    const TunnelStance& st = tunnel_.stances[c.stance];
    if (c.swinging()) {
      const Foot f = c.air();
      const FootPose& a = st.foot(f);
      const FootPose& b = tunnel_.stances[c.stance + 1].foot(f);
      const Eigen::Isometry3d sole = robot_.end_effector_pose(wp.q, feet_[index_of(f)].ee, *ctx_);
      const Eigen::Vector3d s = sole.translation();
      const auto [t, dist] = segment_distance(s.head<2>(), a.planar(), b.planar());
      const std::string what = at + ": the swinging " + std::string(footstep::to_string(f)) + " sole ";
      const std::string between =
          " its footholds of stances " + std::to_string(c.stance) + " and " + std::to_string(c.stance + 1);
      if (dist > p.radius + eps)
        add(k, 0,
            what + "is " + num(dist) + " m (x-y) from the segment between" + between + ", more than radius " +
                num(p.radius) + " m");
      const double yaw = yaw_of(sole.linear());
      const double off = swing_yaw_offset(a, b, yaw);
      if (off > p.heading + eps)
        add(k, 0,
            what + "has yaw " + num(yaw) + " rad, " + num(off) + " rad outside the yaws " + num(a.yaw) + ".." +
                num(b.yaw) + " rad of" + between + ", more than heading " + num(p.heading) + " rad");
      const double above = s.z() - std::max(a.z, b.z);
      if (above > p.swing_height + eps)
        add(k, 0,
            what + "is " + num(above) + " m above the higher of" + between + ", more than swing_height " +
                num(p.swing_height) + " m");
    }
    const Eigen::Vector3d base = wp.q.base.translation();
    const Eigen::Matrix3d r = wp.q.base.linear();
    // The polyline through the midpoints of stances i - 1, i, i + 1 (those that exist; tunnel.h).
    const auto midpoint = [this](std::size_t i) {
      const TunnelStance& s = tunnel_.stances[i];
      return Eigen::Vector2d(0.5 * (s.left.x + s.right.x), 0.5 * (s.left.y + s.right.y));
    };
    const std::size_t first = c.stance == 0 ? 0 : c.stance - 1;
    const std::size_t last = std::min(c.stance + 1, tunnel_.steps());
    double dist = std::numeric_limits<double>::infinity();
    for (std::size_t j = first; j < last; ++j)
      dist = std::min(dist, segment_distance(base.head<2>(), midpoint(j), midpoint(j + 1)).second);
    if (dist > p.base_radius + eps)
      add(k, 0,
          at + ": the base is " + num(dist) + " m (x-y) from the polyline through the stance midpoints of stances " +
              std::to_string(first) + " to " + std::to_string(last) + ", more than base_radius " + num(p.base_radius) +
              " m");
    const double yaw = yaw_of(r);
    const double mean = world::mean_heading(st.left.yaw, st.right.yaw);
    const double off = std::abs(world::wrap_angle(yaw - mean));
    if (off > p.heading + eps)
      add(k, 0,
          at + ": the base yaw " + num(yaw) + " rad is " + num(off) + " rad from the mean foothold yaw " + num(mean) +
              " rad of stance " + std::to_string(c.stance) + ", more than heading " + num(p.heading) + " rad");
    const double roll = std::atan2(r(2, 1), r(2, 2));
    const double pitch = std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2)));
    for (const auto& [name, v] : {std::pair<const char*, double>{"roll", roll}, {"pitch", pitch}}) {
      if (std::abs(v) > p.base_tilt + eps)
        add(k, 0,
            at + ": the base " + name + " " + num(v) + " rad is beyond base_tilt " + num(p.base_tilt) +
                " rad (either way)");
    }
    const double height = base.z() - std::min(st.left.z, st.right.z);
    if (height < p.base_height_min - eps || height > p.base_height_max + eps)
      add(k, 0,
          at + ": the base is " + num(height) + " m above the lower foothold of stance " + std::to_string(c.stance) +
              ", outside [" + num(p.base_height_min) + ", " + num(p.base_height_max) + "] m");
  }

  // ---- interpolated configurations between waypoints k and k + 1: rules 4, 6, 7

  void check_motion(std::size_t k) {
    if (good_[k] == 0 || good_[k + 1] == 0 || legal_[k] == 0 || legal_[k + 1] == 0 || !legal_change(k)) return;
    const Waypoint& wa = trajectory_.waypoints[k];
    const Waypoint& wb = trajectory_.waypoints[k + 1];
    const ContactState& ca = states_[k];
    const ContactState& cb = states_[k + 1];
    // The contacts common to both ends; a foot in contact at one end only is the step's moving foot.
    BodyContacts b;
    for (const Foot f : kBothFeet) {
      const std::size_t i = index_of(f);
      b.contact[i] = ca.contact[i] && cb.contact[i];
      if (!b.contact[i]) {
        set_swing(b, f, ca.stance);
        continue;
      }
      const FootPose& ha = tunnel_.stances[ca.stance].foot(f);
      const FootPose& hb = tunnel_.stances[cb.stance].foot(f);
      if (same_foothold(ha, hb)) b.foothold[i] = &ha;
    }
    const Motion motion(wa.q, wb.q);
    const double steps = substep_count(wa.q, wb.q, trajectory_.interpolation);  // as the graph's edges
    if (!(steps <= static_cast<double>(o_.max_substeps))) {
      add(k, 1,
          "waypoint " + std::to_string(k) + " -> " + std::to_string(k + 1) + ": the motion needs " +
              (std::isfinite(steps) ? world::trimmed_text(steps, 0) : std::string("infinitely many")) +
              " sub-steps at the trajectory's interpolation, more than max_substeps " +
              std::to_string(o_.max_substeps) + ": its interpolated configurations are not checked");
      return;
    }
    const auto n = static_cast<std::size_t>(steps);
    std::array<bool, kKinds> reported{};
    for (std::size_t j = 1; j < n; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(n);
      ConfigResult r = check_configuration(motion.at(t), b, label(k, j, n));
      ++report_.configurations_checked;
      ++report_.interpolated_checked;
      for (std::size_t kind = 0; kind < kKinds; ++kind) {
        if (r.message[kind].empty() || reported[kind]) continue;
        reported[kind] = true;
        add(k, j, std::move(r.message[kind]));
      }
    }
  }

  const world::World& world_;
  const robot::Robot& robot_;
  const Tunnel& tunnel_;
  const FullBodyTrajectory& trajectory_;
  const TrajectoryValidatorOptions& o_;
  std::array<FootModel, 2> feet_;
  std::unique_ptr<robot::RobotContext> ctx_;
  TrajectoryReport report_;
  bool interpolation_ok_ = true;
  std::vector<char> good_;   // well-formed configuration (rule 1)
  std::vector<char> legal_;  // a contact pattern the tunnel allows at its stance (rule 3)
  std::vector<ContactState> states_;
  std::vector<std::array<char, 2>> support_checked_;  // [stance][foot]: rule 5 done
};

/// validate_contact_trajectory's rules C1-C5 (validator.h).
TrajectoryReport check_contact_trajectory(const world::World& world, const robot::Robot& robot,
                                          const std::vector<Configuration>& keys, const FullBodyTrajectory& t,
                                          const ContactTrajectoryOptions& o) {
  TrajectoryReport rep;
  const auto add = [&](std::size_t k, const std::string& m) {
    rep.violations.push_back({k, 0, "waypoint " + std::to_string(k) + ": " + m});
  };
  if (keys.empty()) throw std::invalid_argument("validate_contact_trajectory: no key configurations");
  if (t.waypoints.empty()) {
    rep.violations.push_back({0, 0, "the motion has no waypoint"});
    return rep;
  }
  const robot::RobotDescription& d = robot.description();
  // The contacts C3 knows: every limb's end effector (its frame), then the resting contacts (their points).
  struct Contact {
    std::string what;                // "end effector 'l_hand'", "resting contact 'left_knee'"
    std::vector<std::size_t> links;  // checked against the world (exempt from C2)
    std::size_t link = 0;            // the reference frame: link pose * frame
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    bool raised = false;                // checked sole_clearance above
    std::vector<Eigen::Vector3d> keys;  // the reference point in every key configuration
  };
  std::vector<Contact> contacts;
  for (const robot::Limb l : robot::kAllLimbs) {
    const robot::LimbChain& c = d.limb(l);
    if (c.joints.empty() || c.end_effector >= d.end_effectors.size()) continue;
    const robot::EndEffector& eff = d.end_effectors[c.end_effector];
    contacts.push_back({"end effector '" + eff.name + "'",
                        {eff.link},
                        eff.link,
                        eff.frame,
                        eff.kind == robot::EndEffectorKind::Foot,
                        {}});
  }
  for (const RestingContact& r : o.resting) {
    for (const std::size_t l : r.links)
      if (l >= robot.model().links().size())
        throw std::invalid_argument("validate_contact_trajectory: resting contact '" + r.name + "': no link " +
                                    std::to_string(l));
    if (r.link >= robot.model().links().size() || r.links.empty() || !r.point.allFinite())
      throw std::invalid_argument("validate_contact_trajectory: resting contact '" + r.name + "': a bad link or point");
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.translation() = r.point;
    contacts.push_back({"resting contact '" + r.name + "'", r.links, r.link, frame, true, {}});
  }
  auto ctx = robot.make_context(&world.collision());
  const auto wctx = world.collision().make_context();
  for (const Configuration& q : keys) {
    const std::vector<Eigen::Isometry3d> p = robot.forward_kinematics(q, *ctx);
    for (Contact& c : contacts) c.keys.push_back((p[c.link] * c.frame).translation());
  }
  std::vector<std::size_t> exempt;
  for (const Contact& c : contacts) exempt.insert(exempt.end(), c.links.begin(), c.links.end());
  const Configuration* prev = &keys.front();
  double prev_time = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
    const Waypoint& w = t.waypoints[k];
    const Configuration& q = w.q;
    ++rep.configurations_checked;
    if (static_cast<std::size_t>(q.joints.size()) != robot.dof_count() || !q.joints.allFinite() ||
        !q.base.matrix().allFinite()) {
      add(k, "malformed configuration");
      continue;
    }
    for (const std::string& m : limit_violations(robot, q, o.tolerance)) add(k, m);  // C1
    robot::CollisionQuery body;                                                      // C2
    body.mode = robot::CollisionMode::Exact;
    body.world_exempt_links = exempt;
    const robot::CollisionReport c = robot.check_collision(q, *ctx, body);
    if (c.collision) add(k, robot::describe_collision(robot, q, *ctx, c, robot::CollisionMode::Exact).message);
    Configuration raised = q;  // C3
    raised.base.translation().z() += o.sole_clearance;
    const std::vector<Eigen::Isometry3d> p = robot.forward_kinematics(q, *ctx);
    const std::vector<Eigen::Isometry3d> up = robot.forward_kinematics(raised, *ctx);
    for (const Contact& ct : contacts) {
      std::vector<std::size_t> hits;
      for (const std::size_t l : ct.links) {
        const std::vector<std::size_t> h = robot::link_world_hits(
            robot, l, (ct.raised ? up : p)[l], robot::CollisionMode::Exact, world.collision(), *wctx);
        hits.insert(hits.end(), h.begin(), h.end());
      }
      if (hits.empty()) continue;
      std::sort(hits.begin(), hits.end());
      hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
      const Eigen::Vector3d at = (p[ct.link] * ct.frame).translation();
      bool in_contact = false;
      for (const Eigen::Vector3d& x : ct.keys) in_contact = in_contact || (x - at).norm() <= o.contact_radius;
      if (!in_contact)
        add(k, ct.what + " touches " + robot::solid_names(world.collision(), hits) +
                   " away from every contact of the motion (" + num((at - ct.keys.front()).norm()) +
                   " m from the first)");
    }
    double jump = 0.0;  // C4
    for (Eigen::Index i = 0; i < q.joints.size(); ++i) jump = std::max(jump, std::abs(q.joints[i] - prev->joints[i]));
    const double base = (q.base.translation() - prev->base.translation()).norm();
    if (jump > o.max_joint_jump + o.tolerance || base > o.max_base_jump + o.tolerance)
      add(k, "a jump of " + num(jump) + " rad and " + num(base) + " m from the configuration before (at most " +
                 num(o.max_joint_jump) + " rad and " + num(o.max_base_jump) + " m)");
    if (!(w.time > prev_time)) add(k, "its time " + num(w.time) + " s does not increase");
    prev_time = w.time;
    prev = &q;
  }
  const Configuration& last = t.waypoints.back().q;  // C5
  if (o.end_at_last_key && (!(last.joints == keys.back().joints) || !last.base.isApprox(keys.back().base, 0.0)))
    add(t.waypoints.size() - 1, "the motion does not end at its last key configuration");
  return rep;
}

}  // namespace trajectory_check
}  // namespace

void TrajectoryValidatorOptions::validate() const {
  const auto bad = [](const char* field) {
    throw std::invalid_argument(std::string("TrajectoryValidatorOptions: ") + field + " must be finite and >= 0");
  };
  if (!(std::isfinite(stability_margin))) bad("stability_margin");  // may be negative: a looser margin
  if (!(std::isfinite(slide_tolerance) && slide_tolerance >= 0.0)) bad("slide_tolerance");
  if (!(std::isfinite(slide_angle) && slide_angle >= 0.0)) bad("slide_angle");
  if (!(std::isfinite(sole_clearance) && sole_clearance >= 0.0)) bad("sole_clearance");
  if (!(std::isfinite(near_foothold_height) && near_foothold_height >= 0.0)) bad("near_foothold_height");
  if (!(std::isfinite(surface_tolerance) && surface_tolerance >= 0.0)) bad("surface_tolerance");
  if (!(std::isfinite(time_epsilon) && time_epsilon >= 0.0)) bad("time_epsilon");
  if (!(std::isfinite(tolerance) && tolerance >= 0.0)) bad("tolerance");
  if (max_substeps < 1) throw std::invalid_argument("TrajectoryValidatorOptions: max_substeps must be >= 1");
}

std::string TrajectoryReport::summary() const {
  std::string out;
  for (const TrajectoryViolation& v : violations) out += v.message + "\n";
  return out;
}

std::string TrajectoryReport::first_message() const {
  return violations.empty() ? std::string() : violations[0].message;
}

bool TrajectoryReport::has(const std::string& text) const {
  return std::any_of(violations.begin(), violations.end(),
                     [&text](const TrajectoryViolation& v) { return v.message.find(text) != std::string::npos; });
}

TrajectoryReport validate_trajectory(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel,
                                     const FullBodyTrajectory& trajectory, const TrajectoryValidatorOptions& options) {
  return trajectory_check::Checker(world, robot, tunnel, trajectory, options).run();
}

TrajectoryReport validate_contact_trajectory(const world::World& world, const robot::Robot& robot,
                                             const std::vector<robot::Configuration>& keys,
                                             const FullBodyTrajectory& trajectory,
                                             const ContactTrajectoryOptions& options) {
  return trajectory_check::check_contact_trajectory(world, robot, keys, trajectory, options);
}

}  // namespace mrmha::fullbody
