// grf-probe: a test publisher for the fault tests. It joins a running run (scenario from
// grf/world), publishes malformed samples, and reports what the agents say about them on
// grf/status.
//
//   grf-probe inject --id K [--kinds nan,group,oversize,duplicate,unknown-id] [--rounds R] --set run.domain=D
//       Sends robot K's agent R malformed Sensing samples of each kind, and the world and the
//       monitor malformed commands and poses; then waits until K's AgentStatus counts every kind
//       (exit 0) or --timeout-s passes (exit 1). Prints K's last status as one JSON line.
//   grf-probe status [--timeout-s S] --set run.domain=D
//       Prints every AgentStatus sample as a JSON line until the world leaves or the timeout.
//   grf-probe metrics [--timeout-s S] --set run.domain=D
//       Prints grf/metrics as CSV lines "step,clusters" (what the browser test compares the page with).
//   grf-probe eavesdrop [--cmd R] [--participant-id I] --set run.domain=D --set run.transport=T
//       An outsider (it does not join): reads grf/pose, grf/swarm and grf/world, with --cmd writes
//       robot R's commands, until SIGINT; then prints the counts as JSON (the security tests). In a
//       secure run its identity is $GRF_SECURITY_IDENTITY (default observer) in $GRF_SECURITY_DIR.
//   grf-probe try-write --topic T [--partition P] --set run.transport=secure ...
//       Whether this identity may create a writer on T: exit 0 "created", 1 "refused: ...".
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>
#include <fastdds/dds/log/Log.hpp>

#include "GrfTypesPubSubTypes.h"
#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/topics.hpp"
#include "grf/dds/validate.hpp"
#include "grf/install_paths.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = grf_msgs;
namespace dds = grf::dds;
using Clock = std::chrono::steady_clock;

std::string json(const msg::AgentStatus& a) {
  std::ostringstream o;
  o << "{\"id\": " << a.id() << ", \"group\": " << a.group() << ", \"state\": " << static_cast<int>(a.state())
    << ", \"last_step\": " << a.last_step() << ", \"sampler_mean_us\": " << a.sampler_mean_us()
    << ", \"sampler_max_us\": " << a.sampler_max_us() << ", \"samples_received\": " << a.samples_received()
    << ", \"samples_rejected\": " << a.samples_rejected() << ", \"rejected_nan\": " << a.rejected_nan()
    << ", \"rejected_unknown_group\": " << a.rejected_unknown_group()
    << ", \"rejected_oversize\": " << a.rejected_oversize() << ", \"rejected_stale_step\": " << a.rejected_stale_step()
    << ", \"rejected_duplicate\": " << a.rejected_duplicate()
    << ", \"rejected_unknown_id\": " << a.rejected_unknown_id()
    << ", \"commands_published\": " << a.commands_published() << ", \"states_published\": " << a.states_published()
    << ", \"peer_received\": " << a.peer_received() << ", \"peer_outside_box\": " << a.peer_outside_box()
    << ", \"peer_in_range\": " << a.peer_in_range() << "}";
  return o.str();
}

struct Common {
  std::vector<std::string> overrides;
  double timeout_s = 30.0;
};

// Joins the run: the participant and the scenario from grf/world.
struct Session {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Reader<msg::WorldInfoPubSubType>> world_r;
  dds::Notifier notifier;
  grf::Scenario scenario;

  bool join(const Common& c) {
    const grf::Scenario boot = grf::parseScenario("", "--set", c.overrides);
    participant = std::make_unique<dds::Participant>(
        dds::ParticipantOptions{boot.run.transport, boot.run.domain, "grf-probe",
                                dds::participantIdFor(dds::Role::Tool, 0, boot.run.domain), dds::Role::Tool});
    world_r = std::make_unique<dds::Reader<msg::WorldInfoPubSubType>>(
        *participant, dds::topics::kWorld, dds::readerQos(dds::TopicKind::World, {}), &notifier);
    auto info = std::make_unique<msg::WorldInfo>();
    fdds::SampleInfo si;
    const auto deadline = Clock::now() + std::chrono::duration<double>(c.timeout_s);
    while (Clock::now() < deadline && !grf::app::stopRequested()) {
      const auto seen = notifier.generation();
      while (world_r->take(*info, si)) {
        if (si.valid_data && dds::checkWorldInfo(*info) == dds::Reject::None) {
          scenario = dds::scenarioFromWorldInfo(*info, c.overrides);
          return true;
        }
      }
      notifier.wait(seen, std::chrono::milliseconds(100));
    }
    spdlog::error("no world found on domain {}", boot.run.domain);
    return false;
  }
  bool worldGone() const { return world_r->everMatched() > 0 && world_r->matched() == 0; }
};

