#include "mrmha/adaptive/plan_tracking.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "mrmha/adaptive/crawl_motion.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/ladder/lift.h"
#include "mrmha/world/text.h"

#include "ladder_dismount.h"

namespace mrmha::adaptive {
namespace {

using fullbody::TrackStatus;

/// The chains of consecutive bipedal segments (a ladder or crawl segment ends one).
std::vector<std::vector<std::size_t>> bipedal_chains(const multirep::MultiPlanReport& r) {
  std::vector<std::vector<std::size_t>> chains;
  bool open = false;
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const multirep::Segment& s = r.segments[k];
    if (s.rep != multirep::Rep::Bipedal) {
      open = false;
      continue;
    }
    if (!open || r.segments[chains.back().back()].last != s.first) chains.emplace_back();
    chains.back().push_back(k);
    open = true;
  }
  return chains;
}

/// The limbs whose contacts differ from a to b, in the ladder controller's order.
std::vector<fullbody::LimbMove> ladder_moves(const ladder::LadderState& a, const ladder::LadderState& b) {
  std::vector<fullbody::LimbMove> out;
  for (const robot::Limb l : robot::kAllLimbs)
    if (!(a[l] == b[l])) out.push_back({l, false, false});
  return out;
}

}  // namespace

LadderTracking track_ladder_segment(const multirep::MultiGraph& g, const multirep::MultiPlanReport& plan, std::size_t k,
                                    const robot::Configuration& before, const robot::Configuration& after) {
  const auto t0 = std::chrono::steady_clock::now();
  LadderTracking out;
  out.segment = k;
  const multirep::Segment& seg = plan.segments.at(k);
  const robot::Robot& robot = g.robot();
  const auto finish = [&](std::string message) {
    out.message = std::move(message);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  // The lifted ladder states, then the motions between them.
  out.keys.push_back(before);
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    const multirep::JointState& s = plan.states.at(i);
    if (s.rep != multirep::Rep::Ladder) return finish("plan state " + std::to_string(i) + " is not a ladder state");
    const ladder::LadderSpace& sp = g.ladder(s.ladder).space();
    auto lctx = robot.make_context(&sp.world().collision());
    const ladder::LadderLiftResult l = ladder::lift_ladder_state(robot, sp.contacts(s.climb), *lctx);
    if (!l.ok()) return finish("plan state " + std::to_string(i) + " does not lift: " + l.message);
    out.keys.push_back(l.q);
  }
  out.keys.push_back(after);
  auto ctx = robot.make_context(&g.world().collision());
  const std::size_t n = out.keys.size();
  // Away from the rungs: the ladder climbs along its yaw, the robot stands behind its rung plane.
  const double yaw = g.scene().ladders.at(plan.states[seg.first].ladder).pose.yaw;
  const Eigen::Vector3d away(-std::cos(yaw), -std::sin(yaw), 0.0);
  double time = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    std::vector<fullbody::LimbMove> moves;
    std::string what;
    if (j == 0) {  // the mount: the hands to their rungs, then the feet
      moves = {{robot::Limb::LeftArm, true, false},
               {robot::Limb::RightArm, true, false},
               {robot::Limb::LeftLeg, false, false},
               {robot::Limb::RightLeg, false, false}};
      what = "the mount onto the ladder (plan states " + std::to_string(seg.first - 1) + " -> " +
             std::to_string(seg.first) + ")";
    } else if (j + 2 == n) {  // the dismount: the ladder controller's (ladder_dismount.h)
      const std::string what_d =
          "the dismount (plan states " + std::to_string(seg.last) + " -> " + std::to_string(seg.last + 1) + ")";
      const multirep::JointState& s = plan.states.at(seg.last);
      const robot::Configuration& from = out.trajectory.waypoints.back().q;
      // The rails' grip heights tried in order; a motion counts when the validator accepts it on its own (a
      // hand leaving a rail near its top may touch it beyond the contact radius).
      DismountMotion d;
      std::string tried;
      for (const double margin : {0.07, 0.05, 0.09, 0.11}) {
        DismountOptions dopt;
        dopt.rail_top_margin = margin;
        d = ladder_dismount(robot, g.ladder(s.ladder).space(), s.climb, from, out.keys[j + 1], away, *ctx, dopt);
        out.samples += d.samples;
        if (d.ok) {
          std::vector<robot::Configuration> keys{from};
          keys.insert(keys.end(), d.keys.begin(), d.keys.end());
          keys.push_back(out.keys[j + 1]);
          const fullbody::TrajectoryReport r =
              fullbody::validate_contact_trajectory(g.world(), robot, keys, d.trajectory, {});
          if (r.ok()) break;
          d.ok = false;
          d.message = "the validator refuses it: " + r.first_message();
        }
        tried += (tried.empty() ? "" : "; ") +
                 ("rails held " + world::trimmed_text(margin, 2) + " m below their top: " + d.message);
      }
      if (!d.ok) d.message = tried;
      if (!d.ok) {
        out.dismount_message = what_d + ": " + d.message;
        out.keys.pop_back();  // the motion ends at the last ladder state
        break;
      }
      out.cost += motion_length(robot, from, d.trajectory, *ctx);
      for (std::size_t w = 0; w < d.trajectory.waypoints.size(); ++w) {
        fullbody::Waypoint wp = std::move(d.trajectory.waypoints[w]);
        wp.time += time;
        wp.stance = seg.last;
        out.trajectory.waypoints.push_back(std::move(wp));
      }
      // The dismount's keys before `after`, for the validator's contacts.
      out.keys.insert(out.keys.end() - 1, d.keys.begin(), d.keys.end());
      out.dismount = true;
      break;
    } else {
      const std::size_t i = seg.first + j - 1;
      moves = ladder_moves(plan.states[i].climb, plan.states[i + 1].climb);
      what = "the climb from plan state " + std::to_string(i) + " to " + std::to_string(i + 1);
    }
    // Between lifted ladder states the motion holds their contacts on its own IK branch (the lifts are
    // independent: an arm's elbow may differ by 0.6 rad); it ends at `after` itself.
    fullbody::ContactMotionOptions mo;
    mo.snap = false;
    mo.away = away;
    if (j == 0) mo.base_share = 0.25;  // the mount: the base takes its climbing posture as the first hand reaches up
    const robot::Configuration from = out.trajectory.waypoints.empty() ? before : out.trajectory.waypoints.back().q;
    const fullbody::ContactMotion m =
        fullbody::contact_motion(robot, g.world().collision(), from, out.keys[j + 1], moves, *ctx, mo);
    out.samples += m.samples;
    if (!m.ok) return finish(what + ": " + m.message);
    if (m.trajectory.waypoints.empty()) return finish(what + ": no motion");
    out.cost += motion_length(robot, from, m.trajectory, *ctx);
    for (fullbody::Waypoint w : m.trajectory.waypoints) {
      w.time += time;
      w.stance = seg.first + j;  // the plan state the motion leaves (the mount: the ladder's first)
      out.trajectory.waypoints.push_back(std::move(w));
    }
    time = out.trajectory.waypoints.back().time;
  }
  fullbody::ContactTrajectoryOptions vo;
  vo.end_at_last_key = out.dismount;  // without the dismount the motion ends on the ladder, on its own IK branch
  out.report = fullbody::validate_contact_trajectory(g.world(), robot, out.keys, out.trajectory, vo);
  out.tracked = out.report->ok();
  return finish(out.tracked ? ""
                            : "the validator found " + std::to_string(out.report->violations.size()) +
                                  " violations: " + out.report->first_message());
}

