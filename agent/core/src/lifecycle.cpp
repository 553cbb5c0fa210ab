#include "grf/agent/lifecycle.hpp"

#include <spdlog/spdlog.h>

namespace grf::agent {

void Lifecycle::set(AgentState s) {
  if (s == state_) return;
  spdlog::debug("state {} -> {}", agentStateName(state_), agentStateName(s));
  state_ = s;
  changed_ = true;
}

void Lifecycle::endpointsMatched() {
  if (state_ == AgentState::Starting) set(AgentState::Running);
}

void Lifecycle::noteInput(Clock::time_point now) {
  last_input_ = now;
  if (state_ == AgentState::Stale) set(AgentState::Running);
}

Lifecycle::Change Lifecycle::check(Clock::time_point now) {
  if (state_ == AgentState::Starting || !last_input_) return Change::None;
  const bool stale = std::chrono::duration<double>(now - *last_input_).count() > stale_after_s_;
  if (stale && state_ == AgentState::Running) {
    set(AgentState::Stale);
    return Change::BecameStale;
  }
  if (!stale && state_ == AgentState::Stale) {
    set(AgentState::Running);
    return Change::Recovered;
  }
  return Change::None;
}

std::optional<Lifecycle::Clock::time_point> Lifecycle::staleAt() const {
  if (state_ != AgentState::Running || !last_input_) return std::nullopt;
  return *last_input_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stale_after_s_));
}

}  // namespace grf::agent
