#include "grf/simulation.hpp"

#include <algorithm>

#include "grf/world.hpp"

namespace grf {
namespace {
constexpr std::uint32_t kChunk = 4;  // robots taken at a time by a worker (dynamic balance)
}

Simulation::Simulation(const Scenario& scenario, unsigned threads)
    : scenario_(scenario),
      state_(initialState(scenario)),
      sensing_(scenario.model, scenario.noise, scenario.worldObstacles(), scenario.seed, needsGlobalView(scenario)),
      metrics_computer_(scenario.metrics, scenario.groupCount()),
      commands_(state_.robots.size()),
      threads_(std::max(1u, threads)),
      start_(threads_),
      done_(threads_) {
  controller_per_robot_ = controllerKeepsState(scenario_);
  const std::size_t controllers = controller_per_robot_ ? state_.robots.size() : threads_;
  for (std::size_t c = 0; c < controllers; ++c) controllers_.push_back(makeController(scenario_));
  if (controller_per_robot_ && controllerSendsMessages(scenario_)) {
    // What each robot's controller says before its first step: its neighbours read it at step 0.
    messages_.resize(state_.robots.size());
    collectMessages();
    sensing_.setMessages(&messages_);
    sequential_ = scenario_.controller == Controller::PsoOrca && scenario_.pso.update == PsoUpdate::Sequential;
  }
  buffers_.resize(threads_);
  metrics_computer_.compute(state_, metrics_);
  for (unsigned w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { workerLoop(w); });
}

Simulation::~Simulation() {
  stopping_.store(true);
  if (!workers_.empty()) start_.arriveAndWait();
  for (auto& t : workers_) t.join();
}

void Simulation::work(unsigned worker) {
  const auto n = static_cast<std::uint32_t>(state_.robots.size());
  Neighbourhood& nb = buffers_[worker].nb;
  for (;;) {
    const std::uint32_t begin = next_robot_.fetch_add(kChunk, std::memory_order_relaxed);
    if (begin >= n) break;
    const std::uint32_t end = std::min(n, begin + kChunk);
    for (std::uint32_t i = begin; i < end; ++i) {
      sensing_.sense(i, nb);
      // A robot's own controller is used by one worker at a time: the barriers order the steps.
      commands_[i] = controllers_[controller_per_robot_ ? i : worker]->nextVelocity(nb);
    }
  }
}

void Simulation::workerLoop(unsigned worker) {
  for (;;) {
    start_.arriveAndWait();
    if (stopping_.load()) return;
    work(worker);
    done_.arriveAndWait();
  }
}

void Simulation::collectMessages() {
  for (std::size_t i = 0; i < messages_.size(); ++i) {
    const std::span<const double> m = controllers_[i]->message();
    messages_[i].assign(m.begin(), m.end());
  }
}

void Simulation::computeMetrics() {
  if (metrics_.step != state_.step) metrics_computer_.compute(state_, metrics_);
}

void Simulation::step(bool with_metrics) {
  sensing_.update(state_);
  if (sequential_) {
    // The published PSO's order: robots one by one in index order, each seeing the messages
    // its lower-index neighbours published a moment ago (one thread: the order is the rule).
    Neighbourhood& nb = buffers_[0].nb;
    for (std::uint32_t i = 0; i < state_.robots.size(); ++i) {
      sensing_.sense(i, nb);
      commands_[i] = controllers_[i]->nextVelocity(nb);
      const std::span<const double> m = controllers_[i]->message();
      messages_[i].assign(m.begin(), m.end());
    }
  } else {
    next_robot_.store(0, std::memory_order_relaxed);
    if (!workers_.empty()) start_.arriveAndWait();
    work(0);
    if (!workers_.empty()) done_.arriveAndWait();
    // Synchronous: this step's messages are read at the next step.
    if (!messages_.empty()) collectMessages();
  }
  integrate(state_, commands_, scenario_);
  if (with_metrics) metrics_computer_.compute(state_, metrics_);
}

}  // namespace grf
