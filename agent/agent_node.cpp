#include "agent_node.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "GrfTypesPubSubTypes.h"
#include "grf/agent/lifecycle.hpp"
#include "grf/agent/peer_neighbourhood.hpp"
#include "grf/agent/step_inputs.hpp"
#include "grf/app/signals.hpp"
#include "grf/controller.hpp"
#include "grf/dds/convert.hpp"
#include "grf/dds/participant.hpp"
#include "grf/dds/pubsub.hpp"
#include "grf/dds/qos.hpp"
#include "grf/dds/topics.hpp"
#include "grf/dds/validate.hpp"
#include "grf/dds/world_follower.hpp"
#include "grf/obstacles.hpp"
#include "grf/world.hpp"

namespace grf::agent {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = grf_msgs;
using Clock = std::chrono::steady_clock;
using dds::Reject;

class AgentNode {
 public:
  explicit AgentNode(const AgentOptions& o) : o_(o), id_(o.id) {}

  int run() {
    // Domain and transport first: from the file, or the defaults with --set on top.
    const Scenario boot = o_.scenario_file.empty() ? parseScenario("", "--set", o_.overrides)
                                                   : loadScenario(o_.scenario_file, o_.overrides);
    participant_ = std::make_unique<dds::Participant>(
        dds::ParticipantOptions{boot.run.transport, boot.run.domain, dds::participantName(dds::Role::Agent, id_),
                                dds::participantIdFor(dds::Role::Agent, id_, boot.run.domain), dds::Role::Agent, id_});
    follower_ = std::make_unique<dds::WorldFollower>(*participant_, &notifier_, o_.overrides, o_.world_wait_s);

    if (o_.scenario_file.empty()) {
      if (!follower_->waitForWorld(app::stopFlag(), onChange())) return finish(0);
      scenario_ = follower_->scenario();
      world_obstacles_ = follower_->obstacles();
    } else {
      scenario_ = boot;
      world_obstacles_ = scenario_.worldObstacles();
    }
    if (id_ >= scenario_.robotCount()) {
      spdlog::error("--id {} is not a robot of scenario '{}' ({} robots: ids 0..{})", id_, scenario_.name,
                    scenario_.robotCount(), scenario_.robotCount() - 1);
      return finish(2);
    }
    shape_ = dds::SwarmShape::of(scenario_);
    group_ = shape_.group_of[id_];
    source_ = o_.source.value_or(scenario_.run.source);
    if (source_ == NeighbourSource::Peer && transport::isStar(scenario_.run.transport)) {
      spdlog::error(
          "--source peer needs agents to reach each other, and run.transport '{}' lets them discover only "
          "the world and the monitor: run with --set run.transport=udp (or shm, discovery)",
          scenario_.run.transport);
      return finish(2);
    }
    if (source_ == NeighbourSource::Peer && needsGlobalView(scenario_)) {
      // Peer mode's neighbourhood is the range-limited box around the robot.
      spdlog::error(
          "controller {} needs every robot in its neighbourhood, and --source peer gives only those in sensing "
          "range: run with --source sensing",
          controllerName(scenario_.controller));
      return finish(2);
    }
    if (source_ == NeighbourSource::Peer && controllerSendsMessages(scenario_)) {
      // Peers' grf/state carries no messages and no own position.
      spdlog::error(
          "controller {} needs its own position and its neighbours' messages, which only the world's grf/sensing "
          "carries: run with --source sensing",
          controllerName(scenario_.controller));
      return finish(2);
    }
    try {
      checkDistributedController(scenario_);
    } catch (const ScenarioError& e) {
      spdlog::error("{}", e.what());
      return finish(2);
    }
    realtime_ = isRealTime(scenario_.run.mode);
    controller_ = makeController(scenario_);
    lifecycle_ = Lifecycle(realtime_ ? scenario_.run.command_deadline_s : scenario_.run.command_timeout_s);
    createEndpoints();
    spdlog::info("robot {} (group {}) of '{}': {} robots, {}, neighbours from {}", id_, group_, scenario_.name,
                 scenario_.robotCount(), runModeLabel(scenario_.run.mode), neighbourSourceName(source_));
    if (follower_->info() && !sourceAgreesWithWorld()) return finish(exit_code_);
    loop();
    return finish(exit_code_);
  }

