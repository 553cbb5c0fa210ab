// grf-twist-probe: listens to the command topic of every robot of a scenario (rt/<ns>/cmd_vel,
// geometry_msgs Twist, the QoS a ROS 2 driver subscribes with) and prints each Twist as one JSON
// line on stdout, flushed: {"t": <unix seconds>, "id": <robot>, "vx": .., "vy": .., "wz": ..}.
// Until SIGINT or SIGTERM. For the onboard tests (tests/onboard): what the agents send their robots.
// With --bad-poses ID it also publishes malformed poses on robot ID's pose topic (from a writer of
// its own, once that topic's reader is matched): 5 with a NaN position, 5 with a zero quaternion,
// which the robot's agent must drop and count.
//
//   grf-twist-probe SCENARIO [--set key=value]... [--bad-poses ID]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "Ros2TypesPubSubTypes.h"
#include "grf/app/app.hpp"
#include "grf/app/signals.hpp"
#include "grf/cli_counts.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/ros2.hpp"
#include "grf/install_paths.hpp"
#include "grf/ros_names.hpp"
#include "grf/scenario.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace gm = geometry_msgs::msg::dds_;
namespace dds = grf::dds;

struct Probe {
  std::unique_ptr<dds::Participant> participant;
  std::vector<std::unique_ptr<dds::Reader<gm::Twist_PubSubType>>> readers;
  std::mutex mu;  // the callbacks of the readers, one line at a time
  std::uint64_t rejected = 0;
  bool open = true;  // false once the readers are being deleted

  void take(std::uint32_t id) {
    std::lock_guard<std::mutex> lock(mu);
    if (!open || !readers[id]) return;  // still being made: its samples wait for the next callback
    fdds::SampleInfo info;
    gm::Twist_ in;
    while (readers[id]->take(in, info)) {
      if (!info.valid_data) continue;
      grf::BaseCommand c;
      if (dds::ros2::fromMsg(in, c) != dds::Reject::None) {
        ++rejected;
        continue;
      }
      std::printf("{\"t\": %.6f, \"id\": %u, \"vx\": %.17g, \"vy\": %.17g, \"wz\": %.17g}\n",
                  static_cast<double>(dds::nowNs()) * 1e-9, id, c.vx, c.vy, c.wz);
      std::fflush(stdout);
    }
  }
};

void injectBadPoses(dds::Participant& p, const std::string& topic) {
  dds::Writer<gm::PoseStamped_PubSubType> w(p, topic.c_str(), dds::ros2::writerQos(dds::ros2::Profile::Default));
  const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (w.matched() < 1 && std::chrono::steady_clock::now() < limit && !grf::app::stopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (w.matched() < 1) {
    spdlog::warn("{}: no reader within 20 s: no bad pose sent", topic);
    return;
  }
  gm::PoseStamped_ m;
  m.header().stamp().sec(static_cast<std::int32_t>(dds::nowNs() / 1000000000));
  m.pose().orientation().w(1.0);
  int sent = 0;
  for (int k = 0; k < 5; ++k) {
    m.pose().position().x(std::nan(""));
    m.pose().orientation().w(1.0);
    sent += w.write(m) ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    m.pose().position().x(0.0);
    m.pose().orientation().w(0.0);  // |q| = 0: not a rotation
    sent += w.write(m) ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  spdlog::info("{}: {} malformed poses sent", topic, sent);
}

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-twist-probe";
  CLI::App app{"grf-twist-probe: prints every Twist sent to the robots of a scenario as JSON lines"};
  app.set_version_flag("--version", grf::versionLine(kProgram));
  std::string scenario_path;
  std::vector<std::string> overrides;
  int bad_poses = -1;
  app.add_option("--bad-poses", bad_poses, "Also publish malformed poses on this robot's pose topic")
      ->check(CLI::NonNegativeNumber);
  app.add_option("scenario", scenario_path, "Scenario YAML file (robots.* keys)")->required()->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "Override one scenario key: --set run.domain=7");
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram)) return *rc;
  const grf::Scenario s = grf::loadScenario(scenario_path, overrides);
  Probe probe;
  probe.participant = std::make_unique<dds::Participant>(
      dds::ParticipantOptions{s.run.transport, s.run.domain, "grf-twist-probe", -1, dds::Role::Tool, 0});
  probe.readers.resize(s.robotCount());
  for (std::uint32_t id = 0; id < s.robotCount(); ++id) {
    const std::string topic = grf::ros::cmdTopic(s.robots, id);
    auto reader = std::make_unique<dds::Reader<gm::Twist_PubSubType>>(*probe.participant, topic.c_str(),
                                                                      dds::ros2::readerQos(dds::ros2::Profile::Default),
                                                                      nullptr, [&probe, id] { probe.take(id); });
    std::lock_guard<std::mutex> lock(probe.mu);
    probe.readers[id] = std::move(reader);
  }
  spdlog::info("listening to the Twists of {} robots ({} ...), domain {}", s.robotCount(),
               grf::ros::cmdTopic(s.robots, 0), s.run.domain);
  if (bad_poses >= 0) {
    if (static_cast<std::uint32_t>(bad_poses) >= s.robotCount() ||
        s.robots.pose_type != grf::PoseMessage::PoseStamped) {
      spdlog::error("--bad-poses {}: not a robot of the scenario, or its poses are not PoseStamped", bad_poses);
      return 2;
    }
    injectBadPoses(*probe.participant, grf::ros::poseTopic(s.robots, static_cast<std::uint32_t>(bad_poses)));
  }
  dds::Notifier idle;
  while (!grf::app::stopRequested()) idle.wait(idle.generation(), std::chrono::milliseconds(100));
  {
    std::lock_guard<std::mutex> lock(probe.mu);
    probe.open = false;
    spdlog::info("{} malformed Twists dropped", probe.rejected);
  }
  for (auto& r : probe.readers) r.reset();  // the readers before the participant (callbacks take mu: not held)
  probe.participant.reset();
  return grf::app::exitCode();
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
