// An agent's reported state (agent/core/lifecycle.hpp), on a made-up clock.
#include <gtest/gtest.h>

#include "grf/agent/lifecycle.hpp"

namespace grf::agent {
namespace {

using namespace std::chrono_literals;
using Clock = Lifecycle::Clock;

TEST(Lifecycle, StartsThenRunsOnceMatched) {
  Lifecycle l(1.0);
  EXPECT_EQ(l.state(), AgentState::Starting);
  EXPECT_TRUE(l.changed()) << "the first status sample says Starting";
  l.markReported();
  EXPECT_EQ(l.check(Clock::time_point{} + 10s), Lifecycle::Change::None) << "no input yet: never stale";
  l.endpointsMatched();
  EXPECT_EQ(l.state(), AgentState::Running);
  EXPECT_TRUE(l.changed());
  EXPECT_FALSE(l.staleAt()) << "no input yet";
}

TEST(Lifecycle, StaleWithoutInputAndBackWithTheNext) {
  Lifecycle l(0.5);
  l.endpointsMatched();
  l.markReported();
  const auto t0 = Clock::time_point{} + 1s;
  l.noteInput(t0);
  ASSERT_TRUE(l.staleAt());
  EXPECT_EQ(*l.staleAt(), t0 + 500ms);
  EXPECT_EQ(l.check(t0 + 500ms), Lifecycle::Change::None) << "stale only past the limit";
  EXPECT_FALSE(l.changed());
  EXPECT_EQ(l.check(t0 + 501ms), Lifecycle::Change::BecameStale);
  EXPECT_EQ(l.state(), AgentState::Stale);
  EXPECT_TRUE(l.changed());
  EXPECT_FALSE(l.staleAt()) << "already stale";
  l.markReported();
  l.noteInput(t0 + 2s);
  EXPECT_EQ(l.state(), AgentState::Running);
  EXPECT_TRUE(l.changed());
}

TEST(Lifecycle, Stopping) {
  Lifecycle l(1.0);
  l.endpointsMatched();
  l.stopping();
  EXPECT_EQ(l.state(), AgentState::Stopping);
  EXPECT_STREQ(agentStateName(l.state()), "stopping");
}

}  // namespace
}  // namespace grf::agent
