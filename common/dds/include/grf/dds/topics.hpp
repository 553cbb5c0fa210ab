#pragma once
// The DDS topic names of grf-swarm: a contract between every process (see the topic table in
// shared/spec/architecture.md). Types come from idl/GrfTypes.idl (module grf_msgs).

#include <string_view>

namespace grf::dds::topics {

/// WorldInfo: arena, obstacles, scenario YAML, run id, seed, mode. world -> all.
inline constexpr const char* kWorld = "grf/world";
/// Sensing, keyed by robot id: one robot's senses for one step. world -> agent.
inline constexpr const char* kSensing = "grf/sensing";
/// VelocityCommand, keyed by robot id. agent -> world.
inline constexpr const char* kCmd = "grf/cmd";
/// RobotState, keyed by robot id: true or localised pose. world (or localisation) -> agents, monitor.
inline constexpr const char* kPose = "grf/pose";
/// SwarmState: every robot's true state of one step in one sample. world -> monitor.
inline constexpr const char* kSwarm = "grf/swarm";
/// RobotState, keyed by robot id: self-published state for peer mode. agent -> agents.
inline constexpr const char* kState = "grf/state";
/// SwarmMetrics: one step's metrics. monitor -> anyone.
inline constexpr const char* kMetrics = "grf/metrics";
/// AgentStatus, keyed by robot id: health, timing, rejected-input counters. agent -> world, monitor.
inline constexpr const char* kStatus = "grf/status";

/// Every topic name, for checks and tooling.
inline constexpr std::string_view kAll[] = {kWorld, kSensing, kCmd, kPose, kSwarm, kState, kMetrics, kStatus};

}  // namespace grf::dds::topics
