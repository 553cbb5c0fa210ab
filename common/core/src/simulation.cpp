#include "grf/simulation.hpp"

#include <algorithm>

#include "grf/world.hpp"

namespace grf {
namespace {
constexpr std::uint32_t kChunk = 4;  // the fewest robots a worker takes at a time
}

Simulation::Simulation(const Scenario& scenario, unsigned threads)
    : scenario_(scenario),
      state_(initialState(scenario)),
      sensing_(scenario.model, scenario.noise, scenario.worldObstacles(), scenario.seed, needsGlobalView(scenario)),
      metrics_computer_(scenario.metrics, scenario.groupCount()),
      commands_(state_.robots.size()),
      threads_(std::max(1u, threads)),
      ranges_(std::make_unique<RobotRangeWord[]>(threads_)),
      start_(threads_),
      done_(threads_) {
  controller_per_robot_ = controllerKeepsState(scenario_);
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
    if (!sequential_) next_messages_.resize(messages_.size());
  }
  buffers_.resize(threads_);
  buffers_[0] = std::make_unique<WorkerBuffer>();
  for (unsigned w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { workerLoop(w); });
  sensing_.update(state_);
  runPhase(true, !sequential_ && state_.step < scenario_.steps);
}

Simulation::~Simulation() {
  stopping_.store(true);
  if (!workers_.empty()) start_.arriveAndWait();
  for (auto& t : workers_) t.join();
}

void Simulation::work(unsigned worker) {
  if (phase_metrics_) workMetrics(worker);
  if (!phase_decide_) return;
  Neighbourhood& nb = buffers_[worker]->nb;
  for (;;) {
    const auto [begin, end] = takeRobots(worker);
    if (begin == end) break;
    for (std::uint32_t i = begin; i < end; ++i) {
      sensing_.sense(i, nb);
      // A robot's own controller is used by one worker at a time: the barriers order the steps.
      VelocityController& controller = *controllers_[controller_per_robot_ ? i : worker];
      commands_[i] = controller.nextVelocity(nb);
      // Into the next step's copies: this step's are still read by the others' sensing.
      if (!next_messages_.empty()) copyMessage(controller, next_messages_[i]);
    }
  }
}

namespace {
std::uint64_t packRange(std::uint32_t front, std::uint32_t back) {
  return (static_cast<std::uint64_t>(back) << 32) | front;
}
}  // namespace

void Simulation::resetRanges() {
  const std::uint64_t n = state_.robots.size();
  for (unsigned w = 0; w < threads_; ++w) {
    ranges_[w].word.store(
        packRange(static_cast<std::uint32_t>(n * w / threads_), static_cast<std::uint32_t>(n * (w + 1) / threads_)),
        std::memory_order_relaxed);
  }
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
      metrics_computer_.clusterPass(state_, metrics_);
    } else {
      metrics_computer_.groupPairs(state_, t - 1, metrics_, buffers_[worker]->pairs);
    }
  }
}

void Simulation::workerLoop(unsigned worker) {
  // Before the first barrier, which the constructor's first phase waits at. The scenario made
  // controller 0 already, so this one does not throw.
  if (!controller_per_robot_) controllers_[worker] = makeController(scenario_);
  buffers_[worker] = std::make_unique<WorkerBuffer>();
  for (;;) {
    start_.arriveAndWait();
    if (stopping_.load()) return;
    work(worker);
    done_.arriveAndWait();
  }
}

void Simulation::runPhase(bool metrics, bool decide) {
  if (!metrics && !decide) return;
  if (metrics) metrics_computer_.begin(state_, metrics_);
  phase_metrics_ = metrics;
  phase_decide_ = decide;
  next_task_.store(0, std::memory_order_relaxed);
  if (decide) resetRanges();
  if (!workers_.empty()) start_.arriveAndWait();
  work(0);
  if (!workers_.empty()) done_.arriveAndWait();
  if (metrics) metrics_computer_.end(metrics_);
  if (decide) {
    decided_step_ = state_.step;
    // Synchronous: this step's messages are read at the next step.
    messages_.swap(next_messages_);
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
      commands_[i] = controllers_[i]->nextVelocity(nb);
      copyMessage(*controllers_[i], messages_[i]);
    }
  } else if (decided_step_ != state_.step) {
    runPhase(false, true);  // decided ahead unless the previous step was the scenario's last
  }
  integrate(state_, commands_, scenario_);
  sensing_.update(state_);
  // The metrics of the new state and the robots' next velocities from it, in one parallel
  // phase: both only read the state, so the metrics run beside the robots instead of after
  // them. The last step of the scenario decides nothing ahead (a run that stops earlier wastes
  // one step's decisions, which nothing reads).
  runPhase(with_metrics, !sequential_ && state_.step < scenario_.steps);
}

}  // namespace grf
