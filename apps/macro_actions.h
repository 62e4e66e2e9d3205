#pragma once
// --macro-actions LEFT,RIGHT of `mrmha track` and `mrmha plan` (docs/macro_actions.md, "In the tracking
// search"): the two models read, the set over the robot, and what the tracking searches did with them.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "mrmha/fullbody/tracker.h"
#include "mrmha/macro/pursuit.h"
#include "mrmha/robot/robot.h"

namespace mrmha::cli {

/// The two files of "LEFT,RIGHT" (UsageError "option --macro-actions: LEFT,RIGHT (two model files)").
[[nodiscard]] std::pair<std::string, std::string> macro_action_files(const std::string& value);
/// The models read (errors name the file and line) and their set over `robot` (which must outlive it).
[[nodiscard]] std::shared_ptr<const macro::MacroActionSet> load_macro_actions(const std::string& value,
                                                                              const robot::Robot& robot);

/// What the macro-actions did in one tracked segment: expansions of the pursuit queue, snap edges in the motion.
struct MacroUse {
  bool used = false;  // a search ran with the pursuit queue
  std::uint64_t pursuit_expansions = 0;
  std::size_t snap_edges = 0;
};
[[nodiscard]] MacroUse macro_use(const fullbody::TrackResult& r);

}  // namespace mrmha::cli