msg::Sensing validSensing(const grf::Scenario& s, std::uint32_t id) {
  const auto groups = s.groupOfRobots();
  msg::Sensing m;
  m.robot_id(id);
  m.step(0);
  m.vx(0.1);
  m.vy(0.1);
  for (std::uint32_t j = 0; j < s.robotCount() && m.neighbours().size() < 2; ++j) {
    if (j == id) continue;
    msg::Neighbour n;
    n.id(j);
    n.group(groups[j]);
    n.rx(0.1);
    n.ry(0.1);
    m.neighbours().push_back(n);
  }
  return m;
}

int inject(const Common& c, std::uint32_t id, const std::vector<std::string>& kinds, int rounds) {
  Session session;
  if (!session.join(c)) return 2;
  auto& p = *session.participant;
  const grf::Scenario& sc = session.scenario;
  if (id >= sc.robotCount()) {
    spdlog::error("--id {} is not a robot of the run ({} robots)", id, sc.robotCount());
    return 2;
  }
  dds::QosSettings qs;
  qs.robots = sc.robotCount();
  qs.realtime = sc.run.mode == grf::RunMode::RealTime;
  qs.command_deadline_s = sc.run.command_deadline_s;
  dds::Notifier n;
  // In robot `id`'s partition (topics.hpp), where its agent's Sensing reader is.
  dds::Writer<msg::SensingPubSubType> sensing_w(p, dds::topics::kSensing, dds::writerQos(dds::TopicKind::Sensing, qs),
                                                &n, dds::topics::robotPartition(id));
  // Commands in robot `id`'s agent partition, where the world's command reader hears them.
  dds::Writer<msg::VelocityCommandPubSubType> cmd_w(p, dds::topics::kCmd, dds::writerQos(dds::TopicKind::Cmd, qs), &n,
                                                    dds::topics::agentPartition(id));
  dds::Writer<msg::SwarmStatePubSubType> swarm_w(p, dds::topics::kSwarm, dds::writerQos(dds::TopicKind::Swarm, qs), &n);
  dds::Reader<msg::AgentStatusPubSubType> status_r(p, dds::topics::kStatus, dds::readerQos(dds::TopicKind::Status, qs),
                                                   &n, {}, dds::topics::kAnyRobotPartition);

  const auto deadline = Clock::now() + std::chrono::duration<double>(c.timeout_s);
  // Matched to every filtered Sensing reader of K's partition (agent K's among them: which one
  // is K's cannot be told apart, and a sample sent before K's reader is matched goes nowhere),
  // the world's command reader, the monitor's pose reader.
  const int agents = static_cast<int>(dds::topics::robotsInPartition(dds::topics::partitionIndex(id), sc.robotCount()));
  while ((sensing_w.matched() < agents || cmd_w.matched() < 1 || swarm_w.matched() < 1) && Clock::now() < deadline) {
    n.wait(n.generation(), std::chrono::milliseconds(50));
  }
  if (sensing_w.matched() < agents || cmd_w.matched() < 1) {
    spdlog::error("not matched: sensing readers {}, command readers {}", sensing_w.matched(), cmd_w.matched());
    return 1;
  }
  const std::uint32_t bad_group = sc.groupCount();
  std::set<std::string> sent;
  for (int r = 0; r < rounds; ++r) {
    for (const std::string& k : kinds) {
      msg::Sensing s = validSensing(sc, id);
      s.step(1000000 + static_cast<std::uint64_t>(r));
      if (k == "nan") {
        s.neighbours()[0].rx(std::numeric_limits<double>::quiet_NaN());
      } else if (k == "group") {
        s.neighbours()[0].group(bad_group);
      } else if (k == "oversize") {
        s.neighbours().resize(msg::MAX_NEIGHBOURS + 1, s.neighbours()[0]);
      } else if (k == "duplicate") {
        s.neighbours()[1] = s.neighbours()[0];
      } else if (k == "unknown-id") {
        s.neighbours()[1].id(sc.robotCount() + 3);
      } else {
        spdlog::error("unknown kind '{}'", k);
        return 2;
      }
      sensing_w.write(s);
      sent.insert(k);
    }
    // The world and the monitor get theirs too: a NaN command, a command for an unknown robot,
    // a pose with an unknown group.
    msg::VelocityCommand cmd;
    cmd.robot_id(id);
    cmd.step(0);
    cmd.vx(std::numeric_limits<double>::quiet_NaN());
    cmd_w.write(cmd);
    cmd.robot_id(sc.robotCount() + 7);
    cmd.vx(0.0);
    cmd_w.write(cmd);
    msg::SwarmState swarm;
    swarm.step(0);
    swarm.robots().resize(sc.robotCount());
    const auto group_of = sc.groupOfRobots();
    for (std::uint32_t j = 0; j < sc.robotCount(); ++j) swarm.robots()[j].group(group_of[j]);
    swarm.robots()[id].group(bad_group);
    swarm_w.write(swarm);
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  spdlog::info("injected {} round(s) of {} malformed Sensing samples for robot {}, plus bad commands and swarm states",
               rounds, sent.size(), id);

  // Wait for the agent's report of all of them.
  msg::AgentStatus a, last;
  bool have = false;
  fdds::SampleInfo si;
  auto complete = [&](const msg::AgentStatus& st) {
    const auto need = static_cast<std::uint64_t>(rounds);
    return (!sent.count("nan") || st.rejected_nan() >= need) &&
           (!sent.count("group") || st.rejected_unknown_group() >= need) &&
           (!sent.count("oversize") || st.rejected_oversize() >= need) &&
           (!sent.count("duplicate") || st.rejected_duplicate() >= need) &&
           (!sent.count("unknown-id") || st.rejected_unknown_id() >= need);
  };
  const auto report_deadline = Clock::now() + std::chrono::duration<double>(c.timeout_s);
  while (Clock::now() < report_deadline && !grf::app::stopRequested()) {
    const auto seen = n.generation();
    while (status_r.take(a, si)) {
      if (si.valid_data && a.id() == id) {
        last = a;
        have = true;
      }
    }
    if (have && complete(last)) {
      std::printf("%s\n", json(last).c_str());
      std::fflush(stdout);
      return 0;
    }
    n.wait(seen, std::chrono::milliseconds(100));
  }
  if (have) std::printf("%s\n", json(last).c_str());
  spdlog::error("agent {} did not report every injected sample as rejected", id);
  return 1;
}

std::string json(const msg::VelocityCommand& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "{\"robot_id\": %u, \"step\": %llu, \"vx\": %.17g, \"vy\": %.17g}", c.robot_id(),
                static_cast<unsigned long long>(c.step()), c.vx(), c.vy());
  return buf;
}

