#include "mrmha/adaptive/plan_tracking.h"

#include <chrono>
#include <stdexcept>
#include <utility>

#include "mrmha/fullbody/tunnel.h"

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

}  // namespace

double PlanTracking::fullbody_cost() const {
  double c = 0.0;
  for (const ChainTracking& ch : chains) c += ch.result.cost;
  return c;
}

fullbody::Tunnel segment_tunnel(const world::World& world, const multirep::MultiPlanReport& plan, std::size_t k) {
  const multirep::Segment& s = plan.segments.at(k);
  std::vector<footstep::FootstepState> states;
  for (std::size_t i = s.first; i <= s.last; ++i) states.push_back(plan.states.at(i).bipedal);
  return fullbody::make_bipedal_tunnel(world, states, {}, s.first, s.element);
}

PlanTracking track_multiplan(const world::World& world, const robot::Robot& robot,
                             const multirep::MultiPlanReport& plan, const fullbody::TrackRequest& request,
                             unsigned concurrency) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanTracking out;
  for (std::size_t k = 0; k < plan.segments.size(); ++k)
    if (plan.segments[k].rep != multirep::Rep::Bipedal) out.not_built.push_back(k);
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
  if (out.not_built.empty()) {
    out.status = "tracked";
  } else {
    out.status = "partial";
    out.message = std::to_string(out.not_built.size()) +
                  " ladder or crawl segments have no full-body motion: the full-body models of the ladder and crawl "
                  "controllers are not built (their states lift: 'full body' above)";
  }
  return out;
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