CrawlTracking track_crawl_segment(const multirep::MultiGraph& g, const multirep::MultiPlanReport& plan, std::size_t k) {
  const auto t0 = std::chrono::steady_clock::now();
  CrawlTracking out;
  out.segment = k;
  const multirep::Segment& seg = plan.segments.at(k);
  const robot::Robot& robot = g.robot();
  const auto finish = [&](std::string message) {
    out.message = std::move(message);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  std::vector<crawl::CrawlPose> poses;
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    const multirep::JointState& s = plan.states.at(i);
    if (s.rep != multirep::Rep::Crawl) return finish("plan state " + std::to_string(i) + " is not a crawl state");
    poses.push_back(s.crawl.pose);
  }
  auto ctx = robot.make_context(&g.world().collision());
  CrawlMotion m = crawl_segment_motion(robot, g.world(), g.posture(), poses, seg.first, *ctx);
  out.samples = m.samples;
  out.keys = std::move(m.keys);
  if (!m.ok) return finish(std::move(m.message));
  out.trajectory = std::move(m.trajectory);
  out.cost = m.cost;
  out.resting = crawl_knees(robot, g.posture()).resting;
  fullbody::ContactTrajectoryOptions vo;
  vo.resting = out.resting;
  out.report = fullbody::validate_contact_trajectory(g.world(), robot, out.keys, out.trajectory, vo);
  out.tracked = out.report->ok();
  out.transition_message =
      "the kneel_down and stand_up transitions (the standing stance at the passage's portal to the crawling posture "
      "and back) have no full-body model: not built";
  return finish(out.tracked ? ""
                            : "the validator found " + std::to_string(out.report->violations.size()) +
                                  " violations: " + out.report->first_message());
}