// Prints every sample of `topic` as a JSON line until --timeout-s or a stop signal, and with
// `until_world_gone` until the world is gone too.
template <class PubSubType, class Format>
int printSamples(const Common& c, const char* topic, dds::TopicKind kind, bool until_world_gone, Format format,
                 const char* header = nullptr, const std::string& partition = {}) {
  Session session;
  if (!session.join(c)) return 2;
  const grf::Scenario& sc = session.scenario;
  dds::QosSettings qs;
  qs.robots = sc.robotCount();
  qs.realtime = sc.run.mode == grf::RunMode::RealTime;
  qs.command_deadline_s = sc.run.command_deadline_s;
  dds::Notifier n;
  // The nodes keep the newest sample of a per-step topic (keep-last 1); a recorder keeps what it
  // hears until it has printed it, so a moment without the CPU (a loaded test machine: a
  // real-time step is 20 ms) loses nothing that arrived.
  fdds::DataReaderQos rq = dds::readerQos(kind, qs);
  constexpr std::int32_t kRecorderDepth = 1000;
  rq.history().depth = kRecorderDepth;
  rq.resource_limits().max_samples_per_instance = kRecorderDepth;
  rq.resource_limits().max_samples = rq.resource_limits().max_instances * kRecorderDepth;
  dds::Reader<PubSubType> reader(*session.participant, topic, rq, &n, {}, partition);
  typename PubSubType::type sample;
  fdds::SampleInfo si;
  const auto deadline = Clock::now() + std::chrono::duration<double>(c.timeout_s);
  if (header) std::printf("%s\n", header);
  while (Clock::now() < deadline && !grf::app::stopRequested() && !(until_world_gone && session.worldGone())) {
    const auto seen = n.generation();
    while (reader.take(sample, si)) {
      if (si.valid_data) std::printf("%s\n", format(sample).c_str());
    }
    std::fflush(stdout);
    n.wait(seen, std::chrono::milliseconds(100));
  }
  return 0;
}

