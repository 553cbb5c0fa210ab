#pragma once
// A world's checkpoint: the swarm's state at the start of a step, with the run it belongs to,
// and the controller messages the world relays next (pso-orca's gossip: what each agent sent
// with its last command, which its neighbours sense at this step), so that a world restarted
// after a crash resumes the run where it was. Every random draw is keyed by seed, robot and
// step, and the controllers that keep state (minimal's heading, pso-orca's memory) keep it in
// their agents, which outlive the world: a run resumed from a checkpoint continues bit for bit
// as if nothing had happened.
//
// Text, one robot per line (`id group x y vx vy`, then `m v1 .. vm` when it has a message),
// doubles printed round-trip exact; written to PATH.tmp and renamed, so a crash mid-write
// leaves the previous checkpoint whole.

#include <optional>
#include <string>
#include <vector>

#include "grf/types.hpp"

namespace grf {

struct Checkpoint {
  std::string run_id;
  SwarmState state;
  // Per robot (or empty when no robot has one): its last command's message.
  std::vector<std::vector<double>> messages;
};

/// Throws std::runtime_error naming the file when it cannot be written.
void writeCheckpoint(const std::string& path, const Checkpoint& c);

/// std::nullopt when the file does not exist; throws std::runtime_error naming the file and
/// the line when it exists but is not a whole checkpoint.
std::optional<Checkpoint> readCheckpoint(const std::string& path);

}  // namespace grf