 private:
  // ---- setup ------------------------------------------------------------------------------------

  dds::WorldFollower::OnChange onChange() {
    return [this](WorldWatch::Change c) { onWorldChange(c); };
  }

  void takeWorldInfo() {
    const dds::WorldFollower::Taken t = follower_->take(onChange());
    // A restarted world may resume from an earlier step: answer every step again.
    if (t.taken_over) inputs_.forget();
    if (t.first && !o_.scenario_file.empty() && follower_->info()->robot_count() != scenario_.robotCount()) {
      spdlog::warn("the world's run has {} robots, --scenario {} has {}", follower_->info()->robot_count(),
                   o_.scenario_file, scenario_.robotCount());
    }
    if (t.first) sourceAgreesWithWorld();
  }

  // A world and agents that take neighbours from different places never meet (a world that
  // sends sensing waits for sensing readers that never come, agents in peer mode wait for poses
  // that never come): said at once, here (exit 2) and by the world, which reads this agent's
  // source on grf/status and ends the run naming its robot. Compared with the world's own
  // scenario (its grf/world sample without this agent's --set).
  bool sourceAgreesWithWorld() {
    NeighbourSource world_source = source_;
    try {
      world_source = dds::scenarioFromWorldInfo(*follower_->info()).run.source;
    } catch (const std::exception&) {
      return true;  // not reached: the follower parsed the sample before it followed it
    }
    if (world_source == source_) return true;
    spdlog::error(
        "the world takes neighbours from {}, this agent from {}{}: every process of a run needs the same run.source "
        "(grf-launch --source sets it for all)",
        neighbourSourceName(world_source), neighbourSourceName(source_),
        o_.source ? " (--source)" : " (its run.source)");
    exit_code_ = 2;
    run_over_ = true;
    source_mismatch_ = true;
    return false;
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
    cmd_w_ = std::make_unique<dds::Writer<msg::VelocityCommandPubSubType>>(
        p, dds::topics::kCmd, dds::writerQos(dds::TopicKind::Cmd, qs), &notifier_, own);
    const std::string me = std::to_string(id_);
    if (source_ == NeighbourSource::Sensing) {
      // Only this robot's samples: its robot partition, and in it a content filter on the key
      // (evaluated at the world's writer of that partition).
      auto* cft = p.filteredTopic(p.topic<msg::SensingPubSubType>(dds::topics::kSensing), "grf/sensing/robot" + me,
                                  "robot_id = %0", {me});
      sensing_r_ = std::make_unique<dds::Reader<msg::SensingPubSubType>>(
          p, cft, dds::readerQos(dds::TopicKind::Sensing, qs), &notifier_, [this] { onInput(); },
          dds::topics::robotPartition(id_));
    } else {
      auto* pose_cft = p.filteredTopic(p.topic<msg::RobotStatePubSubType>(dds::topics::kPose), "grf/pose/robot" + me,
                                       "id = %0", {me});
      pose_r_ = std::make_unique<dds::Reader<msg::RobotStatePubSubType>>(
          p, pose_cft, dds::readerQos(dds::TopicKind::Pose, qs), &notifier_, [this] { onInput(); },
          dds::topics::robotPartition(id_));
      state_w_ = std::make_unique<dds::Writer<msg::RobotStatePubSubType>>(
          p, dds::topics::kState, dds::writerQos(dds::TopicKind::State, qs), &notifier_, own);
      // The range-limited neighbourhood, filtered by the middleware: a box of half side
      // lambda + margin around the pose (first guess: the scenario's initial pose).
      peers_ = std::make_unique<PeerNeighbourhood>(scenario_.model, world_obstacles_,
                                                   PeerSettings{id_, group_, scenario_.robotCount(), o_.box_margin,
                                                                o_.peer_wait_s, realtime_, scenario_.run.rate_hz},
                                                   initialState(scenario_).robots[id_].position);
      state_cft_ = p.filteredTopic(p.topic<msg::RobotStatePubSubType>(dds::topics::kState), "grf/state/near" + me,
                                   kBoxFilterExpression, boxFilterParameters(peers_->box()));
      state_r_ = std::make_unique<dds::Reader<msg::RobotStatePubSubType>>(
          p, state_cft_, dds::readerQos(dds::TopicKind::State, qs), &notifier_, [this] { onInput(); },
          dds::topics::kAnyRobotPartition);
    }
    nb_.self_id = id_;
    nb_.self_group = group_;
  }