double PlanTracking::fullbody_cost() const {
  double c = 0.0;
  for (const ChainTracking& ch : chains) c += ch.result.cost;
  for (const LadderTracking& l : ladders) c += l.cost;
  for (const CrawlTracking& l : crawls) c += l.cost;
  return c;
}

fullbody::Tunnel segment_tunnel(const world::World& world, const multirep::MultiPlanReport& plan, std::size_t k) {
  const multirep::Segment& s = plan.segments.at(k);
  std::vector<footstep::FootstepState> states;
  for (std::size_t i = s.first; i <= s.last; ++i) states.push_back(plan.states.at(i).bipedal);
  return fullbody::make_bipedal_tunnel(world, states, {}, s.first, s.element);
}

namespace {

/// The first gap among the motions of a kind of controller segment (ladder or crawl): "" when each has its whole
/// motion; a motion the validator refused sets `invalid` (its segment and why). `missing(l)` says what a tracked
/// motion lacks ("" when nothing: a ladder's dismount, a crawl's transitions).
template <class Tracking, class Missing>
std::string controller_gap(const std::vector<Tracking>& records, const multirep::MultiPlanReport& plan,
                           const char* kind, std::string& invalid, Missing missing) {
  std::string gap;
  for (const Tracking& l : records) {
    const multirep::Segment& seg = plan.segments[l.segment];
    const std::string which = "segment " + std::to_string(l.segment) + " (" + kind + " '" + seg.element +
                              "', plan states " + std::to_string(seg.first) + ".." + std::to_string(seg.last) + ")";
    if (l.report && !l.report->ok()) {
      invalid = which + ": " + l.message;
      return gap;
    }
    if (!gap.empty()) continue;
    if (!l.tracked) {
      gap = which + " has no full-body motion: the " + kind + " controller's model fails at " + l.message;
    } else if (const std::string m = missing(l); !m.empty()) {
      gap = which + m;
    }
  }
  return gap;
}

PlanTracking track(const world::World& world, const robot::Robot& robot, const multirep::MultiGraph* graph,
                   const multirep::MultiPlanReport& plan, const fullbody::TrackRequest& given, unsigned concurrency) {
  const auto t0 = std::chrono::steady_clock::now();
  fullbody::TrackRequest request = given;
  fullbody::use_distance_field(world, request);
  PlanTracking out;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const multirep::Rep r = plan.segments[k].rep;
    if (r != multirep::Rep::Bipedal && graph == nullptr) out.not_built.push_back(k);
  }
  for (const std::vector<std::size_t>& chain : bipedal_chains(plan)) {
    ChainTracking c;
    c.segments = chain;
    std::vector<fullbody::PlanSegment> segs;
    try {  // a plan the tracking phase cannot take (a malformed segment) fails this run, not the others
      for (const std::size_t k : chain) {
        c.tunnels.push_back(segment_tunnel(world, plan, k));
        segs.push_back({c.tunnels.back(), plan.segments[k].executable});
      }
      c.result = fullbody::track_plan(world, robot, segs, request, concurrency);
    } catch (const std::invalid_argument& e) {
      c.result = {};
      c.result.segments.resize(chain.size());
      c.result.message = std::string("the tracking phase refuses the plan: ") + e.what();
    }
    for (const fullbody::SegmentTrack& st : c.result.segments) out.expansions += st.result.search.expansions;
    c.reports.resize(chain.size());
    if (c.result.tracked) {
      for (std::size_t j = 0; j < chain.size(); ++j)
        c.reports[j] =
            fullbody::validate_trajectory(world, robot, c.tunnels[j], c.result.segments[j].result.trajectory);
    }
    out.chains.push_back(std::move(c));
    if (!out.chains.back().result.tracked) break;  // a failed chain ends the phase (Fig. 2.2: plan again)
  }
  const bool chains_tracked =
      std::all_of(out.chains.begin(), out.chains.end(), [](const ChainTracking& c) { return c.result.tracked; });
  // Ladder segments between two tracked chains: from the one's last configuration to the other's first.
  if (graph != nullptr && chains_tracked) {
    const auto chain_of = [&](std::size_t segment) -> const ChainTracking* {
      for (const ChainTracking& c : out.chains)
        if (std::find(c.segments.begin(), c.segments.end(), segment) != c.segments.end()) return &c;
      return nullptr;
    };
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
      if (plan.segments[k].rep != multirep::Rep::Ladder) continue;
      const ChainTracking* before = k > 0 ? chain_of(k - 1) : nullptr;
      const ChainTracking* after = chain_of(k + 1);
      if (before == nullptr || after == nullptr || before->result.segments.empty() || after->result.segments.empty() ||
          before->result.segments.back().result.trajectory.waypoints.empty() ||
          after->result.segments.front().result.trajectory.waypoints.empty()) {
        LadderTracking l;
        l.segment = k;
        l.message = "no tracked bipedal segment on both sides of the ladder";
        out.ladders.push_back(std::move(l));
        break;
      }
      out.ladders.push_back(track_ladder_segment(*graph, plan, k,
                                                 before->result.segments.back().result.trajectory.waypoints.back().q,
                                                 after->result.segments.front().result.trajectory.waypoints.front().q));
    }
  }
  // Crawl segments: the crawl controller's model between their states (its transitions: CrawlTracking).
  if (graph != nullptr && chains_tracked)
    for (std::size_t k = 0; k < plan.segments.size(); ++k)
      if (plan.segments[k].rep == multirep::Rep::Crawl) out.crawls.push_back(track_crawl_segment(*graph, plan, k));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const ChainTracking& c : out.chains) {
    if (!c.result.tracked) {
      out.status = "not_tracked";
      out.message = c.result.message;
      return out;
    }
    for (std::size_t j = 0; j < c.segments.size(); ++j) {
      if (!c.reports[j]->ok()) {
        out.status = "invalid";
        out.message = "segment " + std::to_string(c.segments[j]) + ": the validator found " +
                      std::to_string(c.reports[j]->violations.size()) +
                      " violations: " + c.reports[j]->violations.front().message;
        return out;
      }
    }
  }
  // A motion the validator refuses is invalid; a ladder segment whose model fails, or whose dismount it cannot
  // execute, has no (whole) motion, and so has a crawl segment whose model fails or whose transitions have no
  // motion: partial, with the reason.
  std::string invalid;
  const std::string ladder_gap =
      controller_gap(out.ladders, plan, "ladder", invalid, [](const LadderTracking& l) -> std::string {
        return l.dismount ? std::string() : ": mount and climb in full body, the dismount not: " + l.dismount_message;
      });
  std::string crawl_gap;
  if (invalid.empty()) {
    crawl_gap = controller_gap(out.crawls, plan, "crawl", invalid, [](const CrawlTracking& l) -> std::string {
      return l.transitions ? std::string() : ": the crawl in full body, its transitions not: " + l.transition_message;
    });
  }
  if (!invalid.empty()) {
    out.status = "invalid";
    out.message = invalid;
    return out;
  }
  std::string gap = ladder_gap;
  if (!crawl_gap.empty()) gap += (gap.empty() ? "" : "; ") + crawl_gap;
  if (out.not_built.empty() && gap.empty()) {
    out.status = "tracked";
  } else if (out.not_built.empty()) {
    out.status = "partial";
    out.message = gap;
  } else {
    out.status = "partial";
    out.message = std::to_string(out.not_built.size()) +
                  " ladder or crawl segments have no full-body motion: without the plan's graph their controllers' "
                  "full-body models are not run";
  }
  return out;
}

}  // namespace

