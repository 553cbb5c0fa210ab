// grf-agent --onboard: an agent on its robot's companion computer, with no world (the rules are
// grf/agent/onboard.hpp's, the neighbourhood PeerNeighbourhood's). Its DDS:
//   in:  the robot's own pose on its ROS 2 topic (PoseStamped or Odometry, SensorData QoS), the
//        peers' grf/state through a content-filter box around it (as in peer mode);
//   out: its own grf/state for each step, the Twist on the robot driver's command topic (Default
//        QoS), grf/status.
// It never looks for a world: none is needed, and one that exists changes nothing here.
//
// Threads: the main thread ticks on the wall clock (the own state of the tick's step, the status,
// the filter box, the pose's timeout). The readers' callbacks take their samples in the DDS
// threads that received them, and a step's command is computed and sent where the last peer state
// it waited for arrived, or by the main loop when the wait ran out. Every decision is made under
// mu_. grf/state is written with mu_ released: our own reader receives our sample inside the write
// (intra-process delivery) and its callback takes mu_, while a DDS thread delivering a peer's state
// holds that reader's lock and waits for mu_.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "GrfTypesPubSubTypes.h"
#include "Ros2TypesPubSubTypes.h"
#include "agent_node.hpp"
#include "grf/agent/lifecycle.hpp"
#include "grf/agent/onboard.hpp"
#include "grf/agent/peer_neighbourhood.hpp"
#include "grf/app/signals.hpp"
#include "grf/controller.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/ros2.hpp"
#include "grf/dds/topics.hpp"
#include "grf/dds/validate.hpp"
#include "grf/drive.hpp"
#include "grf/ros_names.hpp"
#include "grf/world.hpp"

namespace grf::agent {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = grf_msgs;
namespace gm = geometry_msgs::msg::dds_;
namespace nm = nav_msgs::msg::dds_;
namespace ros2 = dds::ros2;
using Clock = std::chrono::steady_clock;
using dds::Reject;

const char* poseTypeName(PoseMessage m) { return m == PoseMessage::Odometry ? "Odometry" : "PoseStamped"; }

std::string driveLabel(const RobotParams& r) {
  if (r.drive == DriveKind::DiffDrive) return fmt::format("differential drive, look-ahead {} m", r.lookahead);
  return r.command_frame == CommandFrame::World ? "holonomic, world frame" : "holonomic, body frame";
}

class OnboardNode {
 public:
  explicit OnboardNode(const AgentOptions& o) : o_(o), id_(o.id) {}

  int run() {
    if (!setup()) return 2;
    createEndpoints();
    loop();
    return finish();
  }

 private:
  // ---- setup ------------------------------------------------------------------------------------

  bool setup() {
    if (o_.scenario_file.empty()) {
      spdlog::error(
          "--onboard needs --scenario FILE: with no world to publish it, the scenario comes from a file (the same "
          "one on every robot)");
      return false;
    }
    if (o_.source && *o_.source != NeighbourSource::Peer) {
      spdlog::error("--onboard takes neighbours from the peers' grf/state: --source {} needs a world",
                    neighbourSourceName(*o_.source));
      return false;
    }
    scenario_ = loadScenario(o_.scenario_file, o_.overrides);  // a ScenarioError names the file, key and line
    if (id_ >= scenario_.robotCount()) {
      spdlog::error("--id {} is not a robot of scenario '{}' ({} robots: ids 0..{})", id_, scenario_.name,
                    scenario_.robotCount(), scenario_.robotCount() - 1);
      return false;
    }
    if (transport::isStar(scenario_.run.transport)) {
      spdlog::error(
          "--onboard needs agents to reach each other, and run.transport '{}' lets them discover only a world and "
          "a monitor: run with --set run.transport=udp (or discovery)",
          scenario_.run.transport);
      return false;
    }
    if (controllerSendsMessages(scenario_)) {
      // The peers' grf/state carries no controller messages.
      spdlog::error("--onboard takes neighbours from the peers' grf/state, and controller {} needs their messages",
                    controllerName(scenario_.controller));
      return false;
    }
    shape_ = dds::SwarmShape::of(scenario_);
    group_ = shape_.group_of[id_];
    const RobotParams& robot = scenario_.robots;
    pilot_ = std::make_unique<OnboardPilot>(OnboardSettings{robot, id_, group_, scenario_.arena_half_width,
                                                            stopDistance(robot, scenario_.metrics.robot_radius)});
    steps_ = std::make_unique<WallSteps>(scenario_.run.rate_hz);
    lifecycle_ = Lifecycle(robot.pose_timeout_s);
    controller_ = makeController(scenario_);
    // The first guess of the box, until the first pose: the scenario's initial position.
    peers_ = std::make_unique<PeerNeighbourhood>(
        scenario_.model, scenario_.worldObstacles(),
        PeerSettings{id_, group_, scenario_.robotCount(), o_.box_margin, o_.peer_wait_s, true, scenario_.run.rate_hz},
        initialState(scenario_).robots[id_].position);
    pose_topic_ = ros::poseTopic(robot, id_);
    cmd_topic_ = ros::cmdTopic(robot, id_);
    pose_guard_ = dds::InputGuard(pose_topic_);
    participant_ = std::make_unique<dds::Participant>(dds::ParticipantOptions{
        scenario_.run.transport, scenario_.run.domain, dds::participantName(dds::Role::Agent, id_),
        dds::participantIdFor(dds::Role::Agent, id_, scenario_.run.domain), dds::Role::Agent, id_});
    return true;
  }

