#pragma once
// What the full-body tests share: plans of the stairs scenes (multirep
// planner, as `mrmha plan` makes them) and the tunnels of their stairs
// segments.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

#include "humanoid_test_support.h"

namespace mrmha::test {

/// A scene's multirep planner (its World inside), built once per program.
inline multirep::MultiPlanner& planner_of(const std::string& scene_file) {
  static std::map<std::string, std::unique_ptr<multirep::MultiPlanner>> planners;
  auto& p = planners[scene_file];
  if (!p) {
    const world::Scene scene = world::load_scene(kScenes / scene_file);
    p = std::make_unique<multirep::MultiPlanner>(scene, atlas(), footstep::default_footstep_set(atlas()));
  }
  return *p;
}

struct StairsSegment {
  multirep::MultiPlanReport plan;
  std::size_t segment = 0;  // index of the (first) non-executable segment
  fullbody::Tunnel tunnel;
};

/// Plans `goal` from (x, y, yaw) on the scene (threads 1) and makes the tunnel of its first
/// non-executable segment. Throws std::runtime_error when the plan fails or has none.
inline StairsSegment stairs_segment(const std::string& scene_file, const std::string& goal, double x, double y,
                                    double yaw, const fullbody::TunnelParams& params = {}) {
  multirep::MultiPlanner& planner = planner_of(scene_file);
  multirep::MultiPlanRequest q;
  q.goal = goal;
  q.x = x;
  q.y = y;
  q.yaw = yaw;
  q.search.w1 = 10.0;
  q.search.w2 = 100.0;
  StairsSegment s;
  s.plan = planner.plan(q);
  if (s.plan.status != footstep::PlanStatus::Solved) throw std::runtime_error("the plan failed: " + s.plan.message);
  for (std::size_t k = 0; k < s.plan.segments.size(); ++k) {
    const multirep::Segment& g = s.plan.segments[k];
    if (g.executable) continue;
    std::vector<footstep::FootstepState> states;
    for (std::size_t i = g.first; i <= g.last; ++i) states.push_back(s.plan.states[i].bipedal);
    s.segment = k;
    s.tunnel = fullbody::make_bipedal_tunnel(planner.world(), states, params, g.first, g.element);
    return s;
  }
  throw std::runtime_error("the plan has no segment to track");
}

/// A tracking request with an expansion budget, `threads` search workers and no time limit (budgets in
/// expansions: sanitizer builds run several times slower).
inline fullbody::TrackRequest track_request(std::uint64_t max_expansions, unsigned threads) {
  fullbody::TrackRequest q;
  q.search.parallel.threads = threads;
  q.max_expansions = max_expansions;
  q.time_limit = std::numeric_limits<double>::infinity();
  return q;
}

}  // namespace mrmha::test
