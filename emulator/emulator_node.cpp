#include "emulator_node.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

#include "Ros2TypesPubSubTypes.h"
#include "grf/app/signals.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/ros2.hpp"
#include "grf/emulator/mocap.hpp"
#include "grf/emulator/robot_body.hpp"
#include "grf/random.hpp"
#include "grf/ros_names.hpp"
#include "grf/world.hpp"

namespace grf::emulator {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace gm = geometry_msgs::msg::dds_;
using Clock = std::chrono::steady_clock;

// One emulated robot: its base, its mocap and its two topics.
struct Robot {
  std::uint32_t id;
  RobotBody body;
  Mocap mocap;
  std::unique_ptr<dds::Reader<gm::Twist_PubSubType>> cmd_r;
  std::unique_ptr<dds::Writer<gm::PoseStamped_PubSubType>> pose_w;
  std::unique_ptr<dds::Writer<nav_msgs::msg::dds_::Odometry_PubSubType>> odom_w;
};

class EmulatorNode {
 public:
  EmulatorNode(const Scenario& scenario, const EmulatorOptions& options)
      : scenario_(scenario), options_(options), params_(scenario.robots) {
    participant_ = std::make_unique<dds::Participant>(
        dds::ParticipantOptions{scenario.run.transport, scenario.run.domain, "grf-robot-emu", -1, dds::Role::Tool, 0});
    const SwarmState start = initialState(scenario);
    std::vector<std::uint32_t> ids = options.ids;
    if (ids.empty()) {
      for (std::uint32_t i = 0; i < scenario.robotCount(); ++i) ids.push_back(i);
    }
    robots_.reserve(ids.size());
    for (std::uint32_t id : ids) {
      if (id >= scenario.robotCount()) {
        throw std::runtime_error("robot " + std::to_string(id) + " is not a robot of scenario '" + scenario.name +
                                 "' (ids 0.." + std::to_string(scenario.robotCount() - 1) + ")");
      }
      // A heading of its own for each robot, from the run's seed.
      RandomStream rng(scenario.seed, id, 0, Purpose::Emulator, 1);
      const double heading = rng.uniform(-3.141592653589793, 3.141592653589793);
      Robot r{id,
              RobotBody(params_, baseForControlledPoint(params_, start.robots[id].position, heading)),
              Mocap(scenario.emulator, scenario.seed, id),
              nullptr,
              nullptr,
              nullptr};
      const std::string cmd = ros::cmdTopic(params_, id), pose = ros::poseTopic(params_, id);
      r.cmd_r = std::make_unique<dds::Reader<gm::Twist_PubSubType>>(*participant_, cmd.c_str(),
                                                                    dds::ros2::readerQos(dds::ros2::Profile::Default));
      if (params_.pose_type == PoseMessage::PoseStamped) {
        r.pose_w = std::make_unique<dds::Writer<gm::PoseStamped_PubSubType>>(
            *participant_, pose.c_str(), dds::ros2::writerQos(dds::ros2::Profile::Default));
      } else {
        r.odom_w = std::make_unique<dds::Writer<nav_msgs::msg::dds_::Odometry_PubSubType>>(
            *participant_, pose.c_str(), dds::ros2::writerQos(dds::ros2::Profile::Default));
      }
      robots_.push_back(std::move(r));
    }
    if (!options.trajectory.empty()) {
      trajectory_.open(options.trajectory);
      if (!trajectory_) throw std::runtime_error("cannot write the trajectory file " + options.trajectory);
      trajectory_ << "t_s,id,x,y,heading,point_x,point_y,vx,wz\n";
    }
    spdlog::info("emulating {} robot(s) of '{}' ({}, pose on {} at {} Hz, commands on {}), transport {}, domain {}",
                 robots_.size(), scenario.name,
                 params_.drive == DriveKind::DiffDrive ? "differential drive" : "holonomic",
                 ros::poseTopic(params_, robots_.front().id), scenario.emulator.pose_rate_hz,
                 ros::cmdTopic(params_, robots_.front().id), scenario.run.transport, scenario.run.domain);
  }

  ~EmulatorNode() {
    robots_.clear();  // endpoints before the participant
    participant_.reset();
  }