  void createEndpoints() {
    auto& p = *participant_;
    auto qs = dds::QosSettings::of(scenario_);
    qs.status_lease_s = o_.status_lease_s;
    qs.state_reliable = o_.state_reliable;
    // What this agent writes goes in its robot's partition (topics::agentPartition).
    const std::string own = dds::topics::agentPartition(id_);
    status_w_ = std::make_unique<dds::Writer<msg::AgentStatusPubSubType>>(
        p, dds::topics::kStatus, dds::writerQos(dds::TopicKind::Status, qs), &notifier_, own);
    state_w_ = std::make_unique<dds::Writer<msg::RobotStatePubSubType>>(
        p, dds::topics::kState, dds::writerQos(dds::TopicKind::State, qs), &notifier_, own);
    const std::string me = std::to_string(id_);
    state_cft_ = p.filteredTopic(p.topic<msg::RobotStatePubSubType>(dds::topics::kState), "grf/state/near" + me,
                                 kBoxFilterExpression, boxFilterParameters(peers_->box()));
    state_r_ = std::make_unique<dds::Reader<msg::RobotStatePubSubType>>(
        p, state_cft_, dds::readerQos(dds::TopicKind::State, qs), &notifier_, [this] { onPeerStates(); },
        dds::topics::kAnyRobotPartition);
    const auto pose_qos = ros2::readerQos(ros2::Profile::SensorData);
    if (scenario_.robots.pose_type == PoseMessage::Odometry) {
      odom_r_ = std::make_unique<dds::Reader<nm::Odometry_PubSubType>>(p, pose_topic_.c_str(), pose_qos, &notifier_,
                                                                       [this] { onPoses(); });
    } else {
      pose_r_ = std::make_unique<dds::Reader<gm::PoseStamped_PubSubType>>(p, pose_topic_.c_str(), pose_qos, &notifier_,
                                                                          [this] { onPoses(); });
    }
    twist_w_ = std::make_unique<dds::Writer<gm::Twist_PubSubType>>(p, cmd_topic_.c_str(),
                                                                   ros2::writerQos(ros2::Profile::Default), &notifier_);
    spdlog::info(
        "onboard robot {} (group {}) of '{}': pose from {} ({}), commands to {} ({}), neighbours from the peers' {}; "
        "step = floor(unix time x {} Hz); transport {}, domain {}",
        id_, group_, scenario_.name, pose_topic_, poseTypeName(scenario_.robots.pose_type), cmd_topic_,
        driveLabel(scenario_.robots), dds::topics::kState, scenario_.run.rate_hz, scenario_.run.transport,
        scenario_.run.domain);
  }

  // ---- inputs (DDS threads) ---------------------------------------------------------------------

  void onPoses() {
    std::lock_guard<std::mutex> lock(mu_);
    if (!ready_.load()) return;  // checked under the lock: finish() clears it before deleting the readers
    if (pose_r_) takePoses(*pose_r_, pose_in_);
    if (odom_r_) takePoses(*odom_r_, odom_in_);
  }

