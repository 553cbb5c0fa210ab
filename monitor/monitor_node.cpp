#include "monitor_node.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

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
#include "grf/metrics.hpp"
#include "grf/run_output.hpp"
#include "grf/scenario.hpp"
#include "grf/world_watch.hpp"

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
                                dds::Role::Monitor}, 0);
    world_r_ = std::make_unique<dds::Reader<msg::WorldInfoPubSubType>>(
        hubs_->main(), dds::topics::kWorld, dds::readerQos(dds::TopicKind::World, dds::QosSettings{}), &notifier_);
    if (o_.scenario_file.empty()) {
      if (!waitForWorld()) return 0;
      scenario_ = dds::scenarioFromWorldInfo(*world_info_, o_.overrides);
    } else {
      scenario_ = boot;
    }
    setup();
    loop();
    return finish();
  }

 private:
  bool waitForWorld() {
    auto next_log = Clock::now() + std::chrono::seconds(5);
    while (!app::stopRequested()) {
      const auto seen = notifier_.generation();
      if (takeWorldInfo()) return true;
      if (Clock::now() >= next_log) {
        spdlog::info("waiting for a world on domain {} (grf/world)", hubs_->main().options().domain);
        next_log = Clock::now() + std::chrono::seconds(5);
      }
      notifier_.wait(seen, std::chrono::milliseconds(100));
    }
    return false;
  }

  bool takeWorldInfo() {
    bool got = false;
    fdds::SampleInfo info;
    if (!world_in_) world_in_ = std::make_unique<msg::WorldInfo>();  // ~66 KB: allocated once
    auto& in = world_in_;
    while (world_r_->take(*in, info)) {
      if (!info.valid_data) continue;
      Reject r = dds::checkWorldInfo(*in);
      std::string detail = "run " + in->run_id().to_string();
      if (r == Reject::None) {
        try {
          (void)dds::scenarioFromWorldInfo(*in, o_.overrides);
        } catch (const std::exception& e) {
          r = Reject::Invalid;
          detail += std::string(": ") + e.what();
        }
      }
      if (!world_guard_.accept(r, detail)) continue;
      const auto change = watch_.onWorldInfo(in->run_id().to_string(), in->ended(), Clock::now());
      onWorldChange(change);
      if (change == WorldWatch::Change::Replaced) continue;  // keep the run being monitored
      if (!world_info_) spdlog::info("world found: run {}", in->run_id().to_string());
      world_info_ = std::move(in);
      in = std::make_unique<msg::WorldInfo>();
      got = true;
    }
    return got;
  }

  void setup() {
    n_ = scenario_.robotCount();
    shape_ = dds::SwarmShape::of(scenario_);
    metrics_computer_ = std::make_unique<MetricsComputer>(scenario_.metrics, scenario_.groupCount());
    tracker_ = std::make_unique<RunTracker>(scenario_.groupCount());
    realtime_ = scenario_.run.mode == RunMode::RealTime;
    agents_.assign(n_, msg::AgentState::Stopping);
    agent_seen_.assign(n_, false);

    dds::QosSettings qs;
    qs.robots = n_;
    qs.status_lease_s = o_.status_lease_s;
    hubs_->extendTo(n_);  // each block's agents report their status to its own participant
    auto& p = hubs_->main();
    // A step's metrics are computed and published in the DDS thread that receives its
    // grf/swarm sample (no hand-over).
    swarm_r_ = std::make_unique<dds::Reader<msg::SwarmStatePubSubType>>(
        p, dds::topics::kSwarm, dds::readerQos(dds::TopicKind::Swarm, qs), &notifier_, [this] {
          std::lock_guard<std::mutex> lock(mu_);
          if (!ready_.load()) return;  // checked under the lock: finish() clears it so before deleting the reader
          takeSwarm();
        });
    metrics_w_ = std::make_unique<dds::Writer<msg::SwarmMetricsPubSubType>>(
        p, dds::topics::kMetrics, dds::writerQos(dds::TopicKind::Metrics, qs), &notifier_);
    status_r_ = std::make_unique<dds::HubReader<msg::AgentStatusPubSubType>>(
        *hubs_, dds::topics::kStatus, dds::readerQos(dds::TopicKind::Status, qs), &notifier_);

    if (!o_.out_dir.empty()) {
      dir_ = o_.out_dir;
      std::filesystem::create_directories(dir_);
      std::ofstream(dir_ / "scenario.yaml") << scenarioToYaml(scenario_);
      metrics_csv_ = std::make_unique<MetricsCsvWriter>((dir_ / "metrics.csv").string(), scenario_.groupCount());
      // Real time: a lost step is recorded from the last poses, marked stale (see record()).
      if (o_.trajectory) {
        trajectory_csv_ = std::make_unique<TrajectoryCsvWriter>((dir_ / "trajectory.csv").string(), realtime_);
      }
    }
    spdlog::info("monitoring '{}': {} robots in {} groups, {} steps; outputs in {}", scenario_.name, n_,
                 scenario_.groupCount(), scenario_.steps, o_.out_dir.empty() ? "(none)" : o_.out_dir);
  }

  void loop() {
    ready_.store(true);
    while (!app::stopRequested() && !run_over_) {
      const auto seen = notifier_.generation();
      std::unique_lock<std::mutex> lock(mu_);
      takeWorldInfo();
      // (grf/swarm is taken in its callback only: see drainSwarm)
      takeStatus();
      onWorldChange(watch_.onAlive(world_r_->writersAlive(), Clock::now()));
      onWorldChange(watch_.poll(Clock::now()));
      liveLine(false);
      lock.unlock();
      notifier_.wait(seen, std::chrono::milliseconds(100));
    }
    drainSwarm();  // what the world sent before it left (its last poses precede its leaving)
  }

  void onWorldChange(WorldWatch::Change c) {
    using C = WorldWatch::Change;
    if (c == C::None || c == C::Found) return;
    const std::string what = watch_.describe(c);
    if (c == C::Lost) {
      spdlog::warn("{}", what);
    } else if (c == C::GaveUp) {
      spdlog::error("{}; the run is recorded as unfinished", what);
      world_gone_ = true;
    } else {
      spdlog::info("{}", what);
    }
    if (watch_.over()) run_over_ = true;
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
    if (last_emitted_ && step <= *last_emitted_) {
      // Sent again: the world is missing our metrics of that step (lock-step repair), or a
      // restarted world goes over steps already recorded. Our latest metrics answer both.
      // The same transmission of our last step again is one more copy of a sample already
      // answered (the world sends several on a lossy link): not answered again.
      const bool copy = step == *last_emitted_ && in.transmission() <= last_transmission_ && in.transmission() != 255;
      if (emitted_ > 0 && !copy) {
        for (int c = 0; c < copies; ++c) metrics_w_->write(metrics_out_);
        ++republished_;
      }
      if (step == *last_emitted_) last_transmission_ = std::max(last_transmission_, in.transmission());
      return;
    }
    last_transmission_ = in.transmission();
    answer_copies_ = copies;
    dds::fromMsg(in, incoming_, &incoming_stale_);
    if (last_emitted_ && step > *last_emitted_ + 1) {
      // Steps the world published but we never got (real time, loss): each is recorded with
      // every robot's last pose, marked stale. A lossy run is still a run, with metrics.
      for (std::uint64_t k = *last_emitted_ + 1; k < step; ++k) {
        state_.step = k;
        stale_.assign(n_, true);
        record();
      }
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
      recording_.first_step = state_.step;
      if (state_.step > 0) spdlog::info("recording from step {} (joined a run in progress)", state_.step);
    }
    std::uint64_t stale = 0;
    for (bool b : stale_) stale += b ? 1 : 0;
    recording_.missing_poses += stale;
    recording_.stale_steps += stale > 0 ? 1 : 0;
    metrics_computer_->compute(state_, metrics_);
    tracker_->add(metrics_);
    if (metrics_csv_) metrics_csv_->write(metrics_);
    if (trajectory_csv_) trajectory_csv_->write(state_, &stale_);
    dds::toMsg(metrics_, metrics_out_);
    if (!metrics_w_->write(metrics_out_)) spdlog::warn("grf/metrics: write of step {} failed", state_.step);
    for (int c = 1; c < answer_copies_; ++c) metrics_w_->write(metrics_out_);
    last_emitted_ = state_.step;
    ++emitted_;
    liveLine(false);
  }

  void takeStatus() {
    fdds::SampleInfo info;
    while (status_r_->take(status_in_, info)) {
      if (!info.valid_data) {
        auto it = status_instances_.find(info.instance_handle);
        if (it != status_instances_.end()) agents_[it->second] = msg::Stopping;
        continue;
      }
      if (!status_guard_.check(dds::checkStatus(status_in_, shape_), [&] { return "agent " + std::to_string(status_in_.id()); })) {
        continue;
      }
      status_instances_[info.instance_handle] = status_in_.id();
      agents_[status_in_.id()] = status_in_.state();
      agent_seen_[status_in_.id()] = true;
      agent_rejected_[status_in_.id()] = status_in_.samples_rejected();
    }
  }

  std::uint32_t agentsUp() const {
    std::uint32_t k = 0;
    for (auto s : agents_) k += dds::agentIsUp(s) ? 1 : 0;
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
    live_.show(fmt::format("step {}/{}  clusters {} (min {})  cohesion {:.3f}  collisions {}  agents {}/{}  "
                           "{:.0f} steps/s",
                           state_.step, scenario_.steps, metrics_.clusters, tracker_->minClusters(),
                           metrics_.cohesion, metrics_.collisions, agentsUp(), n_,
                           elapsed > 0 ? static_cast<double>(emitted_) / elapsed : 0.0));
  }

  int finish() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      ready_.store(false);
    }
    swarm_r_.reset();  // no callback touches it now (and mu_ is not held here: the callback takes it)
    liveLine(true);
    const bool interrupted = app::stopRequested() || !last_emitted_ || *last_emitted_ < scenario_.steps;
    RunSummary s;
    s.scenario = scenario_.name;
    s.seed = scenario_.seed;
    s.steps = last_emitted_.value_or(0);
    s.robots = n_;
    s.groups = scenario_.groupCount();
    s.min_clusters = tracker_ ? tracker_->minClusters() : 0;
    if (tracker_) {
      s.first_step_at_min = tracker_->firstStepAtMin();
      s.first_step_at_groups = tracker_->firstStepAtGroups();
    }
    s.final_metrics = metrics_;
    s.wall_s = first_frame_ ? std::chrono::duration<double>(Clock::now() - *first_frame_).count() : 0.0;
    s.robot_steps_per_s = s.wall_s > 0.0 ? static_cast<double>(s.steps) * s.robots / s.wall_s : 0.0;
    s.interrupted = interrupted;
    recording_.rejected_samples = swarm_guard_.counters().rejected;
    s.recording = recording_;
    s.controller = controllerName(scenario_.controller);
    int code = 0;
    try {
      if (metrics_csv_) metrics_csv_->flush();
      if (trajectory_csv_) trajectory_csv_->flush();
      if (!o_.out_dir.empty()) {
        writeSummaryJson((dir_ / "summary.json").string(), s);
        if (emitted_ > 0) writeSnapshotSvg((dir_ / "snapshot.svg").string(), state_, scenario_);
      }
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      code = 2;
    }
    metrics_csv_.reset();
    trajectory_csv_.reset();
    std::uint64_t agent_rejected = 0;
    for (const auto& [id, v] : agent_rejected_) agent_rejected += v;
    spdlog::info("summary: steps {} recorded {} first_step {} missing_poses {} stale_steps {} republished {} "
                 "min_clusters {} first_step_at_groups {} swarm samples: {}; agents reported {} rejected inputs{}",
                 s.steps, emitted_, recording_.first_step, recording_.missing_poses, recording_.stale_steps,
                 republished_, s.min_clusters,
                 s.first_step_at_groups ? std::to_string(*s.first_step_at_groups) : std::string("null"),
                 swarm_guard_.counters().summary(), agent_rejected, interrupted ? " [interrupted]" : "");
    if (metrics_w_) metrics_w_->waitForAcknowledgments(0.5);  // the world may wait for the last metrics
    status_r_.reset();
    metrics_w_.reset();
    swarm_r_.reset();
    world_r_.reset();
    hubs_.reset();
    if (code == 0 && world_gone_) code = 3;
    if (code == 0 && emitted_ == 0 && !app::stopRequested()) {
      spdlog::error("no step was received");
      code = 3;
    }
    return code;
  }

  MonitorOptions o_;
  app::StatusLine live_;
  Scenario scenario_;
  std::uint32_t n_ = 0;
  dds::SwarmShape shape_;
  bool run_over_ = false;
  bool world_gone_ = false;  // the world was lost and did not come back: exit code 3
  WorldWatch watch_{o_.world_wait_s};

  dds::Notifier notifier_;
  std::mutex mu_;                   // the run's state, between the main loop and the grf/swarm callback
  std::atomic<bool> ready_{false};  // the grf/swarm callback may run
  std::unique_ptr<dds::ParticipantHubs> hubs_;
  std::unique_ptr<dds::Reader<msg::WorldInfoPubSubType>> world_r_;
  std::unique_ptr<msg::WorldInfo> world_info_, world_in_;
  std::unique_ptr<dds::Reader<msg::SwarmStatePubSubType>> swarm_r_;
  std::unique_ptr<dds::Writer<msg::SwarmMetricsPubSubType>> metrics_w_;
  std::unique_ptr<dds::HubReader<msg::AgentStatusPubSubType>> status_r_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::uint32_t> status_instances_;
  std::vector<msg::AgentState> agents_;
  std::vector<bool> agent_seen_;
  std::map<std::uint32_t, std::uint64_t> agent_rejected_;

  std::unique_ptr<MetricsComputer> metrics_computer_;
  std::unique_ptr<RunTracker> tracker_;
  std::filesystem::path dir_;
  std::unique_ptr<MetricsCsvWriter> metrics_csv_;
  std::unique_ptr<TrajectoryCsvWriter> trajectory_csv_;

  std::optional<std::uint64_t> last_emitted_;
  std::uint8_t last_transmission_ = 0;  // of the grf/swarm sample of last_emitted_ answered last
  int answer_copies_ = 1;              // copies of the metrics the world asked for
  std::uint64_t emitted_ = 0;
  bool realtime_ = false;
  RunSummary::Recording recording_;
  std::optional<Clock::time_point> first_frame_;
  std::uint64_t republished_ = 0;

  dds::InputGuard world_guard_{std::string(dds::topics::kWorld)};
  dds::InputGuard swarm_guard_{std::string(dds::topics::kSwarm)};
  dds::InputGuard status_guard_{std::string(dds::topics::kStatus)};

  SwarmState state_;
  SwarmMetrics metrics_;
  msg::SwarmState swarm_in_, drain_in_;
  SwarmState incoming_;
  std::vector<bool> stale_, incoming_stale_;
  msg::AgentStatus status_in_;
  msg::SwarmMetrics metrics_out_;
};

}  // namespace

int runMonitor(const MonitorOptions& options) {
  MonitorNode node(options);
  return node.run();
}

}  // namespace grf::monitor
