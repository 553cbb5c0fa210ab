#include "world_node.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "GrfTypesPubSubTypes.h"
#include "grf/app/signals.hpp"
#include "grf/checkpoint.hpp"
#include "grf/controller.hpp"
#include "grf/copy_policy.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/hubs.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/robot_writer.hpp"
#include "grf/dds/topics.hpp"
#include "grf/dds/validate.hpp"
#include "grf/drive.hpp"
#include "grf/resend_timer.hpp"
#include "grf/ros_names.hpp"
#include "grf/sensing.hpp"
#include "grf/world.hpp"
#include "grf/world/bridge_safety.hpp"
#include "grf/world/operator_control.hpp"
#include "grf/world/pose_tracker.hpp"
#include "grf/world/roster.hpp"
#include "grf/world/step_resends.hpp"
#include "robot_link.hpp"

namespace grf::world {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = grf_msgs;
using Clock = std::chrono::steady_clock;
using dds::Reject;

// The resend timer of a swarm of this size. Its floor and its start grow with the robots: a step's
// answers come one agent at a time, and with hundreds of agents on a few cores silences of a few
// milliseconds are the scheduler, not loss. Without that, 150 agents on 2 cores began resending
// every 2 ms, never had a step without a resend to learn from (Karn), and the copies kept the
// machine too busy to have one: 3.6 steps/s instead of 35 (measured).
ResendTimerSettings resendSettings(const Scenario& s) {
  ResendTimerSettings r;
  const double n = static_cast<double>(s.robotCount());
  r.min_timeout_s = std::max(r.min_timeout_s, 20e-6 * n);
  r.initial_s = std::max(r.initial_s, 100e-6 * n);
  // The cap follows the liveness timeout, not a fixed 100 ms: with 300 agents on 2 cores a
  // step's round trip was 0.7 s, a 100 ms cap resent to hundreds of robots ten times a step,
  // and the copies kept the machine saturated (373 190 resent samples in 300 steps, measured).
  r.max_timeout_s = std::max(r.max_timeout_s, 0.5 * s.run.command_timeout_s);
  r.on_silence = s.run.source == NeighbourSource::Sensing;
  return r;
}

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Clock::duration toDuration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

class WorldNode {
 public:
  WorldNode(const Scenario& scenario, const WorldOptions& options)
      : scenario_(scenario),
        options_(options),
        shape_(dds::SwarmShape::of(scenario)),
        n_(scenario.robotCount()),
        lockstep_(scenario.run.mode == RunMode::LockStep),
        bridge_(scenario.run.mode == RunMode::Bridge),
        sensing_source_(scenario.run.source == NeighbourSource::Sensing),
        monitor_sync_(options.monitor && lockstep_),
        state_(initialState(scenario)),
        // The controllers that need every robot get every robot, as in grf-sim.
        sensing_model_(scenario.model, scenario.noise, scenario.worldObstacles(), scenario.seed,
                       needsGlobalView(scenario)),
        roster_(RosterSettings{n_, lockstep_, scenario.run.command_timeout_s, scenario.run.command_deadline_s}),
        commands_(n_),
        resends_(resendSettings(scenario)),
        cmd_guard_(std::string(dds::topics::kCmd)),
        status_guard_(std::string(dds::topics::kStatus)),
        metrics_guard_(std::string(dds::topics::kMetrics)),
        pose_guard_("robot poses"),
        poses_(scenario.robotCount(), scenario.robots.pose_timeout_s),
        safety_(SafetySettings{scenario.robotCount(), scenario.arena_half_width,
                               stopDistance(scenario.robots, scenario.metrics.robot_radius)}) {
    run_id_ = options.run_id.empty()
                  ? scenario.name + "-" + std::to_string(scenario.seed) + "-" + std::to_string(::getpid())
                  : options.run_id;
    control_ = std::make_unique<OperatorControl>(n_, run_id_, scenario.run.mode);
    if (controllerSendsMessages(scenario)) {
      // Gossip: each agent's message comes with its command and goes to its neighbours with
      // their next grf/sensing, as grf-sim hands it over.
      messages_.resize(n_);
      pending_messages_.resize(n_);
      sensing_model_.setMessages(&messages_);
    }
    auto qs = dds::QosSettings::of(scenario);
    qs.status_lease_s = options.status_lease_s;
    hubs_ = std::make_unique<dds::ParticipantHubs>(
        dds::ParticipantOptions{scenario.run.transport, scenario.run.domain, dds::participantName(dds::Role::World), -1,
                                dds::Role::World},
        n_);
    auto& p = hubs_->main();
    world_w_ = std::make_unique<dds::HubWriter<msg::WorldInfoPubSubType>>(
        *hubs_, dds::topics::kWorld, dds::writerQos(dds::TopicKind::World, qs), &notifier_);
    // The monitor reads the whole swarm in one sample; agents in peer mode read their own pose.
    swarm_w_ = std::make_unique<dds::Writer<msg::SwarmStatePubSubType>>(
        p, dds::topics::kSwarm, dds::writerQos(dds::TopicKind::Swarm, qs), &notifier_);
    if (!sensing_source_) {
      pose_w_ = std::make_unique<dds::RobotWriter<msg::RobotStatePubSubType>>(
          *hubs_, dds::topics::kPose, dds::writerQos(dds::TopicKind::Pose, qs), n_, &notifier_);
    }
    if (sensing_source_) {
      sensing_w_ = std::make_unique<dds::RobotWriter<msg::SensingPubSubType>>(
          *hubs_, dds::topics::kSensing, dds::writerQos(dds::TopicKind::Sensing, qs), n_, &notifier_);
    }
    cmd_r_ = std::make_unique<dds::HubReader<msg::VelocityCommandPubSubType>>(
        *hubs_, dds::topics::kCmd, dds::readerQos(dds::TopicKind::Cmd, qs), &notifier_,
        [this](std::size_t hub) { onInput([&] { takeCommands(hub); }); }, dds::topics::kAnyRobotPartition);
    status_r_ = std::make_unique<dds::HubReader<msg::AgentStatusPubSubType>>(
        *hubs_, dds::topics::kStatus, dds::readerQos(dds::TopicKind::Status, qs), &notifier_,
        std::function<void(std::size_t)>{}, dds::topics::kAnyRobotPartition);
    control_r_ = std::make_unique<dds::Reader<msg::OperatorCommandPubSubType>>(
        p, dds::topics::kControl, dds::readerQos(dds::TopicKind::Control, qs), &notifier_);
    if (options.monitor) {
      metrics_r_ = std::make_unique<dds::Reader<msg::SwarmMetricsPubSubType>>(
          p, dds::topics::kMetrics, dds::readerQos(dds::TopicKind::Metrics, qs), &notifier_,
          [this] { onInput([&] { takeMetrics(); }); });
    }
    if (options.monitor && !lockstep_) spdlog::info("--monitor only synchronises lock-step runs; ignored in real time");
    if (bridge_) {
      robot_link_ = std::make_unique<RobotLink>(p, scenario.robots, n_);
      sensed_rx_ns_.assign(n_, 0);
      spdlog::info("bridge: robot poses from {} ({}), commands to {} ({}), stop distance {} m",
                   ros::poseTopic(scenario.robots, 0),
                   scenario.robots.pose_type == PoseMessage::PoseStamped ? "PoseStamped" : "Odometry",
                   ros::cmdTopic(scenario.robots, 0),
                   scenario.robots.drive == DriveKind::DiffDrive ? "differential drive" : "holonomic",
                   stopDistance(scenario.robots, scenario.metrics.robot_radius));
    }
  }