  template <class R, class M>
  void takePoses(R& reader, M& in) {
    fdds::SampleInfo info;
    while (reader.take(in, info)) {
      if (!info.valid_data) continue;
      const auto now = Clock::now();
      ros2::StampedPose sp;
      Reject r = ros2::fromMsg(in, sp);
      if (r == Reject::None &&
          pilot_->onPose(sp.pose, sp.stamp_ns, now, info.publication_handle != pose_writer_) == PoseVerdict::NotNewer) {
        r = Reject::StaleStep;
      }
      if (!pose_guard_.check(r, [&] { return "stamp " + std::to_string(sp.stamp_ns) + " ns"; })) continue;
      pose_writer_ = info.publication_handle;
      lifecycle_.noteInput(now);
      if (pilot_->counters().poses == 1) {
        spdlog::info("first pose of robot {}: ({:.3f}, {:.3f}), heading {:.3f} rad", id_, sp.pose.position.x,
                     sp.pose.position.y, sp.pose.heading);
      }
    }
  }

  void onPeerStates() {
    std::lock_guard<std::mutex> lock(mu_);
    if (!ready_.load()) return;
    fdds::SampleInfo info;
    const std::uint64_t now_step = steps_->stepAt(dds::nowNs());
    while (state_r_->take(state_in_, info)) {
      if (!info.valid_data) continue;
      if (state_in_.id() == id_) continue;  // our own state, through our own box
      Reject r = dds::checkWriter(dds::checkRobotState(state_in_, shape_), info.publication_handle, state_in_.id());
      if (r == Reject::None) checkClock(state_in_.id(), state_in_.step(), now_step);
      if (r == Reject::None && !peers_->onPeer(state_in_.id(), state_in_.step(), dds::fromMsg(state_in_))) {
        r = Reject::StaleStep;
      }
      state_guard_.check(
          r, [&] { return "robot " + std::to_string(state_in_.id()) + " step " + std::to_string(state_in_.step()); });
    }
    answerStep(Clock::now());
  }

  // Steps are the wall clock's: a peer whose states are of steps far from ours has a clock out of
  // sync with ours (or we with it). Its states then count for less than kPeerStaleSteps steps, or
  // not at all: the two robots no longer see each other. Said at most every 5 s, and counted.
  void checkClock(std::uint32_t peer, std::uint64_t step, std::uint64_t now_step) {
    const std::uint64_t off = step > now_step ? step - now_step : now_step - step;
    if (off <= PeerNeighbourhood::kPeerStaleSteps) return;
    ++clock_skews_;
    const auto now = Clock::now();
    if (now < next_skew_log_) return;
    spdlog::warn(
        "robot {}'s state is of step {}, this host's clock is at step {} ({:.2f} s apart): a clock is out of sync "
        "(chrony), and the two robots may not see each other; {} such states so far",
        peer, step, now_step, static_cast<double>(off) / scenario_.run.rate_hz, clock_skews_);
    next_skew_log_ = now + std::chrono::seconds(5);
  }

  // ---- the step (mu_ held) ----------------------------------------------------------------------

  // The tick of `step`: what this robot shows its peers (in state_out_: true when there is one to
  // write), and a zero Twist when it has no fresh pose.
  bool tick(std::uint64_t step, Clock::time_point now) {
    ++ticks_;
    if (last_tick_ && step > *last_tick_ + 1) missed_ticks_ += step - *last_tick_ - 1;
    last_tick_ = step;
    if (!pilot_->seen()) {
      sendTwist(pilot_->stop(StopReason::NoPose));
      if (now >= next_no_pose_log_) {
        spdlog::warn("no pose of robot {} yet on {} ({}): commanding zero", id_, pose_topic_,
                     poseTypeName(scenario_.robots.pose_type));
        next_no_pose_log_ = now + std::chrono::seconds(5);
      }
      return false;
    }
    if (!pilot_->fresh(now)) {
      // Stopped where it was last seen: its peers keep avoiding it there.
      sendTwist(pilot_->stop(StopReason::StalePose));
      dds::toMsg(pilot_->own(), step, dds::nowNs(), state_out_);
      return true;
    }
    const RobotState own = pilot_->own();
    if (peers_->onOwnPose(own, step, now)) box_pending_ = true;  // applied by the main loop (applyBox)
    dds::toMsg(own, step, dds::nowNs(), state_out_);
    return true;
  }

