#include <stdexcept>

#include "mrmha/engine/sharing/sharing_policy.h"

namespace mrmha {

std::unique_ptr<SharingPolicy> make_sharing_policy(SharingMode mode, double on_demand_threshold) {
  switch (mode) {
    case SharingMode::Always: return std::make_unique<AlwaysShare>();
    case SharingMode::Never: return std::make_unique<NeverShare>();
    case SharingMode::OnDemand: return std::make_unique<ShareOnDemand>(on_demand_threshold);
  }
  throw std::invalid_argument("unknown sharing mode");
}

}  // namespace mrmha
