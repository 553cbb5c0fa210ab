// The world's side of operator actions (grf/world/operator_control.hpp): what each request does,
// what is refused and why, repeats, and the version that tells the world to republish grf/world.
#include <gtest/gtest.h>

#include "grf/world/operator_control.hpp"

namespace grf::world {
namespace {

OperatorRequest request(OperatorAction a, std::uint64_t seq, std::uint32_t robot = 0, std::string run = "run-1",
                        std::string issuer = "op") {
  OperatorRequest r;
  r.action = a;
  r.sequence = seq;
  r.robot = robot;
  r.run_id = std::move(run);
  r.issuer = std::move(issuer);
  return r;
}

TEST(OperatorControl, PauseResumeChangeStateAndVersion) {
  OperatorControl c(5, "run-1", RunMode::RealTime);
  EXPECT_FALSE(c.paused());
  EXPECT_EQ(c.version(), 0u);
  OperatorVerdict v = c.apply(request(OperatorAction::Pause, 1));
  EXPECT_TRUE(v.applied);
  EXPECT_TRUE(c.paused());
  EXPECT_EQ(c.version(), 1u);
  v = c.apply(request(OperatorAction::Pause, 2));  // already paused: nothing changes
  EXPECT_FALSE(v.applied);
  EXPECT_FALSE(v.refused);
  EXPECT_EQ(c.version(), 1u);
  EXPECT_EQ(c.counters().unchanged, 1u);
  v = c.apply(request(OperatorAction::Resume, 3));
  EXPECT_TRUE(v.applied);
  EXPECT_FALSE(c.paused());
  EXPECT_EQ(c.version(), 2u);
}

TEST(OperatorControl, HaltHoldsOnlyThatRobotAtZero) {
  OperatorControl c(4, "run-1", RunMode::LockStep);
  ASSERT_TRUE(c.apply(request(OperatorAction::Halt, 1, 2)).applied);
  EXPECT_TRUE(c.halted(2));
  EXPECT_EQ(c.haltedRobots(), (std::vector<std::uint32_t>{2}));
  std::vector<Vec2> cmd{{1, 1}, {2, 2}, {3, 3}, {4, 4}};
  c.holdHalted(cmd);
  EXPECT_EQ(cmd[1], (Vec2{2, 2}));
  EXPECT_EQ(cmd[2], (Vec2{0, 0}));
  EXPECT_EQ(cmd[3], (Vec2{4, 4}));
  ASSERT_TRUE(c.apply(request(OperatorAction::Release, 2, 2)).applied);
  EXPECT_TRUE(c.haltedRobots().empty());
}

TEST(OperatorControl, RefusesAnotherRunAndUnknownRobots) {
  OperatorControl c(3, "run-1", RunMode::RealTime);
  OperatorVerdict v = c.apply(request(OperatorAction::Pause, 1, 0, "run-0"));
  EXPECT_TRUE(v.refused);
  EXPECT_NE(v.detail.find("run-0"), std::string::npos) << v.detail;
  EXPECT_FALSE(c.paused());
  v = c.apply(request(OperatorAction::Halt, 2, 3));
  EXPECT_TRUE(v.refused);
  EXPECT_NE(v.detail.find("robots 0 to 2"), std::string::npos) << v.detail;
  EXPECT_EQ(c.counters().refused, 2u);
  EXPECT_EQ(c.version(), 0u);
}

TEST(OperatorControl, RepeatedSequenceIsIgnoredPerIssuer) {
  OperatorControl c(3, "run-1", RunMode::RealTime);
  EXPECT_TRUE(c.apply(request(OperatorAction::Halt, 5, 1, "run-1", "a")).applied);
  EXPECT_TRUE(c.apply(request(OperatorAction::Release, 5, 1, "run-1", "a")).detail.find("seen already") !=
              std::string::npos);
  EXPECT_TRUE(c.halted(1));
  EXPECT_EQ(c.counters().repeated, 1u);
  // Another issuer's sequence numbers are its own.
  EXPECT_TRUE(c.apply(request(OperatorAction::Release, 1, 1, "run-1", "b")).applied);
  EXPECT_FALSE(c.halted(1));
}

TEST(OperatorControl, EndIsRequestedOnce) {
  OperatorControl c(3, "run-1", RunMode::Bridge);
  EXPECT_FALSE(c.endRequested());
  EXPECT_TRUE(c.apply(request(OperatorAction::End, 1)).applied);
  EXPECT_TRUE(c.endRequested());
  EXPECT_FALSE(c.apply(request(OperatorAction::End, 2)).applied);
}

}  // namespace
}  // namespace grf::world
