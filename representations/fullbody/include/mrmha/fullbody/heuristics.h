#pragma once
// The heuristics of the full-body representation (thesis 2.5.3, "Humanoid
// Representation (Stepping)"): the consistent full-body anchor and the six
// inadmissible heuristics of the thesis's list. Numbers: docs/fullbody.md.
//
// FullBodyAnchor, h0(s) = contact_cost x E(s) + com_weight x D(s), where
//   E(s) = the contact events left (Tunnel::remaining_events), and
//   D(s) = the x-y distance of s's COM to the support polygon of the last
//          stance (0 inside it).
// Proof of consistency. Let s -> s' be an edge of FullBodyGraph, cost
// c = k + com_weight |com' - com| with k = contact_cost when the edge makes
// or breaks a contact, else k = primitive_cost > 0. E drops by exactly 1 on
// an edge that makes or breaks a contact and is unchanged on every other
// edge (the graph's only contact changes are those two primitives, one event
// each, in the tunnel's order). D is the distance to a fixed convex set,
// hence 1-Lipschitz in x-y: D(s) - D(s') <= |com_xy - com'_xy| <= |com -
// com'|. So h0(s) - h0(s') <= k + com_weight |com - com'| = c. At a goal
// (double support at the last stance) E = 0 and the COM is over that
// stance's support polygon (stability), so D = 0 and h0 = 0. Hence h0 is
// consistent (and admissible). tests/fullbody checks the inequality on every
// edge of sampled states.
//
// The inadmissible heuristics (FullBodyHeuristicKind), each
//   h(s) = event_weight x E(s) + its own term,
// so that every queue is drawn along the tunnel's steps (the event term is
// heuristic 6 itself, "remaining steps on the lower-dimensional path"):
//  1. com_dijkstra: a 3-D grid Dijkstra (6-connected voxels of the tunnel's
//     region, occupied voxels of the world removed) from the COM over the
//     last stance to the voxel of s's COM, x term_weight; swinging, the COM
//     stays over the stance foot, so the field is read at the step's target
//     COM (3.) and |COM - target COM| is added;
//  2. heading: |base yaw - mean foot yaw| x heading_weight, plus the
//     step-local term of 5 (alone it would give no direction);
//  3. com_euclid: |COM - target COM| x term_weight, the target COM over the
//     stance foot of the current step (double support: the foot that stays;
//     swinging: the same) at the nominal COM height, after the last step over
//     the last stance's polygon centre;
//  4. feet_euclid: sum over both feet of |sole - its foothold at the next
//     stance| x term_weight + |sole yaw - its yaw| x heading_weight;
//  5. curve: swinging, the distance from the swinging sole to a guiding
//     curve (a parabola from the old foothold to the new one, its apex
//     curve_apex above the higher) plus the curve length left from the
//     nearest point, plus the COM's x-y distance to the target COM (the
//     stance sole's centre: the room the swing leg needs; without it the
//     queues pushed the COM to the front edge of the support and the swing
//     leg could not come forward on stairs_b's 0.18 m risers), both x term_weight, plus the swinging sole's yaw
//     from its new foothold's x heading_weight (without it a swing that had to turn 0.39 rad took 2 855
//     expansions, most of them near the foothold with the sole turned too little to be placed); in double
//     support, the COM's x-y distance to the stance sole it must move over (the single-support region) x
//     term_weight;
//  6. steps: event_weight x E(s) only.
// Threads: evaluate() is const and thread-safe (tables built in the
// constructor).

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/engine/heuristic.h"
#include "mrmha/fullbody/fullbody_graph.h"
#include "mrmha/world/voxel_grid.h"

namespace mrmha::fullbody {

class FullBodyAnchor final : public Heuristic {
 public:
  explicit FullBodyAnchor(const FullBodyGraph& graph);
  [[nodiscard]] double evaluate(StateId s) const override;
  /// The same from a state's stance, phase and features (tests).
  [[nodiscard]] double value(std::size_t stance, bool swinging, const StateFeatures& f) const;
  [[nodiscard]] bool admissible() const override { return true; }
  [[nodiscard]] bool consistent() const override { return true; }
  [[nodiscard]] std::string name() const override { return "fullbody_anchor"; }

