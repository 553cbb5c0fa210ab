// CopyPolicy (copy_policy.hpp): the copies a lock-step world sends, learnt from how many first
// transmissions were answered, on links simulated with a seeded random loss.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "grf/copy_policy.hpp"

namespace grf {
namespace {

// One step of `robots` round trips over a link losing each datagram with probability `loss`,
// each way sent policy.copies() times; returns how many first transmissions were answered.
std::uint32_t simulateStep(const CopyPolicy& policy, double loss, std::uint32_t robots, std::mt19937_64& rng) {
  std::bernoulli_distribution lost(loss);
  std::uint32_t answered = 0;
  for (std::uint32_t r = 0; r < robots; ++r) {
    bool there = false, back = false;
    for (int c = 0; c < policy.copies(); ++c) there = there || !lost(rng);
    for (int c = 0; c < policy.copies(); ++c) back = back || !lost(rng);
    answered += there && back;
  }
  return answered;
}

struct Outcome {
  int final_copies = 0;
  int changes_after_warmup = 0;
  double loss = 0.0;
};

Outcome simulate(double loss, int steps = 2000, std::uint32_t robots = 18) {
  CopyPolicy policy;
  std::mt19937_64 rng(42);
  Outcome out;
  int previous = policy.copies();
  for (int s = 0; s < steps; ++s) {
    policy.addStep(robots, simulateStep(policy, loss, robots, rng));
    if (s >= 200 && policy.copies() != previous) ++out.changes_after_warmup;
    previous = policy.copies();
  }
  out.final_copies = policy.copies();
  out.loss = policy.loss();
  return out;
}

TEST(CopyPolicy, StartsWithOneCopy) {
  CopyPolicy p;
  EXPECT_EQ(p.copies(), 1);
  EXPECT_EQ(p.loss(), 0.0);
}

TEST(CopyPolicy, LosslessLinkKeepsOneCopy) {
  const Outcome r = simulate(0.0);
  EXPECT_EQ(r.final_copies, 1);
  EXPECT_EQ(r.changes_after_warmup, 0);
  EXPECT_EQ(r.loss, 0.0);
}

TEST(CopyPolicy, RareLossKeepsOneCopy) {
  const Outcome r = simulate(0.005);
  EXPECT_EQ(r.final_copies, 1);
  EXPECT_NEAR(r.loss, 0.005, 0.004);
}

TEST(CopyPolicy, FivePercentLossSendsTwoCopiesSteadily) {
  const Outcome r = simulate(0.05);
  EXPECT_EQ(r.final_copies, 2);
  EXPECT_LE(r.changes_after_warmup, 2) << "the copies flip with the noise of the estimate";
  EXPECT_NEAR(r.loss, 0.05, 0.02) << "the loss is learnt through the copies in use";
}

TEST(CopyPolicy, ThirtyPercentLossSendsThree) {
  const Outcome r = simulate(0.30);
  EXPECT_EQ(r.final_copies, 3);
  EXPECT_NEAR(r.loss, 0.30, 0.05);
}

TEST(CopyPolicy, ComesBackToOneCopyWhenTheLossEnds) {
  CopyPolicy policy;
  std::mt19937_64 rng(7);
  for (int s = 0; s < 500; ++s) policy.addStep(18, simulateStep(policy, 0.10, 18, rng));
  EXPECT_GE(policy.copies(), 2);
  for (int s = 0; s < 500; ++s) policy.addStep(18, simulateStep(policy, 0.0, 18, rng));
  EXPECT_EQ(policy.copies(), 1);
}

TEST(CopyPolicy, IgnoresEmptyStepsAndClampsAnswers) {
  CopyPolicy policy;
  policy.addStep(0, 0);
  EXPECT_EQ(policy.loss(), 0.0);
  for (int s = 0; s < 100; ++s) policy.addStep(10, 25);  // more answers than robots: counted as all
  EXPECT_EQ(policy.loss(), 0.0);
  EXPECT_EQ(policy.copies(), 1);
}

TEST(CopyPolicy, MaxCopiesCaps) {
  CopyPolicySettings s;
  s.max_copies = 2;
  CopyPolicy policy(s);
  for (int i = 0; i < 200; ++i) policy.addStep(10, 0);  // nothing answered: total loss
  EXPECT_EQ(policy.copies(), 2);
  EXPECT_GT(policy.loss(), 0.99);
}

}  // namespace
}  // namespace grf
