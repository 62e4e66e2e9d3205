#include "mrmha/adaptive/adaptive.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "mrmha/fullbody/tunnel.h"
#include "mrmha/world/text.h"

namespace mrmha::adaptive {
namespace {

using fullbody::TrackStatus;
using multirep::MultiPlanReport;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Eigen::Vector3d midpoint(const footstep::FootstepState& s) { return 0.5 * (s.left.position() + s.right.position()); }

std::string point_text(const Eigen::Vector3d& p) {
  return "(" + world::trimmed_text(p.x(), 3) + ", " + world::trimmed_text(p.y(), 3) + ", " +
         world::trimmed_text(p.z(), 3) + ")";
}

/// The region check's context: execute_segment makes its own robot contexts.
struct RegionContext final : GraphContext {};

/// Sets the graph's bipedal edge check for a scope, and none again after it.
class EdgeCheckScope {
 public:
  explicit EdgeCheckScope(multirep::MultiGraph& g) : graph_(g) {}
  EdgeCheckScope(const EdgeCheckScope&) = delete;
  EdgeCheckScope& operator=(const EdgeCheckScope&) = delete;
  ~EdgeCheckScope() { graph_.set_bipedal_edge_check(nullptr); }
  void set(std::shared_ptr<const multirep::BipedalEdgeCheck> c) { graph_.set_bipedal_edge_check(std::move(c)); }

 private:
  multirep::MultiGraph& graph_;
};

AdaptiveStatus planning_status(footstep::PlanStatus s) {
  switch (s) {
    case footstep::PlanStatus::Solved: return AdaptiveStatus::Solved;
    case footstep::PlanStatus::NoSolution: return AdaptiveStatus::NoSolution;
    case footstep::PlanStatus::StartUnsupported: return AdaptiveStatus::StartUnsupported;
    case footstep::PlanStatus::StartInCollision: return AdaptiveStatus::StartInCollision;
    case footstep::PlanStatus::Timeout: return AdaptiveStatus::PlanningTimeout;
    case footstep::PlanStatus::ExpansionLimit: return AdaptiveStatus::PlanningExpansionLimit;
    case footstep::PlanStatus::Cancelled: return AdaptiveStatus::Cancelled;
  }
  return AdaptiveStatus::NoSolution;
}

/// The steps of every segment the tracking phase tracked are feasible in full body: the region checks of the
/// next plans take them from the cache.
void allow_tracked_steps(FullDimRegions& regions, const PlanTracking& t, const MultiPlanReport& plan) {
  for (const ChainTracking& c : t.chains)
    for (std::size_t j = 0; j < c.segments.size() && j < c.result.segments.size(); ++j) {
      if (c.result.segments[j].result.status != TrackStatus::Tracked) continue;
      const multirep::Segment& s = plan.segments.at(c.segments[j]);
      for (std::size_t i = s.first; i < s.last; ++i) regions.allow(plan.states[i].bipedal, plan.states[i + 1].bipedal);
    }
}

/// Whether the failed tracking phase ran out of time (a segment's search timed out).
bool timed_out(const PlanTracking& t) {
  for (const ChainTracking& c : t.chains)
    for (const fullbody::SegmentTrack& s : c.result.segments)
      if (s.result.status == TrackStatus::Timeout) return true;
  return false;
}

/// X_r: the plan state before the tracked step with the largest full-body cost per unit of its footstep cost.
std::optional<std::size_t> costliest_step(const PlanTracking& t, const MultiPlanReport& plan) {
  std::optional<std::size_t> best;
  double best_ratio = -1.0;
  for (const ChainTracking& c : t.chains) {
    for (std::size_t j = 0; j < c.segments.size() && j < c.result.segments.size(); ++j) {
      const fullbody::TrackResult& r = c.result.segments[j].result;
      const fullbody::Tunnel& tunnel = c.tunnels.at(j);
      std::vector<double> per_step(tunnel.steps(), 0.0);
      for (std::size_t k = 0; k < r.edge_costs.size() && k + 1 < r.trajectory.waypoints.size(); ++k) {
        const std::size_t stance = r.trajectory.waypoints[k + 1].stance;
        // An edge that reaches stance i + 1 completes step i; the others belong to the step ahead of them.
        const bool makes = k < r.edge_kinds.size() && r.edge_kinds[k] == fullbody::PrimitiveKind::Make;
        const std::size_t step = makes && stance > 0 ? stance - 1 : stance;
        if (step < per_step.size()) per_step[step] += r.edge_costs[k];
      }
      for (std::size_t i = 0; i < per_step.size(); ++i) {
        const std::size_t from = tunnel.plan_first + i;
        if (from >= plan.edge_costs.size()) continue;
        const double ratio = per_step[i] / std::max(plan.edge_costs[from], 1e-9);
        if (ratio > best_ratio) {
          best_ratio = ratio;
          best = from;
        }
      }
    }
  }
  return best;
}

}  // namespace

void AdaptiveParams::validate() const {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("adaptive: ") + name + " must be finite and > 0");
  };
  if (max_iterations < 1) throw std::invalid_argument("adaptive: max_iterations must be >= 1");
  if (!(eps_track > 1.0)) throw std::invalid_argument("adaptive: eps_track must be > 1 (+infinity: no bound)");
  positive(region_radius, "region_radius");
  positive(region_growth, "region_growth");
  if (!(start_goal_radius >= 0.0) || !std::isfinite(start_goal_radius))
    throw std::invalid_argument("adaptive: start_goal_radius must be finite and >= 0");
  if (step_expansions < 1) throw std::invalid_argument("adaptive: step_expansions must be >= 1");
  positive(step_time_limit, "step_time_limit");
}

