#include "mrmha/fullbody/contact_motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <utility>

#include "mrmha/robot/link_hits.h"
#include "mrmha/world/text.h"

namespace mrmha::fullbody {
namespace {
namespace cmotion {  // file-local names apart from the unity build's other files

using robot::Configuration;
using robot::Limb;
constexpr std::size_t kLimbs = robot::kLimbCount;

std::size_t at(Limb l) { return static_cast<std::size_t>(l); }
bool is_leg(Limb l) { return l == Limb::LeftLeg || l == Limb::RightLeg; }
std::string text(double v) { return world::fixed_text(v, 3); }

Eigen::Isometry3d blend(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = Eigen::Quaterniond(a.linear()).slerp(t, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  r.translation() = (1.0 - t) * a.translation() + t * b.translation();
  return r;
}

/// What one motion knows of each limb.
struct LimbInfo {
  bool present = false;
  std::size_t ee = 0;
  std::size_t link = 0;                 // the end effector's link, or the contact point's
  const ContactPoint* point = nullptr;  // the contact point (nullptr: the end effector)
  std::vector<std::size_t> links;       // the links checked as the limb's contact
  std::vector<std::size_t> dofs;
  Eigen::Isometry3d t0 = Eigen::Isometry3d::Identity();  // end effector at q0, q1
  Eigen::Isometry3d t1 = Eigen::Isometry3d::Identity();
  std::vector<std::size_t> touch0;  // solids its link touches at q0, q1
  std::vector<std::size_t> touch1;
  bool free = false;   // no contact now (before a from_free move, after a to_free one)
  bool moved = false;  // its move is done: it holds t1
};

class Motion {
 public:
  Motion(const robot::Robot& robot, const world::CollisionWorld& world, const Configuration& q0,
         const Configuration& q1, robot::RobotContext& ctx, const ContactMotionOptions& o)
      : robot_(robot), world_(world), q0_(q0), q1_(q1), ctx_(ctx), o_(o), wctx_(world.make_context()), q_(q0) {
    const robot::RobotDescription& d = robot.description();
    const std::vector<Eigen::Isometry3d> p0 = robot.forward_kinematics(q0, ctx);
    const std::vector<Eigen::Isometry3d> p1 = robot.forward_kinematics(q1, ctx);
    limb_dof_.assign(static_cast<std::size_t>(q0.joints.size()), false);
    for (const Limb l : robot::kAllLimbs) {
      LimbInfo& i = limbs_[at(l)];
      const robot::LimbChain& chain = d.limb(l);
      if (chain.joints.empty() || chain.end_effector >= d.end_effectors.size()) continue;
      i.present = true;
      i.ee = chain.end_effector;
      i.link = d.end_effectors[chain.end_effector].link;
      i.links = {i.link};
      if (const std::optional<ContactPoint>& cp = o.contact_points[at(l)]) {
        i.point = &*cp;
        i.link = cp->link;
        i.links = cp->links;
      }
      i.dofs = chain.dofs;
      for (const std::size_t k : chain.dofs) limb_dof_.at(k) = true;
      i.t0 = pose(i, p0);
      i.t1 = pose(i, p1);
      i.touch0 = hits(i, p0);
      i.touch1 = hits(i, p1);
      exempt_.insert(exempt_.end(), i.links.begin(), i.links.end());
    }
  }

  /// The limb's contact frame at `poses`: its end effector's, or its contact point with its link's orientation.
  [[nodiscard]] Eigen::Isometry3d pose(const LimbInfo& i, const std::vector<Eigen::Isometry3d>& poses) const {
    if (i.point == nullptr) return robot_.end_effector_pose(poses, i.ee);
    return poses[i.link] * Eigen::Translation3d(i.point->point);
  }
  [[nodiscard]] Eigen::Isometry3d pose(Limb l, const Configuration& c) {
    return pose(limbs_[at(l)], robot_.forward_kinematics(c, ctx_));
  }
  /// The solids the limb's contact links touch at `poses` (exact mode), ascending, once each.
  [[nodiscard]] std::vector<std::size_t> hits(const LimbInfo& i, const std::vector<Eigen::Isometry3d>& poses) const {
    std::vector<std::size_t> out;
    for (const std::size_t link : i.links) {
      const std::vector<std::size_t> h =
          robot::link_world_hits(robot_, link, poses[link], robot::CollisionMode::Exact, world_, *wctx_);
      out.insert(out.end(), h.begin(), h.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  LimbInfo& limb(Limb l) { return limbs_[at(l)]; }
  struct Mark {
    std::size_t waypoints = 0;
    Configuration q;
    double time = 0.0;
  };
  [[nodiscard]] Mark mark() const { return {out_.trajectory.waypoints.size(), q_, time_}; }
  /// Back to `k` (the samples' count stays: they were checked).
  void restore(const Mark& k) {
    out_.trajectory.waypoints.resize(k.waypoints);
    q_ = k.q;
    time_ = k.time;
  }
  [[nodiscard]] const Configuration& q() const { return q_; }
  ContactMotion& out() { return out_; }

  /// One sample at overall progress p (base and the joints of no limb), `moving` at `target`, the others
  /// held. False (and out().message) when it fails.
  enum class Sampled { Ok, Failed, Jump };
  Sampled sample(double p, Limb moving, const Eigen::Isometry3d& target, const std::vector<std::size_t>& allowed,
                 const std::string& what) {
    Configuration c = q_;
    p = std::min(1.0, p / o_.base_share);  // the base (and the joints of no limb) get there by base_share
    c.base = blend(q0_.base, q1_.base, p);
    if (o_.base_path != BasePath::Linear) {  // one of height and position first, then the other
      const bool up_first = o_.base_path == BasePath::HeightFirst;
      const double first = std::min(1.0, 2.0 * p);
      const double second = std::max(0.0, 2.0 * p - 1.0);
      const Eigen::Vector3d a = q0_.base.translation();
      const Eigen::Vector3d b = q1_.base.translation();
      const double tz = up_first ? first : second;
      const double txy = up_first ? second : first;
      c.base.translation() =
          Eigen::Vector3d(a.x() + txy * (b.x() - a.x()), a.y() + txy * (b.y() - a.y()), a.z() + tz * (b.z() - a.z()));
    }
    for (Eigen::Index k = 0; k < c.joints.size(); ++k)
      if (!limb_dof_[static_cast<std::size_t>(k)]) c.joints[k] = (1.0 - p) * q0_.joints[k] + p * q1_.joints[k];
    // The contact points first, all at once (their IK may move the base), then the end effectors.
    std::vector<robot::PointTarget> points;
    std::vector<std::size_t> point_dofs;
    // When that IK moves the base, the end effectors' positions join it (a folded arm cannot follow a base
    // that moves away from its hand), their orientations refined by their own IK after it.
    const bool base_moves = o_.point_ik.base_height || o_.point_ik.base_tilt;
    bool any_point = false;
    for (const Limb l : robot::kAllLimbs) {
      const LimbInfo& i = limbs_[at(l)];
      if (!i.present || (i.point == nullptr && !base_moves) || (l != moving && i.free)) continue;
      const Eigen::Isometry3d& goal = l == moving ? target : (i.moved ? i.t1 : i.t0);
      const double weight = l == moving ? o_.moving_point_weight : 1.0;
      if (i.point != nullptr) {
        any_point = true;
        points.push_back({i.link, i.point->point, goal.translation(), weight});
        point_dofs.insert(point_dofs.end(), i.point->dofs.begin(), i.point->dofs.end());
      } else {
        const robot::EndEffector& ee = robot_.description().end_effectors[i.ee];
        points.push_back({ee.link, ee.frame.translation(), goal.translation(), weight});
        point_dofs.insert(point_dofs.end(), i.dofs.begin(), i.dofs.end());
      }
    }
    if (any_point) (void)robot::solve_points_ik(robot_, points, point_dofs, c, ctx_, o_.point_ik);
    for (const Limb l : robot::kAllLimbs) {
      LimbInfo& i = limbs_[at(l)];
      if (!i.present) continue;
      if (l != moving && i.free) continue;  // a free limb keeps its joints
      const Eigen::Isometry3d& goal = l == moving ? target : (i.moved ? i.t1 : i.t0);
      robot::IkResult ik;
      if (i.point != nullptr)
        ik.position_error = (pose(l, c).translation() - goal.translation()).norm();
      else
        ik = robot::solve_limb_ik(robot_, l, goal, c, ctx_,
                                  (l != moving || o_.arm_ik_moving) && o_.arm_ik && !is_leg(l) ? *o_.arm_ik : o_.ik);
      // The moving limb's path away from its contacts is a guide: it may miss it by via_tolerance.
      const double tolerance = l == moving && allowed.empty() ? o_.via_tolerance : o_.ik_tolerance;
      if (ik.position_error > tolerance) {
        out_.message = what + ": " + robot::to_string(l) +
                       " IK: " + (i.point != nullptr ? "its contact point" : "the end effector") + " stays " +
                       text(ik.position_error) + " m from its target";
        return Sampled::Failed;
      }
    }
    double jump = 0.0;
    for (Eigen::Index k = 0; k < c.joints.size(); ++k) jump = std::max(jump, std::abs(c.joints[k] - q_.joints[k]));
    if (jump > o_.max_joint_jump) {
      out_.message =
          what + ": a joint jumps " + text(jump) + " rad between two samples (at most " + text(o_.max_joint_jump) + ")";
      return Sampled::Jump;
    }
    if (!check(c, moving, allowed, what)) return Sampled::Failed;
    append(c, moving);
    return Sampled::Ok;
  }

  /// The joint interpolation from the current configuration to q1 (the last phase), every sample checked with
  /// the contacts of q1.
  bool settle(const std::string& what) {
    const Configuration from = q_;
    // The limbs in contact may be on another IK branch than q1's: within snap_joint of it, or the motion
    // fails; free limbs and the joints of no limb move freely.
    std::vector<bool> held(limb_dof_.size(), false);
    for (const LimbInfo& i : limbs_)
      if (i.present && !i.free)
        for (const std::size_t k : i.dofs) held[k] = true;
    double worst = 0.0;
    double travel = 0.0;
    for (Eigen::Index k = 0; k < from.joints.size(); ++k) {
      const double d = std::abs(from.joints[k] - q1_.joints[k]);
      travel = std::max(travel, d);
      if (held[static_cast<std::size_t>(k)]) worst = std::max(worst, d);
    }
    const double base = (from.base.translation() - q1_.base.translation()).norm();
    if (!(worst <= o_.snap_joint) || !(base <= o_.snap_base)) {
      out_.message = what + ": the motion ends " + text(worst) + " rad and " + text(base) +
                     " m from the next configuration (at most " + text(o_.snap_joint) + " rad and " +
                     text(o_.snap_base) + " m)";
      return false;
    }
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(travel / o_.max_joint_step - 1e-9)));
    for (std::size_t s = 1; s <= n; ++s) {
      const Configuration c = s == n ? q1_ : interpolate(from, q1_, static_cast<double>(s) / static_cast<double>(n));
      if (!check(c, std::nullopt, {}, what)) return false;
      append(c, std::nullopt);
    }
    return true;
  }

 private:
  bool check(const Configuration& c, std::optional<Limb> moving, const std::vector<std::size_t>& allowed,
             const std::string& what) {
    ++out_.samples;
    robot::CollisionQuery body;
    body.mode = robot::CollisionMode::Exact;
    body.world_exempt_links = exempt_;
    robot::RobotContext& ctx = ctx_;
    const robot::CollisionReport rep = robot_.check_collision(c, ctx, body);
    if (rep.collision) {
      out_.message = what + ": " + robot::describe_collision(robot_, c, ctx, rep, robot::CollisionMode::Exact).message;
      return false;
    }
    Configuration raised = c;
    raised.base.translation().z() += o_.sole_clearance;
    const std::vector<Eigen::Isometry3d> poses = robot_.forward_kinematics(c, ctx);
    const std::vector<Eigen::Isometry3d> up = robot_.forward_kinematics(raised, ctx);
    for (const Limb l : robot::kAllLimbs) {
      const LimbInfo& i = limbs_[at(l)];
      if (!i.present) continue;
      const std::vector<std::size_t>& ok = moving && *moving == l ? allowed
                                           : i.free               ? none_
                                           : i.moved              ? i.touch1
                                                                  : i.touch0;
      std::vector<std::size_t> hits = this->hits(i, is_leg(l) ? up : poses);
      std::erase_if(hits, [&](std::size_t h) { return std::find(ok.begin(), ok.end(), h) != ok.end(); });
      // Within grasp_radius of one of its contacts an end effector closes on it (rigid closed hands overlap a
      // rung before their frame reaches it: validator.h, ContactTrajectoryOptions::contact_radius).
      const bool moving_limb = moving && *moving == l;
      if (!hits.empty() && (!i.free || moving_limb)) {
        const Eigen::Vector3d e = pose(i, poses).translation();
        if ((e - i.t0.translation()).norm() <= o_.grasp_radius || (e - i.t1.translation()).norm() <= o_.grasp_radius)
          hits.clear();
      }
      if (!hits.empty()) {
        out_.message = what + ": " + robot::to_string(l) + " link " + robot::quoted_link_name(robot_, i.link) +
                       " hits " + robot::solid_names(world_, hits);
        return false;
      }
    }
    return true;
  }

  void append(const Configuration& c, std::optional<Limb> moving) {
    const double d = std::max((c.base.translation() - q_.base.translation()).norm(), ee_travel(c));
    time_ += std::max(0.02, d / o_.speed);
    Waypoint w;
    w.time = time_;
    w.q = c;
    w.left_contact = !(moving && *moving == Limb::LeftLeg) && !limbs_[at(Limb::LeftLeg)].free;
    w.right_contact = !(moving && *moving == Limb::RightLeg) && !limbs_[at(Limb::RightLeg)].free;
    out_.trajectory.waypoints.push_back(std::move(w));
    q_ = c;
  }

  /// The largest end-effector displacement from the current configuration to c.
  double ee_travel(const Configuration& c) {
    const std::vector<Eigen::Isometry3d> a = robot_.forward_kinematics(q_, ctx_);
    const std::vector<Eigen::Isometry3d> b = robot_.forward_kinematics(c, ctx_);
    double d = 0.0;
    for (const LimbInfo& i : limbs_)
      if (i.present) d = std::max(d, (a[i.link].translation() - b[i.link].translation()).norm());
    return d;
  }

  const robot::Robot& robot_;
  const world::CollisionWorld& world_;
  const Configuration& q0_;
  const Configuration& q1_;
  robot::RobotContext& ctx_;
  const ContactMotionOptions& o_;
  std::unique_ptr<world::WorldQueryContext> wctx_;
  std::array<LimbInfo, kLimbs> limbs_{};
  std::vector<bool> limb_dof_;
  std::vector<std::size_t> exempt_;
  std::vector<std::size_t> none_;
  Configuration q_;
  double time_ = 0.0;
  ContactMotion out_;
};

}  // namespace cmotion
}  // namespace

ContactMotion contact_motion(const robot::Robot& robot, const world::CollisionWorld& world,
                             const robot::Configuration& q0, const robot::Configuration& q1,
                             const std::vector<LimbMove>& moves, robot::RobotContext& ctx,
                             const ContactMotionOptions& o) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.max_step) || !positive(o.speed) || !positive(o.max_joint_step) || !positive(o.ik_tolerance) ||
      !positive(o.via_tolerance) || !(o.grasp_radius >= 0.0) || !positive(o.base_share) || !(o.base_share <= 1.0) ||
      !(o.retract >= 0.0) || !(o.foot_retract >= 0.0) || !(o.lift >= 0.0) || !(o.sole_clearance >= 0.0) ||
      !(o.snap_joint >= 0.0) || !(o.snap_base >= 0.0))
    throw std::invalid_argument("contact_motion: invalid ContactMotionOptions");
  using cmotion::blend;
  using cmotion::is_leg;
  using cmotion::LimbInfo;
  using cmotion::Motion;
  Motion m(robot, world, q0, q1, ctx, o);
  for (const LimbMove& mv : moves) {
    if (!m.limb(mv.limb).present)
      throw std::invalid_argument(std::string("contact_motion: the robot has no end effector on its ") +
                                  robot::to_string(mv.limb));
    m.limb(mv.limb).free = mv.from_free;
  }
  const double count = static_cast<double>(std::max<std::size_t>(moves.size(), 1));
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const LimbMove& mv = moves[k];
    LimbInfo& i = m.limb(mv.limb);
    const std::string what = std::string("move ") + std::to_string(k + 1) + " of " + std::to_string(moves.size()) +
                             " (" + robot::to_string(mv.limb) + ")";
    // One attempt at the move with its offsets scaled by `scale`: an end effector that cannot reach its
    // offset pose (a foot drawn back on a vertical ladder) tries again closer to its contacts.
    const auto attempt = [&](double scale) -> bool {
      // The path of its end effector: from its pose now to the offset pose by the old contact, to the offset
      // pose by the new one, to the new contact.
      const Eigen::Isometry3d from = m.pose(mv.limb, m.q());
      const auto offset = [&](const Eigen::Isometry3d& t, const Eigen::Isometry3d& base) {
        Eigen::Vector3d in = o.away.norm() > 1e-9 ? o.away : Eigen::Vector3d(base.translation() - t.translation());
        in.z() = 0.0;
        if (in.norm() > 1e-9) in.normalize();
        Eigen::Isometry3d r = t;
        r.translation() +=
            scale * ((is_leg(mv.limb) ? o.foot_retract : o.retract) * in + Eigen::Vector3d(0.0, 0.0, o.lift));
        return r;
      };
      const Eigen::Isometry3d a = mv.from_free ? from : offset(from, m.q().base);
      const Eigen::Isometry3d b = mv.to_free ? i.t1 : offset(i.t1, q1.base);
      // A free hand reaching for a rung comes from further back and above (a line from the hip to the
      // pre-grasp pose would cross the rungs below it).
      Eigen::Isometry3d b2 = b;
      if (mv.from_free && !mv.to_free) {
        b2 = offset(i.t1, q1.base);
        b2.translation() += scale * Eigen::Vector3d(0.0, 0.0, o.lift);
        const Eigen::Vector3d back = (b2.translation() - i.t1.translation());
        b2.translation() += back;  // twice the offset
      }
      const std::array<std::pair<Eigen::Isometry3d, Eigen::Isometry3d>, 4> legs{
          {{from, a}, {a, b2}, {b2, b}, {b, i.t1}}};
      const std::array<const std::vector<std::size_t>*, 4> allowed{&i.touch0, nullptr, nullptr, &i.touch1};
      const std::vector<std::size_t> none;
      double total = 0.0;
      for (const auto& [p, q] : legs) total += (q.translation() - p.translation()).norm();
      const double base_len = (q1.base.translation() - q0.base.translation()).norm() / count;
      double done = 0.0;
      for (std::size_t leg = 0; leg < legs.size(); ++leg) {
        const double len = (legs[leg].second.translation() - legs[leg].first.translation()).norm();
        if (len < 1e-9) continue;
        const double share = total > 0.0 ? len / total : 1.0;
        const auto n =
            static_cast<std::size_t>(std::max(1.0, std::ceil(std::max(len, share * base_len) / o.max_step - 1e-9)));
        const std::vector<std::size_t>& ok = allowed[leg] != nullptr ? *allowed[leg] : none;
        // Samples at t in (t0, t1]: a joint that jumps between two (the IK took another branch near a
        // singularity) is sampled at halves, 6 times at most.
        const auto run = [&](const auto& self, double t0, double t1, int depth) -> bool {
          const double progress = (static_cast<double>(k) + (done + t1 * len) / std::max(total, 1e-9)) / count;
          const Motion::Sampled r = m.sample(progress, mv.limb, blend(legs[leg].first, legs[leg].second, t1), ok, what);
          if (r == Motion::Sampled::Ok) return true;
          if (r == Motion::Sampled::Failed || depth >= 6) return false;
          const double mid = 0.5 * (t0 + t1);
          return self(self, t0, mid, depth + 1) && self(self, mid, t1, depth + 1);
        };
        for (std::size_t s = 1; s <= n; ++s) {
          const double t = static_cast<double>(s) / static_cast<double>(n);
          if (!run(run, static_cast<double>(s - 1) / static_cast<double>(n), t, 0)) return false;
        }
        done += len;
      }
      return true;
    };
    bool done_move = false;
    for (const double scale : {1.0, 0.5, 0.25}) {
      const Motion::Mark mark = m.mark();
      if (attempt(scale)) {
        done_move = true;
        break;
      }
      m.restore(mark);
    }
    if (!done_move) {
      ContactMotion out = std::move(m.out());
      out.ok = false;
      return out;
    }
    i.moved = true;
    i.free = mv.to_free;
  }
  if (!o.snap) {
    ContactMotion out = std::move(m.out());
    out.ok = true;
    return out;
  }
  if (!m.settle("the last motion to the next configuration")) {
    ContactMotion out = std::move(m.out());
    out.ok = false;
    return out;
  }
  ContactMotion out = std::move(m.out());
  out.ok = true;
  return out;
}

}  // namespace mrmha::fullbody
