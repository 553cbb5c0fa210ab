#include "monitor_node.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "GrfTypesPubSubTypes.h"
#include "grf/app/signals.hpp"
#include "grf/app/status_line.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/hubs.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/topics.hpp"
#include "grf/dds/validate.hpp"
#include "grf/dds/world_follower.hpp"
#include "grf/metrics.hpp"
#include "grf/monitor/frame_assembler.hpp"
#include "grf/monitor/state_frames.hpp"
#include "grf/run_recorder.hpp"
#include "grf/scenario.hpp"
#include "grf/view/http_endpoint.hpp"
#include "grf/view/live_view.hpp"
#include "grf/view/view_json.hpp"
#include "grf/wall_steps.hpp"
#include "view_server.hpp"

namespace grf::monitor {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = grf_msgs;
using Clock = std::chrono::steady_clock;
using dds::Reject;

class MonitorNode {
 public:
  explicit MonitorNode(const MonitorOptions& o) : o_(o), live_(!o.quiet) {}

  int run() {
    const Scenario boot = o_.scenario_file.empty() ? parseScenario("", "--set", o_.overrides)
                                                   : loadScenario(o_.scenario_file, o_.overrides);
    hubs_ = std::make_unique<dds::ParticipantHubs>(
        dds::ParticipantOptions{boot.run.transport, boot.run.domain, dds::participantName(dds::Role::Monitor), -1,
                                dds::Role::Monitor},
        0);
    if (o_.onboard) {
      // No world: the scenario is the robots' file, the frames their own states.
      if (o_.scenario_file.empty()) {
        spdlog::error("--onboard needs --scenario FILE (the robots' scenario): there is no world to take it from");
        return 2;
      }
      scenario_ = boot;
      setup();
      loop();
      return finish();
    }
    follower_ = std::make_unique<dds::WorldFollower>(hubs_->main(), &notifier_, o_.overrides, o_.world_wait_s);
    if (o_.scenario_file.empty()) {
      if (!follower_->waitForWorld(app::stopFlag(), onChange())) return 0;
      scenario_ = follower_->scenario();
    } else {
      scenario_ = boot;
    }
    setup();
    loop();
    return finish();
  }

 private:
  dds::WorldFollower::OnChange onChange() {
    return [this](WorldWatch::Change c) { onWorldChange(c); };
  }