FullDimRegions::FullDimRegions(const world::World& world, const robot::Robot& robot,
                               const footstep::FootstepGraph& steps, fullbody::TrackRequest step_request)
    : world_(world), robot_(robot), steps_(steps), request_(std::move(step_request)), flat_(request_) {
  flat_.max_expansions = 0;  // a step the controller model cannot execute ends its search at once
}

std::size_t FullDimRegions::add_or_grow(const Eigen::Vector3d& center, double radius, double growth,
                                        std::size_t iteration, const std::string& reason, bool* grown) {
  if (const std::optional<std::size_t> r = region_of(center)) {
    regions_[*r].radius += growth;
    if (grown != nullptr) *grown = true;
  } else {
    regions_.push_back(Region{center, radius, iteration, reason});
    if (grown != nullptr) *grown = false;
  }
  return region_of(center).value_or(regions_.size() - 1);
}

std::optional<std::size_t> FullDimRegions::region_of(const Eigen::Vector3d& p) const {
  for (std::size_t i = 0; i < regions_.size(); ++i)
    if ((p - regions_[i].center).norm() <= regions_[i].radius) return i;
  return std::nullopt;
}

FullDimRegions::Key FullDimRegions::key_of(const footstep::FootstepState& from, const footstep::FootstepState& to) {
  Key k;
  k.reserve(18);
  for (const footstep::FootstepState* s : {&from, &to}) {
    for (const footstep::FootPose* f : {&s->left, &s->right})
      for (const double v : {f->x, f->y, f->z, f->yaw}) k.push_back(std::llround(v * 1e6));
    k.push_back(static_cast<std::int64_t>(s->next));
  }
  return k;
}

void FullDimRegions::forbid(const footstep::FootstepState& from, const footstep::FootstepState& to) {
  const std::scoped_lock lock(mutex_);
  cache_[key_of(from, to)] = false;
}

void FullDimRegions::allow(const footstep::FootstepState& from, const footstep::FootstepState& to) {
  const std::scoped_lock lock(mutex_);
  cache_.emplace(key_of(from, to), true);
}

bool FullDimRegions::inside(const footstep::FootstepState& s) const { return region_of(midpoint(s)).has_value(); }

std::unique_ptr<GraphContext> FullDimRegions::make_context() const { return std::make_unique<RegionContext>(); }

