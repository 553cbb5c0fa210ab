// Peer mode's neighbourhood source (agent/core/peer_neighbourhood.hpp): the box rules, stale
// peers, when a step is answered, and a neighbourhood equal bit for bit to the world's
// noise-free sensing of the same states.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "grf/agent/peer_neighbourhood.hpp"
#include "grf/random.hpp"
#include "grf/scenario.hpp"
#include "grf/sensing.hpp"
#include "grf/world.hpp"
#include "support/same_bits.hpp"

namespace grf::agent {
namespace {

using namespace std::chrono_literals;
using Clock = PeerNeighbourhood::Clock;

ModelParams model() {
  ModelParams m;
  m.sensing_range = 1.0;
  m.max_speed = 0.1;
  m.dt = 0.1;
  return m;
}

PeerSettings settings(std::uint32_t robots, bool realtime = false) {
  PeerSettings s;
  s.self_id = 0;
  s.self_group = 0;
  s.robots = robots;
  s.box_margin = 0.2;
  s.peer_wait_s = 0.05;
  s.realtime = realtime;
  s.rate_hz = 10.0;
  return s;
}

RobotState at(std::uint32_t id, double x, double y, std::uint32_t group = 0) {
  RobotState r;
  r.id = id;
  r.group = group;
  r.position = {x, y};
  return r;
}

TEST(PeerNeighbourhood, BoxIsLambdaPlusMarginAroundTheFirstGuess) {
  PeerNeighbourhood p(model(), {}, settings(3), {2.0, -1.0});
  EXPECT_DOUBLE_EQ(p.box().x0, 0.8);
  EXPECT_DOUBLE_EQ(p.box().x1, 3.2);
  EXPECT_DOUBLE_EQ(p.box().y0, -2.2);
  EXPECT_DOUBLE_EQ(p.box().y1, 0.2);
  EXPECT_TRUE(p.box().contains(2.0, -1.0));
  EXPECT_FALSE(p.box().contains(3.2, -1.0)) << "the filter's bounds are strict";
}

TEST(PeerNeighbourhood, BoxMovesAtTheFirstPoseThenOnlyPastHalfTheMargin) {
  PeerNeighbourhood p(model(), {}, settings(3), {0.0, 0.0});
  const auto t0 = Clock::now();
  EXPECT_TRUE(p.onOwnPose(at(0, 0.0, 0.0), 0, t0)) << "the first pose sets the box, even where it was";
  EXPECT_FALSE(p.onOwnPose(at(0, 0.1, 0.0), 1, t0)) << "within half the margin";
  EXPECT_FALSE(p.onOwnPose(at(0, 0.1, -0.1), 2, t0));
  const Box before = p.box();
  EXPECT_TRUE(p.onOwnPose(at(0, 0.1001, -0.1001), 3, t0) || p.onOwnPose(at(0, 0.11, 0.0), 4, t0));
  EXPECT_EQ(p.previousBox().x0, before.x0) << "the previous box still counts while the filter moves";
  EXPECT_NEAR(p.box().centre().x, p.own().position.x, 1e-12);
}

TEST(PeerNeighbourhood, OlderStateOfAPeerIsStaleAndCountsAreKept) {
  PeerNeighbourhood p(model(), {}, settings(3), {0.0, 0.0});
  p.onOwnPose(at(0, 0.0, 0.0), 5, Clock::now());
  EXPECT_TRUE(p.onPeer(1, 5, at(1, 0.5, 0.0)));
  EXPECT_FALSE(p.onPeer(1, 4, at(1, 0.4, 0.0)));
  EXPECT_TRUE(p.onPeer(1, 5, at(1, 0.5, 0.0))) << "the same step again is not stale";
  EXPECT_TRUE(p.onPeer(2, 5, at(2, 5.0, 0.0)));  // far outside both boxes and lambda
  EXPECT_EQ(p.counters().received, 3u);
  EXPECT_EQ(p.counters().in_range, 2u);
  EXPECT_EQ(p.counters().outside_box, 1u);
}

TEST(PeerNeighbourhood, StepIsDueWhenEveryPeerThatCanBeNearHasSentIt) {
  PeerNeighbourhood p(model(), {}, settings(3), {0.0, 0.0});
  const auto t0 = Clock::now();
  // Step 0: the first step waits half a second in lock-step, whatever is known.
  p.onOwnPose(at(0, 0.0, 0.0), 0, t0);
  EXPECT_FALSE(p.due(t0 + 100ms));
  EXPECT_EQ(p.due(t0 + 500ms), 0u);
  EXPECT_FALSE(p.pending());
  p.onPeer(1, 0, at(1, 0.9, 0.0));  // near
  p.onPeer(2, 0, at(2, 3.0, 0.0));  // far: beyond lambda plus two steps of motion
  // Step 1: peer 1 is near and has not sent step 1 yet: wait for it, up to the cap.
  p.onOwnPose(at(0, 0.0, 0.0), 1, t0 + 1s);
  EXPECT_FALSE(p.due(t0 + 1s + 10ms));
  p.onPeer(1, 1, at(1, 0.9, 0.0));
  EXPECT_EQ(p.due(t0 + 1s + 11ms), 1u) << "the far peer does not matter";
  // Step 2: peer 1 never sends it: answered at the cap.
  p.onOwnPose(at(0, 0.0, 0.0), 2, t0 + 2s);
  EXPECT_FALSE(p.due(t0 + 2s + 49ms));
  EXPECT_EQ(p.due(t0 + 2s + 50ms), 2u);
}

TEST(PeerNeighbourhood, RealTimeWaitsAQuarterPeriodAtMost) {
  PeerSettings s = settings(2, true);
  s.peer_wait_s = 1.0;
  s.rate_hz = 10.0;
  PeerNeighbourhood p(model(), {}, s, {0.0, 0.0});
  const auto t0 = Clock::now();
  p.onOwnPose(at(0, 0.0, 0.0), 0, t0);
  p.onPeer(1, 0, at(1, 0.1, 0.0));
  EXPECT_EQ(p.due(t0 + 25ms), 0u);
  p.onOwnPose(at(0, 0.0, 0.0), 1, t0 + 1s);
  EXPECT_FALSE(p.due(t0 + 1s + 24ms));
  EXPECT_EQ(p.due(t0 + 1s + 25ms), 1u);
}

TEST(PeerNeighbourhood, PeersTooFarBehindAreLeftOut) {
  PeerNeighbourhood p(model(), {}, settings(3), {0.0, 0.0});
  const auto t0 = Clock::now();
  p.onOwnPose(at(0, 0.0, 0.0), 10, t0);
  p.onPeer(1, 8, at(1, 0.2, 0.0));  // two steps behind: kept
  p.onPeer(2, 7, at(2, 0.3, 0.0));  // three: gone
  Neighbourhood nb;
  p.build(10, nb);
  ASSERT_EQ(nb.neighbours.size(), 1u);
  EXPECT_EQ(nb.neighbours[0].id, 1u);
}

using grf::test::sameBits;

// What a peer-mode agent builds from its peers' states is what the world's sensing gives it
// without noise, bit for bit (why a peer-mode lock-step run equals grf-sim).
TEST(PeerNeighbourhood, EqualsNoiseFreeSensingOfTheSameStates) {
  Scenario sc = parseScenario("", "--set", {"groups.count=5", "groups.size=30", "noise.level=0"});
  SwarmState state = initialState(sc);
  RandomStream rs(7, 0, 0, Purpose::NoiseRobot);
  for (RobotState& r : state.robots) r.velocity = {0.05 * rs.normal(), 0.05 * rs.normal()};
  state.step = 3;
  SensingModel sensing(sc.model, sc.noise, sc.worldObstacles(), sc.seed);
  sensing.update(state);
  std::size_t neighbours = 0;
  for (std::uint32_t i = 0; i < state.robots.size(); ++i) {
    PeerSettings s = settings(static_cast<std::uint32_t>(state.robots.size()));
    s.self_id = i;
    s.self_group = state.robots[i].group;
    PeerNeighbourhood p(sc.model, sc.worldObstacles(), s, state.robots[i].position);
    p.onOwnPose(state.robots[i], state.step, Clock::now());
    for (const RobotState& r : state.robots) {
      if (r.id != i) p.onPeer(r.id, state.step, r);
    }
    Neighbourhood from_peers, sensed;
    p.build(state.step, from_peers);
    sensing.sense(i, sensed);
    ASSERT_EQ(from_peers.self_id, sensed.self_id);
    ASSERT_EQ(from_peers.self_group, sensed.self_group);
    ASSERT_EQ(from_peers.step, sensed.step);
    ASSERT_TRUE(sameBits(from_peers.own_velocity.x, sensed.own_velocity.x));
    ASSERT_EQ(from_peers.neighbours.size(), sensed.neighbours.size()) << "robot " << i;
    neighbours += sensed.neighbours.size();
    for (std::size_t k = 0; k < sensed.neighbours.size(); ++k) {
      const Neighbour &a = from_peers.neighbours[k], &b = sensed.neighbours[k];
      ASSERT_EQ(a.id, b.id);
      ASSERT_EQ(a.group, b.group);
      ASSERT_TRUE(sameBits(a.rel_position.x, b.rel_position.x) && sameBits(a.rel_position.y, b.rel_position.y));
      ASSERT_TRUE(sameBits(a.rel_velocity.x, b.rel_velocity.x) && sameBits(a.rel_velocity.y, b.rel_velocity.y));
    }
    ASSERT_EQ(from_peers.obstacles.segments.size(), sensed.obstacles.segments.size());
    ASSERT_EQ(from_peers.obstacles.circles.size(), sensed.obstacles.circles.size());
  }
  EXPECT_GT(neighbours, state.robots.size()) << "the case must have neighbours to compare";
}

}  // namespace
}  // namespace grf::agent

namespace grf::agent {
namespace {

// The box as the content filter's parameters: the same test as Box::contains, six decimals.
TEST(PeerBoxFilter, ParametersAreTheBoxInFilterOrder) {
  const Box b{-0.25, 1.5, -3.0, 0.1234567};
  EXPECT_EQ(boxFilterParameters(b), (std::vector<std::string>{"-0.250000", "1.500000", "-3.000000", "0.123457"}));
  EXPECT_STREQ(kBoxFilterExpression, "x > %0 AND x < %1 AND y > %2 AND y < %3");
}

}  // namespace
}  // namespace grf::agent
