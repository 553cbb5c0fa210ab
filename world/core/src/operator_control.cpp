#include "grf/world/operator_control.hpp"

#include <utility>

namespace grf::world {

OperatorControl::OperatorControl(std::uint32_t robots, std::string run_id, RunMode mode)
    : halted_(robots, false), run_id_(std::move(run_id)), mode_(mode) {}

OperatorVerdict OperatorControl::apply(const OperatorRequest& r) {
  OperatorVerdict v;
  const std::string what = describe(r);
  auto refuse = [&](const std::string& why) {
    ++counters_.refused;
    v.refused = true;
    v.detail = what + " refused: " + why;
    return v;
  };
  // Reliable delivery may repeat a sample to a late-matched reader, and two monitors may both
  // be operators: a request is applied once per issuer and sequence.
  auto [it, fresh] = last_sequence_.try_emplace(r.issuer, r.sequence);
  if (!fresh) {
    if (r.sequence <= it->second) {
      ++counters_.repeated;
      v.detail = what + " ignored: request " + std::to_string(r.sequence) + " from " + r.issuer + " seen already";
      return v;
    }
    it->second = r.sequence;
  }
  if (r.run_id != run_id_) return refuse("it is meant for run '" + r.run_id + "', this is run '" + run_id_ + "'");
  if (!operatorAllows(mode_, r.action))
    return refuse("a " + std::string(runModeLabel(mode_)) + " run does not allow it");
  if (actsOnRobot(r.action) && r.robot >= halted_.size()) {
    return refuse("the swarm has robots 0 to " + std::to_string(halted_.size() - 1));
  }
  bool changed = false;
  switch (r.action) {
    case OperatorAction::Pause:
      changed = !paused_;
      paused_ = true;
      break;
    case OperatorAction::Resume:
      changed = paused_;
      paused_ = false;
      break;
    case OperatorAction::Halt:
      changed = !halted_[r.robot];
      halted_[r.robot] = true;
      break;
    case OperatorAction::Release:
      changed = halted_[r.robot];
      halted_[r.robot] = false;
      break;
    case OperatorAction::End:
      changed = !end_;
      end_ = true;
      break;
  }
  if (!changed) {
    ++counters_.unchanged;
    v.detail = what + ": nothing to change";
    return v;
  }
  ++counters_.applied;
  ++version_;
  v.applied = true;
  v.detail = what + ": done";
  return v;
}

std::vector<std::uint32_t> OperatorControl::haltedRobots() const {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < halted_.size(); ++i) {
    if (halted_[i]) ids.push_back(i);
  }
  return ids;
}

void OperatorControl::holdHalted(std::vector<Vec2>& commands) const {
  for (std::uint32_t i = 0; i < halted_.size() && i < commands.size(); ++i) {
    if (halted_[i]) commands[i] = Vec2{0.0, 0.0};
  }
}

}  // namespace grf::world
