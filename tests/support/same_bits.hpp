#pragma once
// For tests that promise "bit for bit": the same double, sign of zero and NaN payload included
// (a plain == would call 0.0 and -0.0 equal).

#include <cstdint>
#include <cstring>

namespace grf::test {

inline bool sameBits(double a, double b) {
  std::uint64_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

}  // namespace grf::test
