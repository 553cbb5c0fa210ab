#pragma once
// The QoS of every grf-swarm topic, kept in one place (src/qos.cpp): the topic table of
// shared/spec/architecture.md plus what this Fast DDS version needs (shared/notes/fastdds-2.9.md):
// resource limits sized for the swarm (the 10-instance default silently drops robots),
// writer-side content filters for every reader, no data-sharing, short heartbeats.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <cstdint>

#include "grf/scenario.hpp"

namespace grf::dds {

/// One entry per row of the topic table.
enum class TopicKind { World, Sensing, Cmd, Pose, Swarm, State, Metrics, Status, Control };

/// What the QoS depends on: the swarm and the run.
struct QosSettings {
  std::uint32_t robots = 1;         ///< swarm size: sizes the keyed resource limits
  bool realtime = false;            ///< real-time mode: grf/cmd writers offer and readers request a deadline
  double command_deadline_s = 0.5;  ///< run.command_deadline_s
  double status_lease_s = 1.5;      ///< liveliness lease of grf/status (writers offer, readers request)
  bool state_reliable = false;      ///< grf/state writers RELIABLE (readers are BEST_EFFORT: they match both)
  double world_lease_s = 2.0;       ///< liveliness lease of grf/world: a killed world is noticed this fast

  /// What the scenario decides (robots, mode, command deadline); the rest keeps its default.
  static QosSettings of(const Scenario& scenario);
};

/// Instances a keyed reader or writer may hold beyond the robots (room for samples from unknown
/// ids, which must arrive to be counted and rejected rather than be dropped silently by DDS).
inline constexpr std::uint32_t kInstanceMargin = 32;

eprosima::fastdds::dds::DataWriterQos writerQos(TopicKind topic, const QosSettings& settings);
eprosima::fastdds::dds::DataReaderQos readerQos(TopicKind topic, const QosSettings& settings);

/// Whether samples of the topic are keyed by robot id.
bool isKeyed(TopicKind topic);

}  // namespace grf::dds