  // ---- the loop ---------------------------------------------------------------------------------

  // Runs in the DDS thread that received an input sample: the answer is computed and published
  // right there (no hand-over to the main thread). Before the endpoints are complete the main
  // loop picks inputs up instead.
  void onInput() {
    // Our own grf/state sample is delivered to our own state reader synchronously, inside our
    // write, in this very thread (intra-process delivery), while mu_ is held: the sample is
    // taken by the caller's loop, so there is nothing to do here (and locking would deadlock).
    if (t_in_inputs) return;
    std::lock_guard<std::mutex> lock(mu_);
    // Checked under the lock: finish() clears it under the lock before it deletes the readers.
    // (Before the loop starts, inputs wait for the next sample: nothing is sent to us before
    // we are Running.)
    if (!ready_.load()) return;
    t_in_inputs = true;
    processInputs();
    t_in_inputs = false;
  }
  static thread_local bool t_in_inputs;

  void processInputs() {
    if (source_ == NeighbourSource::Sensing) {
      takeSensing();
    } else {
      takePeerInputs();
      answerPeerStep();
    }
  }

  bool endpointsMatched() const {
    if (cmd_w_->matched() < 1) return false;
    if (source_ == NeighbourSource::Sensing) return sensing_r_->matched() >= 1;
    const int peers = static_cast<int>(scenario_.robotCount()) - 1;
    // Every peer's state writer and reader (each agent's own writer matches its own reader too).
    return pose_r_->matched() >= 1 && state_r_->matched() >= peers && state_w_->matched() >= peers;
  }

  std::string matchReport() const {
    std::string r = "grf/cmd writer " + std::to_string(cmd_w_->matched()) + " reader(s)";
    if (source_ == NeighbourSource::Sensing) return r + ", grf/sensing reader " + std::to_string(sensing_r_->matched());
    return r + ", grf/pose reader " + std::to_string(pose_r_->matched()) + ", grf/state reader " +
           std::to_string(state_r_->matched()) + " writer " + std::to_string(state_w_->matched());
  }

  static constexpr std::chrono::seconds kMatchReportPeriod{10};

