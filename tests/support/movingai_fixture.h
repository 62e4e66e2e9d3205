#pragma once
// Shared pieces of the Moving AI planner tests: the seven shipped sets, their
// loading, and the stride knob (MRMHA_SCEN_STRIDE=k keeps every k-th problem;
// the sanitizer runs of CI use it to stay within their time budget).

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"

namespace mrmha::test {

struct MovingAiSet {
  std::string map;
  std::string scen;
};

inline const std::vector<MovingAiSet>& movingai_sets() {
  static const std::vector<MovingAiSet> sets{
      {"empty-8-8.map", "empty-8-8-random-1.scen"},
      {"maze-32-32-2.map", "maze-32-32-2-random-1.scen"},
      {"random-32-32-10.map", "random-32-32-10-random-1.scen"},
      {"room-32-32-4.map", "room-32-32-4-random-1.scen"},
      {"arena.map", "arena.map.scen"},
      {"brc202d.map", "brc202d.map.scen"},
      {"maze512-1-0.map", "maze512-1-0.map.scen"},
  };
  return sets;
}

inline std::size_t env_stride() {
  const char* s = std::getenv("MRMHA_SCEN_STRIDE");
  if (s == nullptr) return 1;
  const long v = std::strtol(s, nullptr, 10);
  return v >= 1 ? static_cast<std::size_t>(v) : 1;
}

struct LoadedSet {
  grid::MovingAiMap map;
  std::vector<grid::ScenarioProblem> problems;
  std::unique_ptr<grid::GridGraph> graph;
};

/// Loads a set; keeps the problems whose index i satisfies i % stride == offset.
inline LoadedSet load_set(const MovingAiSet& set, std::size_t stride = 1, std::size_t offset = 0) {
  const std::string dir = std::string(MRMHA_DATA_DIR) + "/movingai/";
  LoadedSet l{grid::parse_map(dir + set.map), grid::parse_scenario(dir + set.scen), nullptr};
  grid::validate_scenario_against_map(l.problems, l.map, set.scen);
  std::vector<grid::ScenarioProblem> kept;
  for (std::size_t i = 0; i < l.problems.size(); ++i) {
    if (i % stride == offset) kept.push_back(l.problems[i]);
  }
  l.problems = std::move(kept);
  l.graph = std::make_unique<grid::GridGraph>(l.map.grid);
  return l;
}

}  // namespace mrmha::test
