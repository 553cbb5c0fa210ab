#include "grf/copy_policy.hpp"

#include <algorithm>
#include <cmath>

namespace grf {

CopyPolicy::CopyPolicy(CopyPolicySettings settings) : s_(settings) {
  s_.max_copies = std::clamp(s_.max_copies, 1, 3);  // the thresholds define up to 3
}

void CopyPolicy::addStep(std::uint32_t sent, std::uint32_t first_answered) {
  if (sent == 0) return;
  const double q = static_cast<double>(std::min(first_answered, sent)) / static_cast<double>(sent);
  answered_ += s_.gain * (q - answered_);
  // The loss that gives this answered fraction with the copies sent meanwhile.
  loss_ = std::pow(std::max(0.0, 1.0 - std::sqrt(std::max(0.0, answered_))), 1.0 / copies_);
  // A threshold already passed holds with a margin, so that a loss near it does not flip the
  // copies every step.
  const double thresholds[] = {s_.two_copies_from, s_.three_copies_from};
  int want = 1;
  for (int i = 0; i < 2; ++i) {
    const double t = copies_ >= i + 2 ? s_.hysteresis * thresholds[i] : thresholds[i];
    if (loss_ >= t) want = i + 2;
  }
  copies_ = std::min(want, s_.max_copies);
}

}  // namespace grf
