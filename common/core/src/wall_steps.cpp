#include "grf/wall_steps.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grf {

namespace {

constexpr long double kNsPerSecond = 1e9L;

}  // namespace

WallSteps::WallSteps(double rate_hz) : rate_hz_(rate_hz) {
  if (!std::isfinite(rate_hz) || !(rate_hz > 0.0)) {
    throw std::invalid_argument("the step rate must be a finite number > 0, got " + std::to_string(rate_hz));
  }
}

std::uint64_t WallSteps::stepAt(std::int64_t unix_ns) const {
  if (unix_ns <= 0) return 0;
  // long double: a 64-bit mantissa holds every int64 nanosecond count exactly.
  return static_cast<std::uint64_t>(std::floor(static_cast<long double>(unix_ns) * rate_hz_ / kNsPerSecond));
}

std::int64_t WallSteps::startOf(std::uint64_t step) const {
  const long double t = std::ceil(static_cast<long double>(step) * kNsPerSecond / rate_hz_);
  // Past the year 2262 nanoseconds no longer fit: the last representable instant (one step short).
  constexpr std::int64_t kLast = std::numeric_limits<std::int64_t>::max() - 1;
  if (t >= static_cast<long double>(kLast)) return kLast;
  auto ns = static_cast<std::int64_t>(t);
  // The quotient above may round either way at a boundary: settle on stepAt's own view of it.
  while (ns > 0 && stepAt(ns - 1) >= step) --ns;
  while (stepAt(ns) < step) ++ns;
  return ns;
}

}  // namespace grf
