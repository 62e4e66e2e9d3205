#include "macro_actions.h"

#include "mrmha/cli/args.h"
#include "mrmha/macro/model.h"

namespace mrmha::cli {

std::pair<std::string, std::string> macro_action_files(const std::string& value) {
  const std::size_t comma = value.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == value.size() ||
      value.find(',', comma + 1) != std::string::npos)
    throw UsageError("option --macro-actions: LEFT,RIGHT (two model files)");
  return {value.substr(0, comma), value.substr(comma + 1)};
}

std::shared_ptr<const macro::MacroActionSet> load_macro_actions(const std::string& value, const robot::Robot& robot) {
  const auto [left, right] = macro_action_files(value);
  return std::make_shared<const macro::MacroActionSet>(macro::read_model(left), macro::read_model(right),
                                                       macro::LegKinematics(robot));
}

MacroUse macro_use(const fullbody::TrackResult& r) {
  MacroUse u;
  for (const QueueStats& q : r.search.queues)
    if (q.name.find("macro_pursuit") != std::string::npos) {
      u.used = true;
      u.pursuit_expansions += q.expansions;
    }
  for (const fullbody::PrimitiveKind k : r.edge_kinds) u.snap_edges += k == fullbody::PrimitiveKind::Snap ? 1 : 0;
  return u;
}

}  // namespace mrmha::cli