  void setup() {
    n_ = scenario_.robotCount();
    shape_ = dds::SwarmShape::of(scenario_);
    metrics_computer_ = std::make_unique<MetricsComputer>(scenario_.metrics, scenario_.groupCount());
    realtime_ = isRealTime(scenario_.run.mode) || o_.onboard;
    agents_.assign(n_, AgentState::Stopping);
    health_.assign(n_, view::AgentHealth{});
    for (std::uint32_t i = 0, g = 0, k = 0; i < n_; ++i, ++k) {
      while (k >= scenario_.group_sizes[g]) {
        k = 0;
        ++g;
      }
      health_[i].id = i;
      health_[i].group = g;
    }

    auto qs = dds::QosSettings::of(scenario_);
    qs.status_lease_s = o_.status_lease_s;
    hubs_->extendTo(n_);  // each block's agents report their status to its own participant
    auto& p = hubs_->main();
    // A step's metrics are computed and published in the DDS thread that receives its
    // grf/swarm sample (no hand-over).
    if (o_.onboard) {
      // Every robot's own state (onboard agents publish theirs at every tick), unfiltered.
      state_frames_ =
          std::make_unique<StateFrames>(StateFramesSettings{n_, kOnboardLag, kOnboardMaxGapS * rateSteps()});
      wall_steps_ = std::make_unique<WallSteps>(scenario_.run.rate_hz);
      state_r_ = std::make_unique<dds::Reader<msg::RobotStatePubSubType>>(
          p, dds::topics::kState, dds::readerQos(dds::TopicKind::State, qs), &notifier_,
          [this] {
            std::lock_guard<std::mutex> lock(mu_);
            if (!ready_.load()) return;  // checked under the lock: finish() clears it so before deleting the reader
            takeStates();
          },
          dds::topics::kAnyRobotPartition);
    } else {
      swarm_r_ = std::make_unique<dds::Reader<msg::SwarmStatePubSubType>>(
          p, dds::topics::kSwarm, dds::readerQos(dds::TopicKind::Swarm, qs), &notifier_, [this] {
            std::lock_guard<std::mutex> lock(mu_);
            if (!ready_.load()) return;  // checked under the lock: finish() clears it so before deleting the reader
            takeSwarm();
          });
    }
    metrics_w_ = std::make_unique<dds::Writer<msg::SwarmMetricsPubSubType>>(
        p, dds::topics::kMetrics, dds::writerQos(dds::TopicKind::Metrics, qs), &notifier_);
    status_r_ = std::make_unique<dds::HubReader<msg::AgentStatusPubSubType>>(
        *hubs_, dds::topics::kStatus, dds::readerQos(dds::TopicKind::Status, qs), &notifier_,
        std::function<void(std::size_t)>{}, dds::topics::kAnyRobotPartition);

    RecorderOptions ro;
    ro.out_dir = o_.out_dir;
    ro.trajectory = o_.trajectory;
    ro.stale_column = realtime_;  // real time: a lost step is recorded from the last poses, marked stale
    ro.recording = true;
    recorder_ = std::make_unique<RunRecorder>(scenario_, ro);
    if (!o_.http.empty()) startView(p, qs);
    if (o_.onboard) {
      spdlog::info(
          "monitoring onboard agents of '{}' (no world): {} robots in {} groups, frames from their {} at {} Hz of the "
          "wall clock; outputs in {}",
          scenario_.name, n_, scenario_.groupCount(), dds::topics::kState, scenario_.run.rate_hz,
          o_.out_dir.empty() ? "(none)" : o_.out_dir);
    } else {
      spdlog::info("monitoring '{}': {} robots in {} groups, {} steps; outputs in {}", scenario_.name, n_,
                   scenario_.groupCount(), scenario_.steps, o_.out_dir.empty() ? "(none)" : o_.out_dir);
    }
  }

  // ---- the live view (--http) -------------------------------------------------------------------

  void startView(dds::Participant& p, const dds::QosSettings& qs) {
    const view::HttpEndpoint at = view::parseHttpEndpoint(o_.http);
    view::LiveViewSettings vs;
    vs.frame_period = std::chrono::milliseconds(o_.http_period_ms);
    vs.max_viewers = o_.http_max_viewers;
    live_view_ = std::make_unique<view::LiveView>(vs);
    const std::string run_id = follower_ && follower_->watch().found() ? follower_->watch().runId() : "";
    live_view_->setScene(
        view::sceneJson(scenario_, run_id, o_.onboard ? "onboard" : view::modeName(scenario_.run.mode)),
        scenario_.groupCount());
    view::ViewHandlers h;
    h.state_json = [this] { return live_view_->stateJson(view::Clock::now()); };
    h.metrics_csv = [this] { return live_view_->metricsCsv(); };
    h.live = live_view_.get();
    if (o_.http_control && !o_.onboard) {
      control_w_ = std::make_unique<dds::Writer<msg::OperatorCommandPubSubType>>(
          p, dds::topics::kControl, dds::writerQos(dds::TopicKind::Control, qs), &notifier_);
      issuer_ = dds::participantName(dds::Role::Monitor) + "/" + std::to_string(::getpid());
      h.control = [this](OperatorAction a, std::optional<std::uint32_t> robot) { return operatorRequest(a, robot); };
    } else if (o_.http_control) {
      spdlog::warn("--http-control: onboard agents have no world to act on; the view is read-only");
    }
    view_server_ = std::make_unique<view::ViewServer>(at, std::move(h), o_.http_max_viewers);
    spdlog::info("live view: {} ({}; at most {} viewers, a frame per {} ms at most)", view_server_->url(),
                 control_w_ ? "operator actions allowed" : "read-only", o_.http_max_viewers, o_.http_period_ms);
    publishControlView();
  }