  ~WorldNode() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      ready_.store(false);
    }
    if (robot_link_) stopRobots();  // again, for a run that ended early (interrupted, failed)
    // The end of the run, as agents and the monitor see it: the grf/world writer goes away
    // first (their readers unmatch at once), then everything else with the participant.
    // The poses are best-effort (acknowledged at once): give the monitor time to take the last
    // ones before it sees the world leave (in lock-step with --monitor it already has).
    if (!monitor_sync_) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    // The run is over: said on grf/world (reliable), so that agents and the monitor end too,
    // and tell this from a world that was killed (whose liveliness just lapses). A run that
    // ends at once (a setup error in an agent's first grf/status) may end before that agent's
    // grf/world reader has matched this writer, and an agent that never hears a world waits
    // for one: give every participant whose grf/status writer is matched up to 2 s to have
    // its grf/world reader matched too.
    if (world_w_ && status_r_) {
      const auto deadline = Clock::now() + std::chrono::seconds(2);
      const auto unmatched = [&] {
        for (const auto& p : status_r_->writerParticipants())
          if (!world_w_->readerMatchedIn(p)) return true;
        return false;
      };
      while (unmatched() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    try {
      auto info = worldInfo();
      info->ended(true);
      world_w_->write(*info);
      world_w_->waitForAcknowledgments(1.0);
    } catch (const std::exception& e) {
      spdlog::warn("cannot publish the end of the run on grf/world: {}", e.what());
    }
    world_w_.reset();
    control_r_.reset();
    robot_link_.reset();
    metrics_r_.reset();
    status_r_.reset();
    cmd_r_.reset();
    sensing_w_.reset();
    pose_w_.reset();
    swarm_w_.reset();
    hubs_.reset();
  }

  WorldReport run() {
    const auto t0 = Clock::now();
    resumeFromCheckpoint();
    ready_.store(true);
    publishWorldInfo();
    if (!waitForAgents()) {
      report_.interrupted = true;
      return finish(t0);
    }
    const auto run_start = Clock::now();
    if (lockstep_) {
      runLockStep();
    } else {
      runRealTime();
    }
    report_.wall_s = secondsSince(run_start);
    return finish(t0);
  }

 private:
  WorldReport finish(Clock::time_point) {
    report_.steps = state_.step;
    const RosterCounters& rc = roster_.counters();
    report_.stopped_robot_steps = rc.stopped_robot_steps;
    report_.timeouts = rc.timeouts;
    report_.deadline_stops = rc.deadline_stops;
    report_.rejoins = rc.rejoins;
    report_.duplicate_agents = rc.duplicate_agents;
    const ResendTimer& resend_timer = resends_.timer();
    report_.interrupted = report_.interrupted || app::stopRequested();
    report_.operator_applied = control_->counters().applied;
    report_.operator_refused = control_->counters().refused;
    if (control_->paused()) resumedAfterPause();  // the pause lasted until the end
    spdlog::info("run {}: {} steps ({}), {} robots, {:.2f} s, {:.1f} steps/s{}", run_id_, report_.steps,
                 runModeLabel(scenario_.run.mode), n_, report_.wall_s,
                 report_.wall_s > 0 ? static_cast<double>(report_.steps) / report_.wall_s : 0.0,
                 report_.interrupted ? " [interrupted]" : "");
    spdlog::info(
        "stopped robot-steps {}, timeouts {}, deadline stops {}, rejoins {}, monitor timeouts {}, "
        "re-sent samples {} in {} rounds; resend after {:.2f} ms of silence or {:.2f} ms (smoothed step round trip "
        "{:.2f} ms)",
        report_.stopped_robot_steps, report_.timeouts, report_.deadline_stops, report_.rejoins,
        report_.monitor_timeouts, report_.resent_samples, report_.resend_rounds, 1e3 * resend_timer.silenceTimeout(),
        1e3 * resend_timer.roundTripTimeout(), 1e3 * resend_timer.smoothedRoundTrip());
    if (lockstep_ && sensing_source_) {
      spdlog::info("copies of each input and answer at the end: {} (one-way loss learnt {:.1f} %)",
                   copy_policy_.copies(), 100.0 * copy_policy_.loss());
    }
    if (report_.duplicate_agents > 0) {
      spdlog::error("{} robot(s) were commanded by two agents at once", report_.duplicate_agents);
    }
    spdlog::info("commands: {}; status: {}{}", cmd_guard_.counters().summary(), status_guard_.counters().summary(),
                 metrics_r_ ? "; metrics: " + metrics_guard_.counters().summary() : std::string());
    if (bridge_) finishBridge();
    if (!options_.report.empty()) {
      std::ofstream out(options_.report);
      out << reportJson(report_) << "\n";
      if (!out) spdlog::error("cannot write the report {}", options_.report);
    }
    return report_;
  }

  void finishBridge() {
    BridgeReport b;
    b.poses_accepted = poses_.counters().accepted;
    b.poses_out_of_order = poses_.counters().out_of_order;
    b.pose_clock_resets = poses_.counters().clock_resets;
    b.poses_rejected = pose_guard_.counters().rejected;
    b.commands_sent = twists_sent_;
    const SafetyCounters& c = safety_.counters();
    b.stale_pose_stops = c.stale_pose_stops;
    b.silent_agent_stops = c.silent_agent_stops;
    b.arena_stops = c.arena_stops;
    b.proximity_stops = c.proximity_stops;
    b.stopped_robot_ticks = c.stopped_robot_ticks;
    b.pose_to_command = summarise(latencies_s_);
    report_.bridge = b;
    spdlog::info(
        "bridge: poses accepted {}, rejected {}, out of order {}, clock resets {}; commands sent {}; safety stops: "
        "stale pose {}, "
        "silent agent {}, outside the arena {}, too close {} ({} robot-ticks stopped); pose to command {:.1f} ms mean, "
        "{:.1f} ms p95, {:.1f} ms max ({} commands)",
        b.poses_accepted, b.poses_rejected, b.poses_out_of_order, b.pose_clock_resets, b.commands_sent,
        b.stale_pose_stops, b.silent_agent_stops, b.arena_stops, b.proximity_stops, b.stopped_robot_ticks,
        1e3 * b.pose_to_command.mean_s, 1e3 * b.pose_to_command.p95_s, 1e3 * b.pose_to_command.max_s,
        b.pose_to_command.count);
  }

  static LatencyStats summarise(std::vector<double> v) {
    LatencyStats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.count = v.size();
    double sum = 0.0;
    for (double x : v) sum += x;
    s.mean_s = sum / static_cast<double>(v.size());
    s.p50_s = v[v.size() / 2];
    s.p95_s = v[std::min(v.size() - 1, v.size() * 95 / 100)];
    s.max_s = v.back();
    return s;
  }

  // A checkpoint of this run (a restarted world): the run goes on from its step.
  void resumeFromCheckpoint() {
    if (options_.checkpoint.empty()) return;
    const auto c = readCheckpoint(options_.checkpoint);
    if (!c) return;
    if (c->run_id != run_id_) {
      spdlog::info("checkpoint {} is of run {}, not {}: starting at step 0 (and replacing it)", options_.checkpoint,
                   c->run_id, run_id_);
      return;
    }
    if (c->state.robots.size() != n_) {
      throw std::runtime_error("checkpoint " + options_.checkpoint + " of run " + run_id_ + " has " +
                               std::to_string(c->state.robots.size()) + " robots, the scenario " + std::to_string(n_));
    }
    for (std::uint32_t i = 0; i < n_; ++i) {
      if (c->state.robots[i].group != state_.robots[i].group) {
        throw std::runtime_error("checkpoint " + options_.checkpoint + ": robot " + std::to_string(i) +
                                 " is in another group than in the scenario");
      }
    }
    state_ = c->state;
    // The messages to relay at this step (pso-orca's): each of the controller's size.
    if (!c->messages.empty()) {
      if (pending_messages_.empty()) {
        throw std::runtime_error("checkpoint " + options_.checkpoint + " holds controller messages, and controller " +
                                 controllerName(scenario_.controller) + " sends none");
      }
      for (std::uint32_t i = 0; i < n_; ++i) {
        if (!c->messages[i].empty() && c->messages[i].size() != maxControllerMessage(scenario_)) {
          throw std::runtime_error("checkpoint " + options_.checkpoint + ": robot " + std::to_string(i) +
                                   "'s message has " + std::to_string(c->messages[i].size()) + " doubles, not " +
                                   std::to_string(maxControllerMessage(scenario_)));
        }
      }
      pending_messages_ = c->messages;
    }
    report_.resumed_at = state_.step;
    spdlog::info("resuming run {} at step {} from checkpoint {}", run_id_, state_.step, options_.checkpoint);
  }

  void saveCheckpoint() {
    if (options_.checkpoint.empty()) return;
    writeCheckpoint(options_.checkpoint, Checkpoint{run_id_, state_, pending_messages_});
    if (options_.crash_after_checkpoint != 0 && state_.step == options_.crash_after_checkpoint) {
      std::fprintf(stderr, "grf-world: --crash-after-checkpoint: dying after the checkpoint of step %llu\n",
                   static_cast<unsigned long long>(state_.step));
      ::_exit(9);
    }
  }

  // grf/world now: the run, and the operator's actions in force.
  std::unique_ptr<msg::WorldInfo> worldInfo() const {
    auto info = dds::makeWorldInfo(published_, run_id_);
    info->paused(control_->paused());
    info->paused_step(control_->paused() ? state_.step : 0);
    const std::vector<std::uint32_t> halted = control_->haltedRobots();
    info->halted().assign(halted.begin(), halted.end());
    return info;
  }

  void publishWorldInfo() {
    published_ = scenario_;
    published_.source.clear();
    auto info = worldInfo();
    if (!world_w_->write(*info)) throw dds::DdsError("cannot publish grf/world");
    spdlog::info("run {}: {} robots in {} groups, {} steps, {}, neighbours from {}, transport {}, domain {}", run_id_,
                 n_, scenario_.groupCount(), scenario_.steps, runModeLabel(scenario_.run.mode),
                 neighbourSourceName(scenario_.run.source), scenario_.run.transport, scenario_.run.domain);
  }

  // ---- inputs ------------------------------------------------------------------------------------

  // Commands and metrics are taken in the DDS thread that receives them; the main thread is
  // woken only when the step it waits for is complete (one wake-up per step, not per robot).
  // Each callback takes from its own reader only: the hub participants receive in threads of
  // their own, each holding its reader's lock in the callback (see HubReader).
  template <class Take>
  void onInput(Take take) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!ready_.load()) return;  // checked under the lock: the destructor clears it so before deleting readers
    take();
    if (waiting_step_ && stepDone(*waiting_step_)) notifier_.notify();
  }

  void takeCommands(std::size_t hub) {
    fdds::SampleInfo info;
    while (cmd_r_->take(hub, cmd_in_, info)) {
      if (!info.valid_data) continue;
      handleCommand(cmd_in_, info.publication_handle);
    }
  }

  // Called with mu_ held. Never takes from the readers with callbacks (commands, metrics):
  // Fast DDS runs a callback holding its reader's lock and the callback then takes mu_, so
  // taking such a reader with mu_ held would deadlock. They are only taken in their callbacks
  // (which start before any command or metrics sample can exist: nothing answers before the
  // world publishes).
  void pollInputs() {
    if (bridge_) takePoses();
    takeControl();
    fdds::SampleInfo info;
    while (status_r_->take(status_in_, info)) {
      if (!info.valid_data) {
        auto it = status_instances_.find(info.instance_handle);
        if (it != status_instances_.end()) roster_.onAgentGone(it->second, "its liveliness lapsed or it left");
        continue;
      }
      const Reject r = dds::checkWriter(dds::checkStatus(status_in_, shape_), info.publication_handle, status_in_.id());
      if (!status_guard_.check(r, [&] { return "agent " + std::to_string(status_in_.id()); })) continue;
      checkAgentSource(status_in_);
      status_instances_[info.instance_handle] = status_in_.id();
      roster_.onStatus(status_in_.id(), dds::fromMsg(status_in_.state()), Clock::now());
    }
  }

  // Operator requests (grf/control), with mu_ held: applied, logged, and what holds then said on
  // grf/world. A pause's length is noted (real time shifts the command deadlines by it).
  void takeControl() {
    fdds::SampleInfo info;
    while (control_r_->take(control_in_, info)) {
      if (!info.valid_data) continue;
      if (!control_guard_.check(dds::checkOperatorCommand(control_in_, shape_),
                                [&] { return "request " + std::to_string(control_in_.request()); })) {
        continue;
      }
      const bool was_paused = control_->paused();
      const OperatorVerdict v = control_->apply(dds::fromMsg(control_in_));
      if (v.refused) {
        spdlog::warn("step {}: operator: {}", state_.step, v.detail);
      } else {
        spdlog::info("step {}: operator: {}", state_.step, v.detail);
      }
      if (!was_paused && control_->paused()) paused_at_ = Clock::now();
      if (was_paused && !control_->paused()) resumedAfterPause();
    }
    // Lock-step: a pause asked for during a step takes hold after it (holdWhilePaused), and is
    // said then, with the step it holds at.
    const bool pause_pending = lockstep_ && control_->paused() && !holding_;
    if (control_->version() != published_control_ && !pause_pending) publishControl();
  }

  void publishControl() {
    published_control_ = control_->version();
    if (!world_w_->write(*worldInfo())) spdlog::warn("grf/world: cannot publish the operator's actions");
  }

  void resumedAfterPause() {
    const Clock::duration paused = Clock::now() - paused_at_;
    report_.paused_s += std::chrono::duration<double>(paused).count();
    if (!lockstep_) roster_.shiftCommandTimes(paused);
  }

  // Lock-step, before a step's inputs go out: while paused, nothing is sent (the agents wait for
  // their next input). Returns false when the run is to stop or end.
  bool holdWhilePaused(std::unique_lock<std::mutex>& lock) {
    if (control_->paused()) {
      holding_ = true;
      publishControl();  // paused at this step, now that it holds
    }
    struct Release {
      bool& h;
      ~Release() { h = false; }
    } release{holding_};
    while (control_->paused() && !control_->endRequested()) {
      if (app::stopRequested()) return false;
      const auto seen = notifier_.generation();
      pollInputs();
      if (!control_->paused()) break;
      lock.unlock();
      notifier_.wait(seen, std::chrono::milliseconds(100));
      lock.lock();
    }
    return !control_->endRequested() && !app::stopRequested();
  }

  void holdHalted() {
    control_->holdHalted(commands_);
    for (std::uint32_t i = 0; i < n_; ++i) report_.halted_robot_steps += control_->halted(i) ? 1 : 0;
  }

  // An agent that takes its neighbours from elsewhere than this world sends them (sensing or
  // peers' states) never gets an input: the run cannot work, so it ends now, naming the robot
  // (a setup error: grf-world exits 2, after saying on grf/world that the run is over).
  void checkAgentSource(const msg::AgentStatus& a) const {
    const NeighbourSource theirs = dds::fromMsg(a.source());
    if (theirs == scenario_.run.source) return;
    throw std::runtime_error(fmt::format(
        "robot {}'s agent takes neighbours from {}, this world from {}: every process of a run needs the same "
        "run.source (grf-launch --source sets it for all); ending the run",
        a.id(), neighbourSourceName(theirs), neighbourSourceName(scenario_.run.source)));
  }

  void takeMetrics() {
    fdds::SampleInfo info;
    if (metrics_r_) {
      while (metrics_r_->take(metrics_in_, info)) {
        if (!info.valid_data) continue;
        if (!metrics_guard_.check(dds::checkMetrics(metrics_in_, shape_),
                                  [&] { return "step " + std::to_string(metrics_in_.step()); })) {
          continue;
        }
        last_metrics_step_ = metrics_in_.step();
        monitor_heard_ = Clock::now();
        if (!monitor_sync_ && options_.monitor && lockstep_) {
          spdlog::info("the monitor answers again (metrics of step {}): waiting for it again", metrics_in_.step());
          monitor_sync_ = true;
        }
      }
    }
  }

  void handleCommand(const msg::VelocityCommand& c, const fdds::InstanceHandle_t& writer) {
    const Reject r = dds::checkWriter(dds::checkCommand(c, shape_), writer, c.robot_id());
    if (r != Reject::None) {
      cmd_guard_.check(r,
                       [&] { return "robot " + std::to_string(c.robot_id()) + " step " + std::to_string(c.step()); });
      return;
    }
    CommandSample sample{c.robot_id(), c.step(), c.transmission(), {c.vx(), c.vy()}, {}};
    if (writer.isDefined()) {
      const eprosima::fastrtps::rtps::octet* bytes = writer.value;
      std::copy(bytes, bytes + sample.writer.size(), sample.writer.begin());
    }
    const auto now = Clock::now();
    const CommandVerdict v = roster_.onCommand(sample, state_.step, now);
    if (v.kind != CommandVerdict::Kind::Accepted) {
      cmd_guard_.accept(Reject::StaleStep, v.detail);
      return;
    }
    cmd_guard_.accept(Reject::None);
    if (!pending_messages_.empty()) pending_messages_[c.robot_id()].assign(c.message().begin(), c.message().end());
    if (v.awaited) resends_.noteAnswer(now, v.first_transmission);
    if (bridge_) forwardNow(c.robot_id(), {c.vx(), c.vy()}, c.step());
  }

  // ---- start ------------------------------------------------------------------------------------

  bool everyoneThere(std::vector<std::uint32_t>* missing) const {
    bool all = roster_.allActive(missing);
    const int n = static_cast<int>(n_);
    if (cmd_r_->matched() < n) all = false;
    if (sensing_source_ && sensing_w_->matched() < n) all = false;
    if (!sensing_source_ && pose_w_->matched() < n) all = false;
    if (options_.monitor && (metrics_r_->matched() < 1 || swarm_w_->matched() < 1)) all = false;
    if (bridge_ && (!poses_.allSeen() || !robot_link_->unmatchedCommands().empty())) all = false;
    return all;
  }

  bool waitForAgents() {
    const auto start = Clock::now();
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(std::max(0.0, options_.wait_agents_s)));
    auto next_log = start + std::chrono::seconds(5);
    for (;;) {
      const auto seen = notifier_.generation();
      std::unique_lock<std::mutex> lock(mu_);
      pollInputs();
      if (everyoneThere(nullptr)) {
        report_.discovery_s = secondsSince(start);
        spdlog::info("all {} agents{} present after {:.3f} s", n_, options_.monitor ? " and the monitor" : "",
                     report_.discovery_s);
        break;
      }
      if (app::stopRequested()) return false;
      const auto now = Clock::now();
      if (now >= deadline || now >= next_log) {
        std::vector<std::uint32_t> missing;
        everyoneThere(&missing);
        std::string what = fmt::format(
            "{}/{} agents present{}{}; matched: cmd writers {}, {} readers {}{}", n_ - missing.size(), n_,
            missing.empty() ? "" : " (missing ", missing.empty() ? "" : idList(missing) + ")", cmd_r_->matched(),
            sensing_source_ ? "sensing" : "pose", sensing_source_ ? sensing_w_->matched() : pose_w_->matched(),
            options_.monitor ? fmt::format(", monitor {}", metrics_r_->matched() > 0 ? "yes" : "no") : "");
        if (bridge_) what += robotsMissing();
        if (now >= deadline && bridge_ && !poses_.allSeen()) {
          // Robots cannot join later without a pose to start from: a bridge needs them all.
          spdlog::error("no pose from every robot after {:.0f} s: {}", options_.wait_agents_s, what);
          throw std::runtime_error("bridge: robots missing after --wait-agents-s");
        }
        if (now >= deadline) {
          spdlog::warn("starting after {:.0f} s without everyone: {} (robots join when their agent appears)",
                       options_.wait_agents_s, what);
          report_.discovery_s = secondsSince(start);
          if (options_.monitor && metrics_r_->matched() < 1) monitor_sync_ = false;
          break;
        }
        spdlog::info("waiting: {}", what);
        next_log = now + std::chrono::seconds(5);
      }
      lock.unlock();
      notifier_.wait(seen, std::chrono::milliseconds(50));
    }
    const auto now = Clock::now();
    roster_.start(now);
    monitor_heard_ = now;
    return true;
  }

  // ---- outputs ----------------------------------------------------------------------------------

  void publishPoses() {
    const std::int64_t stamp = dds::nowNs();
    dds::toMsg(state_, stamp, nullptr, swarm_out_);
    sendCopies(swarm_out_, 0, inputCopies(), [&](const msg::SwarmState& s) {
      if (!swarm_w_->write(s)) spdlog::warn("grf/swarm: write of step {} failed", state_.step);
    });
    if (!pose_w_) return;
    dds::toMsgs(state_, stamp, pose_out_);
    for (const auto& s : pose_out_) {
      if (!pose_w_->write(s.id(), s)) spdlog::warn("grf/pose: write of robot {} step {} failed", s.id(), s.step());
    }
  }

  void publishSensing() {
    if (bridge_) {
      for (std::uint32_t i = 0; i < n_; ++i) sensed_rx_ns_[i] = pose_rx_ns_[i];
      sensed_step_ = state_.step;
    }
    if (!sensing_source_) return;
    // The messages that came with the commands of the step just integrated (a resend of this
    // step's sensing keeps them: they change only here).
    for (std::size_t i = 0; i < messages_.size(); ++i) messages_[i] = pending_messages_[i];
    sensing_model_.update(state_);
    const int copies = inputCopies();
    for (std::uint32_t i = 0; i < n_; ++i) {
      sensing_model_.sense(i, nb_);
      dds::toMsg(nb_, sensing_out_);  // throws when a bound of the IDL is exceeded
      sendCopies(sensing_out_, 0, copies, [&](const msg::Sensing& s) {
        if (!sensing_w_->write(i, s)) spdlog::warn("grf/sensing: write of robot {} step {} failed", i, nb_.step);
      });
    }
  }

  // The outcome of the previous step for CopyPolicy, once the current one is over (answers to
  // a first transmission that come after their step are late, not lost: on a loaded machine
  // that is common, and counting them lost made 300 agents on loopback send 2 copies of
  // everything): of the robots sent their input then, how many answered its first transmission.
  void learnCopies() {
    const auto [sent, answered] = roster_.firstAnswersOfPreviousStep();
    copy_policy_.addStep(sent, answered);
  }

  void integrateStep() {
    roster_.lockStepCommands(commands_);
    holdHalted();
    integrate(state_, commands_, scenario_);
  }

  // ---- lock-step --------------------------------------------------------------------------------

  // Waits for the commands of step t from every Active robot and, with --monitor, for the
  // metrics of step t. Returns false when interrupted.
  bool commandsDone() const { return roster_.commandsDone(); }
  bool metricsDone(std::uint64_t t) const { return !monitor_sync_ || (last_metrics_step_ && *last_metrics_step_ >= t); }
  bool stepDone(std::uint64_t t) const { return commandsDone() && metricsDone(t); }

  // The lock-step repair of lost samples (the per-step topics are best-effort, see qos.cpp):
  // whoever has not answered step t is sent its input of step t again (agents answer a repeated
  // step with the command they already computed; the monitor answers a repeated grf/swarm
  // sample with the metrics it already published), on the schedule of resends_.
  // Every resend goes out kResendCopies times (and agents repeat a command as often): a round
  // trip then fails only when every copy is lost one way, 17 % instead of 51 % of the time at
  // 30 % loss, at the cost of one more small datagram per lost sample.
  static constexpr int kResendCopies = 2;

  void resend(std::uint64_t t) {
    ++report_.resend_rounds;
    const int copies = std::max(kResendCopies, inputCopies());
    const auto transmission = static_cast<std::uint8_t>(std::min(resends_.resends() + 1, 255));
    roster_.forEachAwaited([&](std::uint32_t i) {
      report_.resent_samples += static_cast<std::uint64_t>(copies);
      if (sensing_source_) {
        sensing_model_.sense(i, nb_);
        dds::toMsg(nb_, sensing_out_);
        sendCopies(sensing_out_, transmission, copies, [&](const msg::Sensing& s) { sensing_w_->write(i, s); });
      } else {
        for (int c = 0; c < copies; ++c) pose_w_->write(i, pose_out_[i]);
      }
    });
    if (!metricsDone(t)) {
      report_.resent_samples += static_cast<std::uint64_t>(copies);
      sendCopies(swarm_out_, transmission, copies, [&](const msg::SwarmState& s) { swarm_w_->write(s); });
    }
  }

  // Copies of each first transmission of a step's inputs (and of each answer, asked for in the
  // sample): learnt from the link in lock-step with sensing (peer-mode poses carry no such
  // field); one in real time, where the next tick replaces a lost sample anyway.
  int inputCopies() const { return lockstep_ && sensing_source_ ? copy_policy_.copies() : 1; }

  // Stamps a lock-step input (Sensing or SwarmState) with its transmission and the copies of
  // the answer asked for, and sends it `copies` times.
  template <class Sample, class Send>
  static void sendCopies(Sample& sample, std::uint8_t transmission, int copies, Send send) {
    sample.transmission(transmission);
    sample.extra_copies(static_cast<std::uint8_t>(copies - 1));
    for (int c = 0; c < copies; ++c) send(sample);
  }

  // Lock-step, at the command timeout: a robot still unanswered is stopped only when its agent
  // gave no sign of life for run.command_timeout_s (dead, hung or gone: a liveness fault); one
  // whose agent is alive is waited for. Returns when the next such check is due.
  Clock::time_point checkLiveness(std::uint64_t t, Clock::time_point now, Clock::time_point& next_warn) {
    const Clock::duration timeout = toDuration(scenario_.run.command_timeout_s);
    const LivenessCheck check = roster_.checkLiveness(t, now);
    Clock::time_point next = check.next;
    const std::vector<std::uint32_t>& alive = check.alive;
    if (!metricsDone(t)) {
      // Until the monitor's first metrics its reader may not have matched this world's
      // grf/swarm writer yet, though the world has matched it (each side matches on the other's
      // announcement, and a lost one is repeated only later: a 5 % lossy link once cost the
      // monitor step 0): the first answer gets the discovery wait, later ones a step's timeout.
      const double monitor_timeout_s = last_metrics_step_
                                           ? scenario_.run.command_timeout_s
                                           : std::max(options_.wait_agents_s, scenario_.run.command_timeout_s);
      const Clock::duration monitor_timeout = toDuration(monitor_timeout_s);
      if (now - monitor_heard_ >= monitor_timeout) {
        ++report_.monitor_timeouts;
        monitor_sync_ = false;
        spdlog::warn("step {}: no metrics from the monitor within {} s: no longer waiting for it", t,
                     monitor_timeout_s);
      } else {
        next = std::min(next, monitor_heard_ + monitor_timeout);
      }
    }
    if (!alive.empty() && now >= next_warn) {
      spdlog::warn("step {}: robot{} {} not answered for {:.1f} s, but the agent{} alive: waiting (inputs re-sent)", t,
                   alive.size() > 1 ? "s have" : " has", idList(alive), scenario_.run.command_timeout_s,
                   alive.size() > 1 ? "s are" : " is");
      next_warn = now + std::chrono::seconds(5);
    }
    return next;
  }

  // Waits for the commands of step t from every Active robot and, with --monitor, for the
  // metrics of step t; `sent` is when the step's inputs went out. Called with mu_ held (in
  // `lock`), which it releases while it waits. Returns false when interrupted.
  bool waitStep(std::uint64_t t, std::unique_lock<std::mutex>& lock, Clock::time_point sent, bool learn = true) {
    Clock::time_point check = sent + toDuration(scenario_.run.command_timeout_s);
    Clock::time_point next_warn = sent;
    resends_.begin(sent);
    waiting_step_ = t;
    struct Clear {
      std::optional<std::uint64_t>& w;
      ~Clear() { w.reset(); }
    } clear{waiting_step_};
    for (;;) {
      const auto seen = notifier_.generation();
      pollInputs();
      if (stepDone(t)) {
        if (learn) resends_.learn();
        return true;
      }
      if (app::stopRequested() || control_->endRequested()) return false;
      const auto now = Clock::now();
      if (now >= check) {
        check = checkLiveness(t, now, next_warn);
        if (stepDone(t)) return true;
      }
      Clock::time_point due = resends_.due();
      if (now >= due) {
        resend(t);
        resends_.resent(Clock::now());
        due = resends_.due();
      }
      lock.unlock();
      notifier_.wait(seen, std::max(Clock::duration::zero(), std::min(check, due) - Clock::now()));
      lock.lock();
    }
  }

  // One lock-step round: the inputs of step t out, every answer in. False when interrupted or
  // ended by the operator.
  bool waitStepOrEnd(std::uint64_t t, std::unique_lock<std::mutex>& lock) {
    roster_.beginStep(t);
    const auto sent = Clock::now();
    publishSensing();
    return waitStep(t, lock, sent);
  }

  // The operator ended the run: logged once, reported, and not an interruption.
  bool endedByOperator() {
    if (!control_->endRequested() || app::stopRequested()) return false;
    if (!report_.ended_by_operator) spdlog::info("step {}: the operator ended the run", state_.step);
    report_.ended_by_operator = true;
    return true;
  }

  void runLockStep() {
    std::unique_lock<std::mutex> lock(mu_);
    saveCheckpoint();
    publishPoses();  // step 0 (or the step resumed at)
    auto last_log = Clock::now();
    std::uint64_t last_log_step = 0;
    while (state_.step < scenario_.steps) {
      const std::uint64_t t = state_.step;
      if (!holdWhilePaused(lock) || !waitStepOrEnd(t, lock)) {
        if (!endedByOperator()) report_.interrupted = true;
        return;
      }
      learnCopies();
      integrateStep();
      saveCheckpoint();
      publishPoses();
      if (!options_.quiet && Clock::now() - last_log >= std::chrono::seconds(5)) {
        const double dt = secondsSince(last_log);
        spdlog::info("step {}/{}: {:.1f} steps/s", state_.step, scenario_.steps,
                     static_cast<double>(state_.step - last_log_step) / dt);
        last_log = Clock::now();
        last_log_step = state_.step;
      }
    }
    // The monitor's metrics of the final poses.
    if (monitor_sync_) {
      roster_.awaitNothing();                            // no commands are awaited for the final step
      waitStep(state_.step, lock, Clock::now(), false);  // the monitor alone: no step round trip
    }
  }

  // ---- real-time --------------------------------------------------------------------------------

  void runRealTime() {
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / scenario_.run.rate_hz));
    std::unique_lock<std::mutex> lock(mu_);
    if (bridge_) {
      takePoses();
      updateStateFromPoses({});
      sent_.assign(n_, BaseCommand{});
      bridge_running_ = true;
    }
    publishPoses();
    publishSensing();
    auto next = Clock::now() + period;
    std::uint64_t overruns = 0;
    auto last_log = Clock::now();
    std::uint64_t last_log_step = 0;
    while (state_.step < scenario_.steps && !app::stopRequested() && !endedByOperator()) {
      for (;;) {
        const auto seen = notifier_.generation();
        pollInputs();
        const auto now = Clock::now();
        if (now >= next || app::stopRequested()) break;
        lock.unlock();
        notifier_.wait(seen, next - now);
        lock.lock();
      }
      if (app::stopRequested() || endedByOperator()) break;
      if (control_->paused()) {
        // Paused: no tick (the step stays, nothing is sent); real robots are held at zero.
        if (bridge_) stopRobots();
        next += period;
        if (Clock::now() > next + period) next = Clock::now() + period;
        continue;
      }
      roster_.realTimeCommands(state_.step, Clock::now(), commands_);
      holdHalted();
      if (bridge_) {
        bridgeTick();
      } else {
        integrate(state_, commands_, scenario_);
      }
      saveCheckpoint();
      publishPoses();
      publishSensing();
      next += period;
      if (Clock::now() > next + period) {  // far behind: do not burst to catch up
        ++overruns;
        next = Clock::now() + period;
      }
      if (!options_.quiet && Clock::now() - last_log >= std::chrono::seconds(5)) {
        spdlog::info("tick {}/{}: {:.1f} Hz, {}/{} robots moving, {} overruns", state_.step, scenario_.steps,
                     static_cast<double>(state_.step - last_log_step) / secondsSince(last_log), roster_.moving(), n_,
                     overruns);
        last_log = Clock::now();
        last_log_step = state_.step;
      }
    }
    if (bridge_) {
      bridge_running_ = false;
      stopRobots();
    }
  }

  // ---- bridge ------------------------------------------------------------------------------------

  // The robots are not left running on their last command when the run ends.
  void stopRobots() {
    for (std::uint32_t i = 0; i < n_; ++i) robot_link_->send(i, BaseCommand{});
  }

  void takePoses() {
    robot_link_->takePoses(pose_guard_, [&](std::uint32_t i, const dds::ros2::StampedPose& p, std::int64_t rx_ns) {
      if (poses_.onPose(i, p.pose, p.stamp_ns, Clock::now()) == PoseVerdict::Accepted) pose_rx_ns_[i] = rx_ns;
    });
  }

  std::string robotsMissing() const {
    std::vector<std::uint32_t> no_pose;
    poses_.allSeen(&no_pose);
    const auto no_cmd = robot_link_->unmatchedCommands();
    std::string out;
    if (!no_pose.empty()) out += fmt::format("; no pose yet from robot(s) {}", idList(no_pose));
    if (!no_cmd.empty()) out += fmt::format("; nobody subscribes the cmd_vel of robot(s) {}", idList(no_cmd));
    return out;
  }

  // The swarm as the agents see it: each robot at its controlled point, moving with the velocity
  // its last base command gives that point.
  void updateStateFromPoses(const std::vector<BaseCommand>& sent) {
    for (std::uint32_t i = 0; i < n_; ++i) {
      const Pose2& pose = poses_.pose(i);
      state_.robots[i].position = controlledPoint(scenario_.robots, pose);
      state_.robots[i].velocity = sent.empty() ? Vec2{} : controlledVelocity(scenario_.robots, pose, sent[i]);
    }
  }

  // What the safety stops look at, from the latest poses and commands.
  void refreshChecks(Clock::time_point now) {
    checks_.resize(n_);
    for (std::uint32_t i = 0; i < n_; ++i) {
      checks_[i] =
          RobotCheck{controlledPoint(scenario_.robots, poses_.pose(i)), poses_.fresh(i, now), roster_.commandStale(i)};
    }
  }

  void logSafetyEvents() {
    for (const SafetyEvent& e : events_) {
      if (e.began) {
        spdlog::warn("tick {}: robot {} stopped: {}{}", state_.step, e.robot, stopReasonName(e.reason),
                     e.detail.empty() ? "" : " (" + e.detail + ")");
      } else {
        spdlog::info("tick {}: robot {} no longer stopped for {}", state_.step, e.robot, stopReasonName(e.reason));
      }
    }
    events_.clear();
  }

  void sendTwist(std::uint32_t i, Vec2 u) {
    sent_[i] = toBaseCommand(scenario_.robots, poses_.pose(i), u);
    if (robot_link_->send(i, sent_[i])) {
      ++twists_sent_;
    } else {
      spdlog::warn("robot {}: cmd_vel write failed", i);
    }
  }

  // A command goes to its robot as soon as it comes (called with mu_ held, in the DDS thread
  // that received it), through the safety stops on the latest poses: from the pose it was
  // computed from to the Twist there is then the agent's round trip, not a tick.
  void forwardNow(std::uint32_t i, Vec2 u, std::uint64_t step) {
    if (!bridge_running_ || control_->paused()) return;
    if (control_->halted(i)) u = Vec2{0.0, 0.0};
    takePoses();
    refreshChecks(Clock::now());
    checks_[i].agent_silent = false;  // it just answered
    const bool passes = safety_.applyOne(i, checks_, u, events_);
    logSafetyEvents();
    sendTwist(i, u);
    if (passes && sensed_step_ == step && sensed_rx_ns_[i] > 0 && latencies_s_.size() < kMaxLatencySamples) {
      latencies_s_.push_back(1e-9 * static_cast<double>(dds::nowNs() - sensed_rx_ns_[i]));
    }
  }

  // One tick of the bridge: every robot is sent its latest command through the safety stops
  // (those whose agent went silent, or whose pose went stale, are stopped here).
  void bridgeTick() {
    takePoses();
    refreshChecks(Clock::now());
    safety_.apply(checks_, commands_, events_);
    logSafetyEvents();
    for (std::uint32_t i = 0; i < n_; ++i) sendTwist(i, commands_[i]);
    updateStateFromPoses(sent_);
    ++state_.step;
  }

  static constexpr std::size_t kMaxLatencySamples = 1 << 20;

  Scenario scenario_;
  WorldOptions options_;
  dds::SwarmShape shape_;
  std::uint32_t n_;
  bool lockstep_;
  bool bridge_;
  bool sensing_source_;
  bool monitor_sync_;
  std::string run_id_;
  Scenario published_;  // the scenario as grf/world carries it
  SwarmState state_;
  SensingModel sensing_model_;
  // Controllers that gossip: each robot's message as its neighbours' sensing carries it, and as
  // its latest accepted command brought it (taken over when the next step's sensing goes out).
  std::vector<std::vector<double>> messages_, pending_messages_;
  Roster roster_;
  std::vector<Vec2> commands_;
  WorldReport report_;
  std::optional<std::uint64_t> last_metrics_step_;
  Clock::time_point monitor_heard_{};  // the monitor's last metrics sample
  StepResends resends_;
  CopyPolicy copy_policy_;  // lock-step: copies of each input and answer (lossy links)

  dds::Notifier notifier_;
  std::mutex mu_;                              // the run's state, between the main thread and input callbacks
  std::atomic<bool> ready_{false};             // input callbacks may run
  std::optional<std::uint64_t> waiting_step_;  // lock-step: the step whose inputs are awaited
  std::unique_ptr<dds::ParticipantHubs> hubs_;
  std::unique_ptr<dds::HubWriter<msg::WorldInfoPubSubType>> world_w_;
  std::unique_ptr<dds::RobotWriter<msg::RobotStatePubSubType>> pose_w_;
  std::unique_ptr<dds::Writer<msg::SwarmStatePubSubType>> swarm_w_;
  std::unique_ptr<dds::RobotWriter<msg::SensingPubSubType>> sensing_w_;
  std::unique_ptr<dds::HubReader<msg::VelocityCommandPubSubType>> cmd_r_;
  std::unique_ptr<dds::HubReader<msg::AgentStatusPubSubType>> status_r_;
  std::unique_ptr<dds::Reader<msg::SwarmMetricsPubSubType>> metrics_r_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::uint32_t> status_instances_;

  dds::InputGuard cmd_guard_, status_guard_, metrics_guard_;
  dds::InputGuard control_guard_{std::string(dds::topics::kControl)};
  std::unique_ptr<OperatorControl> control_;
  std::unique_ptr<dds::Reader<msg::OperatorCommandPubSubType>> control_r_;
  std::uint64_t published_control_ = 0;  // the control_->version() grf/world last said
  bool holding_ = false;                 // lock-step: holding before a step's inputs (paused)
  Clock::time_point paused_at_{};
  msg::OperatorCommand control_in_;

  // Bridge (run.mode bridge).
  dds::InputGuard pose_guard_;
  PoseTracker poses_;
  BridgeSafety safety_;
  std::unique_ptr<RobotLink> robot_link_;
  std::vector<std::int64_t> pose_rx_ns_ = std::vector<std::int64_t>(n_, 0);  // reception of each robot's latest pose
  std::vector<std::int64_t> sensed_rx_ns_;  // ... of the pose each robot's last sensing was built from
  std::optional<std::uint64_t> sensed_step_;
  std::vector<RobotCheck> checks_;
  std::vector<SafetyEvent> events_;
  std::vector<BaseCommand> sent_;
  std::vector<double> latencies_s_;
  std::uint64_t twists_sent_ = 0;
  bool bridge_running_ = false;  // commands are forwarded to the robots (the run is on)
  // Reused buffers: no allocation per step once grown.
  Neighbourhood nb_;
  msg::Sensing sensing_out_;
  std::vector<msg::RobotState> pose_out_;
  msg::SwarmState swarm_out_;
  msg::VelocityCommand cmd_in_;
  msg::AgentStatus status_in_;
  msg::SwarmMetrics metrics_in_;
};

}  // namespace

