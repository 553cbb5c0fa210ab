// The QoS of every grf-swarm topic (architecture.md, topic table). The participant-level
// settings (transport, discovery) are in the XML profiles of deploy/fastdds/; everything per
// topic is here, because the resource limits depend on the swarm size.
//
// | topic       | reliability  | durability      | history     | extras                                   |
// |-------------|--------------|-----------------|-------------|------------------------------------------|
// | grf/world   | reliable     | transient-local | keep-last 1 |                                          |
// | grf/sensing | best-effort* | volatile        | keep-last 1 | keyed; filters evaluated at the writer   |
// | grf/cmd     | best-effort* | volatile        | keep-last 1 | keyed; deadline in real-time mode        |
// | grf/pose    | best-effort* | volatile        | keep-last 1 | keyed; filters evaluated at the writer   |
// | grf/swarm   | best-effort* | volatile        | keep-last 1 | every robot of one step in one sample    |
// | grf/state   | configurable | volatile        | keep-last 1 | keyed; readers best-effort (match both)  |
// | grf/metrics | best-effort* | volatile        | keep-last 1 |                                          |
// | grf/status  | reliable     | transient-local | keep-last 1 | keyed; liveliness (manual by topic) with |
// |             |              |                 |             | a configurable lease, see writerQos      |
// | grf/control | reliable     | volatile        | keep-last 16| operator requests: a burst is not lost;  |
// |             |              |                 |             | volatile, so no old request is replayed  |
//
// * The per-step topics are best-effort at the DDS level and made reliable by the lock-step
//   protocol itself (world_node.cpp): the world re-sends a step's Sensing (or poses) to every
//   robot that has not answered it when grf/resend_timer.hpp says so, an agent answers a
//   repeated step with the command it already computed, the monitor answers a repeated grf/swarm
//   sample with the metrics it already published. Measured on this machine with 18 agents (lock-step, shared memory):
//   DDS-reliable ran at 60-90 steps/s (piggybacked heartbeats and their acknowledgements: ~20 thread wake-ups per agent
//   per step), 180-210 steps/s without piggyback and without positive acks, and 430-470 steps/s best-effort. In real
//   time the newest sample is what matters anyway.
#include "grf/dds/qos.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace grf::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

constexpr std::int32_t kControlDepth = 16;

Duration_t seconds(double s) {
  if (!(s > 0.0) || !std::isfinite(s)) return eprosima::fastrtps::c_TimeInfinite;
  const double whole = std::floor(s);
  return Duration_t(static_cast<std::int32_t>(whole), static_cast<std::uint32_t>(std::llround((s - whole) * 1e9)));
}

std::int32_t instancesFor(TopicKind t, const QosSettings& s) {
  if (!isKeyed(t)) return 1;
  const std::uint64_t n = static_cast<std::uint64_t>(s.robots) + kInstanceMargin;
  return static_cast<std::int32_t>(std::min<std::uint64_t>(n, std::numeric_limits<std::int32_t>::max()));
}

template <class Qos>
void commonLimits(Qos& q, TopicKind t, const QosSettings& s) {
  const std::int32_t instances = instancesFor(t, s);
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  // Operator requests come in bursts (halt three robots): each must arrive, none replace another.
  const std::int32_t depth = t == TopicKind::Control ? kControlDepth : 1;
  q.history().depth = depth;
  q.resource_limits().max_instances = instances;
  q.resource_limits().max_samples_per_instance = depth;
  q.resource_limits().max_samples = instances * depth;
  // Preallocate little (the default is 100 samples of maximum size): the pools grow to what an
  // endpoint really holds during the first steps and then stay (an agent's filtered Sensing
  // reader holds one sample, not one per robot). Saves RSS in every agent.
  q.resource_limits().allocated_samples = std::min<std::int32_t>(instances, 8);
  // No data-sharing: it would bypass writer-side content filtering (every agent would be woken
  // for every robot's sample) and leave extra segments in /dev/shm. The transport of the
  // profile (shared memory on one host) carries everything.
  q.data_sharing().off();
}

bool reliable(TopicKind t, const QosSettings& s, bool writer) {
  switch (t) {
    case TopicKind::World:
    case TopicKind::Status:
    case TopicKind::Control: return true;
    case TopicKind::State: return writer && s.state_reliable;
    default: return false;  // per-step topics: see the table above
  }
}

bool transientLocal(TopicKind t) { return t == TopicKind::World || t == TopicKind::Status; }

}  // namespace

QosSettings QosSettings::of(const Scenario& scenario) {
  QosSettings s;
  s.robots = scenario.robotCount();
  s.realtime = isRealTime(scenario.run.mode);
  s.command_deadline_s = scenario.run.command_deadline_s;
  return s;
}

bool isKeyed(TopicKind t) {
  return !(t == TopicKind::World || t == TopicKind::Metrics || t == TopicKind::Swarm || t == TopicKind::Control);
}

fdds::DataWriterQos writerQos(TopicKind t, const QosSettings& s) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  commonLimits(q, t, s);
  q.reliability().kind = reliable(t, s, true) ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = transientLocal(t) ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  q.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  // Reliable topics: lost samples repaired within 100 ms instead of the default 3 s heartbeat.
  q.reliable_writer_qos().times.heartbeatPeriod = seconds(0.1);
  // Every matched reader may have a content filter evaluated here, at the writer, so that
  // filtered-out samples are never sent (default room: 32 readers, fewer than a swarm).
  const std::size_t filters = static_cast<std::size_t>(s.robots) + kInstanceMargin;
  q.writer_resource_limits().reader_filters_allocation =
      eprosima::fastrtps::ResourceLimitedContainerConfig(0u, filters, 1u);
  // A deadline costs a timer restart per sample: only in real time, where it means something.
  // (Agents and world must then agree on the mode and on run.command_deadline_s, or the
  // endpoints do not match: an "incompatible QoS (deadline)" error is logged.)
  if (t == TopicKind::Cmd && s.realtime) q.deadline().period = seconds(s.command_deadline_s);
  if (t == TopicKind::World) {
    // Automatic: asserted by the world's participant (one message per lease to each process
    // that discovered it), so agents and the monitor tell a killed world from a slow step.
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = seconds(s.world_lease_s);
    q.liveliness().announcement_period = seconds(s.world_lease_s / 4.0);  // 3 of 4 may be lost
  }
  if (t == TopicKind::Status) {
    // Asserted by the agent's own status samples (every --status-period-s), not by the
    // participant: AUTOMATIC liveliness goes through the participant-wide WLP, which sends every
    // assertion to every participant of the domain (N^2 messages: 51 participants with a 1 s
    // lease cost each agent ~400 received messages a second, measured). MANUAL_BY_TOPIC only
    // reaches the matched status readers (the world and the monitor), and still detects a dead
    // or hung agent within the lease. Readers request AUTOMATIC, which any kind satisfies.
    q.liveliness().kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = seconds(s.status_lease_s);
  }
  return q;
}

fdds::DataReaderQos readerQos(TopicKind t, const QosSettings& s) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  commonLimits(q, t, s);
  q.reliability().kind = reliable(t, s, false) ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = transientLocal(t) ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  if (t == TopicKind::Cmd && s.realtime) q.deadline().period = seconds(s.command_deadline_s);
  if (t == TopicKind::World) {
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = seconds(s.world_lease_s);
  }
  if (t == TopicKind::Status) {
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = seconds(s.status_lease_s);
  }
  return q;
}

}  // namespace grf::dds
