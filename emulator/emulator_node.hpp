// grf-robot-emu: a swarm of emulated robots that speak only ROS 2 on the wire, as real hardware
// does: each robot takes Twist on rt/<ns>/cmd_vel, moves its base (grf::emulator::RobotBody)
// and publishes its pose on rt/<ns>/pose as a motion-capture system would
// (grf::emulator::Mocap: rate, noise, latency, dropouts), all from the scenario's robots and
// emulator sections. Robots start at the scenario's initial positions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grf/scenario.hpp"

namespace grf::emulator {

struct EmulatorOptions {
  std::vector<std::uint32_t> ids;  ///< the robots to emulate; empty: every robot of the scenario
  std::string trajectory;          ///< CSV of the true poses (every trajectory_period_s); empty: none
  double trajectory_period_s = 0.1;
  double duration_s = 0.0;  ///< 0: until SIGINT/SIGTERM
};

struct EmulatorReport {
  std::uint64_t ticks = 0;
  std::uint64_t twists = 0;           ///< commands taken
  std::uint64_t twists_rejected = 0;  ///< non-finite ones (dropped, counted)
  std::uint64_t poses = 0;            ///< poses published
  std::uint64_t dropped = 0;          ///< captures the mocap model dropped
};

EmulatorReport runEmulator(const Scenario& scenario, const EmulatorOptions& options);

}  // namespace grf::emulator
