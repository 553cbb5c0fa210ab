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
  std::string scenario_file;              ///< empty: the scenario comes from grf/world
  std::optional<NeighbourSource> source;  ///< default: the scenario's run.source
  std::vector<std::string> overrides;     ///< --set, applied to the file or to grf/world's scenario
  double status_lease_s = 1.5;            ///< liveliness lease offered on grf/status
  double status_period_s = 0.5;           ///< AgentStatus publication period
  bool state_reliable = false;            ///< peer mode: grf/state written RELIABLE (else best-effort)
  double box_margin = 0.25;               ///< peer mode: the filter box is lambda + margin around the pose
  double peer_wait_s = 0.05;              ///< peer mode: longest wait for the current step's peer states
  double world_wait_s = 10.0;             ///< how long a lost world (killed, cut off) may take to come back
  bool onboard = false;                   ///< on the robot: no world (runOnboard)
};

/// Runs until the world ends the run (grf/world says so, or a new run id appears), or
/// SIGINT/SIGTERM: exit code 0. A world lost without ending the run (its liveliness lapsed)
/// makes the agent command zero and wait world_wait_s for it to come back (a restarted world of
/// the same run resumes it); then exit code 3.
int runAgent(const AgentOptions& options);

/// An onboard agent (agent/onboard_node.cpp, rules in grf/agent/onboard.hpp): on the robot's
/// companion computer, with no world. The scenario comes from options.scenario_file (required);
/// the agent's own pose from the robot's ROS 2 topic, its neighbours from its peers' grf/state,
/// its command goes to the robot's driver as a Twist; it ticks at run.rate_hz on the wall clock.
/// Runs until SIGINT/SIGTERM (exit code 0, made 130/143 by the caller), whether or not any world,
/// monitor or peer exists; 2 for a bad setup (no scenario, --source sensing, transport star, id).
int runOnboard(const AgentOptions& options);

}  // namespace grf::agent