bool FullDimRegions::keep(const footstep::FootstepState& from, const footstep::FootstepState& to,
                          GraphContext& /*ctx*/) const {
  if (!inside(from) && !inside(to)) return true;
  const Key key = key_of(from, to);
  {
    const std::scoped_lock lock(mutex_);
    if (const auto it = cache_.find(key); it != cache_.end()) {
      cached_.fetch_add(1, std::memory_order_relaxed);
      return it->second;
    }
  }
  const auto t0 = Clock::now();
  bool ok = false;
  try {
    const fullbody::Tunnel tunnel = fullbody::make_bipedal_tunnel(world_, {from, to}, {}, 0, "region");
    const bool stairs = steps_.on_stairs(from.left_surface) || steps_.on_stairs(from.right_surface) ||
                        steps_.on_stairs(to.left_surface) || steps_.on_stairs(to.right_surface);
    ok = fullbody::execute_segment(world_, robot_, tunnel, stairs ? request_ : flat_).status == TrackStatus::Tracked;
  } catch (const std::invalid_argument&) {
    ok = false;  // no tunnel of this step: no full-body motion
  }
  nanoseconds_.fetch_add(
      static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count()),
      std::memory_order_relaxed);
  checked_.fetch_add(1, std::memory_order_relaxed);
  if (ok) kept_.fetch_add(1, std::memory_order_relaxed);
  const std::scoped_lock lock(mutex_);
  cache_.emplace(key, ok);  // another thread's equal result may be there already
  return ok;
}

FullDimRegions::Stats FullDimRegions::stats() const {
  Stats s;
  s.checked = checked_.load();
  s.kept = kept_.load();
  s.cached = cached_.load();
  s.seconds = static_cast<double>(nanoseconds_.load()) * 1e-9;
  return s;
}

const char* to_string(AdaptiveStatus s) noexcept {
  switch (s) {
    case AdaptiveStatus::Solved: return "solved";
    case AdaptiveStatus::Partial: return "partial";
    case AdaptiveStatus::NoSolution: return "no_solution";
    case AdaptiveStatus::StartUnsupported: return "start_unsupported";
    case AdaptiveStatus::StartInCollision: return "start_in_collision";
    case AdaptiveStatus::PlanningTimeout: return "planning_timeout";
    case AdaptiveStatus::PlanningExpansionLimit: return "planning_expansion_limit";
    case AdaptiveStatus::Cancelled: return "cancelled";
    case AdaptiveStatus::NotTracked: return "not_tracked";
    case AdaptiveStatus::TrackingTimeout: return "tracking_timeout";
    case AdaptiveStatus::BoundExceeded: return "bound_exceeded";
    case AdaptiveStatus::Invalid: return "invalid";
  }
  return "unknown";
}

bool has_motion(AdaptiveStatus s) noexcept {
  return s == AdaptiveStatus::Solved || s == AdaptiveStatus::Partial || s == AdaptiveStatus::BoundExceeded;
}

