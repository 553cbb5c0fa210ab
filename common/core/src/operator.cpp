#include "grf/operator.hpp"

#include <array>
#include <utility>

namespace grf {

namespace {
constexpr std::array<std::pair<OperatorAction, std::string_view>, 5> kNames{{
    {OperatorAction::Pause, "pause"},
    {OperatorAction::Resume, "resume"},
    {OperatorAction::Halt, "halt"},
    {OperatorAction::Release, "release"},
    {OperatorAction::End, "end"},
}};
}  // namespace

std::string_view operatorActionName(OperatorAction a) {
  for (const auto& [action, name] : kNames) {
    if (action == a) return name;
  }
  return "unknown";
}

std::optional<OperatorAction> parseOperatorAction(std::string_view name) {
  for (const auto& [action, n] : kNames) {
    if (n == name) return action;
  }
  return std::nullopt;
}

bool operatorAllows(RunMode mode, OperatorAction) {
  switch (mode) {
    case RunMode::LockStep:
    case RunMode::RealTime:
    case RunMode::Bridge: return true;
  }
  return false;
}

std::string describe(const OperatorRequest& r) {
  std::string s(operatorActionName(r.action));
  if (actsOnRobot(r.action)) s += " robot " + std::to_string(r.robot);
  s += " (request " + std::to_string(r.sequence);
  if (!r.issuer.empty()) s += " from " + r.issuer;
  return s + ")";
}

}  // namespace grf