// A participant of the domain that does not join the run (it needs no grf/world): what an
// outsider on the network would make. run.transport and run.domain come from --set.
std::unique_ptr<dds::Participant> outsider(const Common& c, std::int32_t participant_id) {
  const grf::Scenario boot = grf::parseScenario("", "--set", c.overrides);
  const std::int32_t id =
      participant_id >= 0 ? participant_id : dds::participantIdFor(dds::Role::Tool, 0, boot.run.domain);
  return std::make_unique<dds::Participant>(
      dds::ParticipantOptions{boot.run.transport, boot.run.domain, "grf-probe", id, dds::Role::Tool});
}

// Reads grf/pose (every robot partition), grf/swarm and grf/world, and with `cmd_robot` >= 0
// writes a command every 5 ms in that robot's agent partition (for robot `claim`, or for that
// robot when claim < 0; steps counting up from 0), until a stop signal or --timeout-s. Says on
// stdout "matched" once its pose or swarm reader has matched a writer, "cmd matched" once its
// command writer has matched a reader, "unauthorized" once a participant failed
// authentication, and at the end one JSON line of what it received and sent.
int eavesdrop(const Common& c, std::int32_t participant_id, std::int64_t cmd_robot, std::int64_t claim) {
  auto p = outsider(c, participant_id);
  dds::QosSettings qs;
  qs.robots = 256;
  dds::Notifier n;
  // A reader this identity may not have (DDS-Security) is left out, and said so on stderr.
  auto reader = [&]<class PubSubType>(PubSubType*, const char* topic, dds::TopicKind kind, const char* partition) {
    std::unique_ptr<dds::Reader<PubSubType>> r;
    try {
      r = std::make_unique<dds::Reader<PubSubType>>(*p, topic, dds::readerQos(kind, qs), &n, std::function<void()>{},
                                                    partition);
    } catch (const dds::DdsError& e) {
      spdlog::warn("{}", e.what());
    }
    return r;
  };
  auto pose_r = reader(static_cast<msg::RobotStatePubSubType*>(nullptr), dds::topics::kPose, dds::TopicKind::Pose,
                       "grf.robots.*");
  auto swarm_r =
      reader(static_cast<msg::SwarmStatePubSubType*>(nullptr), dds::topics::kSwarm, dds::TopicKind::Swarm, "");
  auto world_r =
      reader(static_cast<msg::WorldInfoPubSubType*>(nullptr), dds::topics::kWorld, dds::TopicKind::World, "");
  std::unique_ptr<dds::Writer<msg::VelocityCommandPubSubType>> cmd_w;
  if (cmd_robot >= 0) {
    cmd_w = std::make_unique<dds::Writer<msg::VelocityCommandPubSubType>>(
        *p, dds::topics::kCmd, dds::writerQos(dds::TopicKind::Cmd, qs), &n,
        dds::topics::agentPartition(static_cast<std::uint32_t>(cmd_robot)));
  }
  std::printf("listening\n");
  std::fflush(stdout);
  std::uint64_t poses = 0, swarms = 0, worlds = 0, written = 0;
  bool said_matched = false, said_cmd_matched = false, said_unauthorized = false;
  msg::RobotState pose;
  msg::SwarmState swarm;
  msg::WorldInfo world;
  msg::VelocityCommand cmd;
  fdds::SampleInfo si;
  const auto deadline = Clock::now() + std::chrono::duration<double>(c.timeout_s);
  while (Clock::now() < deadline && !grf::app::stopRequested()) {
    while (pose_r && pose_r->take(pose, si)) poses += si.valid_data ? 1 : 0;
    while (swarm_r && swarm_r->take(swarm, si)) swarms += si.valid_data ? 1 : 0;
    while (world_r && world_r->take(world, si)) worlds += si.valid_data ? 1 : 0;
    if (!said_matched && ((pose_r && pose_r->everMatched() > 0) || (swarm_r && swarm_r->everMatched() > 0))) {
      std::printf("matched\n");
      std::fflush(stdout);
      said_matched = true;
    }
    if (cmd_w && !said_cmd_matched && cmd_w->counters().ever_matched.load() > 0) {
      std::printf("cmd matched\n");
      std::fflush(stdout);
      said_cmd_matched = true;
    }
    if (!said_unauthorized && dds::authenticationCounts().unauthorized > 0) {
      std::printf("unauthorized\n");
      std::fflush(stdout);
      said_unauthorized = true;
    }
    if (cmd_w) {
      cmd.robot_id(static_cast<std::uint32_t>(claim >= 0 ? claim : cmd_robot));
      cmd.step(written);
      cmd.vx(0.2);
      cmd.vy(-0.2);
      written += cmd_w->write(cmd) ? 1 : 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const dds::AuthenticationCounts auth = dds::authenticationCounts();
  std::printf(
      "{\"pose_samples\": %llu, \"swarm_samples\": %llu, \"world_samples\": %llu, \"writers_matched_ever\": %d, "
      "\"cmd_readers_matched_ever\": %d, \"commands_written\": %llu, \"authorized\": %llu, \"unauthorized\": %llu}\n",
      static_cast<unsigned long long>(poses), static_cast<unsigned long long>(swarms),
      static_cast<unsigned long long>(worlds),
      (pose_r ? pose_r->everMatched() : 0) + (swarm_r ? swarm_r->everMatched() : 0) +
          (world_r ? world_r->everMatched() : 0),
      cmd_w ? cmd_w->counters().ever_matched.load() : 0, static_cast<unsigned long long>(written),
      static_cast<unsigned long long>(auth.authorized), static_cast<unsigned long long>(auth.unauthorized));
  std::fflush(stdout);
  return 0;
}

template <class PubSubType>
int tryWriter(dds::Participant& p, const std::string& topic, const std::string& partition) {
  // Fast DDS reports a refusal from its logging thread too, on stdout, in pieces: the verdict
  // waits until that thread has written everything (else it could land inside one of its lines,
  // as it did in security.access, twice in a row on 2026-12-25).
  try {
    dds::Writer<PubSubType> w(p, topic.c_str(), dds::writerQos(dds::TopicKind::World, {}), nullptr, partition);
  } catch (const dds::DdsError& e) {
    eprosima::fastdds::dds::Log::Flush();
    std::printf("refused: %s\n", e.what());
    return 1;
  }
  eprosima::fastdds::dds::Log::Flush();
  std::printf("created\n");
  return 0;
}

// Creates a writer on `topic` in `partition` and says whether DDS (its access control, in a
// secure run) let it: exit 0 "created", exit 1 "refused: ...".
int tryWrite(const Common& c, const std::string& topic, const std::string& partition) {
  auto p = outsider(c, -1);
  if (topic == dds::topics::kPose || topic == dds::topics::kState)
    return tryWriter<msg::RobotStatePubSubType>(*p, topic, partition);
  if (topic == dds::topics::kWorld) return tryWriter<msg::WorldInfoPubSubType>(*p, topic, partition);
  if (topic == dds::topics::kCmd) return tryWriter<msg::VelocityCommandPubSubType>(*p, topic, partition);
  if (topic == dds::topics::kSensing) return tryWriter<msg::SensingPubSubType>(*p, topic, partition);
  if (topic == dds::topics::kSwarm) return tryWriter<msg::SwarmStatePubSubType>(*p, topic, partition);
  if (topic == dds::topics::kMetrics) return tryWriter<msg::SwarmMetricsPubSubType>(*p, topic, partition);
  if (topic == dds::topics::kStatus) return tryWriter<msg::AgentStatusPubSubType>(*p, topic, partition);
  if (topic == dds::topics::kControl) return tryWriter<msg::OperatorCommandPubSubType>(*p, topic, partition);
  spdlog::error("--topic {}: not a grf topic", topic);
  return 2;
}

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-probe";
  CLI::App app{"grf-probe: malformed-sample injector and status reader for the fault tests"};
  app.set_version_flag("--version", grf::versionLine(kProgram));
  Common c;
  app.add_option("--set", c.overrides, "Scenario key override (run.domain, run.transport)");
  app.add_option("--timeout-s", c.timeout_s, "How long to wait for the run and for the reports");
  app.require_subcommand(1);
  auto* inj = app.add_subcommand("inject", "Publish malformed samples for one robot and check they are counted");
  std::uint32_t id = 0;
  std::string kinds = "nan,group,oversize,duplicate,unknown-id";
  int rounds = 1;
  grf::cli::addCount(*inj, "--id", id, "Robot whose agent receives the malformed Sensing samples")->required();
  inj->add_option("--kinds", kinds, "Comma-separated: nan,group,oversize,duplicate,unknown-id");
  grf::cli::addCount(*inj, "--rounds", rounds, "How many samples of each kind", 1);
  auto* st = app.add_subcommand("status", "Print AgentStatus samples as JSON lines");
  auto* mt = app.add_subcommand("metrics", "Print grf/metrics as CSV lines step,clusters (header first)");
  auto* cm = app.add_subcommand("commands", "Print VelocityCommand samples as JSON lines (not over star)");
  auto* ev =
      app.add_subcommand("eavesdrop",
                         "Without joining the run: read grf/pose, grf/swarm and grf/world (and with --cmd R write "
                         "robot R's commands) until stopped; print what was received as JSON");
  std::int32_t participant_id = -1;
  std::int64_t cmd_robot = -1;
  ev->add_option("--participant-id", participant_id, "RTPS participant id (default: the tool's, 2)");
  std::int64_t claim = -1;
  ev->add_option("--cmd", cmd_robot, "Also write commands in this robot's agent partition");
  ev->add_option("--claim", claim, "The robot id those commands carry (default: --cmd's)");
  auto* tw = app.add_subcommand("try-write", "Try to create a writer (exit 0 created, 1 refused)");
  std::string topic, partition;
  tw->add_option("--topic", topic, "grf topic")->required();
  tw->add_option("--partition", partition, "DDS partition (default: the default one)");
  std::string log_level;
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;
  try {
    if (*inj) {
      std::vector<std::string> list;
      std::stringstream ss(kinds);
      for (std::string k; std::getline(ss, k, ',');) list.push_back(k);
      return grf::app::exitCode(inject(c, id, list, rounds));
    }
    if (*ev) return grf::app::exitCode(eavesdrop(c, participant_id, cmd_robot, claim));
    if (*tw) return grf::app::exitCode(tryWrite(c, topic, partition));
    if (*st)
      return grf::app::exitCode(printSamples<msg::AgentStatusPubSubType>(
          c, grf::dds::topics::kStatus, grf::dds::TopicKind::Status, true,
          [](const msg::AgentStatus& a) { return json(a); }, nullptr, grf::dds::topics::kAnyRobotPartition));
    if (*mt) {
      return grf::app::exitCode(printSamples<msg::SwarmMetricsPubSubType>(
          c, grf::dds::topics::kMetrics, grf::dds::TopicKind::Metrics, true,
          [](const msg::SwarmMetrics& m) { return std::to_string(m.step()) + "," + std::to_string(m.clusters()); },
          "step,clusters"));
    }
    // What agents command once their world is gone is the point: on past the world's end. The
    // run must let agents meet a tool (multicast discovery: run.transport=udp or shm), not star.
    if (*cm)
      return grf::app::exitCode(printSamples<msg::VelocityCommandPubSubType>(
          c, grf::dds::topics::kCmd, grf::dds::TopicKind::Cmd, false,
          [](const msg::VelocityCommand& v) { return json(v); }, nullptr, grf::dds::topics::kAnyRobotPartition));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
