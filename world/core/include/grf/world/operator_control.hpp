#pragma once
// The operator's actions as the world applies them (DDS-free; the requests come on grf/control):
// whether the run is paused, which robots are halted (commanded zero while their agents keep
// running), whether the run is to end. Each request is checked (its run, its robot, the mode)
// and answered with a verdict the world logs; a change bumps version(), and the world then
// says on grf/world what holds.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "grf/operator.hpp"
#include "grf/scenario.hpp"
#include "grf/types.hpp"

namespace grf::world {

struct OperatorVerdict {
  bool applied = false;  ///< it changed something
  bool refused = false;  ///< it was refused (detail says why); neither: it changed nothing (already so)
  std::string detail;    ///< what was done, or why not
};

struct OperatorCounters {
  std::uint64_t applied = 0;
  std::uint64_t refused = 0;
  std::uint64_t unchanged = 0;
  std::uint64_t repeated = 0;  ///< a sequence number seen before from the same issuer (a DDS repair)
};

class OperatorControl {
 public:
  OperatorControl(std::uint32_t robots, std::string run_id, RunMode mode);

  OperatorVerdict apply(const OperatorRequest& r);

  bool paused() const { return paused_; }
  bool halted(std::uint32_t robot) const { return halted_[robot]; }
  std::vector<std::uint32_t> haltedRobots() const;
  bool endRequested() const { return end_; }
  /// Zero for every halted robot.
  void holdHalted(std::vector<Vec2>& commands) const;
  /// Increases with every change (the world republishes grf/world when it moved).
  std::uint64_t version() const { return version_; }
  const OperatorCounters& counters() const { return counters_; }

 private:
  std::vector<bool> halted_;
  std::string run_id_;
  RunMode mode_;
  bool paused_ = false;
  bool end_ = false;
  std::uint64_t version_ = 0;
  std::map<std::string, std::uint64_t> last_sequence_;  // per issuer
  OperatorCounters counters_;
};

}  // namespace grf::world
