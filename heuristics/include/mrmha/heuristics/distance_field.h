#pragma once
// Distance fields to a goal for the footstep heuristics (thesis 2.5.3): the
// distance a foot still has to travel from a foot point (the sole centre, z =
// its surface's height) to the goal. Definitions, the proof and the storage:
// docs/heuristics.md.
//
// AnchorField: Dijkstra over the cells of the support surfaces, joined when a
//   step could go between them, obstacles ignored. Guarantee: at(p) <= at(q) +
//   |p - q| + quantization() for foot points within max_hop and max_rise, so
//   it bounds a consistent heuristic for step costs >= |p - q| + quantization().
// WalkField: Dijkstra over the standable voxels with headroom and clearance,
//   around obstacles; informed, NOT proven admissible.
// at() is +inf off the field, where the goal is unreachable, and for a
// non-finite point. Constructors throw std::invalid_argument for invalid
// options, a grid that would be too large, or a goal off the nodes, and
// FieldTimeout when the clock passes the options' deadline while they build
// (checked between the phases and every 4096 Dijkstra steps: a 400 m hall's
// fields took minutes, and a plan's --time-limit must hold for them too).
// Threads: immutable after construction; const members are safe from any
// number of threads. Copyable and movable.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

namespace mrmha::heuristics {

/// A field was not finished by its deadline (AnchorFieldOptions::deadline, WalkFieldOptions::deadline).
class FieldTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// No deadline.
inline constexpr std::chrono::steady_clock::time_point kNoFieldDeadline = std::chrono::steady_clock::time_point::max();

/// Told about a long build: progress("anchor field" or "walk field", seconds since the build started), every
/// progress_seconds (default kFieldProgressSeconds) while it runs (from the thread that builds; empty: none).
using FieldProgress = std::function<void(const char* field, double seconds)>;
inline constexpr double kFieldProgressSeconds = 2.0;

/// The deadline and the progress reports of one field's build (every field of the project keeps one):
/// check() throws FieldTimeout "WHAT: not built within the time limit" past `deadline` and calls
/// progress(WHAT, seconds so far) every `every` seconds of a long build. `what` and `progress` must outlive it.
/// One thread: the one that builds.
class FieldClock {
 public:
  using Clock = std::chrono::steady_clock;
  FieldClock(const char* what, Clock::time_point deadline, const FieldProgress& progress, double every);
  void check();

 private:
  const char* what_;
  Clock::time_point deadline_;
  const FieldProgress& progress_;
  std::chrono::duration<double> every_;
  Clock::time_point start_;
  Clock::time_point next_report_;
};

namespace detail {

/// The storage of a distance field: nodes per x-y column of an nx x ny grid
/// (column c = ix + nx iy holds nodes [column_begin[c], column_begin[c + 1]),
/// their z indices ascending in `row`), and each node's distance.
struct ColumnNodes {
  int nx = 0;
  int ny = 0;
  std::vector<std::uint32_t> column_begin;
  std::vector<std::int32_t> row;
  std::vector<double> dist;

  [[nodiscard]] std::size_t column(int ix, int iy) const noexcept {
    return static_cast<std::size_t>(ix) + static_cast<std::size_t>(nx) * static_cast<std::size_t>(iy);
  }
  /// The node at (ix, iy, iz); -1 when none.
  [[nodiscard]] std::ptrdiff_t find(int ix, int iy, int iz) const noexcept;
  /// Nodes with a finite distance.
  [[nodiscard]] std::size_t reachable() const noexcept;
};

}  // namespace detail

struct AnchorFieldOptions {
  double resolution = 0.1;  // cell edge r, metres
  double max_hop = 1.0;     // longest foot displacement the guarantee covers, metres
  double max_rise = 0.25;   // largest height change the guarantee covers, metres
  std::chrono::steady_clock::time_point deadline = kNoFieldDeadline;  // FieldTimeout beyond it
  FieldProgress progress;                                             // reports of a long build
  double progress_seconds = kFieldProgressSeconds;                    // between two reports
};

class AnchorField {
 public:
  /// Builds the graph over `surfaces` (those of `scene`; the scene itself is not read
  /// again) and runs Dijkstra from the goal's cell. Throws std::invalid_argument (see the header comment).
  AnchorField(const world::Scene& scene, const world::SupportSurfaces& surfaces, const Eigen::Vector3d& goal,
              const AnchorFieldOptions& options = {});

