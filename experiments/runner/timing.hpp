// The measured side of a batch, kept apart from its results: aggregate.json is a function of the
// runs' results only (the same bytes from one host or from shards merged), while the times,
// which differ between any two batches, go to OUT/timing.json.
//
// Every invocation that ran something leaves a record {utc, wall_s, runs_executed, jobs, host,
// pid, shard}:
//   - the whole plan (no --shard): appended to OUT/batches.json ({"invocations": [...]});
//   - a shard (--shard K/N): a file of its own, OUT/batches/shard-K-of-N-<host>-<pid>.json (-2,
//     -3 ... added if that name is taken), so hosts sharing OUT never write the same file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "experiment.hpp"
#include "shard.hpp"

namespace grf::experiments {

void recordInvocation(const std::filesystem::path& out, double wall_s, std::size_t runs_executed, unsigned jobs,
                      const std::optional<Shard>& shard = std::nullopt);

// Writes OUT/timing.json: batch_wall_s (the sum of every record found, batches.json's and the
// shard files'; this_call_wall_s when there is none), invocation_count, hosts (their names),
// the invocations (batches.json's, then the shard files' in name order, each with its file),
// and per configuration and method over its finished runs: runs, run_wall_s_sum (their
// summary.json wall_s), robot_steps, robot_steps_per_s and us_per_robot_step (one thread each).
void writeTiming(const Experiment& e, const std::vector<RunSpec>& runs, const std::filesystem::path& out,
                 double this_call_wall_s);

}  // namespace grf::experiments
