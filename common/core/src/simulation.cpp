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
  for (unsigned w = 0; w < threads_; ++w) controllers_.push_back(makeController(scenario_));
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
  VelocityController& controller = *controllers_[worker];
  for (;;) {
    const std::uint32_t begin = next_robot_.fetch_add(kChunk, std::memory_order_relaxed);
    if (begin >= n) break;
    const std::uint32_t end = std::min(n, begin + kChunk);
    for (std::uint32_t i = begin; i < end; ++i) {
      sensing_.sense(i, nb);
      commands_[i] = controller.nextVelocity(nb);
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

void Simulation::step() {
  sensing_.update(state_);
  next_robot_.store(0, std::memory_order_relaxed);
  if (!workers_.empty()) start_.arriveAndWait();
  work(0);
  if (!workers_.empty()) done_.arriveAndWait();
  integrate(state_, commands_, scenario_);
  metrics_computer_.compute(state_, metrics_);
}

}  // namespace grf
