#pragma once
// An agent's state as it reports it on grf/status (the IDL's grf_msgs::AgentState, mirrored
// here so that the DDS-free cores of the world and the monitor can reason about it), and its
// name, in one place for every log line and report.

#include <cstdint>

namespace grf {

enum class AgentState : std::uint8_t {
  Starting,  ///< endpoints not all matched yet
  Running,   ///< answering its inputs
  Stale,     ///< alive, but its inputs stopped coming (still part of the run)
  Stopping,  ///< leaving
};

const char* agentStateName(AgentState s);

/// Alive and part of the run: Running, or Stale (waiting for inputs that stopped).
inline bool agentIsUp(AgentState s) { return s == AgentState::Running || s == AgentState::Stale; }

}  // namespace grf
