#include <cmath>
#include <stdexcept>
#include <string>

#include "mrmha/engine/sharing/dynamic_thompson.h"
#include "mrmha/engine/sharing/sharing_policy.h"

namespace mrmha {

void validate(const DtsParameters& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.window))
    throw std::invalid_argument("DTS: window C must be a finite number > 0, got " + std::to_string(p.window));
  if (!positive(p.alpha0) || !positive(p.beta0))
    throw std::invalid_argument("DTS: prior alpha0 and beta0 must be finite and > 0");
}

std::string_view to_string(SharingMode m) noexcept {
  switch (m) {
    case SharingMode::Always: return "always";
    case SharingMode::Never: return "never";
    case SharingMode::OnDemand: return "on_demand";
  }
  return "unknown";
}

SharingMode parse_sharing_mode(std::string_view s) {
  if (s == "always") return SharingMode::Always;
  if (s == "never") return SharingMode::Never;
  if (s == "on_demand") return SharingMode::OnDemand;
  throw std::invalid_argument("unknown sharing mode '" + std::string(s) + "' (expected always, never or on_demand)");
}

std::unique_ptr<SharingPolicy> make_sharing_policy(SharingMode mode, double on_demand_threshold) {
  switch (mode) {
    case SharingMode::Always: return std::make_unique<AlwaysShare>();
    case SharingMode::Never: return std::make_unique<NeverShare>();
    case SharingMode::OnDemand: return std::make_unique<ShareOnDemand>(on_demand_threshold);
  }
  throw std::invalid_argument("unknown sharing mode");
}

}  // namespace mrmha
