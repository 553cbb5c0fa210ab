// grf-agent: one robot's controller over DDS (architecture.md, "agent"). Its whole input is
// what the robot senses (grf/sensing, or its peers' grf/state in peer mode); its output is a
// velocity command (grf/cmd). The controller is the core's (makeController): no DDS in it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grf/scenario.hpp"

namespace grf::agent {

struct AgentOptions {
  std::uint32_t id = 0;
  std::string scenario_file;               ///< empty: the scenario comes from grf/world
  std::optional<NeighbourSource> source;   ///< default: the scenario's run.source
  std::vector<std::string> overrides;      ///< --set, applied to the file or to grf/world's scenario
  double status_lease_s = 1.5;             ///< liveliness lease offered on grf/status
  double status_period_s = 0.5;            ///< AgentStatus publication period
  bool state_reliable = false;             ///< peer mode: grf/state written RELIABLE (else best-effort)
  double box_margin = 0.25;                ///< peer mode: the filter box is lambda + margin around the pose
  double peer_wait_s = 0.05;               ///< peer mode: longest wait for the current step's peer states
};

/// Runs until the world ends the run (its grf/world writer goes away, or a new run id appears),
/// or SIGINT/SIGTERM. Returns the process exit code (0 on a clean end).
int runAgent(const AgentOptions& options);

}  // namespace grf::agent
