#pragma once
// Sharing policies of MR-MHA* (thesis section 2.5.2): when an expansion from
// queue `source` generates a successor s' whose g improved, may s' be inserted
// into the inadmissible queue `target` (of s' 's representation)?
//
//  * always    : yes (SMHA* / plain MR-MHA*, Fig. 2.5).
//  * never     : only when target == source, or for a hand-off (a successor of
//                another representation than the expanded state, e.g. bipedal
//                -> ladder: its queues can receive states in no other way).
//  * on_demand : Sharing-on-Demand, Fig. 2.8: `target` refuses states from other
//                queues (hand-offs included) while the mean of its DTS belief
//                is above `threshold`; a stalled (mean <= threshold) or empty
//                queue accepts them.
//
// A policy only decides which queues receive states; the anchor and w2 tests
// are untouched, so no policy changes the w1 * w2 bound. accepts() is const
// and thread-safe. Why these rules (measured cases): docs/engine.md.

#include <memory>
#include <vector>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/sharing/dynamic_thompson.h"
#include "mrmha/engine/vocabulary.h"

namespace mrmha {

class SharingPolicy : private NonCopyable<SharingPolicy> {
 public:
  virtual ~SharingPolicy() = default;
  /// Queue indices: 0 is the anchor, 1..n the inadmissible queues;
  /// beliefs[i] is the DTS belief of queue i (beliefs[0] unused); `handoff`:
  /// the successor's representation differs from the expanded state's;
  /// `target_empty`: queue `target` holds no state right now.
  [[nodiscard]] virtual bool accepts(std::size_t target, std::size_t source, const std::vector<DtsBelief>& beliefs,
                                     bool handoff, bool target_empty) const = 0;
};

class AlwaysShare final : public SharingPolicy {
 public:
  [[nodiscard]] bool accepts(std::size_t /*target*/, std::size_t /*source*/, const std::vector<DtsBelief>& /*beliefs*/,
                             bool /*handoff*/, bool /*target_empty*/) const override {
    return true;
  }
};

class NeverShare final : public SharingPolicy {
 public:
  [[nodiscard]] bool accepts(std::size_t target, std::size_t source, const std::vector<DtsBelief>& /*beliefs*/,
                             bool handoff, bool /*target_empty*/) const override {
    return target == source || handoff;
  }
};

class ShareOnDemand final : public SharingPolicy {
 public:
  explicit ShareOnDemand(double threshold) : threshold_(threshold) {}
  [[nodiscard]] bool accepts(std::size_t target, std::size_t source, const std::vector<DtsBelief>& beliefs,
                             bool /*handoff*/, bool target_empty) const override {
    return target == source || target_empty || beliefs[target].mean() <= threshold_;
  }

 private:
  double threshold_;
};

[[nodiscard]] std::unique_ptr<SharingPolicy> make_sharing_policy(SharingMode mode, double on_demand_threshold);

}  // namespace mrmha