AdaptiveResult adaptive_plan(multirep::MultiPlanner& planner, const AdaptiveRequest& request) {
  request.params.validate();
  const AdaptiveParams& p = request.params;
  const auto t0 = Clock::now();
  const world::World& world = planner.graph().world();
  const robot::Robot& robot = planner.graph().robot();
  // The World's distance field for every iteration's tracking and the regions' step checks.
  fullbody::TrackRequest track = request.track;
  fullbody::use_distance_field(world, track);
  fullbody::TrackRequest step = track;
  step.max_expansions = p.step_expansions;
  step.time_limit = p.step_time_limit;
  step.search.parallel.threads = 1;  // the planning search checks its candidates on its own threads
  step.termination.reset();
  step.start.reset();
  auto regions = std::make_shared<FullDimRegions>(world, robot, planner.graph().bipedal(), step);
  EdgeCheckScope scope(planner.graph());
  AdaptiveResult out;

  if (p.start_goal_radius > 0.0) {
    const world::Goal& goal = footstep::find_goal(planner.world().scene(), request.plan.goal);
    (void)regions->add_or_grow({request.plan.x, request.plan.y, request.plan.z}, p.start_goal_radius, 0.0, 0,
                               "lambda(X_S)");
    (void)regions->add_or_grow({goal.pose.x, goal.pose.y, goal.pose.z}, p.start_goal_radius, 0.0, 0, "lambda(X_G)");
  }
  for (std::size_t it = 1; it <= p.max_iterations; ++it) {
    scope.set(regions->regions().empty() ? nullptr : regions);
    const FullDimRegions::Stats before = regions->stats();
    AdaptiveIteration iter;
    iter.plan = planner.plan(request.plan);
    const FullDimRegions::Stats after = regions->stats();
    iter.region_checks = {after.checked - before.checked, after.kept - before.kept, after.cached - before.cached,
                          after.seconds - before.seconds};
    out.plan_seconds += iter.plan.plan_seconds;
    const bool last = it == p.max_iterations;
    if (iter.plan.status != footstep::PlanStatus::Solved) {
      out.status = planning_status(iter.plan.status);
      out.message = "iteration " + std::to_string(it) + ", planning: " + iter.plan.message;
      out.iterations.push_back(std::move(iter));
      break;
    }
    iter.tracking = track_multiplan(planner.graph(), iter.plan, track, request.track_concurrency);
    out.track_seconds += iter.tracking->seconds;
    const PlanTracking& t = *iter.tracking;
    allow_tracked_steps(*regions, t, iter.plan);
    if (t.status == "invalid") {
      out.status = AdaptiveStatus::Invalid;
      out.message = "iteration " + std::to_string(it) + ": " + t.message;
      out.iterations.push_back(std::move(iter));
      break;
    }
    if (t.ok()) {
      iter.ad_cost = iter.plan.cost + t.fullbody_cost();
      if (!(iter.ad_cost > p.eps_track * iter.plan.cost)) {
        out.status = t.status == "tracked" ? AdaptiveStatus::Solved : AdaptiveStatus::Partial;
        out.message = t.message;
        out.iterations.push_back(std::move(iter));
        break;
      }
      const std::string why = "c_ad " + world::trimmed_text(iter.ad_cost) + " > eps_track " +
                              world::trimmed_text(p.eps_track) + " x c(plan) " + world::trimmed_text(iter.plan.cost);
      const std::optional<std::size_t> xr = costliest_step(t, iter.plan);
      if (last || !xr) {
        out.status = AdaptiveStatus::BoundExceeded;
        out.message = why + (xr ? " after " + std::to_string(it) + " iterations" : "; no step to refine");
        out.iterations.push_back(std::move(iter));
        break;
      }
      const Eigen::Vector3d at = midpoint(iter.plan.states.at(*xr).bipedal);
      bool grown = false;
      const std::size_t r = regions->add_or_grow(at, p.region_radius, p.region_growth, it, "X_r: " + why, &grown);
      iter.region_change = std::string(grown ? "grew region " : "added region ") + std::to_string(r) + " at X_r " +
                           "= plan state " + std::to_string(*xr) + " " + point_text(at) + ", radius " +
                           world::trimmed_text(regions->regions()[r].radius) + " m: " + why;
      out.iterations.push_back(std::move(iter));
      continue;
    }
    // Not tracked: X_end.
    const std::optional<TrackingFailure> f = tracking_failure(t);
    iter.failure = f;
    if (last || !f) {
      out.status = timed_out(t) ? AdaptiveStatus::TrackingTimeout : AdaptiveStatus::NotTracked;
      out.message =
          "iteration " + std::to_string(it) + ", tracking: " + t.message + (f ? "" : " (no stance to add a region at)");
      out.iterations.push_back(std::move(iter));
      break;
    }
    const footstep::FootstepState& xe = iter.plan.states.at(f->from).bipedal;
    if (f->to != f->from) regions->forbid(xe, iter.plan.states.at(f->to).bipedal);
    const Eigen::Vector3d at = midpoint(xe);
    bool grown = false;
    const std::size_t r =
        regions->add_or_grow(at, p.region_radius, p.region_growth, it, "X_end: " + f->message, &grown);
    iter.region_change = std::string(grown ? "grew region " : "added region ") + std::to_string(r) +
                         " at X_end = plan state " + std::to_string(f->from) + " " + point_text(at) + ", radius " +
                         world::trimmed_text(regions->regions()[r].radius) + " m (step " + std::to_string(f->from) +
                         " -> " + std::to_string(f->to) + " marked infeasible)";
    out.iterations.push_back(std::move(iter));
  }
  out.regions = regions->regions();
  out.seconds = seconds_since(t0);
  return out;
}

}  // namespace mrmha::adaptive
