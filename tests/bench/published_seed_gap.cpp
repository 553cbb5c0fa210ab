// The gap between the published GRF code's two clock reads that seed a chain's x and y
// engines (grf_swarm.cpp, metropolisHastings: an `unsigned` from system_clock, an engine
// made from it, a second read): the distribution that published_draws.hpp's kSeedGaps holds.
// Prints each gap (ns) seen in more than 0.1 % of 200 000 chains, with its share.
#include <chrono>
#include <cstdio>
#include <map>
#include <random>

int main() {
  std::map<unsigned, long> seen;
  unsigned long keep = 0;
  const long chains = 200000;
  for (long i = 0; i < chains; ++i) {
    const auto x = static_cast<unsigned>(std::chrono::system_clock::now().time_since_epoch().count());
    std::minstd_rand0 engine_x(x);
    const auto y = static_cast<unsigned>(std::chrono::system_clock::now().time_since_epoch().count());
    std::minstd_rand0 engine_y(y);
    keep += engine_x() ^ engine_y();  // the engines are used, as in the published code
    ++seen[y - x];
  }
  for (const auto& [gap, n] : seen) {
    if (n * 1000 > chains) std::printf("gap %u ns: %.1f %%\n", gap, 100.0 * static_cast<double>(n) / chains);
  }
  std::printf("(checksum %lu)\n", keep % 2);
  return 0;
}
