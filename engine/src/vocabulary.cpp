#include "mrmha/engine/vocabulary.h"

#include <stdexcept>
#include <string>

namespace mrmha {

std::string_view to_string(PlannerKind k) noexcept {
  switch (k) {
    case PlannerKind::AStar: return "astar";
    case PlannerKind::WeightedAStar: return "wastar";
    case PlannerKind::Imha: return "imha";
    case PlannerKind::Smha: return "smha";
    case PlannerKind::MrMha: return "mrmha";
  }
  return "unknown";
}

std::string_view to_string(QueueScheduler s) noexcept {
  switch (s) {
    case QueueScheduler::RoundRobin: return "round_robin";
    case QueueScheduler::Thompson: return "dts";
  }
  return "unknown";
}

std::string_view to_string(SharingMode m) noexcept {
  switch (m) {
    case SharingMode::Always: return "always";
    case SharingMode::Never: return "never";
    case SharingMode::OnDemand: return "on_demand";
  }
  return "unknown";
}

std::string_view to_string(ParallelMode m) noexcept {
  switch (m) {
    case ParallelMode::Auto: return "auto";
    case ParallelMode::Always: return "always";
  }
  return "unknown";
}

PlannerKind parse_planner_kind(std::string_view s) {
  for (const PlannerKind k :
       {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::Imha, PlannerKind::Smha, PlannerKind::MrMha}) {
    if (s == to_string(k)) return k;
  }
  throw std::invalid_argument("unknown planner '" + std::string(s) + "' (expected astar, wastar, imha, smha or mrmha)");
}

QueueScheduler parse_queue_scheduler(std::string_view s) {
  if (s == "round_robin" || s == "rr") return QueueScheduler::RoundRobin;
  if (s == "dts") return QueueScheduler::Thompson;
  throw std::invalid_argument("unknown queue scheduler '" + std::string(s) + "' (expected round_robin or dts)");
}

SharingMode parse_sharing_mode(std::string_view s) {
  if (s == "always") return SharingMode::Always;
  if (s == "never") return SharingMode::Never;
  if (s == "on_demand") return SharingMode::OnDemand;
  throw std::invalid_argument("unknown sharing mode '" + std::string(s) + "' (expected always, never or on_demand)");
}

ParallelMode parse_parallel_mode(std::string_view s) {
  if (s == "auto") return ParallelMode::Auto;
  if (s == "always") return ParallelMode::Always;
  throw std::invalid_argument("unknown parallel mode '" + std::string(s) + "' (expected auto or always)");
}

}  // namespace mrmha
