// The step numbers of the wall clock, for processes that step without a world to number the
// steps (onboard agents, grf-agent --onboard, and the monitor that records them): step k lasts from
// k / rate_hz to (k + 1) / rate_hz seconds after the Unix epoch. Hosts whose clocks agree (NTP,
// chrony) agree on the step numbers without talking to each other; a clock off by e seconds
// shifts its steps by e x rate_hz.
#pragma once

#include <cstdint>

namespace grf {

class WallSteps {
 public:
  /// Throws std::invalid_argument unless rate_hz is finite and > 0.
  explicit WallSteps(double rate_hz);
  /// The step of the instant `unix_ns` (nanoseconds since the epoch; 0 before it).
  std::uint64_t stepAt(std::int64_t unix_ns) const;
  /// The first nanosecond of step k (stepAt(startOf(k)) == k, stepAt(startOf(k) - 1) == k - 1).
  std::int64_t startOf(std::uint64_t step) const;
  double rateHz() const { return static_cast<double>(rate_hz_); }

 private:
  long double rate_hz_;
};

}  // namespace grf
