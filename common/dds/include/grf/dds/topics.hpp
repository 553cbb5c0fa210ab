#pragma once
// The DDS topic names of grf-swarm: a contract between every process (see the topic table in
// shared/spec/architecture.md). Types come from idl/GrfTypes.idl (module grf_msgs).

#include <cstdint>
#include <string>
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
/// OperatorCommand: pause, resume, halt or release a robot, end the run. monitor --http-control -> world.
inline constexpr const char* kControl = "grf/control";

/// The per-robot topics written by the world (grf/sensing, grf/pose) are split into DDS
/// partitions of kRobotsPerPartition consecutive robots, with one world writer per partition;
/// an agent's reader sits in its robot's partition and keeps its own samples with a content
/// filter on its id. Why: Fast DDS 2.9's writer-side filtering costs each sample O(readers^2)
/// (ReaderFilterCollection::update_filter_info walks a std::map with std::advance for every
/// reader) and 16 bytes of inline QoS per reader. With one writer, 300 agents made 2.2 lock-step
/// steps/s, with partitions of 64 10.6-17 (issue 8). Since an agent discovers only its block's
/// world participant (participant.hpp, kRobotsPerBlock), smaller partitions no longer cost
/// discovery much. Partitions of 16 against 64 (tests/bench/scale_bench.sh, same session), as
/// lock-step steps/s over grf-sim's: 0.025 and 0.025 with 50 agents, 0.0126 and 0.0108 with 150,
/// 0.0100 and 0.0087 with 300. Single runs with partitions of 8 and 32 were no faster than 16.
inline constexpr std::uint32_t kRobotsPerPartition = 16;
/// The partition of robot `robot`'s samples on grf/sensing and grf/pose.
inline std::uint32_t partitionIndex(std::uint32_t robot) { return robot / kRobotsPerPartition; }
inline std::string partitionName(std::uint32_t index) { return "grf.robots." + std::to_string(index); }
inline std::string robotPartition(std::uint32_t robot) { return partitionName(partitionIndex(robot)); }
/// How many partitions a swarm of `robots` robots uses.
inline std::uint32_t partitionCount(std::uint32_t robots) {
  return (robots + kRobotsPerPartition - 1) / kRobotsPerPartition;
}
/// How many robots of a swarm of `robots` share partition `index`.
inline std::uint32_t robotsInPartition(std::uint32_t index, std::uint32_t robots) {
  const std::uint32_t first = index * kRobotsPerPartition;
  if (first >= robots) return 0;
  return robots - first < kRobotsPerPartition ? robots - first : kRobotsPerPartition;
}

/// What an agent writes (grf/cmd, grf/state, grf/status) goes in a partition of its own robot,
/// `grf.robot.<id>`, and the readers of those topics sit in kAnyRobotPartition, which matches
/// them all. Why: DDS-Security 1.1 grants topics and partitions, not keys, so a robot's
/// permissions (security/grf-security) can name its own partition only, and the readers check
/// that a sample's robot id is its writer's (WriterRobots, participant.hpp). In runs without
/// security the same partitions are used, so a run behaves the same with and without it.
inline constexpr const char* kAnyRobotPartition = "grf.robot.*";
inline std::string agentPartition(std::uint32_t robot) { return "grf.robot." + std::to_string(robot); }
/// The robot of an agent partition name ("grf.robot.7" -> 7), or -1 when `name` is none.
inline std::int64_t robotOfAgentPartition(std::string_view name) {
  constexpr std::string_view kPrefix = "grf.robot.";
  if (name.size() <= kPrefix.size() || name.size() > kPrefix.size() + 10 || name.substr(0, kPrefix.size()) != kPrefix) {
    return -1;
  }
  std::int64_t id = 0;
  for (char c : name.substr(kPrefix.size())) {
    if (c < '0' || c > '9') return -1;
    id = id * 10 + (c - '0');
  }
  if (name.size() > kPrefix.size() + 1 && name[kPrefix.size()] == '0') return -1;  // one spelling per id
  return id <= 0xFFFFFFFFLL ? id : -1;                                             // a robot id is 32 bits
}

/// Every topic name, for checks and tooling.
inline constexpr std::string_view kAll[] = {kWorld, kSensing, kCmd, kPose, kSwarm, kState, kMetrics, kStatus, kControl};

}  // namespace grf::dds::topics
