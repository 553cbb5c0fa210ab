#include "grf/agent_state.hpp"

namespace grf {

const char* agentStateName(AgentState s) {
  switch (s) {
    case AgentState::Starting: return "starting";
    case AgentState::Running: return "running";
    case AgentState::Stale: return "stale";
    case AgentState::Stopping: return "stopping";
  }
  return "?";
}

}  // namespace grf
