#pragma once
// A world's checkpoint: the swarm's state at the start of a step, with the run it belongs to,
// so that a world restarted after a crash resumes the run where it was. Agents keep no state
// between steps (every random draw is keyed by seed, robot and step), so a run resumed from a
// checkpoint continues bit for bit as if nothing had happened.
//
// Text, one robot per line, doubles printed round-trip exact; written to PATH.tmp and renamed,
// so a crash mid-write leaves the previous checkpoint whole.

#include <optional>
#include <string>

#include "grf/types.hpp"

namespace grf {

struct Checkpoint {
  std::string run_id;
  SwarmState state;
};

/// Throws std::runtime_error naming the file when it cannot be written.
void writeCheckpoint(const std::string& path, const Checkpoint& c);

/// std::nullopt when the file does not exist; throws std::runtime_error naming the file and
/// the line when it exists but is not a whole checkpoint.
std::optional<Checkpoint> readCheckpoint(const std::string& path);

}  // namespace grf