  // The pending step's command, once its peers are in or its wait ran out.
  void answerStep(Clock::time_point now) {
    const std::optional<std::uint64_t> t = peers_->due(now);
    if (!t) return;
    peers_->build(*t, nb_);
    const auto t0 = Clock::now();
    const Vec2 u = controller_->nextVelocity(nb_);
    const auto t1 = Clock::now();
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    sampler_total_us_ += us;
    sampler_max_us_ = std::max(sampler_max_us_, us);
    ++sampler_calls_;
    last_step_ = *t;
    sendTwist(pilot_->command(u, nb_, t1));
  }

  void sendTwist(const OnboardPilot::Command& c) {
    noteStop(c.stop);
    ros2::toMsg(c.base, twist_out_);
    if (twist_w_->write(twist_out_)) {
      ++twists_sent_;
    } else {
      spdlog::warn("{}: write failed", cmd_topic_);
    }
  }

  // The arena and proximity stops, logged when they begin and end (the pose's own are in checkPose).
  void noteStop(StopReason why) {
    const bool guard = why == StopReason::Arena || why == StopReason::Proximity;
    if (guard && why != guard_stop_) {
      const Vec2 at = pilot_->own().position;
      spdlog::warn("robot {} at ({:.3f}, {:.3f}): zero Twist, {} (stop distance {:.3f} m)", id_, at.x, at.y,
                   stopReasonName(why), stopDistance(scenario_.robots, scenario_.metrics.robot_radius));
    } else if (!guard && why == StopReason::None && guard_stop_ != StopReason::None) {
      spdlog::info("robot {}: no longer {}: commanding again", id_, stopReasonName(guard_stop_));
    }
    if (guard || why == StopReason::None) guard_stop_ = guard ? why : StopReason::None;
  }

  void checkPose(Clock::time_point now) {
    switch (pilot_->check(now)) {
      case OnboardPilot::PoseChange::BecameStale:
        spdlog::warn(
            "pose of robot {} on {} is {:.2f} s old (robots.pose_timeout_s {}): zero Twist until a fresh one comes "
            "({} pose timeouts so far)",
            id_, pose_topic_, pilot_->poseAge(now), scenario_.robots.pose_timeout_s, pilot_->counters().pose_timeouts);
        sendTwist(pilot_->stop(StopReason::StalePose));
        break;
      case OnboardPilot::PoseChange::Recovered: spdlog::info("pose of robot {} fresh again: commanding", id_); break;
      case OnboardPilot::PoseChange::None: break;
    }
    if (lifecycle_.state() == AgentState::Starting && endpointsMatched()) lifecycle_.endpointsMatched();
    lifecycle_.check(now);
  }

  // The robot's driver is there: its pose writer and its command reader.
  bool endpointsMatched() const {
    const int poses = pose_r_ ? pose_r_->matched() : odom_r_->matched();
    return poses >= 1 && twist_w_->matched() >= 1;
  }

  // ---- the loop ---------------------------------------------------------------------------------