 private:
  const FullBodyGraph& graph_;
};

enum class FullBodyHeuristicKind { ComDijkstra, Heading, ComEuclid, FeetEuclid, Curve, Steps };
inline constexpr std::size_t kFullBodyHeuristicCount = 6;
/// "com_dijkstra", "heading", "com_euclid", "feet_euclid", "curve", "steps".
[[nodiscard]] const char* to_string(FullBodyHeuristicKind k) noexcept;
/// All six, in the thesis's order.
[[nodiscard]] std::vector<FullBodyHeuristicKind> all_fullbody_heuristics();
/// Parses a comma-separated list of names; throws std::invalid_argument naming the bad one.
[[nodiscard]] std::vector<FullBodyHeuristicKind> parse_fullbody_heuristics(const std::string& text);

struct FullBodyHeuristicParams {
  double event_weight = 2.0;    // per contact event left
  double term_weight = 4.0;     // per metre of the distance terms
  double heading_weight = 1.0;  // per radian
  double curve_apex = 0.10;     // metres above the higher foothold
  double voxel = 0.05;          // metres: the Dijkstra grid of heuristic 1
};

/// The tables the inadmissible heuristics share (the Dijkstra field, the
/// target COMs, the curves): built once per tunnel.
class FullBodyFields {
 public:
  FullBodyFields(const FullBodyGraph& graph, FullBodyHeuristicParams params = {});
  [[nodiscard]] const FullBodyHeuristicParams& params() const noexcept { return params_; }
  /// Dijkstra distance (metres) from the voxel of p to the goal COM's; +infinity when unreachable or outside.
  [[nodiscard]] double com_distance(const Eigen::Vector3d& p) const;
  /// The target COM of stance i (see 3).
  [[nodiscard]] const Eigen::Vector3d& target_com(std::size_t stance) const { return target_com_.at(stance); }
  /// The guiding curve of step i sampled (x, y, z), old foothold to new.
  [[nodiscard]] const std::vector<Eigen::Vector3d>& curve(std::size_t step) const { return curves_.at(step); }
  /// tail[k]: the curve's length from sample k to its end.
  [[nodiscard]] const std::vector<double>& curve_tail(std::size_t step) const { return curve_tails_.at(step); }
  /// The estimates of the phases after phase j (2 i: double support at stance i, 2 i + 1: the swing of step i).
  [[nodiscard]] double after(std::size_t phase) const { return after_.at(phase); }
  [[nodiscard]] double seconds() const noexcept { return seconds_; }

 private:
  std::chrono::steady_clock::time_point t0_;  // construction began (seconds())
  FullBodyHeuristicParams params_;
  world::VoxelGrid grid_;
  std::vector<double> distance_;
  std::vector<Eigen::Vector3d> target_com_;
  std::vector<std::vector<Eigen::Vector3d>> curves_;
  std::vector<std::vector<double>> curve_tails_;
  std::vector<double> after_;
  double seconds_ = 0.0;
};

class FullBodyHeuristic final : public Heuristic {
 public:
  FullBodyHeuristic(const FullBodyGraph& graph, const FullBodyFields& fields, FullBodyHeuristicKind kind);
  [[nodiscard]] double evaluate(StateId s) const override;
  [[nodiscard]] double value(std::size_t stance, bool swinging, const StateFeatures& f) const;
  [[nodiscard]] bool admissible() const override { return false; }
  [[nodiscard]] bool consistent() const override { return false; }
  [[nodiscard]] std::string name() const override { return to_string(kind_); }

 private:
  const FullBodyGraph& graph_;
  const FullBodyFields& fields_;
  FullBodyHeuristicKind kind_;
};

}  // namespace mrmha::fullbody
