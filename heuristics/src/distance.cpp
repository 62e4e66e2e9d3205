#include "mrmha/heuristics/distance.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mrmha::heuristics {

PlanarDistanceHeuristic::PlanarDistanceHeuristic(const Projection2D& projection, Cell2 goal, double weight)
    : project_(projection), goal_(goal), weight_(weight) {
  if (!std::isfinite(weight) || weight < 0.0) {
    throw std::invalid_argument("distance heuristic: weight must be finite and >= 0");
  }
}

std::string PlanarDistanceHeuristic::weighted_name(const char* base) const {
  if (weight_ == 1.0) return base;
  std::ostringstream os;
  os << base << "(w=" << weight_ << ")";
  return os.str();
}

}  // namespace mrmha::heuristics