  void loop() {
    const auto status_period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.status_period_s));
    auto next_status = Clock::now();
    bool clock_back_logged = false;
    ready_.store(true);
    while (!app::stopRequested()) {
      const auto seen = notifier_.generation();
      bool write_state = false;
      Clock::duration wait{};
      {
        std::lock_guard<std::mutex> lock(mu_);
        const auto now = Clock::now();
        const std::uint64_t step = steps_->stepAt(dds::nowNs());
        if (!last_tick_ || step > *last_tick_) {
          write_state = tick(step, now);
        } else if (step < *last_tick_ && !clock_back_logged) {
          spdlog::warn("the wall clock went back to step {} (last tick {}): waiting for it to pass", step, *last_tick_);
          clock_back_logged = true;
        }
        checkPose(now);
        answerStep(now);
        if (now >= next_status || lifecycle_.changed()) {
          publishStatus();
          next_status = now + status_period;
        }
        wait = untilNextDuty(now, next_status);
      }
      if (write_state) {
        if (state_w_->write(state_out_)) {
          ++states_published_;
        } else {
          spdlog::warn("{}: write of step {} failed", dds::topics::kState, state_out_.step());
        }
      }
      applyBox();
      notifier_.wait(seen, wait);
    }
  }

  // Until the next tick, status sample, pose timeout, or (a step pending) 1 ms; 100 ms at most,
  // so that a stop request is seen. With mu_ held.
  Clock::duration untilNextDuty(Clock::time_point now, Clock::time_point next_status) const {
    const std::int64_t to_tick = steps_->startOf(*last_tick_ + 1) - dds::nowNs();
    Clock::duration wait = std::min<Clock::duration>(std::chrono::milliseconds(100), next_status - now);
    wait = std::min<Clock::duration>(wait, std::chrono::nanoseconds(std::max<std::int64_t>(0, to_tick)));
    if (const auto stale_at = pilot_->staleAt(); stale_at && pilot_->fresh(now)) {
      wait = std::min<Clock::duration>(wait, *stale_at - now + std::chrono::milliseconds(1));
    }
    if (peers_->pending()) wait = std::min<Clock::duration>(wait, std::chrono::milliseconds(1));
    return std::max<Clock::duration>(wait, Clock::duration::zero());
  }

  // Sets the filter's new box: not from a callback and not with mu_ held (see AgentNode::applyBox).
  void applyBox() {
    std::vector<std::string> parameters;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!box_pending_) return;
      box_pending_ = false;
      parameters = boxFilterParameters(peers_->box());
      ++box_updates_;
    }
    if (state_cft_->set_expression_parameters(parameters) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      spdlog::warn("{}: cannot update the content filter's box", dds::topics::kState);
    }
  }

  // ---- status and the end -----------------------------------------------------------------------

  dds::RejectCounters inputCounters() const {
    dds::RejectCounters c = pose_guard_.counters();
    c += state_guard_.counters();
    return c;
  }

  void publishStatus() {
    const dds::RejectCounters c = inputCounters();
    const PeerCounters pc = peers_->counters();
    status_out_.id(id_);
    status_out_.group(group_);
    status_out_.state(dds::toMsg(lifecycle_.state()));
    status_out_.last_step(last_step_.value_or(0));
    status_out_.sampler_mean_us(sampler_calls_ ? sampler_total_us_ / static_cast<double>(sampler_calls_) : 0.0);
    status_out_.sampler_max_us(sampler_max_us_);
    status_out_.samples_received(c.received);
    status_out_.samples_rejected(c.rejected);
    status_out_.rejected_nan(c.non_finite + c.invalid);
    status_out_.rejected_unknown_group(c.unknown_group);
    status_out_.rejected_oversize(c.oversize);
    status_out_.rejected_stale_step(c.stale_step);
    status_out_.rejected_duplicate(c.duplicate);
    status_out_.rejected_unknown_id(c.unknown_id);
    status_out_.commands_published(twists_sent_);
    status_out_.states_published(states_published_);
    status_out_.peer_received(pc.received);
    status_out_.peer_outside_box(pc.outside_box);
    status_out_.peer_in_range(pc.in_range);
    status_out_.source(dds::toMsg(NeighbourSource::Peer));
    status_w_->write(status_out_);
    lifecycle_.markReported();
  }

  int finish() {
    // Inputs first: ready_ cleared under the lock, so no callback is inside a take when the
    // readers go; the readers are deleted without the lock, which their callbacks take.
    {
      std::lock_guard<std::mutex> lock(mu_);
      ready_.store(false);
    }
    pose_r_.reset();
    odom_r_.reset();
    state_r_.reset();
    {
      std::lock_guard<std::mutex> lock(mu_);
      sendTwist(pilot_->stop(StopReason::Leaving));  // the robot stands when its agent leaves
      lifecycle_.stopping();
      publishStatus();
    }
    if (!twist_w_->waitForAcknowledgments(2.0) && twist_w_->matched() > 0) {
      spdlog::warn("{}: the driver did not acknowledge the final zero Twist within 2 s", cmd_topic_);
    }
    status_w_->waitForAcknowledgments(0.2);
    const OnboardCounters& oc = pilot_->counters();
    const dds::RejectCounters c = inputCounters();
    const PeerCounters pc = peers_->counters();
    // One summary line, in a fixed "key value" format tests and tools can read.
    spdlog::info(
        "summary: id {} mode onboard ticks {} missed_ticks {} last_step {} commands {} stops {} arena_stops {} "
        "proximity_stops {} pose_timeouts {} poses {} poses_not_newer {} twists {} sampler_mean_us {:.1f} "
        "sampler_max_us {:.1f} received {} rejected {} non_finite {} invalid {} unknown_id {} unknown_group {} "
        "stale_step {} states_published {} peer_received {} peer_outside_box {} peer_in_range {} box_updates {} "
        "clock_skews {}",
        id_, ticks_, missed_ticks_, last_step_ ? std::to_string(*last_step_) : std::string("none"), oc.commands,
        oc.stops, oc.arena_stops, oc.proximity_stops, oc.pose_timeouts, oc.poses, oc.poses_not_newer, twists_sent_,
        sampler_calls_ ? sampler_total_us_ / static_cast<double>(sampler_calls_) : 0.0, sampler_max_us_, c.received,
        c.rejected, c.non_finite, c.invalid, c.unknown_id, c.unknown_group, c.stale_step, states_published_,
        pc.received, pc.outside_box, pc.in_range, box_updates_, clock_skews_);
    state_w_.reset();
    twist_w_.reset();
    status_w_.reset();
    participant_.reset();
    return 0;
  }

  AgentOptions o_;
  std::uint32_t id_;
  Scenario scenario_;
  dds::SwarmShape shape_;
  std::uint32_t group_ = 0;
  std::string pose_topic_, cmd_topic_;
  std::unique_ptr<VelocityController> controller_;
  std::unique_ptr<OnboardPilot> pilot_;
  std::unique_ptr<WallSteps> steps_;
  std::unique_ptr<PeerNeighbourhood> peers_;
  Lifecycle lifecycle_{1.0};  // replaced once the scenario is known

  dds::Notifier notifier_;
  std::mutex mu_;                   // everything below, between the main loop and the input callbacks
  std::atomic<bool> ready_{false};  // the input callbacks may run
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Writer<msg::AgentStatusPubSubType>> status_w_;
  std::unique_ptr<dds::Writer<msg::RobotStatePubSubType>> state_w_;
  std::unique_ptr<dds::Reader<msg::RobotStatePubSubType>> state_r_;
  fdds::ContentFilteredTopic* state_cft_ = nullptr;
  std::unique_ptr<dds::Reader<gm::PoseStamped_PubSubType>> pose_r_;
  std::unique_ptr<dds::Reader<nm::Odometry_PubSubType>> odom_r_;
  std::unique_ptr<dds::Writer<gm::Twist_PubSubType>> twist_w_;
  fdds::InstanceHandle_t pose_writer_;  // of the last pose accepted

  std::optional<std::uint64_t> last_tick_;  // the step of the last tick
  std::optional<std::uint64_t> last_step_;  // the last step answered
  bool box_pending_ = false;
  StopReason guard_stop_ = StopReason::None;  // an arena or proximity stop in progress
  Clock::time_point next_no_pose_log_ = Clock::now() + std::chrono::seconds(2);

  // Counters.
  dds::InputGuard pose_guard_{"pose"};  // named after the pose topic in setup()
  dds::InputGuard state_guard_{std::string(dds::topics::kState)};
  std::uint64_t ticks_ = 0, missed_ticks_ = 0, twists_sent_ = 0, states_published_ = 0, box_updates_ = 0;
  std::uint64_t clock_skews_ = 0;  // peer states of steps far from ours (checkClock)
  Clock::time_point next_skew_log_{};
  double sampler_total_us_ = 0.0, sampler_max_us_ = 0.0;
  std::uint64_t sampler_calls_ = 0;

  // Reused buffers.
  Neighbourhood nb_;
  gm::PoseStamped_ pose_in_;
  nm::Odometry_ odom_in_;
  gm::Twist_ twist_out_;
  msg::RobotState state_in_, state_out_;
  msg::AgentStatus status_out_;
};

}  // namespace

int runOnboard(const AgentOptions& options) {
  OnboardNode node(options);
  return node.run();
}

}  // namespace grf::agent
