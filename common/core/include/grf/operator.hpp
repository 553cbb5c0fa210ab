#pragma once
// Operator actions on a running swarm (issue 11): pause and resume the run, halt one robot (the
// world commands it zero while its agent keeps running) and release it, end the run cleanly.
// They travel on grf/control (monitor --http-control -> world), never through a side channel;
// the world applies them (grf/world/operator_control.hpp) and says what holds on grf/world.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "grf/scenario.hpp"

namespace grf {

enum class OperatorAction { Pause, Resume, Halt, Release, End };

/// "pause", "resume", "halt", "release", "end": the names of the HTTP routes and the logs.
std::string_view operatorActionName(OperatorAction a);
std::optional<OperatorAction> parseOperatorAction(std::string_view name);
/// Whether the action names one robot (halt, release).
inline bool actsOnRobot(OperatorAction a) { return a == OperatorAction::Halt || a == OperatorAction::Release; }

/// What a run in `mode` allows. Every mode the world runs allows every action: lock-step holds
/// before the next step's inputs, real time and the bridge stop ticking (the bridge commands
/// every robot zero while paused). Onboard agents (no world) allow none.
bool operatorAllows(RunMode mode, OperatorAction a);

/// One request, as the world receives it.
struct OperatorRequest {
  OperatorAction action = OperatorAction::Pause;
  std::uint32_t robot = 0;  ///< halt, release
  std::string run_id;       ///< the run it is meant for: another run's request is refused
  std::uint64_t sequence = 0;
  std::string issuer;  ///< who asked (a name for the logs)
};

/// "halt robot 3 (sequence 7 from monitor@host)": for logs and answers.
std::string describe(const OperatorRequest& r);

}  // namespace grf
