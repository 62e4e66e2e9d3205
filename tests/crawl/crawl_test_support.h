#pragma once
// What the crawl tests share: the Atlas crawl posture, found by IK once per test program.
#include <numbers>

#include "mrmha/crawl/posture.h"

#include "humanoid_test_support.h"

namespace mrmha::crawl::test {

inline constexpr double kPi = std::numbers::pi;

/// make_crawl_posture(atlas()), computed on first use (thread-safe static).
inline const CrawlPosture& posture() {
  static const CrawlPosture p = make_crawl_posture(mrmha::test::atlas());
  return p;
}

}  // namespace mrmha::crawl::test
