#include "shard.hpp"

#include <charconv>

namespace grf::experiments {
namespace {

bool isDigits(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

// Digits as a number; false if it does not fit in 64 bits.
bool toNumber(std::string_view digits, std::uint64_t& value) {
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return ec == std::errc() && end == digits.data() + digits.size();
}

}  // namespace

ShardParse parseShard(std::string_view text) {
  ShardParse r;
  const auto slash = text.find('/');
  if (slash == std::string_view::npos || !isDigits(text.substr(0, slash)) || !isDigits(text.substr(slash + 1))) {
    r.problem = "must be K/N (shard K of N, 1 <= K <= N <= " + std::to_string(kMaxShards) + ")";
    return r;
  }
  std::uint64_t k = 0, n = 0;
  const bool k_fits = toNumber(text.substr(0, slash), k), n_fits = toNumber(text.substr(slash + 1), n);
  if (!n_fits || n < 1 || n > kMaxShards) {
    r.problem = "N must be from 1 to " + std::to_string(kMaxShards);
  } else if (!k_fits || k < 1 || k > n) {
    r.problem = "K must be from 1 to N (" + std::to_string(n) + ")";
  } else {
    r.value = {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(n)};
  }
  return r;
}

std::string shardName(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

std::uint32_t shardOf(std::size_t run_index, std::uint32_t count) {
  return static_cast<std::uint32_t>(run_index % count) + 1;
}

std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& plan, const Shard& shard) {
  std::vector<RunSpec> slice;
  for (std::size_t i = 0; i < plan.size(); ++i)
    if (shardOf(i, shard.count) == shard.index) slice.push_back(plan[i]);
  return slice;
}

}  // namespace grf::experiments