  // In an HTTP thread: one operator request, published on grf/control for the world to apply.
  view::ControlAnswer operatorRequest(OperatorAction a, std::optional<std::uint32_t> robot) {
    OperatorRequest r;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!follower_ || !follower_->watch().found()) return {409, "no world has been found yet: nothing to act on\n"};
      if (follower_->watch().over()) return {409, "the run is over\n"};
      if (robot && *robot >= n_) {
        return {400, fmt::format("robot {} is not in this swarm (robots 0 to {})\n", *robot, n_ - 1)};
      }
      r.run_id = follower_->watch().runId();
    }
    r.action = a;
    r.robot = robot.value_or(0);
    r.sequence = ++control_sequence_;
    r.issuer = issuer_;
    msg::OperatorCommand out;  // this HTTP thread's own
    dds::toMsg(r, out);
    if (!control_w_->write(out)) return {500, "grf/control: the write failed\n"};
    spdlog::info("operator: sent {}", describe(r));
    std::string body = "{\"ok\":true,\"sent\":";
    view::appendJsonString(body, describe(r));
    return {200, body + "}"};
  }

  // With mu_ held: the agents' health and what the world says of the operator's actions.
  void publishControlView() {
    if (!live_view_) return;
    const auto now = view::Clock::now();
    view::ControlView c;
    c.enabled = control_w_ != nullptr;
    if (c.enabled) {
      for (OperatorAction a : {OperatorAction::Pause, OperatorAction::Resume, OperatorAction::Halt,
                               OperatorAction::Release, OperatorAction::End}) {
        if (operatorAllows(scenario_.run.mode, a)) c.actions.emplace_back(operatorActionName(a));
      }
    }
    if (follower_ && follower_->info()) {
      c.paused = follower_->info()->paused();
      c.paused_step = follower_->info()->paused_step();
      c.halted.assign(follower_->info()->halted().begin(), follower_->info()->halted().end());
    }
    live_view_->onControl(c, now);
    live_view_->onAgents(health_, now);
    live_view_->flush(now);
  }

  void loop() {
    ready_.store(true);
    while (!app::stopRequested() && !run_over_) {
      const auto seen = notifier_.generation();
      std::unique_lock<std::mutex> lock(mu_);
      if (follower_) follower_->take(onChange());
      // (grf/swarm and grf/state are taken in their callbacks only: see drainSwarm)
      takeStatus();
      if (follower_) follower_->poll(onChange());
      if (state_frames_) waitingForRobots();
      publishControlView();
      liveLine(false);
      lock.unlock();
      notifier_.wait(seen, std::chrono::milliseconds(100));
    }
    if (swarm_r_) drainSwarm();  // what the world sent before it left (its last poses precede its leaving)
  }

  // ---- onboard agents (no world) -----------------------------------------------------------------

  // A frame waits at most this many steps for its last states; a silence of the whole swarm
  // longer than this many seconds is skipped, not filled with stale frames.
  static constexpr std::uint64_t kOnboardLag = 2;
  static constexpr std::uint64_t kOnboardMaxGapS = 5;
  std::uint64_t rateSteps() const {
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(scenario_.run.rate_hz)));
  }

  // In the grf/state callback (Fast DDS holds the reader's lock, then we take mu_).
  void takeStates() {
    fdds::SampleInfo info;
    const std::uint64_t now_step = wall_steps_->stepAt(dds::nowNs());
    while (state_r_->take(state_in_, info)) {
      if (!info.valid_data) continue;
      if (!state_guard_.check(
              dds::checkWriter(dds::checkRobotState(state_in_, shape_), info.publication_handle, state_in_.id()),
              [&] { return "robot " + std::to_string(state_in_.id()); })) {
        continue;
      }
      // Steps are the wall clock's: a robot far from this host's step has a clock out of sync.
      const std::uint64_t step = state_in_.step();
      const std::uint64_t off = step > now_step ? step - now_step : now_step - step;
      if (off > kOnboardLag + 1) {
        ++clock_skews_;
        const auto now = Clock::now();
        if (now >= next_skew_log_) {
          spdlog::warn(
              "robot {} sends states of step {}, this host's clock is at step {} ({:.2f} s apart): a clock is out of "
              "sync (chrony); {} such states so far",
              state_in_.id(), step, now_step, static_cast<double>(off) / scenario_.run.rate_hz, clock_skews_);
          next_skew_log_ = now + std::chrono::seconds(5);
        }
      }
      state_frames_->onState(state_in_.id(), step, dds::fromMsg(state_in_));
    }
    while (state_frames_->next(incoming_, incoming_stale_)) {
      const std::uint64_t first = *state_frames_->firstStep();
      if (!first_frame_) {
        spdlog::info("recording from wall-clock step {} (step 0 of the outputs: unix time {:.3f} s)", first,
                     static_cast<double>(wall_steps_->startOf(first)) * 1e-9);
      }
      state_.step = incoming_.step - first;
      state_.robots.swap(incoming_.robots);
      stale_.swap(incoming_stale_);
      record();
    }
  }

  // The main loop, until every robot was heard: who is missing, every 5 s.
  void waitingForRobots() {
    if (state_frames_->started()) return;
    const auto now = Clock::now();
    if (now < next_wait_log_) return;
    const std::vector<std::uint32_t> missing = state_frames_->unheard();
    if (missing.empty()) return;
    std::string ids;
    for (std::size_t i = 0; i < missing.size() && i < 20; ++i) ids += (i ? ", " : "") + std::to_string(missing[i]);
    if (missing.size() > 20) ids += ", ...";
    spdlog::info("waiting for the first state of {} robot(s) on {}: {}", missing.size(), dds::topics::kState, ids);
    next_wait_log_ = now + std::chrono::seconds(5);
  }

  void onWorldChange(WorldWatch::Change c) {
    using C = WorldWatch::Change;
    if (c == C::None || c == C::Found) return;
    const WorldWatch& watch = follower_->watch();
    const std::string what = watch.describe(c);
    if (c == C::Lost) {
      spdlog::warn("{}", what);
    } else if (c == C::GaveUp) {
      spdlog::error("{}; the run is recorded as unfinished", what);
      world_gone_ = true;
    } else {
      spdlog::info("{}", what);
    }
    if (watch.over()) run_over_ = true;
  }

  // In the grf/swarm callback (Fast DDS holds the reader's lock, then we take mu_).
  void takeSwarm() {
    fdds::SampleInfo info;
    while (swarm_r_->take(swarm_in_, info)) {
      if (info.valid_data) handleSwarm(swarm_in_);
    }
  }

  // From the main thread, which must not hold mu_ while it takes from the reader (lock order:
  // reader, then mu_, as in the callback).
  void drainSwarm() {
    fdds::SampleInfo info;
    while (swarm_r_->take(drain_in_, info)) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mu_);
      handleSwarm(drain_in_);
    }
  }

  void handleSwarm(const msg::SwarmState& in) {
    const Reject r = dds::checkSwarm(in, shape_);
    if (!swarm_guard_.check(r, [&] { return "step " + std::to_string(in.step()); })) return;
    const std::uint64_t step = in.step();
    const int copies = 1 + in.extra_copies();
    const FrameDecision d = frames_.onSwarm(step, in.transmission());
    if (d.kind == FrameDecision::Kind::Republish) {
      for (int c = 0; c < copies; ++c) metrics_w_->write(metrics_out_);
    }
    if (d.kind != FrameDecision::Kind::Record) return;
    answer_copies_ = copies;
    dds::fromMsg(in, incoming_, &incoming_stale_);
    // Steps that never came (real time, loss): recorded from every robot's last pose, stale.
    for (std::uint64_t k = d.given_up_from; k < d.given_up_to; ++k) {
      state_.step = k;
      stale_.assign(n_, true);
      record();
    }
    state_.step = step;
    state_.robots.swap(incoming_.robots);
    stale_.swap(incoming_stale_);
    record();
  }

  // Computes, writes and publishes the metrics of state_ (stale_: poses not updated).
  void record() {
    if (!first_frame_) {
      first_frame_ = Clock::now();
      if (state_.step > 0) spdlog::info("recording from step {} (joined a run in progress)", state_.step);
    }
    metrics_computer_->compute(state_, metrics_);
    recorder_->record(state_, metrics_, &stale_);
    if (live_view_) live_view_->onFrame(state_, metrics_, &stale_, view::Clock::now());
    dds::toMsg(metrics_, metrics_out_);
    if (!metrics_w_->write(metrics_out_)) spdlog::warn("grf/metrics: write of step {} failed", state_.step);
    for (int c = 1; c < answer_copies_; ++c) metrics_w_->write(metrics_out_);
    liveLine(false);
  }

  void takeStatus() {
    fdds::SampleInfo info;
    while (status_r_->take(status_in_, info)) {
      if (!info.valid_data) {
        auto it = status_instances_.find(info.instance_handle);
        if (it != status_instances_.end()) agents_[it->second] = AgentState::Stopping;
        continue;
      }
      if (!status_guard_.check(
              dds::checkWriter(dds::checkStatus(status_in_, shape_), info.publication_handle, status_in_.id()),
              [&] { return "agent " + std::to_string(status_in_.id()); })) {
        continue;
      }
      status_instances_[info.instance_handle] = status_in_.id();
      agents_[status_in_.id()] = dds::fromMsg(status_in_.state());
      view::AgentHealth& h = health_[status_in_.id()];
      h.heard = true;
      h.last_step = status_in_.last_step();
      h.sampler_mean_us = status_in_.sampler_mean_us();
      h.sampler_max_us = status_in_.sampler_max_us();
      h.rejected = status_in_.samples_rejected();
      h.heard_at = view::Clock::now();
    }
    for (std::uint32_t i = 0; i < n_; ++i) {
      health_[i].state = agents_[i];  // a lost agent's liveliness turns it Stopping
    }
  }

  std::uint32_t agentsUp() const {
    std::uint32_t k = 0;
    for (auto s : agents_) k += agentIsUp(s) ? 1 : 0;
    return k;
  }

  // The live status line (a terminal only); with mu_ held, from the loop or the grf/swarm callback.
  void liveLine(bool final) {
    if (final) {
      live_.clear();
      return;
    }
    if (!first_frame_ || !live_.due()) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - *first_frame_).count();
    live_.show(fmt::format(
        "step {}/{}  clusters {} (min {})  cohesion {:.3f}  collisions {}  agents {}/{}  "
        "{:.0f} steps/s",
        state_.step, scenario_.steps, metrics_.clusters, recorder_->tracker().minClusters(), metrics_.cohesion,
        metrics_.collisions, agentsUp(), n_, elapsed > 0 ? static_cast<double>(recorder_->recorded()) / elapsed : 0.0));
  }

  int finish() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      ready_.store(false);
    }
    swarm_r_.reset();  // no callback touches it now (and mu_ is not held here: the callback takes it)
    state_r_.reset();
    liveLine(true);
    // Onboard agents run until they are stopped: a recording of them always ends interrupted.
    const bool interrupted =
        app::stopRequested() || state_frames_ || !frames_.any() || frames_.lastStep() < scenario_.steps;
    const double wall_s = first_frame_ ? std::chrono::duration<double>(Clock::now() - *first_frame_).count() : 0.0;
    stopView();  // after the run's wall time: viewers may take up to a second to leave
    const RunSummary s = recorder_->summarize(state_, metrics_, wall_s, interrupted, swarm_guard_.counters().rejected);
    int code = 0;
    try {
      recorder_->finish(s, state_, metrics_);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      code = 2;
    }
    recorder_.reset();
    const RunSummary::Recording& rec = *s.recording;
    std::uint64_t agent_rejected = 0;
    for (const view::AgentHealth& h : health_) agent_rejected += h.rejected;
    spdlog::info(
        "summary: steps {} recorded {} first_step {} missing_poses {} stale_steps {} republished {} "
        "min_clusters {} first_step_at_groups {} swarm samples: {}; agents reported {} rejected inputs{}",
        s.steps, state_frames_ ? state_frames_->counters().frames : frames_.recorded(), rec.first_step,
        rec.missing_poses, rec.stale_steps, frames_.republished(), s.min_clusters,
        s.first_step_at_groups ? std::to_string(*s.first_step_at_groups) : std::string("null"),
        swarm_guard_.counters().summary(), agent_rejected, interrupted ? " [interrupted]" : "");
    if (state_frames_) {
      const StateFramesCounters& fc = state_frames_->counters();
      spdlog::info(
          "onboard: frames {} complete {} stale_poses {} skipped_steps {} late_states {} clock_skews {}; states: {}",
          fc.frames, fc.complete, fc.stale_poses, fc.skipped_steps, fc.late, clock_skews_,
          state_guard_.counters().summary());
    }
    if (metrics_w_) metrics_w_->waitForAcknowledgments(0.5);  // the world may wait for the last metrics
    status_r_.reset();
    metrics_w_.reset();
    swarm_r_.reset();
    follower_.reset();
    hubs_.reset();
    if (code == 0 && world_gone_) code = 3;
    const bool any = state_frames_ ? state_frames_->counters().frames > 0 : frames_.any();
    if (code == 0 && !any && !app::stopRequested()) {
      spdlog::error("no step was received");
      code = 3;
    }
    return code;
  }

  // The run is over: viewers get the last frame and an end event (a second at most to read it).
  void stopView() {
    if (!live_view_) return;
    live_view_->end(state_.step);
    const auto until = Clock::now() + std::chrono::seconds(1);
    while (live_view_->viewers() > 0 && Clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const view::LiveViewCounters c = live_view_->counters();
    view_server_.reset();
    spdlog::info("live view: {} frames recorded, {} sent to viewers, {} viewers refused", c.frames_offered,
                 c.frames_encoded, c.viewers_refused);
  }

  MonitorOptions o_;
  app::StatusLine live_;
  Scenario scenario_;
  std::uint32_t n_ = 0;
  dds::SwarmShape shape_;
  bool run_over_ = false;
  bool world_gone_ = false;  // the world was lost and did not come back: exit code 3

  dds::Notifier notifier_;
  std::mutex mu_;                   // the run's state, between the main loop and the grf/swarm callback
  std::atomic<bool> ready_{false};  // the grf/swarm callback may run
  std::unique_ptr<dds::ParticipantHubs> hubs_;
  std::unique_ptr<dds::WorldFollower> follower_;
  std::unique_ptr<dds::Reader<msg::SwarmStatePubSubType>> swarm_r_;
  std::unique_ptr<dds::Reader<msg::RobotStatePubSubType>> state_r_;  // --onboard
  std::unique_ptr<StateFrames> state_frames_;                        // --onboard
  std::unique_ptr<WallSteps> wall_steps_;                            // --onboard
  std::uint64_t clock_skews_ = 0;
  Clock::time_point next_skew_log_{}, next_wait_log_ = Clock::now() + std::chrono::seconds(2);
  std::unique_ptr<dds::Writer<msg::SwarmMetricsPubSubType>> metrics_w_;
  std::unique_ptr<dds::HubReader<msg::AgentStatusPubSubType>> status_r_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::uint32_t> status_instances_;
  std::vector<AgentState> agents_;
  std::vector<view::AgentHealth> health_;  // each agent as grf/status last told it (summary, live view)
  // The live view (--http): declared before the server, which is destroyed first.
  std::unique_ptr<view::LiveView> live_view_;
  std::unique_ptr<dds::Writer<msg::OperatorCommandPubSubType>> control_w_;
  std::string issuer_;
  std::atomic<std::uint64_t> control_sequence_{0};
  std::unique_ptr<view::ViewServer> view_server_;

  std::unique_ptr<MetricsComputer> metrics_computer_;
  std::unique_ptr<RunRecorder> recorder_;
  FrameAssembler frames_;
  int answer_copies_ = 1;  // copies of the metrics the world asked for
  bool realtime_ = false;
  std::optional<Clock::time_point> first_frame_;

  dds::InputGuard swarm_guard_{std::string(dds::topics::kSwarm)};
  dds::InputGuard status_guard_{std::string(dds::topics::kStatus)};
  dds::InputGuard state_guard_{std::string(dds::topics::kState)};

  SwarmState state_;
  SwarmMetrics metrics_;
  msg::SwarmState swarm_in_, drain_in_;
  SwarmState incoming_;
  std::vector<bool> stale_, incoming_stale_;
  msg::AgentStatus status_in_;
  msg::RobotState state_in_;
  msg::SwarmMetrics metrics_out_;
};

}  // namespace

int runMonitor(const MonitorOptions& options) {
  MonitorNode node(options);
  return node.run();
}

}  // namespace grf::monitor
