#include "grf/simulation.hpp"

#include <algorithm>

#include "grf/world.hpp"

namespace grf {
namespace {
constexpr std::uint32_t kChunk = 2;  // the fewest robots a worker takes at a time

std::uint64_t packRange(std::uint32_t front, std::uint32_t back) {
  return (static_cast<std::uint64_t>(back) << 32) | front;
}
}  // namespace

Simulation::Simulation(const Scenario& scenario, unsigned threads)
    : scenario_(scenario),
      state_(initialState(scenario)),
      sensing_(scenario.model, scenario.noise, scenario.worldObstacles(), scenario.seed, needsGlobalView(scenario)),
      metrics_computer_(scenario.metrics, scenario.groupCount()),
      threads_(std::max(1u, threads)),
      ranges_(std::make_unique<RobotRangeWord[]>(threads_)),
      done_(threads_) {
  // One set on one thread (no view to integrate), as before there were two.
  for (unsigned c = 0; c < (threads_ > 1 ? 2u : 1u); ++c) commands_[c].resize(state_.robots.size());
  controller_per_robot_ = controllerKeepsState(scenario_);
  // A robot decided twice for one step (early, then again after a metrics-only phase reset the
  // ranges) must give the same velocity: so only controllers that keep nothing of a robot.
  early_start_ = threads_ > 1 && !controller_per_robot_;
  // Per worker, each worker makes its own (below, in its thread): the allocator then takes its
  // scratch space from that thread's arena, so no two workers write into one cache line. Made
  // one after another here, two samplers shared lines and a 300-robot run took 10 % longer on
  // two threads.
  controllers_.resize(controller_per_robot_ ? state_.robots.size() : threads_);
  for (std::size_t c = 0; c < (controller_per_robot_ ? controllers_.size() : 1); ++c) {
    controllers_[c] = makeController(scenario_);
  }
  if (controller_per_robot_ && controllerSendsMessages(scenario_)) {
    // What each robot's controller says before its first step: its neighbours read it at step 0.
    messages_.resize(state_.robots.size());
    for (std::size_t i = 0; i < messages_.size(); ++i) copyMessage(*controllers_[i], messages_[i]);
    sensing_.setMessages(&messages_);
    sequential_ = scenario_.controller == Controller::PsoOrca && scenario_.pso.update == PsoUpdate::Sequential;
    copies_messages_ = !sequential_;
    if (copies_messages_) next_messages_.resize(messages_.size());
  }
  buffers_.resize(threads_);
  buffers_[0] = std::make_unique<WorkerBuffer>();
  for (unsigned w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { workerLoop(w); });
  sensing_.update(state_);
  runPhase(true, !sequential_ && state_.step < scenario_.steps);
}

Simulation::~Simulation() {
  stopping_.store(true);
  start_.post();
  for (auto& t : workers_) t.join();
}

void Simulation::work(unsigned worker) {
  syncView(worker, state_.step, phase_decide_);
  if (phase_metrics_) workMetrics(worker);
  if (phase_decide_) decideRobots(worker, state_.step);
}

void Simulation::decideRobots(unsigned worker, std::uint64_t step) {
  const SensingModel& sensing = sensingOf(worker);
  std::vector<Vec2>& commands = commandsFor(step);
  Neighbourhood& nb = buffers_[worker]->nb;
  // Read once: perf put 3.7 % of a two-thread run's samples on a load per robot from the array
  // of controllers (a stall in both threads), probably because the array shares its cache line
  // with whatever the allocator put beside it, such as controller 0, which the main thread writes.
  VelocityController* const own = controller_per_robot_ ? nullptr : controllers_[worker].get();
  for (;;) {
    const auto [begin, end] = takeRobots(worker);
    if (begin == end) break;
    for (std::uint32_t i = begin; i < end; ++i) {
      sensing.sense(i, nb);
      // A robot's own controller is used by one worker at a time: the barriers order the steps.
      VelocityController& controller = own != nullptr ? *own : *controllers_[i];
      commands[i] = controller.nextVelocity(nb);
      // Into the next step's copies: this step's are still read by the others' sensing.
      if (copies_messages_) copyMessage(controller, next_messages_[i]);
    }
  }
}

bool Simulation::decidesEarly(std::uint64_t decided_step) const {
  return early_start_ && decided_step + 1 < scenario_.steps;
}

void Simulation::decideEarly(unsigned worker, std::uint64_t step) {
  syncView(worker, step, true);
  resetRange(worker);
  decideRobots(worker, step);
}

void Simulation::syncView(unsigned worker, std::uint64_t now, bool sense) {
  if (worker == 0) return;  // the main thread reads state_ and sensing_ themselves
  if (!buffers_[worker]->view) buffers_[worker]->view = std::make_unique<WorkerView>();
  WorkerView& view = *buffers_[worker]->view;
  const std::size_t n = state_.robots.size();
  if (view.state.step + 1 == now && view.state.robots.size() == n) {
    // The velocities the main thread integrates state_ with; this phase writes the other set.
    integrate(view.state, commandsFor(view.state.step), scenario_);
  } else if (view.state.step != now || view.state.robots.size() != n) {
    // The first phase, phases skipped (no metrics, no decisions), or a view an early start
    // took ahead of a metrics-only phase. Only in a phase: state_ is not written during one.
    view.state = state_;
  }
  if (sense && view.sensed_step != now) {
    if (!view.sensing) view.sensing.emplace(sensing_);
    view.sensing->update(view.state);
    view.sensed_step = now;
  }
}

const SwarmState& Simulation::stateOf(unsigned worker) const {
  return worker == 0 ? state_ : buffers_[worker]->view->state;
}

const SensingModel& Simulation::sensingOf(unsigned worker) const {
  return worker == 0 ? sensing_ : *buffers_[worker]->view->sensing;
}

void Simulation::resetRange(unsigned worker) {
  // The robots' count only: state_.robots is never resized after construction, so an early
  // worker may read it while the main thread integrates.
  const std::uint64_t n = state_.robots.size();
  ranges_[worker].word.store(packRange(static_cast<std::uint32_t>(n * worker / threads_),
                                       static_cast<std::uint32_t>(n * (worker + 1) / threads_)),
                             std::memory_order_relaxed);
}

// Guided: a chunk is the rest of its range over 2 x threads, at least kChunk, so chunks shrink
// as the phase ends (the workers finish together) and the words are updated a few dozen times
// a step, not n / kChunk (10 000 robots: 2 500 updates, each moving its cache line between
// cores). A worker's own range from the front, then the others' from the back.
Simulation::RobotRange Simulation::takeRobots(unsigned worker) {
  for (unsigned k = 0; k < threads_; ++k) {
    const unsigned w = (worker + k) % threads_;
    const bool own = k == 0;
    std::atomic<std::uint64_t>& word = ranges_[w].word;
    std::uint64_t cur = word.load(std::memory_order_relaxed);
    for (;;) {
      const auto front = static_cast<std::uint32_t>(cur), back = static_cast<std::uint32_t>(cur >> 32);
      if (front >= back) break;
      const std::uint32_t rest = back - front;
      const std::uint32_t chunk = std::min(rest, std::max(kChunk, rest / (2 * threads_)));
      const RobotRange taken = own ? RobotRange{front, front + chunk} : RobotRange{back - chunk, back};
      const std::uint64_t next = own ? packRange(taken.end, back) : packRange(front, taken.begin);
      if (word.compare_exchange_weak(cur, next, std::memory_order_relaxed)) return taken;
    }
  }
  return {0, 0};
}

void Simulation::workMetrics(unsigned worker) {
  const std::uint32_t tasks = 1 + metrics_computer_.groups();
  for (;;) {
    const std::uint32_t t = next_task_.fetch_add(1, std::memory_order_relaxed);
    if (t >= tasks) break;
    if (t == 0) {
      metrics_computer_.clusterPass(stateOf(worker), metrics_);
    } else {
      metrics_computer_.groupPairs(stateOf(worker), t - 1, metrics_, buffers_[worker]->pairs);
    }
  }
}

void Simulation::workerLoop(unsigned worker) {
  // Before the first phase, which only this thread reads them in. The scenario made controller
  // 0 already, so this one does not throw.
  if (!controller_per_robot_) controllers_[worker] = makeController(scenario_);
  buffers_[worker] = std::make_unique<WorkerBuffer>();
  std::uint32_t phase = 0;
  for (;;) {
    phase = start_.wait(phase);
    if (stopping_.load()) return;
    work(worker);
    // Read before the barrier: after it the main thread writes the next phase's.
    const bool early = phase_decide_ && decidesEarly(state_.step);
    const std::uint64_t next = state_.step + 1;
    done_.arriveAndWait();
    if (early) decideEarly(worker, next);
  }
}

void Simulation::runPhase(bool metrics, bool decide) {
  if (!metrics && !decide) return;
  if (metrics) metrics_computer_.begin(state_, metrics_);
  phase_metrics_ = metrics;
  phase_decide_ = decide;
  next_task_.store(0, std::memory_order_relaxed);
  // The workers started on their own ranges at the end of the last phase if it decided the
  // step before this one (decideEarly, the same rule on both sides); otherwise all start here.
  const bool started_early =
      decide && last_decided_phase_ && *last_decided_phase_ + 1 == state_.step && decidesEarly(*last_decided_phase_);
  if (decide) {
    for (unsigned w = 0; w < (started_early ? 1 : threads_); ++w) resetRange(w);
  }
  if (!workers_.empty()) start_.post();
  work(0);
  if (!workers_.empty()) done_.arriveAndWait();
  if (metrics) metrics_computer_.end(metrics_);
  last_decided_phase_ = decide ? std::optional<std::uint64_t>(state_.step) : std::nullopt;
  if (decide) {
    decided_step_ = state_.step;
    // Synchronous: this step's messages are read at the next step.
    if (copies_messages_) messages_.swap(next_messages_);
  }
}

void Simulation::copyMessage(const VelocityController& controller, std::vector<double>& to) {
  const std::span<const double> m = controller.message();
  to.assign(m.begin(), m.end());
}

void Simulation::computeMetrics() {
  if (metrics_.step != state_.step) runPhase(true, false);
}

void Simulation::step(bool with_metrics) {
  if (sequential_) {
    // The published PSO's order: robots one by one in index order, each seeing the messages
    // its lower-index neighbours published a moment ago (one thread: the order is the rule).
    Neighbourhood& nb = buffers_[0]->nb;
    for (std::uint32_t i = 0; i < state_.robots.size(); ++i) {
      sensing_.sense(i, nb);
      commandsFor(state_.step)[i] = controllers_[i]->nextVelocity(nb);
      copyMessage(*controllers_[i], messages_[i]);
    }
  } else if (decided_step_ != state_.step) {
    runPhase(false, true);  // decided ahead unless the previous step was the scenario's last
  }
  integrate(state_, commandsFor(state_.step), scenario_);
  sensing_.update(state_);
  // The metrics of the new state and the robots' next velocities from it, in one parallel
  // phase: both only read the state, so the metrics run beside the robots instead of after
  // them. The last step of the scenario decides nothing ahead (a run that stops earlier wastes
  // one step's decisions, which nothing reads).
  runPhase(with_metrics, !sequential_ && state_.step < scenario_.steps);
}

}  // namespace grf
