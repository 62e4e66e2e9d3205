#pragma once
// The step data set of the macro-actions (thesis 3.4.1, training phase; docs/macro_actions.md, "Data set"):
// stepping motions cut from full-body trajectories of the tracking search at their contact changes,
// resampled to kFrames frames of 15 DOFs: the 12 leg joints (LegKinematics order: left leg, right leg)
// and the centre of mass (x, y, z) in the stance sole's frame at the step's start.
//
// extract_steps(): step k of a trajectory runs from the waypoint where the previous contact was made
// (the trajectory's first waypoint for the first step) to the waypoint where its swing foot's contact is
// made again: the weight shift in double support, the break, the swing and the make. Its frames are
// sampled uniformly in time (fullbody::interpolate between waypoints, by index where times do not grow).
//
// The file (text, one record a line, '#' comments, blank lines ignored):
//   mrmha-macro-steps 1
//   frames 50
//   dofs l_leg_hpz ... r_leg_akx com_x com_y com_z
//   step <left|right> <source> <start dx dy dz> <end dx dy dz>     (the swing sole in the stance sole frame)
//   then `frames` lines of 15 numbers each, the step's frames in order
// read_dataset() checks everything and throws DatasetError naming the file and line ("steps.txt:12: ...").
// Threads: free functions without shared state; reentrant.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/footstep/types.h"
#include "mrmha/fullbody/trajectory.h"
#include "mrmha/macro/leg_kinematics.h"

namespace mrmha::macro {

inline constexpr std::size_t kFrames = 50;
/// Leg joints and the COM.
inline constexpr std::size_t kStepDofs = kLegJoints + 3;

struct StepSample {
  footstep::Foot foot = footstep::Foot::Left;       // the swing foot
  std::string source;                               // where it was cut from (no white space)
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // swing sole in the stance sole frame, first frame
  Eigen::Vector3d end = Eigen::Vector3d::Zero();    // ... and last frame (x: length, z: height of the step)
  Eigen::MatrixXd frames;                           // frames x kStepDofs
};

struct StepDataset {
  std::size_t frames = kFrames;
  std::vector<std::string> dofs;  // kStepDofs names
  std::vector<StepSample> steps;
  /// The steps of one swing foot.
  [[nodiscard]] std::vector<StepSample> of_foot(footstep::Foot f) const;
};

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ExtractOptions {
  std::size_t frames = kFrames;
  /// Only climbing steps: the swing sole ends at least this much higher (stance frame z) than it started.
  double min_climb = 0.05;
};

/// The DOF names: the legs' joints, then com_x, com_y, com_z.
[[nodiscard]] std::vector<std::string> step_dof_names(const LegKinematics& legs);

/// The steps of `trajectory` (see above). `source` names them ("<source>:<k>", k the step's index in the
/// trajectory). Throws std::invalid_argument for fewer than 2 frames.
[[nodiscard]] std::vector<StepSample> extract_steps(const LegKinematics& legs,
                                                    const fullbody::FullBodyTrajectory& trajectory,
                                                    const std::string& source, const ExtractOptions& options = {});

void write_dataset(const StepDataset& data, std::ostream& out);
void write_dataset_file(const StepDataset& data, const std::filesystem::path& path);
/// Parses the text of a file named `name` (messages). Throws DatasetError.
[[nodiscard]] StepDataset parse_dataset(const std::string& text, const std::string& name);
[[nodiscard]] StepDataset read_dataset(const std::filesystem::path& path);

}  // namespace mrmha::macro