std::string reportJson(const WorldReport& r) {
  nlohmann::ordered_json j;
  j["steps"] = r.steps;
  j["wall_s"] = r.wall_s;
  j["discovery_s"] = r.discovery_s;
  j["interrupted"] = r.interrupted;
  j["stopped_robot_steps"] = r.stopped_robot_steps;
  j["timeouts"] = r.timeouts;
  j["deadline_stops"] = r.deadline_stops;
  j["rejoins"] = r.rejoins;
  j["monitor_timeouts"] = r.monitor_timeouts;
  j["resent_samples"] = r.resent_samples;
  j["resend_rounds"] = r.resend_rounds;
  j["duplicate_agents"] = r.duplicate_agents;
  j["operator"] = {{"applied", r.operator_applied},
                   {"refused", r.operator_refused},
                   {"ended_run", r.ended_by_operator},
                   {"halted_robot_steps", r.halted_robot_steps},
                   {"paused_s", r.paused_s}};
  if (r.resumed_at) j["resumed_at"] = *r.resumed_at;
  if (r.bridge) {
    const BridgeReport& b = *r.bridge;
    auto& o = j["bridge"];
    o["poses_accepted"] = b.poses_accepted;
    o["poses_rejected"] = b.poses_rejected;
    o["poses_out_of_order"] = b.poses_out_of_order;
    o["pose_clock_resets"] = b.pose_clock_resets;
    o["commands_sent"] = b.commands_sent;
    o["stale_pose_stops"] = b.stale_pose_stops;
    o["silent_agent_stops"] = b.silent_agent_stops;
    o["arena_stops"] = b.arena_stops;
    o["proximity_stops"] = b.proximity_stops;
    o["stopped_robot_ticks"] = b.stopped_robot_ticks;
    const LatencyStats& l = b.pose_to_command;
    o["pose_to_command"] = {
        {"count", l.count}, {"mean_s", l.mean_s}, {"p50_s", l.p50_s}, {"p95_s", l.p95_s}, {"max_s", l.max_s}};
  }
  return j.dump(2);
}

WorldReport runWorld(const Scenario& scenario, const WorldOptions& options) {
  WorldNode node(scenario, options);
  return node.run();
}

}  // namespace grf::world
