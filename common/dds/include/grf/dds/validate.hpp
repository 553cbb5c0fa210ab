#pragma once
// Validation of every received sample: nothing from the wire is trusted. A sample that fails a
// check is dropped and counted by category (and logged at a bounded rate); the run goes on.
// The checks: finite numbers; robot id < robot count; group < group count and equal to the
// group the scenario gives that id; sequence lengths within their IDL bounds (fastcdr does not
// enforce them on receipt); neighbours sorted by id, no duplicate id, not the robot itself;
// steps that go forward (checked by the caller, which knows its last step).

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "GrfTypes.h"
#include "grf/scenario.hpp"

namespace grf::dds {

/// ForeignWriter: a sample of an agent topic whose robot id is not the robot of the partition
/// its writer writes in (WriterRobots, participant.hpp): another robot's agent, or a tool.
enum class Reject : std::uint8_t {
  None,
  NonFinite,
  UnknownId,
  UnknownGroup,
  Oversize,
  StaleStep,
  Duplicate,
  Invalid,
  ForeignWriter
};

const char* rejectName(Reject r);

/// Counters of one input (or of several, summed).
struct RejectCounters {
  std::uint64_t received = 0;  ///< samples with data seen (accepted + rejected)
  std::uint64_t rejected = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t unknown_id = 0;
  std::uint64_t unknown_group = 0;
  std::uint64_t oversize = 0;
  std::uint64_t stale_step = 0;
  std::uint64_t duplicate = 0;
  std::uint64_t invalid = 0;         ///< anything else (a negative radius, an unparsable scenario...)
  std::uint64_t foreign_writer = 0;  ///< a robot id that is not its writer's robot
  void add(Reject r);
  RejectCounters& operator+=(const RejectCounters& o);
  std::string summary() const;  ///< "received 10, rejected 2 (non-finite 1, oversize 1)"
};

/// What a sample is checked against: the swarm of the run.
struct SwarmShape {
  std::uint32_t robots = 0;
  std::uint32_t groups = 0;
  std::vector<std::uint32_t> group_of;  ///< group of each robot id
  /// Doubles of a controller message (grf::maxControllerMessage): a message holds this many or
  /// none (not yet sent); 0: the controller sends none.
  std::size_t message_size = 0;
  static SwarmShape of(const Scenario& s);
  bool knownId(std::uint64_t id) const { return id < robots; }
};

/// A Sensing sample meant for robot `self_id` (neighbours and their messages, obstacles, own
/// velocity and position).
Reject checkSensing(const grf_msgs::Sensing& s, const SwarmShape& shape, std::uint32_t self_id);
/// A VelocityCommand with its message (the caller checks its step against the step it waits for).
Reject checkCommand(const grf_msgs::VelocityCommand& c, const SwarmShape& shape);
/// A RobotState of grf/pose or grf/state.
Reject checkRobotState(const grf_msgs::RobotState& r, const SwarmShape& shape);
/// A SwarmState sample: one pose per robot of the swarm, known groups, finite values.
Reject checkSwarm(const grf_msgs::SwarmState& s, const SwarmShape& shape);
/// A SwarmMetrics sample.
Reject checkMetrics(const grf_msgs::SwarmMetrics& m, const SwarmShape& shape);
/// An AgentStatus sample.
Reject checkStatus(const grf_msgs::AgentStatus& a, const SwarmShape& shape);
/// A WorldInfo's structure (bounds, finite geometry, counts); its YAML is checked by parsing it.
Reject checkWorldInfo(const grf_msgs::WorldInfo& w);
/// An OperatorCommand: a known action; a robot id within the swarm for halt and release.
Reject checkOperatorCommand(const grf_msgs::OperatorCommand& c, const SwarmShape& shape);

/// One input topic's guard: counts every sample and logs rejections at most once per
/// `log_period` (with how many were suppressed in between).
class InputGuard {
 public:
  explicit InputGuard(std::string input, std::chrono::milliseconds log_period = std::chrono::seconds(1))
      : input_(std::move(input)), period_(log_period) {}
  /// Counts the sample; returns true when it is accepted (r == None). `detail` names the
  /// sample in the log line (e.g. "robot 7 step 12").
  bool accept(Reject r, const std::string& detail = {});
  /// Same, with the detail built only for a rejected sample (no allocation on the good path).
  template <class Detail>
  bool check(Reject r, Detail&& detail) {
    if (r == Reject::None) return accept(r);
    return accept(r, detail());
  }
  const RejectCounters& counters() const { return counters_; }

 private:
  std::string input_;
  std::chrono::milliseconds period_;
  RejectCounters counters_;
  std::chrono::steady_clock::time_point last_log_{};
  std::uint64_t suppressed_ = 0;
  bool logged_once_ = false;
};

}  // namespace grf::dds
