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
  dds::Writer<msg::VelocityCommandPubSubType> cmd_w(p, dds::topics::kCmd, dds::writerQos(dds::TopicKind::Cmd, qs), &n);
  dds::Writer<msg::SwarmStatePubSubType> swarm_w(p, dds::topics::kSwarm, dds::writerQos(dds::TopicKind::Swarm, qs), &n);
  dds::Reader<msg::AgentStatusPubSubType> status_r(p, dds::topics::kStatus, dds::readerQos(dds::TopicKind::Status, qs),
                                                   &n);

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
                 const char* header = nullptr) {
  Session session;
  if (!session.join(c)) return 2;
  const grf::Scenario& sc = session.scenario;
  dds::QosSettings qs;
  qs.robots = sc.robotCount();
  qs.realtime = sc.run.mode == grf::RunMode::RealTime;
  qs.command_deadline_s = sc.run.command_deadline_s;
  dds::Notifier n;
  dds::Reader<PubSubType> reader(*session.participant, topic, dds::readerQos(kind, qs), &n);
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
    if (*st)
      return grf::app::exitCode(
          printSamples<msg::AgentStatusPubSubType>(c, grf::dds::topics::kStatus, grf::dds::TopicKind::Status, true,
                                                   [](const msg::AgentStatus& a) { return json(a); }));
    if (*mt) {
      return grf::app::exitCode(printSamples<msg::SwarmMetricsPubSubType>(
          c, grf::dds::topics::kMetrics, grf::dds::TopicKind::Metrics, true,
          [](const msg::SwarmMetrics& m) { return std::to_string(m.step()) + "," + std::to_string(m.clusters()); },
          "step,clusters"));
    }
    // What agents command once their world is gone is the point: on past the world's end. The
    // run must let agents meet a tool (multicast discovery: run.transport=udp or shm), not star.
    if (*cm)
      return grf::app::exitCode(
          printSamples<msg::VelocityCommandPubSubType>(c, grf::dds::topics::kCmd, grf::dds::TopicKind::Cmd, false,
                                                       [](const msg::VelocityCommand& v) { return json(v); }));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