  /// D(cell(foot_point)); +inf outside the grid, off the nodes, or unreachable.
  [[nodiscard]] double at(const Eigen::Vector3d& foot_point) const noexcept;
  /// sqrt(3) * resolution: the slack of the guarantee (a step cost must be at least this).
  [[nodiscard]] double quantization() const noexcept { return quantization_; }

  [[nodiscard]] const AnchorFieldOptions& options() const noexcept { return options_; }
  [[nodiscard]] const Eigen::Vector3d& goal() const noexcept { return goal_; }
  /// Number of nodes (cells on support surfaces).
  [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.row.size(); }
  /// Number of nodes with a finite distance.
  [[nodiscard]] std::size_t reachable_count() const noexcept { return nodes_.reachable(); }
  /// Wall-clock time the constructor took (graph and Dijkstra), seconds.
  [[nodiscard]] double build_seconds() const noexcept { return build_seconds_; }

 private:
  AnchorFieldOptions options_;
  Eigen::Vector3d goal_;
  Eigen::Vector3d origin_;  // corner of cell (0, 0, 0)
  double quantization_ = 0.0;
  detail::ColumnNodes nodes_;  // D of each node
  double build_seconds_ = 0.0;
};

struct WalkFieldOptions {
  double resolution = 0.05;  // voxel edge, metres
  double headroom = 1.0;     // free height needed above a node, metres
  double max_rise = 0.25;    // largest height change of one move, metres
  double clearance = 0.15;   // horizontal distance kept from obstacles, metres (0: none)
  double knee_height = 0.5;  // obstacles are looked for up to this above the node's floor, metres
  /// Horizontal distance kept from obstacles between knee_height and headroom above the node's floor, metres (0:
  /// none): how far the body reaches beyond a foot (footstep::walk_field_options derives it from the robot).
  double body_clearance = 0.0;
  std::chrono::steady_clock::time_point deadline = kNoFieldDeadline;  // FieldTimeout beyond it
  FieldProgress progress;                                             // reports of a long build
  double progress_seconds = kFieldProgressSeconds;                    // between two reports
};

class WalkField {
 public:
  /// Voxelises `scene` and runs Dijkstra from the goal. `surfaces` is not used
  /// (the voxel grid decides what is standable); it keeps the signature of
  /// AnchorField. Throws std::invalid_argument (see the header comment).
  WalkField(const world::Scene& scene, const world::SupportSurfaces& surfaces, const Eigen::Vector3d& goal,
            const WalkFieldOptions& options = {});

  /// The walking distance from the foot point to the goal (see the header comment); +inf when none.
  [[nodiscard]] double at(const Eigen::Vector3d& foot_point) const noexcept;

  [[nodiscard]] const WalkFieldOptions& options() const noexcept { return options_; }
  [[nodiscard]] const Eigen::Vector3d& goal() const noexcept { return goal_; }
  /// Number of nodes (standable voxels with headroom and clearance).
  [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.row.size(); }
  /// Number of nodes with a finite distance.
  [[nodiscard]] std::size_t reachable_count() const noexcept { return nodes_.reachable(); }
  /// Wall-clock time the constructor took (voxel grid, nodes and Dijkstra), seconds.
  [[nodiscard]] double build_seconds() const noexcept { return build_seconds_; }

 private:
  /// The Dijkstra's seeds (distance, node): the goal's node, else the nodes near it; their distances set.
  [[nodiscard]] std::vector<std::pair<double, std::uint32_t>> goal_seeds(const Eigen::Vector3d& goal);
  /// D(n) + |point - c(n)| minimised over the nodes within 2 voxels of (ix, iy, iz); +inf when none.
  [[nodiscard]] double nearby(const Eigen::Vector3d& point, int ix, int iy, int iz) const noexcept;

  WalkFieldOptions options_;
  Eigen::Vector3d goal_;
  Eigen::Vector3d origin_;  // corner of voxel (0, 0, 0)
  detail::ColumnNodes nodes_;
  double build_seconds_ = 0.0;
};

}  // namespace mrmha::heuristics
