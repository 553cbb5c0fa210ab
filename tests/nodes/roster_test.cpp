// The world's roster without DDS: presence, late join, silent robots, duplicate writers, stale
// and early commands, copy learning and real-time freshness (world/core/roster.hpp).
#include <gtest/gtest.h>

#include "grf/world/roster.hpp"

namespace grf::world {
namespace {

using namespace std::chrono_literals;

constexpr double kTimeout = 1.0;
constexpr double kDeadline = 0.5;

Roster lockStep(std::uint32_t n) { return Roster(RosterSettings{n, true, kTimeout, kDeadline}); }
Roster realTime(std::uint32_t n) { return Roster(RosterSettings{n, false, kTimeout, kDeadline}); }

WriterId writer(std::uint8_t k) {
  WriterId w{};
  w[15] = k;
  return w;
}

CommandSample command(std::uint32_t robot, std::uint64_t step, std::uint8_t k = 1, std::uint8_t transmission = 0) {
  return CommandSample{robot, step, transmission, {0.01 * robot, -0.02}, writer(k)};
}

// Every robot present before the start, then step 0 begun.
Roster running(std::uint32_t n, Clock::time_point t0) {
  Roster r = lockStep(n);
  for (std::uint32_t i = 0; i < n; ++i) r.onStatus(i, AgentState::Running, t0);
  r.start(t0);
  r.beginStep(0);
  return r;
}

TEST(Roster, AgentsPresentBeforeTheStartAreActiveAtOnce) {
  Roster r = lockStep(3);
  const auto t0 = Clock::now();
  std::vector<std::uint32_t> missing;
  EXPECT_FALSE(r.allActive(&missing));
  EXPECT_EQ(missing, (std::vector<std::uint32_t>{0, 1, 2}));
  r.onStatus(0, AgentState::Running, t0);
  r.onStatus(2, AgentState::Stale, t0);     // stale is alive too
  r.onStatus(1, AgentState::Starting, t0);  // not yet
  missing.clear();
  EXPECT_FALSE(r.allActive(&missing));
  EXPECT_EQ(missing, (std::vector<std::uint32_t>{1}));
  r.onStatus(1, AgentState::Running, t0);
  EXPECT_TRUE(r.allActive());
}

TEST(Roster, LateJoinerIsWaitedForFromTheNextStepOnly) {
  const auto t0 = Clock::now();
  Roster r = lockStep(2);
  r.onStatus(0, AgentState::Running, t0);
  r.start(t0);
  r.beginStep(0);
  r.onStatus(1, AgentState::Running, t0 + 10ms);
  EXPECT_EQ(r.presence(1), Presence::Absent);
  EXPECT_TRUE(r.joinsNextStep(1));
  r.onCommand(command(0, 0), 0, t0 + 20ms);
  EXPECT_TRUE(r.commandsDone()) << "a robot joining mid-step is not waited for in that step";
  r.beginStep(1);
  EXPECT_EQ(r.presence(1), Presence::Active);
  EXPECT_EQ(r.counters().rejoins, 1u);
  r.onCommand(command(0, 1), 1, t0 + 30ms);
  EXPECT_FALSE(r.commandsDone());
  r.onCommand(command(1, 1, 2), 1, t0 + 40ms);
  EXPECT_TRUE(r.commandsDone());
}

TEST(Roster, SilentRobotIsStoppedAtTheTimeoutAndRejoinsWhenItAnswers) {
  const auto t0 = Clock::now();
  Roster r = running(2, t0);
  r.onCommand(command(0, 0), 0, t0 + 1ms);
  EXPECT_FALSE(r.commandsDone());
  // Before the timeout: alive, waited for; the next check when its timeout runs out.
  LivenessCheck early = r.checkLiveness(0, t0 + 500ms);
  EXPECT_TRUE(early.silent.empty());
  EXPECT_EQ(early.alive, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(early.next, t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kTimeout)));
  LivenessCheck late = r.checkLiveness(0, t0 + 1s);
  EXPECT_EQ(late.silent, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(r.presence(1), Presence::Silent);
  EXPECT_EQ(r.counters().timeouts, 1u);
  EXPECT_TRUE(r.commandsDone()) << "a silent robot is no longer waited for";
  std::vector<Vec2> v;
  r.lockStepCommands(v);
  EXPECT_EQ(v[1].x, 0.0);
  EXPECT_EQ(v[1].y, 0.0);
  EXPECT_EQ(v[0].x, 0.0);
  EXPECT_EQ(v[0].y, -0.02);
  EXPECT_EQ(r.counters().stopped_robot_steps, 1u);
  // It answers the current step again: back at once.
  r.beginStep(1);
  const CommandVerdict verdict = r.onCommand(command(1, 1), 1, t0 + 1100ms);
  EXPECT_EQ(verdict.kind, CommandVerdict::Kind::Accepted);
  EXPECT_TRUE(verdict.awaited);
  EXPECT_EQ(r.presence(1), Presence::Active);
  EXPECT_EQ(r.counters().rejoins, 1u);
}

TEST(Roster, StatusSamplesKeepAnUnansweredRobotAlive) {
  const auto t0 = Clock::now();
  Roster r = running(1, t0);
  r.onStatus(0, AgentState::Running, t0 + 800ms);  // a sign of life, no command (its answers are lost)
  LivenessCheck c = r.checkLiveness(0, t0 + 1s);
  EXPECT_TRUE(c.silent.empty());
  EXPECT_EQ(c.alive, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(r.presence(0), Presence::Active);
}

TEST(Roster, LateAnswerOfAStoppedRobotMakesItJoinTheNextStep) {
  const auto t0 = Clock::now();
  Roster r = running(1, t0);
  r.checkLiveness(0, t0 + 2s);
  ASSERT_EQ(r.presence(0), Presence::Silent);
  r.beginStep(1);
  r.onCommand(command(0, 0), 1, t0 + 2100ms);  // the answer to step 0, late
  EXPECT_EQ(r.presence(0), Presence::Silent);
  EXPECT_TRUE(r.joinsNextStep(0));
  r.beginStep(2);
  EXPECT_EQ(r.presence(0), Presence::Active);
}

TEST(Roster, StaleAndEarlyCommandsAreDroppedWithAReason) {
  const auto t0 = Clock::now();
  Roster r = running(1, t0);
  r.onCommand(command(0, 0), 0, t0);
  r.beginStep(1);
  r.onCommand(command(0, 1), 1, t0);
  r.beginStep(2);
  const CommandVerdict stale = r.onCommand(command(0, 0), 2, t0);
  EXPECT_EQ(stale.kind, CommandVerdict::Kind::StaleStep);
  EXPECT_EQ(stale.detail, "robot 0 step 0 after step 1");
  const CommandVerdict ahead = r.onCommand(command(0, 3), 2, t0);
  EXPECT_EQ(ahead.kind, CommandVerdict::Kind::AheadOfStep);
  EXPECT_EQ(ahead.detail, "robot 0 step 3 ahead of the world's step 2");
  EXPECT_FALSE(r.hasCommand(0));
}

TEST(Roster, RepeatedCommandCountsOnce) {
  const auto t0 = Clock::now();
  Roster r = running(1, t0);
  CommandSample first = command(0, 0);
  CommandSample again = first;
  again.velocity = {9.0, 9.0};
  again.transmission = 1;
  EXPECT_TRUE(r.onCommand(first, 0, t0).awaited);
  const CommandVerdict v = r.onCommand(again, 0, t0);
  EXPECT_EQ(v.kind, CommandVerdict::Kind::Accepted);
  EXPECT_FALSE(v.awaited);
  std::vector<Vec2> out;
  r.lockStepCommands(out);
  EXPECT_EQ(out[0].x, 0.0) << "the first command of a step counts";
}

TEST(Roster, TwoAgentsWithOneIdAreReportedOnce) {
  const auto t0 = Clock::now();
  Roster r = running(2, t0);
  // Robot 0: a restarted agent is a new writer once, and that is fine.
  r.onCommand(command(0, 0, 1), 0, t0);
  r.onCommand(command(0, 0, 2), 0, t0);
  r.onCommand(command(0, 0, 2), 0, t0);
  EXPECT_EQ(r.counters().duplicate_agents, 0u);
  // Robot 1: two agents alternate.
  for (int k = 0; k < 6; ++k) r.onCommand(command(1, 0, static_cast<std::uint8_t>(10 + k % 2)), 0, t0);
  EXPECT_EQ(r.counters().duplicate_agents, 1u);
}

TEST(Roster, StoppingOrLostAgentIsAbsent) {
  const auto t0 = Clock::now();
  Roster r = running(2, t0);
  r.onStatus(0, AgentState::Stopping, t0);
  r.onAgentGone(1, "its liveliness lapsed or it left");
  EXPECT_EQ(r.presence(0), Presence::Absent);
  EXPECT_EQ(r.presence(1), Presence::Absent);
  EXPECT_TRUE(r.commandsDone());
  // And it comes back at the next step.
  r.onStatus(1, AgentState::Running, t0);
  EXPECT_TRUE(r.joinsNextStep(1));
}

TEST(Roster, FirstAnswersOfThePreviousStepForTheCopyPolicy) {
  const auto t0 = Clock::now();
  Roster r = running(3, t0);
  EXPECT_EQ(r.firstAnswersOfPreviousStep(), std::make_pair(0u, 0u)) << "nothing was sent before step 0";
  r.onCommand(command(0, 0, 1, 0), 0, t0);
  r.onCommand(command(1, 0, 2, 1), 0, t0);  // answers a resend: its first transmission was lost
  r.beginStep(1);
  // Robot 2 answers step 0's first transmission late, during step 1.
  r.onCommand(command(2, 0, 3, 0), 1, t0);
  EXPECT_EQ(r.firstAnswersOfPreviousStep(), std::make_pair(3u, 2u));
}

TEST(Roster, RealTimeCommandsMoveOnlyWhileFresh) {
  const auto t0 = Clock::now();
  Roster r = realTime(2);
  std::vector<Vec2> v;
  r.realTimeCommands(0, t0, v);
  EXPECT_EQ(r.counters().stopped_robot_steps, 2u);
  EXPECT_EQ(r.counters().deadline_stops, 0u) << "never commanded: not a deadline stop";
  r.onCommand(command(0, 7), 0, t0);
  r.realTimeCommands(1, t0 + 100ms, v);
  EXPECT_EQ(v[0].x, 0.0);
  EXPECT_EQ(v[0].y, -0.02);
  EXPECT_EQ(r.moving(), 1u);
  r.realTimeCommands(2, t0 + 600ms, v);  // older than the deadline
  EXPECT_EQ(v[0].y, 0.0);
  EXPECT_EQ(r.counters().deadline_stops, 1u);
  r.onCommand(command(0, 8), 0, t0 + 700ms);
  r.realTimeCommands(3, t0 + 750ms, v);
  EXPECT_EQ(v[0].y, -0.02);
  EXPECT_EQ(r.counters().rejoins, 1u);
  const CommandVerdict old = r.onCommand(command(0, 5), 0, t0 + 800ms);
  EXPECT_EQ(old.kind, CommandVerdict::Kind::StaleStep);
}

TEST(Roster, IdListIsBounded) {
  EXPECT_EQ(idList({1, 2, 3}), "1, 2, 3");
  EXPECT_EQ(idList({1, 2, 3, 4}, 2), "1, 2, ... (4 in all)");
}

}  // namespace
}  // namespace grf::world
