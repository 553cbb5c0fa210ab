// How agents and the monitor follow their world (grf/world_watch.hpp).
#include <gtest/gtest.h>

#include <chrono>

#include "grf/world_watch.hpp"

namespace grf {
namespace {

using C = WorldWatch::Change;
using namespace std::chrono_literals;

TEST(WorldWatch, FoundLostBackEnded) {
  WorldWatch w(3.0);
  const auto t0 = WorldWatch::Clock::now();
  EXPECT_EQ(w.onAlive(false, t0), C::None) << "nothing to lose before a world was found";
  EXPECT_EQ(w.onWorldInfo("run-a", false, t0), C::Found);
  EXPECT_EQ(w.onAlive(true, t0), C::None);
  EXPECT_EQ(w.onAlive(false, t0 + 1s), C::Lost);
  EXPECT_TRUE(w.lost());
  EXPECT_DOUBLE_EQ(w.lostFor(t0 + 2s), 1.0);
  EXPECT_EQ(w.poll(t0 + 3s), C::None) << "within the wait";
  EXPECT_EQ(w.onAlive(true, t0 + 3s), C::Back);
  EXPECT_FALSE(w.lost());
  EXPECT_EQ(w.onWorldInfo("run-a", true, t0 + 4s), C::Ended);
  EXPECT_TRUE(w.over() && w.ended() && !w.gaveUp());
  EXPECT_EQ(w.onAlive(false, t0 + 5s), C::None) << "an ended run is not lost";
}

TEST(WorldWatch, GivesUpAfterTheWait) {
  WorldWatch w(3.0);
  const auto t0 = WorldWatch::Clock::now();
  w.onWorldInfo("run-a", false, t0);
  EXPECT_EQ(w.onAlive(false, t0), C::Lost);
  EXPECT_EQ(w.poll(t0 + 2999ms), C::None);
  EXPECT_EQ(w.poll(t0 + 3s), C::GaveUp);
  EXPECT_TRUE(w.gaveUp() && w.over());
  EXPECT_EQ(w.poll(t0 + 4s), C::None) << "once";
  EXPECT_EQ(w.describe(C::GaveUp), "the world of run run-a did not come back within 3 s: giving up");
}

TEST(WorldWatch, ASampleFromARestartedWorldIsBack) {
  WorldWatch w(10.0);
  const auto t0 = WorldWatch::Clock::now();
  w.onWorldInfo("run-a", false, t0);
  w.onAlive(false, t0 + 1s);
  EXPECT_EQ(w.onWorldInfo("run-a", false, t0 + 2s), C::Back) << "a sample only comes from a live writer";
}

TEST(WorldWatch, AnotherRunReplacesOurs) {
  WorldWatch w(10.0);
  const auto t0 = WorldWatch::Clock::now();
  w.onWorldInfo("run-a", false, t0);
  EXPECT_EQ(w.onWorldInfo("run-b", false, t0), C::Replaced);
  EXPECT_TRUE(w.over() && !w.ended());
  EXPECT_EQ(w.runId(), "run-a");
  EXPECT_EQ(w.describe(C::Replaced), "a new run replaced run run-a: this run is over");
  EXPECT_EQ(w.describe(C::None), "");
}

}  // namespace
}  // namespace grf
