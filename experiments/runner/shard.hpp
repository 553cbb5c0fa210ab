// A batch split over hosts: `grf-experiment EXP --shard K/N` runs the K-th of N slices of the
// plan (experiments/CLUSTER.md). Run i of planRuns (0-based) belongs to shard (i mod N) + 1:
// interleaved, so every shard gets its share of each configuration and method (the slow ones
// are spread over the shards, not given to one), and the slice depends only on the plan and N.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "experiment.hpp"

namespace grf::experiments {

inline constexpr std::uint32_t kMaxShards = 10000;

// Shard `index` of `count`, 1 <= index <= count <= kMaxShards.
struct Shard {
  std::uint32_t index = 1;
  std::uint32_t count = 1;
};

// "K/N" as a shard, or what is wrong with it.
struct ShardParse {
  Shard value;
  std::string problem;  // empty if the text is a shard
};

ShardParse parseShard(std::string_view text);

// "K/N".
std::string shardName(const Shard& shard);

// The shard (1 .. count) that run `run_index` of the plan belongs to.
std::uint32_t shardOf(std::size_t run_index, std::uint32_t count);

// The runs of `plan` that belong to `shard`, in plan order.
std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& plan, const Shard& shard);

}  // namespace grf::experiments