PlanTracking track_multiplan(const world::World& world, const robot::Robot& robot,
                             const multirep::MultiPlanReport& plan, const fullbody::TrackRequest& request,
                             unsigned concurrency) {
  return track(world, robot, nullptr, plan, request, concurrency);
}

PlanTracking track_multiplan(const multirep::MultiGraph& graph, const multirep::MultiPlanReport& plan,
                             const fullbody::TrackRequest& request, unsigned concurrency) {
  return track(graph.world(), graph.robot(), &graph, plan, request, concurrency);
}

std::optional<TrackingFailure> tracking_failure(const PlanTracking& t) {
  if (t.ok() || t.chains.empty()) return std::nullopt;
  const ChainTracking& c = t.chains.back();
  if (c.result.tracked || c.tunnels.size() != c.segments.size()) return std::nullopt;
  // The segment that failed: not tracked and not stopped by another's failure; else the first restarted one.
  std::optional<std::size_t> at;
  for (std::size_t j = 0; j < c.result.segments.size() && !at; ++j) {
    const TrackStatus s = c.result.segments[j].result.status;
    if (s != TrackStatus::Tracked && s != TrackStatus::Cancelled) at = j;
  }
  // A join that failed: X_end is the joined segment's stance 0 (the plan must reach it another way).
  const bool join = !at && c.result.failed_join && *c.result.failed_join < c.segments.size();
  if (join) at = *c.result.failed_join;
  if (!at) return std::nullopt;
  const fullbody::Tunnel& tunnel = c.tunnels[*at];
  const fullbody::TrackResult& r = c.result.segments[*at].result;
  TrackingFailure f;
  f.segment = c.segments[*at];
  const std::size_t stance = !join && r.furthest ? r.furthest->stance : 0;
  f.from = tunnel.plan_first + stance;
  f.to = stance < tunnel.steps() ? f.from + 1 : f.from;
  f.message = join || r.message.empty() ? c.result.message : r.message;
  return f;
}

}  // namespace mrmha::adaptive
