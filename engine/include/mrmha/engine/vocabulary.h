#pragma once
// The words of the engine's configuration, in one place: planner kinds, queue
// schedulers, sharing modes and parallel modes, each with to_string() and a
// parser. Command lines, scene files and reports use exactly these spellings.
//
//   planner    astar | wastar | imha | smha | mrmha
//   scheduler  round_robin | dts            ("rr" is accepted as an alias of round_robin)
//   sharing    always | never | on_demand
//   parallel   auto | always
//
// to_string() returns the canonical spelling; each parser accepts the canonical
// spellings (and the aliases listed above) and throws std::invalid_argument
// naming the bad word and the expected ones otherwise. Thread-safe (pure).

#include <string_view>

namespace mrmha {

enum class PlannerKind {
  AStar,          // weighted A* with w = 1
  WeightedAStar,  // weighted A* with PlannerConfig::w
  Imha,           // IMHA*: independent searches, one representation, serial
  Smha,           // SMHA*: MR-MHA* over one representation, sharing always, round robin
  MrMha,          // MR-MHA* with the configured sharing and scheduler
};

/// How MR-MHA* picks the inadmissible queue of a step.
enum class QueueScheduler {
  RoundRobin,  // the next non-empty queue after the last one picked (thesis Fig. 2.5)
  Thompson,    // "dts": a draw from every queue's DTS belief, the largest wins
};

/// Which inadmissible queues receive a successor (sharing/sharing_policy.h).
enum class SharingMode { Always, Never, OnDemand };

enum class ParallelMode {
  /// With threads > 1, the parallel engine runs only when the graph says its
  /// edges are costly (Graph::costly_edges()); cheap graphs stay serial.
  Auto,
  /// The parallel engine whenever threads > 1 (tests, experiments).
  Always,
};

[[nodiscard]] std::string_view to_string(PlannerKind k) noexcept;
[[nodiscard]] std::string_view to_string(QueueScheduler s) noexcept;
[[nodiscard]] std::string_view to_string(SharingMode m) noexcept;
[[nodiscard]] std::string_view to_string(ParallelMode m) noexcept;

/// "astar", "wastar", "imha", "smha" or "mrmha".
[[nodiscard]] PlannerKind parse_planner_kind(std::string_view s);
/// "round_robin" (alias "rr") or "dts".
[[nodiscard]] QueueScheduler parse_queue_scheduler(std::string_view s);
/// "always", "never" or "on_demand".
[[nodiscard]] SharingMode parse_sharing_mode(std::string_view s);
/// "auto" or "always".
[[nodiscard]] ParallelMode parse_parallel_mode(std::string_view s);

}  // namespace mrmha