  EmulatorReport run() {
    const auto t0 = Clock::now();
    const auto wall0 = dds::nowNs();
    const double tick = 1.0 / scenario_.emulator.integration_hz;
    const double capture_period = 1.0 / scenario_.emulator.pose_rate_hz;
    double last = 0.0, next_capture = 0.0, next_row = 0.0;
    auto next_tick = t0;
    while (!app::stopRequested()) {
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      if (options_.duration_s > 0.0 && t >= options_.duration_s) break;
      for (Robot& r : robots_) {
        takeCommands(r);
        r.body.advance(t - last);
      }
      last = t;
      if (t >= next_capture) {
        for (Robot& r : robots_) r.mocap.capture(t, r.body.pose());
        next_capture += capture_period;
        if (next_capture < t) next_capture = t + capture_period;  // far behind: no burst
      }
      for (Robot& r : robots_) {
        while (auto c = r.mocap.due(t)) publish(r, *c, wall0);
      }
      if (trajectory_.is_open() && t >= next_row) {
        writeRows(t);
        next_row += options_.trajectory_period_s;
      }
      ++report_.ticks;
      next_tick += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tick));
      if (next_tick < Clock::now()) next_tick = Clock::now();
      std::this_thread::sleep_until(next_tick);
    }
    if (trajectory_.is_open()) writeRows(std::chrono::duration<double>(Clock::now() - t0).count());
    for (const Robot& r : robots_) report_.dropped += r.mocap.dropped();
    spdlog::info("emulator: {} ticks, {} commands taken ({} rejected), {} poses published, {} captures dropped",
                 report_.ticks, report_.twists, report_.twists_rejected, report_.poses, report_.dropped);
    return report_;
  }

 private:
  void takeCommands(Robot& r) {
    fdds::SampleInfo info;
    while (r.cmd_r->take(twist_in_, info)) {
      if (!info.valid_data) continue;
      BaseCommand c;
      if (dds::ros2::fromMsg(twist_in_, c) != dds::Reject::None) {
        ++report_.twists_rejected;
        spdlog::debug("robot {}: non-finite Twist dropped", r.id);
        continue;
      }
      ++report_.twists;
      r.body.command(c);
      spdlog::trace("robot {}: twist ({:.6f}, {:.6f}, {:.6f}) -> base ({:.6f}, {:.6f})", r.id, c.vx, c.vy, c.wz,
                    r.body.current().vx, r.body.current().wz);
    }
  }

  void publish(Robot& r, const Capture& c, std::int64_t wall0) {
    dds::ros2::StampedPose p{c.pose, wall0 + static_cast<std::int64_t>(c.captured_at_s * 1e9)};
    bool ok = false;
    if (r.pose_w) {
      dds::ros2::toMsg(p, "world", pose_out_);
      ok = r.pose_w->write(pose_out_);
    } else {
      dds::ros2::toMsg(p, r.body.current(), "world", "base_link", odom_out_);
      ok = r.odom_w->write(odom_out_);
    }
    if (ok) ++report_.poses;
  }

  void writeRows(double t) {
    char line[256];
    for (const Robot& r : robots_) {
      const Pose2& p = r.body.pose();
      const Vec2 point = controlledPoint(params_, p);
      std::snprintf(line, sizeof line, "%.4f,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, r.id, p.position.x,
                    p.position.y, p.heading, point.x, point.y, r.body.current().vx, r.body.current().wz);
      trajectory_ << line;
    }
    trajectory_.flush();
  }

  Scenario scenario_;
  EmulatorOptions options_;
  RobotParams params_;
  std::unique_ptr<dds::Participant> participant_;
  std::vector<Robot> robots_;
  std::ofstream trajectory_;
  EmulatorReport report_;
  gm::Twist_ twist_in_;
  gm::PoseStamped_ pose_out_;
  nav_msgs::msg::dds_::Odometry_ odom_out_;
};

}  // namespace

EmulatorReport runEmulator(const Scenario& scenario, const EmulatorOptions& options) {
  EmulatorNode node(scenario, options);
  return node.run();
}

}  // namespace grf::emulator
