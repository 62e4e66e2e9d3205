#include "mrmha/engine/search_result.h"

namespace mrmha {

std::string_view to_string(SearchStatus s) noexcept {
  switch (s) {
    case SearchStatus::Solved: return "Solved";
    case SearchStatus::NoSolution: return "NoSolution";
    case SearchStatus::Timeout: return "Timeout";
    case SearchStatus::Cancelled: return "Cancelled";
    case SearchStatus::ExpansionLimit: return "ExpansionLimit";
    case SearchStatus::InvalidStart: return "InvalidStart";
    case SearchStatus::InvalidGoal: return "InvalidGoal";
  }
  return "Unknown";
}

}  // namespace mrmha
