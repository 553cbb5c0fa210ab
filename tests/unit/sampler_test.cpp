// The Metropolis-Hastings accept pass on crafted energies, the chain mean with burn-in,
// and the sampler's determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "grf/random.hpp"
#include "grf/sampler.hpp"

namespace grf {
namespace {

struct Chain {
  std::vector<double> ux, uy, e, xi;  // xi: the exponential accept draws
  explicit Chain(int k) : ux(k), uy(k), e(k), xi(k, 0.5) {
    for (int i = 0; i < k; ++i) ux[i] = i + 1, uy[i] = -(i + 1);
  }
  Vec2 run(Vec2 x0, double e0, double t = 1.0, double burn = 0.6, SamplerOutput out = SamplerOutput::Mean) const {
    return runChain(x0, e0, ux.data(), uy.data(), e.data(), xi.data(), static_cast<int>(ux.size()), t, burn, out);
  }
};

TEST(Chain, AlwaysDownhillAcceptsEveryProposal) {
  Chain c(100);
  for (int i = 0; i < 100; ++i) c.e[i] = -i;  // each proposal lower than the last
  // b = floor(0.6 * 101) = 60: the mean of x_60 .. x_100 (41 states), x_k = k.
  const Vec2 m = c.run({0, 0}, 1.0);
  EXPECT_DOUBLE_EQ(m.x, 80.0);
  EXPECT_DOUBLE_EQ(m.y, -80.0);
  EXPECT_EQ(c.run({0, 0}, 1.0, 1.0, 0.6, SamplerOutput::Sample).x, 100.0);
}

TEST(Chain, HugeEnergiesAreNeverAccepted) {
  Chain c(100);
  for (int i = 0; i < 100; ++i) c.e[i] = 1e9;
  const Vec2 m = c.run({0.25, -0.5}, 0.0);
  EXPECT_EQ(m.x, 0.25);
  EXPECT_EQ(m.y, -0.5);
}

TEST(Chain, UphillAcceptedWhenWithinTheExponentialDraw) {
  // Accept iff dE <= T xi: with xi ~ Exp(1) that has probability exp(-dE / T).
  Chain c(4);
  const double t = 2.0, l2 = std::log(2.0);
  c.e = {t * l2, 2 * t * l2, 3 * t * l2, 4 * t * l2};
  c.xi = {0.70, 0.69, 1.3, 0.1};
  // k=1: dE = T ln 2 <= 0.70 T: accept (x=1); k=2: dE = T ln 2 > 0.69 T: reject;
  // k=3: dE = 2 T ln 2 > 1.3 T: reject; k=4: reject. Burn-in 0: mean of x_0..x_4.
  EXPECT_DOUBLE_EQ(c.run({0, 0}, 0.0, t, 0.0).x, 4.0 / 5.0);
  c.xi = {0.70, 0.69, 1.4, 0.1};  // now k=3 accepts: x = 0, 1, 1, 3, 3
  EXPECT_DOUBLE_EQ(c.run({0, 0}, 0.0, t, 0.0).x, (0 + 1 + 1 + 3 + 3) / 5.0);
}

TEST(Chain, AcceptanceRateIsMetropolis) {
  // Many single-step chains with dE = 1.5 T and exponential draws: accepted exp(-1.5) of the time.
  RandomStream rs(4, 0, 0, Purpose::Accept);
  int accepted = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = 1.0, e = 1.5, xi = rs.exponential();
    accepted += runChain({0, 0}, 0.0, &u, &u, &e, &xi, 1, 1.0, 0.0, SamplerOutput::Sample).x == 1.0;
  }
  EXPECT_NEAR(accepted / double(n), std::exp(-1.5), 0.004);
}

TEST(Chain, EqualEnergyIsAccepted) {
  Chain c(3);
  c.e = {5.0, 5.0, 5.0};
  c.xi = {0.0, 0.0, 0.0};
  EXPECT_EQ(c.run({0, 0}, 5.0, 1.0, 0.0, SamplerOutput::Sample).x, 3.0);
}

TEST(Chain, BurnInCountsStates) {
  Chain c(10);
  for (int i = 0; i < 10; ++i) c.e[i] = -i;
  // b = floor(0.5 * 11) = 5: mean of x_5 .. x_10 = 7.5
  EXPECT_DOUBLE_EQ(c.run({0, 0}, 1.0, 1.0, 0.5).x, 7.5);
  // b = floor(0.99 * 11) = 10: only the last state.
  EXPECT_DOUBLE_EQ(c.run({0, 0}, 1.0, 1.0, 0.99).x, 10.0);
}

// The chain one step at a time, as grf-model.md states it: the reference the blocked chain
// in runChain() must equal bit for bit.
Vec2 stepByStep(Vec2 x0, double e0, const Chain& c, double t, double burn, SamplerOutput out) {
  const int k_max = static_cast<int>(c.ux.size());
  const int b = std::min(static_cast<int>(std::floor(burn * (k_max + 1))), k_max);
  Vec2 x = x0;
  double e = e0, sx = 0.0, sy = 0.0;
  int count = 0;
  for (int k = 0; k <= k_max; ++k) {
    if (k > 0 && c.e[k - 1] - t * c.xi[k - 1] <= e) {
      x = {c.ux[k - 1], c.uy[k - 1]};
      e = c.e[k - 1];
    }
    if (k >= b) {
      sx += x.x;
      sy += x.y;
      ++count;
    }
  }
  return out == SamplerOutput::Sample ? x : Vec2{sx / count, sy / count};
}

TEST(Chain, BlocksEqualTheStepByStepChainBitForBit) {
  // Random energies on a coarse grid (so ties happen), draws that are sometimes zero, a NaN
  // now and then; every chain length around the block sizes and several burn-ins.
  RandomStream rs(11, 0, 0, Purpose::Accept);
  int chains = 0;
  for (int k = 1; k <= 23; ++k) {
    for (const double burn : {0.0, 0.1, 0.35, 0.6, 0.9, 1.0}) {
      for (int rep = 0; rep < 40; ++rep) {
        Chain c(k);
        for (int i = 0; i < k; ++i) {
          c.ux[i] = rs.normal();
          c.uy[i] = rs.normal();
          c.e[i] = std::floor(rs.uniform(-4.0, 4.0) * 2.0) / 2.0;
          c.xi[i] = rs.uniform() < 0.2 ? 0.0 : rs.exponential();
          if (rs.uniform() < 0.03) c.e[i] = std::nan("");
        }
        const double e0 = rep % 7 == 0 ? std::nan("") : rs.uniform(-4.0, 4.0);
        const double t = rep % 2 == 0 ? 1.0 : 0.3;
        for (const SamplerOutput out : {SamplerOutput::Mean, SamplerOutput::Sample}) {
          const Vec2 want = stepByStep({0.5, -0.25}, e0, c, t, burn, out);
          const Vec2 got = c.run({0.5, -0.25}, e0, t, burn, out);
          ASSERT_EQ(std::bit_cast<std::uint64_t>(got.x), std::bit_cast<std::uint64_t>(want.x))
              << "K " << k << " burn " << burn << " rep " << rep;
          ASSERT_EQ(std::bit_cast<std::uint64_t>(got.y), std::bit_cast<std::uint64_t>(want.y))
              << "K " << k << " burn " << burn << " rep " << rep;
        }
        ++chains;
      }
    }
  }
  EXPECT_EQ(chains, 23 * 6 * 40);
}

Neighbourhood sample(std::uint64_t step) {
  Neighbourhood nb;
  nb.self_id = 4;
  nb.self_group = 1;
  nb.step = step;
  nb.own_velocity = {0.3, -0.2};
  nb.neighbours.push_back({1, 1, {0.25, 0.1}, {0.1, 0.0}});
  nb.neighbours.push_back({7, 0, {-0.2, 0.2}, {0.0, 0.3}});
  return nb;
}

TEST(GrfSampler, DeterministicPerSeedRobotAndStep) {
  const ModelParams mp;
  const SamplerParams sp;
  GrfSampler a(mp, sp, 42), b(mp, sp, 42), c(mp, sp, 43);
  const Vec2 va = a.nextVelocity(sample(10));
  const Vec2 vb = b.nextVelocity(sample(10));
  EXPECT_EQ(va.x, vb.x);
  EXPECT_EQ(va.y, vb.y);
  const Vec2 vc = c.nextVelocity(sample(10));
  EXPECT_NE(va.x, vc.x);
  const Vec2 vd = a.nextVelocity(sample(11));
  EXPECT_NE(va.x, vd.x);
  // Calling again with the same input gives the same output (no hidden state).
  const Vec2 ve = a.nextVelocity(sample(10));
  EXPECT_EQ(va.x, ve.x);
}

TEST(Chain, AcceptedProposalsCountsTheChainsAccepts) {
  // The energies and draws of UphillAcceptedWhenWithinTheExponentialDraw: one accept, then two.
  Chain c(4);
  const double t = 2.0, l2 = std::log(2.0);
  c.e = {t * l2, 2 * t * l2, 3 * t * l2, 4 * t * l2};
  c.xi = {0.70, 0.69, 1.3, 0.1};
  EXPECT_EQ(acceptedProposals(0.0, c.e.data(), c.xi.data(), 4, t), 1);
  c.xi = {0.70, 0.69, 1.4, 0.1};
  EXPECT_EQ(acceptedProposals(0.0, c.e.data(), c.xi.data(), 4, t), 2);
  for (int i = 0; i < 4; ++i) c.e[i] = -i;
  EXPECT_EQ(acceptedProposals(1.0, c.e.data(), c.xi.data(), 4, t), 4);
}

// sampler.proposal adaptive: sigma starts at sampler.sigma (the first step is the normal
// proposal's, bit for bit), moves against the acceptance's gap to the target, and stays within
// its bounds; a sampler keeps one robot's sigma.
TEST(GrfSampler, AdaptiveStepFollowsTheAcceptance) {
  const ModelParams mp;
  SamplerParams normal;
  SamplerParams adaptive = normal;
  adaptive.proposal = ProposalDraws::Adaptive;
  GrfSampler a(mp, adaptive, 42), n(mp, normal, 42);
  EXPECT_EQ(a.sigma(), normal.sigma);
  const Vec2 va = a.nextVelocity(sample(10)), vn = n.nextVelocity(sample(10));
  EXPECT_EQ(va.x, vn.x);
  EXPECT_EQ(va.y, vn.y);
  EXPECT_NE(a.sigma(), normal.sigma);
  EXPECT_EQ(n.sigma(), normal.sigma);
  for (const double target : {0.0, 1.0}) {
    SamplerParams p = adaptive;
    p.adaptive_target = target;
    p.adaptive_gain = 0.5;
    GrfSampler s(mp, p, 7);
    double last = s.sigma();
    for (std::uint64_t step = 0; step < 60; ++step) {
      Neighbourhood nb = sample(step);
      s.nextVelocity(nb);
      // A low target: every step accepts more than it, sigma grows; a high one, it shrinks.
      if (target < 0.5) {
        EXPECT_GE(s.sigma(), last) << step;
      } else {
        EXPECT_LE(s.sigma(), last) << step;
      }
      last = s.sigma();
    }
    EXPECT_EQ(last, target < 0.5 ? p.adaptive_sigma_max : p.adaptive_sigma_min) << "target " << target;
  }
  Neighbourhood other = sample(11);
  other.self_id += 1;
  EXPECT_THROW(a.nextVelocity(other), std::logic_error);
}

TEST(GrfSampler, OutputIsSpeedLimitedAndDrivenToFullSpeed) {
  const ModelParams mp;
  SamplerParams sp;
  sp.temperature = 0.01;  // at T = 1 the drive term (at most 0.15) barely tilts the chain
  GrfSampler s(mp, sp, 1);
  Neighbourhood nb;
  nb.own_velocity = {0.0, 0.0};
  double speed = 0.0;
  for (std::uint64_t step = 0; step < 200; ++step) {
    nb.step = step;
    const Vec2 v = s.nextVelocity(nb);
    ASSERT_LE(std::max(std::fabs(v.x), std::fabs(v.y)), mp.max_speed);
    nb.own_velocity = v;
    speed = std::hypot(v.x, v.y);
  }
  // Alone, the drive term -0.5 m |u|^2 pushes the robot towards full speed.
  EXPECT_GT(speed, 0.95);
}

TEST(GrfSampler, SlowsDownBeforeAWall) {
  // A wall 0.15 m ahead: candidates that keep full speed towards it cost far more energy,
  // so the chain settles on slower ones.
  const ModelParams mp;
  const SamplerParams sp;
  GrfSampler s(mp, sp, 3);
  Neighbourhood nb;
  nb.own_velocity = {1.0, 0.0};
  nb.obstacles.segments.push_back({{0.15, -1.0}, {0.15, 1.0}, true});
  double mean_vx = 0.0;
  for (std::uint64_t step = 0; step < 20; ++step) {
    nb.step = step;
    mean_vx += s.nextVelocity(nb).x / 20.0;
  }
  Neighbourhood open = nb;
  open.obstacles.segments.clear();
  double open_vx = 0.0;
  for (std::uint64_t step = 0; step < 20; ++step) {
    open.step = step;
    open_vx += s.nextVelocity(open).x / 20.0;
  }
  EXPECT_LT(mean_vx, open_vx - 0.05);
}

TEST(GrfSampler, GeometricTemperatureSchedule) {
  ModelParams mp;
  SamplerParams sp;
  sp.schedule = TemperatureSchedule::Geometric;
  sp.temperature = 2.0;
  sp.cooling_rate = 0.5;
  sp.temperature_min = 0.1;
  GrfSampler s(mp, sp, 1);
  EXPECT_DOUBLE_EQ(s.temperatureAt(0), 2.0);
  EXPECT_DOUBLE_EQ(s.temperatureAt(2), 0.5);
  EXPECT_DOUBLE_EQ(s.temperatureAt(20), 0.1);
}

}  // namespace
}  // namespace grf
