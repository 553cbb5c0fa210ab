#pragma once
// Peer mode's neighbourhood source: a robot that learns its own pose from grf/pose and its
// neighbours' states from the peers themselves (grf/state), range-limited by a box filter the
// middleware evaluates. No DDS here: the agent's shell hands over validated samples and the
// time, applies the box to its content filter when it moves, and answers when this says so.
//
// The rules:
//  - the box: half side lambda + margin around the own pose; it moves when the pose drifted
//    more than half the margin from its centre (so it still holds every robot within lambda
//    while the update reaches the writers). A state inside the previous box still counts.
//  - a peer whose latest state is more than kPeerStaleSteps behind is ignored (gone, or far);
//    an older state of a peer than one already known is stale.
//  - a step is answered once every peer that can be within lambda has sent its state of that
//    step (one last seen within lambda plus what both robots can have moved since), or after
//    the wait cap (peer_wait_s; a quarter period in real time); the first step waits longer.
//  - the neighbourhood is built by the same NeighbourhoodBuilder as the world's sensing.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grf/neighbourhood_builder.hpp"
#include "grf/params.hpp"
#include "grf/types.hpp"

namespace grf::agent {

struct Box {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
  Vec2 centre() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
};

/// The grf/state content filter of a box (the test of Box::contains, in DDS-SQL), and the box as
/// its parameters (%0..%3: x0, x1, y0, y1), for the agents that read their peers through it.
inline constexpr const char* kBoxFilterExpression = "x > %0 AND x < %1 AND y > %2 AND y < %3";
std::vector<std::string> boxFilterParameters(const Box& b);

struct PeerSettings {
  std::uint32_t self_id = 0;
  std::uint32_t self_group = 0;
  std::uint32_t robots = 0;
  double box_margin = 0.25;   ///< the box is lambda + margin around the pose
  double peer_wait_s = 0.05;  ///< longest wait for the current step's peer states
  bool realtime = false;
  double rate_hz = 10.0;  ///< real time: the world's rate
};

/// What peer mode counted, for the agent's status and summary.
struct PeerCounters {
  std::uint64_t received = 0;     ///< peer states accepted
  std::uint64_t outside_box = 0;  ///< ... of robots outside the box (the filter let them through)
  std::uint64_t in_range = 0;     ///< ... of robots within lambda
};

class PeerNeighbourhood {
 public:
  using Clock = std::chrono::steady_clock;
  /// A peer whose latest state is more than this many steps behind is ignored.
  static constexpr std::uint64_t kPeerStaleSteps = 2;

  /// `first_guess`: where the robot is before its first pose (the scenario's initial pose).
  PeerNeighbourhood(const ModelParams& model, ObstacleSet world_obstacles, const PeerSettings& settings,
                    Vec2 first_guess);

  /// The robot's own pose of `step`, arrived at `now`: the step is pending from now.
  /// Returns true when the box moved (to be applied to the filter).
  bool onOwnPose(const RobotState& own, std::uint64_t step, Clock::time_point now);
  /// A validated state of peer `id` (not this robot) of `step`. False when it is older than a
  /// state of that peer already known (stale: dropped).
  bool onPeer(std::uint32_t id, std::uint64_t step, const RobotState& state);
  /// The pending step when it is to be answered now (then it is no longer pending).
  std::optional<std::uint64_t> due(Clock::time_point now);
  bool pending() const { return pending_.has_value(); }
  /// The neighbourhood of step t from what is known now.
  void build(std::uint64_t t, Neighbourhood& out) const;

  const Box& box() const { return box_; }
  const Box& previousBox() const { return previous_box_; }
  const RobotState& own() const { return own_; }
  const PeerCounters& counters() const { return counters_; }

 private:
  struct Peer {
    bool known = false;
    RobotState state;
    std::uint64_t step = 0;
  };
  Box boxAround(Vec2 c) const { return {c.x - half_, c.x + half_, c.y - half_, c.y + half_}; }
  bool peersComplete(std::uint64_t t) const;

  ModelParams model_;
  PeerSettings settings_;
  NeighbourhoodBuilder builder_;
  double half_;
  Box box_, previous_box_;
  bool box_set_from_pose_ = false;
  RobotState own_;
  std::vector<Peer> peers_;
  std::optional<std::uint64_t> pending_;
  Clock::time_point pending_since_{};
  bool first_step_ = true;
  PeerCounters counters_;
};

}  // namespace grf::agent
