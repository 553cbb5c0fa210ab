// The world's checkpoint file: the state and the relayed controller messages come back bit for
// bit, a checkpoint without messages reads, and a damaged one is refused naming file and line.
#include "grf/checkpoint.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace grf {
namespace {

// Per process too: ctest may run this binary's tests, or a sanitizer build's, side by side.
std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("grf-checkpoint-test-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

Checkpoint sample() {
  Checkpoint c;
  c.run_id = "run-7";
  c.state.step = 1234;
  for (std::uint32_t i = 0; i < 3; ++i) {
    RobotState r;
    r.id = i;
    r.group = i % 2;
    r.position = {0.1 * i + 1.0 / 3.0, -std::nextafter(0.7, 1.0)};
    r.velocity = {1e-300 * i, -0.0};
    c.state.robots.push_back(r);
  }
  c.messages = {{1.0 / 3.0, -2.5, 1e-310}, {}, {7.0, std::nextafter(1.0, 2.0), -0.0}};
  return c;
}

void expectSameBits(double a, double b) { EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)); }

TEST(Checkpoint, StateAndMessagesComeBackBitForBit) {
  const std::string path = tempPath("roundtrip");
  const Checkpoint in = sample();
  writeCheckpoint(path, in);
  const auto out = readCheckpoint(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->run_id, in.run_id);
  EXPECT_EQ(out->state.step, in.state.step);
  ASSERT_EQ(out->state.robots.size(), in.state.robots.size());
  for (std::size_t i = 0; i < in.state.robots.size(); ++i) {
    EXPECT_EQ(out->state.robots[i].group, in.state.robots[i].group);
    expectSameBits(out->state.robots[i].position.x, in.state.robots[i].position.x);
    expectSameBits(out->state.robots[i].position.y, in.state.robots[i].position.y);
    expectSameBits(out->state.robots[i].velocity.x, in.state.robots[i].velocity.x);
    expectSameBits(out->state.robots[i].velocity.y, in.state.robots[i].velocity.y);
  }
  ASSERT_EQ(out->messages.size(), in.messages.size());
  for (std::size_t i = 0; i < in.messages.size(); ++i) {
    ASSERT_EQ(out->messages[i].size(), in.messages[i].size()) << "robot " << i;
    for (std::size_t k = 0; k < in.messages[i].size(); ++k) expectSameBits(out->messages[i][k], in.messages[i][k]);
  }
}

TEST(Checkpoint, WithoutMessagesThereAreNone) {
  const std::string path = tempPath("plain");
  Checkpoint in = sample();
  in.messages.clear();
  writeCheckpoint(path, in);
  const auto out = readCheckpoint(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(out.has_value());
  EXPECT_TRUE(out->messages.empty());
  EXPECT_EQ(out->state.robots.size(), 3u);
}

TEST(Checkpoint, MissingFileIsNoCheckpoint) { EXPECT_FALSE(readCheckpoint(tempPath("absent")).has_value()); }

TEST(Checkpoint, DamagedMessagesAreRefusedNamingTheLine) {
  const std::string path = tempPath("damaged");
  const auto refused = [&](const std::string& robot_line) {
    std::ofstream(path) << "grf-checkpoint 1\nrun_id r\nstep 5\nrobots 1\n" << robot_line << "\nend\n";
    try {
      readCheckpoint(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused("0 0 0.5 0.5 0 0 3 1 2").find(path + ":5:"), std::string::npos) << "shorter than its length";
  EXPECT_NE(refused("0 0 0.5 0.5 0 0 2 1 2 9").find("after the robot's message"), std::string::npos);
  EXPECT_NE(refused("0 0 0.5 0.5 0 0 0").find("a message of 0 doubles"), std::string::npos);
  EXPECT_NE(refused("0 0 0.5 0.5 0 0 2 1 x").find("'x' is not a number"), std::string::npos);
  EXPECT_EQ(refused("0 0 0.5 0.5 0 0 2 1 2"), "") << "a whole message reads";
  std::filesystem::remove(path);
}

TEST(Checkpoint, MessagesMustBeOnePerRobot) {
  Checkpoint in = sample();
  in.messages.pop_back();
  EXPECT_THROW(writeCheckpoint(tempPath("mismatch"), in), std::invalid_argument);
}

}  // namespace
}  // namespace grf