  void loop() {
    next_match_report_ = Clock::now() + kMatchReportPeriod;
    auto next_status = Clock::now();
    ready_.store(true);
    while (!app::stopRequested() && !run_over_) {
      const auto seen = notifier_.generation();
      std::unique_lock<std::mutex> lock(mu_);
      takeWorldInfo();
      follower_->poll(onChange());
      if (run_over_) break;
      if (lifecycle_.state() == AgentState::Starting && endpointsMatched()) {
        lifecycle_.endpointsMatched();
        next_status = Clock::now();
      } else if (lifecycle_.state() == AgentState::Starting && Clock::now() >= next_match_report_) {
        // What is still missing, for whoever reads this agent's log while the world waits.
        spdlog::info("endpoints not all matched yet: {}", matchReport());
        next_match_report_ = Clock::now() + kMatchReportPeriod;
      }
      // Inputs are taken in their callbacks only: Fast DDS runs a callback holding its reader's
      // lock, and the callback then takes mu_, so taking those readers here with mu_ held would
      // deadlock. What the main loop does for inputs is the end of a peer-mode wait.
      if (source_ == NeighbourSource::Peer) answerPeerStep();
      const auto now = Clock::now();
      checkStale(now);
      if (now >= next_status || lifecycle_.changed()) {
        publishStatus();
        next_status =
            now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.status_period_s));
      }
      auto wait = untilNextDuty(next_status);
      if (lifecycle_.state() == AgentState::Starting)
        wait = std::min<Clock::duration>(wait, std::max<Clock::duration>(next_match_report_ - now, {}));
      lock.unlock();
      if (source_ == NeighbourSource::Peer) applyBox();
      notifier_.wait(seen, wait);
    }
  }

  // How long the main loop may sleep (called with mu_ held): until the next status sample or
  // the moment the inputs would turn stale, unless something needs polling (a lost world's
  // wait, peer mode's box, a pending peer step). Everything else wakes it through the notifier.
  // Waking only for its duties matters at scale: hundreds of idle agents polling at 10 Hz kept
  // 2 cores busy while a large swarm was still starting.
  Clock::duration untilNextDuty(Clock::time_point next_status) const {
    const auto now = Clock::now();
    auto until = next_status;
    if (const auto stale_at = lifecycle_.staleAt()) until = std::min(until, *stale_at + std::chrono::milliseconds(1));
    auto wait = std::max<Clock::duration>(until - now, Clock::duration::zero());
    if (follower_->watch().lost() || source_ == NeighbourSource::Peer)
      wait = std::min<Clock::duration>(wait, std::chrono::milliseconds(100));
    if (peers_ && peers_->pending()) wait = std::min<Clock::duration>(wait, std::chrono::milliseconds(1));
    return wait;
  }

  // What the world's comings and goings mean here (called with mu_ held, or before the loop).
  void onWorldChange(WorldWatch::Change c) {
    using C = WorldWatch::Change;
    if (c == C::None || c == C::Found) return;
    const WorldWatch& watch = follower_->watch();
    const std::string what = watch.describe(c);
    if (c == C::Lost) {
      // In real time a robot moves on its last command: stop it. In lock-step nothing moves
      // without the world, and a zero command could answer a step whose real answer was lost
      // (a world that only looked lost, at 30 % loss: the run diverged, measured).
      spdlog::warn("{}; {}", what, realtime_ ? "commanding zero velocity" : "lock-step, so nothing moves");
      if (cmd_w_ && realtime_) publishCommand(inputs_.lastStep().value_or(0), {0.0, 0.0});
    } else if (c == C::GaveUp) {
      spdlog::error("{}", what);
      exit_code_ = 3;
    } else {
      spdlog::info("{}", what);
    }
    // A restarted world may resume from an earlier step: every step is answered again (the
    // controller is a function of the step's inputs, so the answers are the same).
    if (c == C::Back) inputs_.forget();
    if (watch.over()) run_over_ = true;
  }

  void checkStale(Clock::time_point now) {
    if (lifecycle_.check(now) == Lifecycle::Change::BecameStale && realtime_) {
      // No fresh input: command a stop rather than let the last velocity run on.
      publishCommand(inputs_.lastStep().value_or(0), {0.0, 0.0});
      spdlog::warn("no input for {} s: commanding zero velocity", lifecycle_.staleAfterSeconds());
    }
  }

  // ---- sensing mode -----------------------------------------------------------------------------

  void takeSensing() {
    fdds::SampleInfo info;
    while (sensing_r_->take(sensing_in_, info)) {
      if (!info.valid_data) continue;
      Reject r = dds::checkSensing(sensing_in_, shape_, id_);
      const int copies = 1 + sensing_in_.extra_copies();
      if (r == Reject::None) {
        // A later transmission of the step answered last: the world did not get our answer,
        // the same again. The same transmission again is one more copy of an input already
        // answered (lossy links get several, world_node.cpp).
        const InputAction action = inputs_.onSensing(sensing_in_.step(), sensing_in_.transmission());
        if (action == InputAction::Repeat) repeat(sensing_in_.step(), sensing_in_.transmission(), copies);
        if (action == InputAction::Repeat || action == InputAction::IgnoreCopy) continue;
        if (action == InputAction::Stale) r = Reject::StaleStep;
      }
      if (!sensing_guard_.check(r, [&] { return "step " + std::to_string(sensing_in_.step()); })) continue;
      lifecycle_.noteInput(Clock::now());
      dds::fromMsg(sensing_in_, group_, nb_);
      answer(sensing_in_.transmission(), copies);
    }
  }

  // Runs the controller on nb_ and publishes the command for nb_.step.
  // `transmission`: of the input answered, echoed to the world (its resend timer learns from
  // the answers to first transmissions only).
  // `copies`: how many times to send it (the world asks for more on a lossy link).
  void answer(std::uint8_t transmission = 0, int copies = 1) {
    if (spdlog::should_log(spdlog::level::trace)) {
      std::string ids;
      for (const auto& n : nb_.neighbours)
        ids += fmt::format(" {}({:.17g},{:.17g})", n.id, n.rel_position.x, n.rel_position.y);
      spdlog::trace("step {} own v ({:.17g},{:.17g}) neighbours:{} obstacles {} segments {} circles", nb_.step,
                    nb_.own_velocity.x, nb_.own_velocity.y, ids, nb_.obstacles.segments.size(),
                    nb_.obstacles.circles.size());
    }
    const auto t0 = Clock::now();
    const Vec2 v = controller_->nextVelocity(nb_);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    sampler_total_us_ += us;
    sampler_max_us_ = std::max(sampler_max_us_, us);
    ++sampler_calls_;
    publishCommand(nb_.step, v, transmission, copies);
  }

  // A repeated input of a step already answered: the world lost the command (or the input
  // was duplicated); send the same command again, without recomputing it, twice: the link is
  // lossy (the world re-sends its inputs twice for the same reason, world_node.cpp).
  void repeat(std::uint64_t step, std::uint8_t transmission = 0, int copies = 2) {
    ++repeats_;
    if (commands_published_ > 0 && cmd_out_.step() == step) {
      cmd_out_.transmission(transmission);
      for (int c = 0; c < copies; ++c) cmd_w_->write(cmd_out_);
    }
  }

  void publishCommand(std::uint64_t step, Vec2 v, std::uint8_t transmission = 0, int copies = 1) {
    cmd_out_.robot_id(id_);
    cmd_out_.step(step);
    cmd_out_.transmission(transmission);
    cmd_out_.vx(v.x);
    cmd_out_.vy(v.y);
    // The controller's message for its neighbours (gossip), relayed by the world.
    const std::span<const double> message = controller_ ? controller_->message() : std::span<const double>();
    cmd_out_.message().assign(message.begin(), message.end());
    if (cmd_w_->write(cmd_out_)) {
      ++commands_published_;
    } else {
      spdlog::warn("grf/cmd: write of step {} failed", step);
    }
    for (int c = 1; c < copies; ++c) cmd_w_->write(cmd_out_);
  }

  // ---- peer mode --------------------------------------------------------------------------------

  void takePeerInputs() {
    fdds::SampleInfo info;
    while (pose_r_->take(pose_in_, info)) {
      if (!info.valid_data) continue;
      Reject r = dds::checkRobotState(pose_in_, shape_);
      if (r == Reject::None && pose_in_.id() != id_) r = Reject::UnknownId;
      if (r == Reject::None) {
        const InputAction action = inputs_.onPose(pose_in_.step());
        if (action == InputAction::Repeat) {
          if (state_w_->write(state_out_)) ++states_published_;  // peers may have missed it too
          repeat(pose_in_.step());
          continue;
        }
        if (action == InputAction::Stale) r = Reject::StaleStep;
      }
      if (!pose_guard_.check(r, [&] { return "step " + std::to_string(pose_in_.step()); })) continue;
      lifecycle_.noteInput(Clock::now());
      spdlog::trace("own pose step {} ({:.17g},{:.17g})", pose_in_.step(), pose_in_.x(), pose_in_.y());
      const RobotState own = dds::fromMsg(pose_in_);
      const bool box_moved = peers_->onOwnPose(own, pose_in_.step(), Clock::now());
      // Tell the peers first, so that their answers for this step can use it.
      dds::toMsg(own, pose_in_.step(), dds::nowNs(), state_out_);
      if (state_w_->write(state_out_)) ++states_published_;
      if (box_moved) {
        box_pending_ = true;  // applied by the main loop: see applyBox()
        notifier_.notify();
      }
    }
    while (state_r_->take(state_in_, info)) {
      if (!info.valid_data) continue;
      if (state_in_.id() == id_) continue;  // our own state comes back through our own box
      Reject r = dds::checkWriter(dds::checkRobotState(state_in_, shape_), info.publication_handle, state_in_.id());
      if (r == Reject::None && !peers_->onPeer(state_in_.id(), state_in_.step(), dds::fromMsg(state_in_))) {
        r = Reject::StaleStep;
      }
      if (!state_guard_.check(r, [&] {
            return "robot " + std::to_string(state_in_.id()) + " step " + std::to_string(state_in_.step());
          })) {
        continue;
      }
      spdlog::trace("state of {} step {} ({:.17g},{:.17g})", state_in_.id(), state_in_.step(), state_in_.x(),
                    state_in_.y());
    }
  }

  // Sets the filter's new box. Not from a DDS callback: set_expression_parameters takes Fast DDS's
  // discovery lock, and a callback holds its reader's lock, which discovery takes in the other
  // order (a deadlock, seen here). Not with mu_ held either (callbacks of the state reader wait
  // for mu_ while holding that reader's lock, which set_expression_parameters needs).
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
      spdlog::warn("grf/state: cannot update the content filter's box");
    }
  }

  void answerPeerStep() {
    const std::optional<std::uint64_t> t = peers_->due(Clock::now());
    if (!t) return;
    peers_->build(*t, nb_);
    answer();
  }

  // ---- status -----------------------------------------------------------------------------------

  dds::RejectCounters inputCounters() const {
    dds::RejectCounters c = sensing_guard_.counters();
    c += pose_guard_.counters();
    c += state_guard_.counters();
    if (follower_) c += follower_->counters();
    return c;
  }

  PeerCounters peerCounters() const { return peers_ ? peers_->counters() : PeerCounters{}; }

  void publishStatus() {
    if (!status_w_) return;
    const dds::RejectCounters c = inputCounters();
    status_out_.id(id_);
    status_out_.group(group_);
    status_out_.state(dds::toMsg(lifecycle_.state()));
    status_out_.last_step(inputs_.lastStep().value_or(0));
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
    status_out_.commands_published(commands_published_);
    status_out_.states_published(states_published_);
    const PeerCounters pc = peerCounters();
    status_out_.peer_received(pc.received);
    status_out_.peer_outside_box(pc.outside_box);
    status_out_.peer_in_range(pc.in_range);
    status_out_.source(dds::toMsg(source_));
    status_w_->write(status_out_);
    lifecycle_.markReported();
  }

  // At the end of a run the agents leave after the world and the monitor. A Fast DDS 2.9
  // participant that removes a leaving participant while that one's lease check fires aborts
  // (an assertion in PDP::check_remote_participant_liveliness: the proxy was cleared under it;
  // seen in grf-world as 300 agents left at once). A participant being deleted stops its event
  // and receive threads before anything else, so by the time the world and the monitor have
  // left, the agents' departures can no longer race with their lease checks. Bounded: a world
  // or monitor that lingers only delays this exit.
  void leaveLast() {
    const auto limit = Clock::now() + std::chrono::seconds(5);
    auto others = [this] {
      return participant_->peersNamed(dds::participantName(dds::Role::World)) +
             participant_->peersNamed(dds::participantName(dds::Role::Monitor));
    };
    while (others() > 0 && Clock::now() < limit) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (others() > 0) spdlog::debug("the world or the monitor still there after 5 s: leaving anyway");
  }

  int finish(int code) {
    // Inputs first. ready_ is cleared under the lock, so no callback is inside processInputs()
    // when the readers go (and none enters it after); the readers are deleted without the lock,
    // which their callbacks take.
    {
      std::lock_guard<std::mutex> lock(mu_);
      ready_.store(false);
    }
    sensing_r_.reset();
    state_r_.reset();
    pose_r_.reset();
    if (status_w_) {
      lifecycle_.stopping();
      if (realtime_ && cmd_w_ && inputs_.lastStep()) publishCommand(*inputs_.lastStep(), {0.0, 0.0});
      // A source that disagrees with the world's: make sure the world hears it (our source is in
      // the status) before we go, so that it ends the run too instead of waiting for us.
      if (source_mismatch_) {
        const auto limit = Clock::now() + std::chrono::seconds(3);
        while (status_w_->matched() < 1 && Clock::now() < limit)
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      publishStatus();
      status_w_->waitForAcknowledgments(source_mismatch_ ? 2.0 : 0.2);
    }
    const dds::RejectCounters c = inputCounters();
    const PeerCounters pc = peerCounters();
    // One summary line, in a fixed format tests and tools can read.
    spdlog::info(
        "summary: id {} last_step {} commands {} sampler_mean_us {:.1f} sampler_max_us {:.1f} received {} rejected {} "
        "non_finite {} unknown_id {} unknown_group {} oversize {} stale_step {} duplicate {} invalid {} "
        "states_published {} peer_received {} peer_outside_box {} peer_in_range {} box_updates {} repeats {} "
        "copies_ignored {}",
        id_, inputs_.lastStep() ? std::to_string(*inputs_.lastStep()) : std::string("none"), commands_published_,
        sampler_calls_ ? sampler_total_us_ / static_cast<double>(sampler_calls_) : 0.0, sampler_max_us_, c.received,
        c.rejected, c.non_finite, c.unknown_id, c.unknown_group, c.oversize, c.stale_step, c.duplicate, c.invalid,
        states_published_, pc.received, pc.outside_box, pc.in_range, box_updates_, repeats_, inputs_.copiesIgnored());
    if (follower_ && follower_->watch().ended()) leaveLast();
    // Endpoints before the participant (a filtered topic's readers before the filter).
    state_w_.reset();
    // A whole swarm leaves at once when the run ends; each leaving participant locks the
    // shared-memory port of every other one to say so. On a loaded machine that contention
    // outlasted Fast DDS's 2 s interprocess lock timeout (an uncaught boost interprocess_exception
    // in one of 51 agents, measured): spread the departures over ~0.3 s.
    if (scenario_.robotCount() > 16) std::this_thread::sleep_for(std::chrono::milliseconds(15 * (id_ % 20)));
    cmd_w_.reset();
    status_w_.reset();
    follower_.reset();
    participant_.reset();
    return code;
  }

  AgentOptions o_;
  std::uint32_t id_;
  Scenario scenario_;
  ObstacleSet world_obstacles_;
  dds::SwarmShape shape_;
  std::uint32_t group_ = 0;
  NeighbourSource source_ = NeighbourSource::Sensing;
  bool realtime_ = false;
  Lifecycle lifecycle_{1.0};  // replaced once the scenario is known
  StepInputs inputs_;
  std::unique_ptr<VelocityController> controller_;
  int exit_code_ = 0;
  bool run_over_ = false;
  bool source_mismatch_ = false;  // the world takes neighbours from elsewhere: exit 2

  dds::Notifier notifier_;
  std::mutex mu_;                   // everything below, between the main loop and input callbacks
  std::atomic<bool> ready_{false};  // the input callbacks may run
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::WorldFollower> follower_;
  std::unique_ptr<dds::Writer<msg::AgentStatusPubSubType>> status_w_;
  std::unique_ptr<dds::Writer<msg::VelocityCommandPubSubType>> cmd_w_;
  std::unique_ptr<dds::Reader<msg::SensingPubSubType>> sensing_r_;
  std::unique_ptr<dds::Reader<msg::RobotStatePubSubType>> pose_r_;
  std::unique_ptr<dds::Writer<msg::RobotStatePubSubType>> state_w_;
  std::unique_ptr<dds::Reader<msg::RobotStatePubSubType>> state_r_;
  fdds::ContentFilteredTopic* state_cft_ = nullptr;

  // Peer mode.
  std::unique_ptr<PeerNeighbourhood> peers_;
  bool box_pending_ = false;  // the box moved: applyBox() sets the filter's parameters

  // Counters.
  dds::InputGuard sensing_guard_{std::string(dds::topics::kSensing)};
  dds::InputGuard pose_guard_{std::string(dds::topics::kPose)};
  dds::InputGuard state_guard_{std::string(dds::topics::kState)};
  std::uint64_t commands_published_ = 0, states_published_ = 0;
  std::uint64_t box_updates_ = 0, repeats_ = 0;
  Clock::time_point next_match_report_{};
  double sampler_total_us_ = 0.0, sampler_max_us_ = 0.0;
  std::uint64_t sampler_calls_ = 0;

  // Reused buffers.
  Neighbourhood nb_;
  msg::Sensing sensing_in_;
  msg::RobotState pose_in_, state_in_, state_out_;
  msg::VelocityCommand cmd_out_;
  msg::AgentStatus status_out_;
};

thread_local bool AgentNode::t_in_inputs = false;

}  // namespace

int runAgent(const AgentOptions& options) {
  AgentNode node(options);
  return node.run();
}

}  // namespace grf::agent
