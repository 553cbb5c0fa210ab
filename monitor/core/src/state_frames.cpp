#include "grf/monitor/state_frames.hpp"

#include <algorithm>

namespace grf::monitor {

StateFrames::StateFrames(const StateFramesSettings& settings)
    : s_(settings), latest_(settings.robots), heard_(settings.robots, false) {}

void StateFrames::onState(std::uint32_t id, std::uint64_t step, const RobotState& state) {
  ++counters_.states;
  heard_[id] = true;
  newest_ = std::max(newest_, step);
  if (next_ && step < *next_) {
    ++counters_.late;
    Known& k = latest_[id];
    if (!k.heard || step > k.step) k = {true, step, state};
    return;
  }
  auto& slot = pending_[step];
  if (slot.empty()) slot.resize(s_.robots);
  slot[id] = state;
}

std::vector<std::uint32_t> StateFrames::unheard() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < s_.robots; ++i)
    if (!heard_[i]) out.push_back(i);
  return out;
}

bool StateFrames::due(std::uint64_t t) const {
  if (newest_ >= t + s_.lag) return true;
  for (std::uint32_t id = 0; id < s_.robots; ++id) {
    bool has = false;
    for (auto it = pending_.lower_bound(t); it != pending_.end() && !has; ++it) has = it->second[id].has_value();
    if (!has) return false;
  }
  return true;
}

void StateFrames::absorbBefore(std::uint64_t t) {
  while (!pending_.empty() && pending_.begin()->first < t) {
    const auto& [step, slot] = *pending_.begin();
    for (std::uint32_t id = 0; id < s_.robots; ++id) {
      Known& k = latest_[id];
      if (slot[id] && (!k.heard || step >= k.step)) k = {true, step, *slot[id]};
    }
    pending_.erase(pending_.begin());
  }
}

bool StateFrames::next(SwarmState& out, std::vector<bool>& stale) {
  if (!next_) {
    if (!unheard().empty()) return false;
    std::uint64_t start = newest_ >= s_.lag ? newest_ - s_.lag : 0;
    if (!pending_.empty()) start = std::max(start, pending_.begin()->first);
    absorbBefore(start);
    next_ = first_ = start;
  }
  if (newest_ > *next_ + s_.max_gap) {
    const std::uint64_t to = newest_ - s_.lag;
    counters_.skipped_steps += to - *next_;
    absorbBefore(to);
    next_ = to;
  }
  const std::uint64_t t = *next_;
  if (!due(t)) return false;
  const auto it = pending_.find(t);
  out.step = t;
  out.robots.resize(s_.robots);
  stale.assign(s_.robots, false);
  bool complete = true;
  for (std::uint32_t id = 0; id < s_.robots; ++id) {
    if (it != pending_.end() && it->second[id]) {
      latest_[id] = {true, t, *it->second[id]};
      out.robots[id] = *it->second[id];
      continue;
    }
    complete = false;
    stale[id] = true;
    ++counters_.stale_poses;
    if (latest_[id].heard) {
      out.robots[id] = latest_[id].state;
      continue;
    }
    // Heard so far only at later steps (recording just started): its earliest state.
    for (auto later = pending_.upper_bound(t); later != pending_.end(); ++later) {
      if (later->second[id]) {
        out.robots[id] = *later->second[id];
        break;
      }
    }
  }
  if (it != pending_.end()) pending_.erase(it);
  ++counters_.frames;
  if (complete) ++counters_.complete;
  next_ = t + 1;
  return true;
}

}  // namespace grf::monitor
