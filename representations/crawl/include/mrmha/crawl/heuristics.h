#pragma once
// Goals and heuristics of the crawl representation (thesis 2.5.3: "3D grid
// search (Dijkstra) from goal to the COM of the humanoid robot") over a
// CrawlGraph. A goal is a point (the COM frame's origin), a heading and
// tolerances; a state is at the goal when its COM is within tolerance_xy of the
// point in x-y and tolerance_z in height and its heading within tolerance_yaw.
//  anchor   (consistent, admissible, never infinite): max(0, |p_s - g| - r),
//           p_s the COM frame's origin, r = sqrt(tolerance_xy^2 + tolerance_z^2);
//           every move costs at least |p_s' - p_s| (crawl_graph.h).
//  dijkstra (inadmissible): a heuristics::WalkField from the goal with the
//           crawling posture's headroom and clearance; +inf where the goal
//           cannot be reached through such cells.
// The proof and the field's parameters: docs/crawl.md, "Heuristics".
// All are immutable after construction; evaluate() is thread-safe (the
// graph's state() takes its shared lock).

#include <chrono>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "mrmha/crawl/crawl_graph.h"
#include "mrmha/crawl/types.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/problem.h"
#include "mrmha/heuristics/distance_field.h"
#include "mrmha/world/scene.h"

namespace mrmha::crawl {

struct CrawlGoal {
  Eigen::Vector3d point{0.0, 0.0, 0.0};  // the COM frame's origin (z = the surface height)
  double yaw = 0.0;
  double tolerance_xy = 0.25;
  double tolerance_yaw = 0.5;  // >= pi: any heading
  double tolerance_z = 0.05;
};

/// The goal of a scene goal (its pose and tolerances; tolerance_z 0.05).
[[nodiscard]] CrawlGoal crawl_goal(const world::Goal& goal);
[[nodiscard]] bool at_goal(const CrawlPose& pose, const CrawlGoal& goal);

/// The goal condition for the planners (mrmha::Goal).
class CrawlGoalTest final : public Goal {
 public:
  /// Borrows the graph.
  CrawlGoalTest(const CrawlGraph& graph, const CrawlGoal& goal) : graph_(graph), goal_(goal) {}
  [[nodiscard]] bool contains(StateId s) const override { return at_goal(graph_.state(s).pose, goal_); }
  [[nodiscard]] bool valid() const override;
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] const CrawlGoal& goal() const noexcept { return goal_; }

 private:
  const CrawlGraph& graph_;
  CrawlGoal goal_;
};

struct CrawlFieldOptions {
  double resolution = 0.05;  // voxel edge of the walk field, metres
  double headroom = -1.0;    // free height above a cell; < 0: the posture's height
  double clearance = -1.0;   // horizontal distance from obstacles; < 0: half the body box's width - 2 voxels
  std::chrono::steady_clock::time_point deadline = heuristics::kNoFieldDeadline;  // FieldTimeout past it
  heuristics::FieldProgress progress;                                             // reports of a long build
};

/// The field of one goal, computed once and shared by every heuristic and thread.
struct CrawlGoalFields {
  CrawlGoal goal;
  std::unique_ptr<heuristics::WalkField> walk;
};

/// Builds the walk field for `goal` (throws std::invalid_argument when the goal is on no node of it).
[[nodiscard]] CrawlGoalFields make_crawl_goal_fields(const CrawlGraph& graph, const CrawlGoal& goal,
                                                     const CrawlFieldOptions& options = {});

enum class CrawlHeuristicKind { Anchor, Dijkstra };

class CrawlHeuristic final : public Heuristic {
 public:
  /// Borrows both; `fields.walk` is needed for Dijkstra only.
  CrawlHeuristic(const CrawlGraph& graph, const CrawlGoalFields& fields, CrawlHeuristicKind kind);
  [[nodiscard]] double evaluate(StateId s) const override;
  [[nodiscard]] double evaluate(const CrawlPose& pose) const;
  [[nodiscard]] bool admissible() const override { return kind_ == CrawlHeuristicKind::Anchor; }
  [[nodiscard]] bool consistent() const override { return kind_ == CrawlHeuristicKind::Anchor; }
  /// "crawl_anchor", "crawl_dijkstra".
  [[nodiscard]] std::string name() const override;

 private:
  const CrawlGraph& graph_;
  const CrawlGoalFields& fields_;
  CrawlHeuristicKind kind_;
  double radius_ = 0.0;  // r of the anchor
};

}  // namespace mrmha::crawl
