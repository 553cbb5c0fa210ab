// A literal reading of grf-model.md's reference profile, written apart from the batched
// energy (absolute coordinates, one candidate at a time), must give Simulation's trajectory
// bit for bit. This catches silent drift in the vectorised candidate loop, the
// relative-coordinate energy and the wall-chord code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "grf/params.hpp"
#include "grf/random_lanes.hpp"
#include "grf/scenario.hpp"
#include "grf/simulation.hpp"
#include "grf/types.hpp"

namespace grf {
namespace {

// The constants of grf-model.md (reference profile), typed in from the spec text.
struct SpecConstants {
  double dt = 0.02, vmax = 1.0, lambda = 0.5;
  double eps = 0.04, eps0 = 0.04, r0 = 0.8, alpha = 1.0, floor = 1e-9;
  double k_obs = 0.5, c_obs = 16.0, r_obs = 0.3, spacing = 0.1;
  double k_pair = 0.8, c_same = -16.0, c_other = 16.0, r_safe = 0.3, e_break = 10000.0;
  double m = 0.3, g_limit = 1.0, g_floor = 1e-9;
  int K = 100;
  double sigma = 0.2, T = 1.0, burn_in = 0.6;
};
const SpecConstants kSpec;

// How often each branch of the energy ran: a test must exercise what it claims to check.
struct Branches {
  long wall_chords = 0;  // a chord cut from a wall line
  long corners = 0;      // one candidate with chords on two walls
  long breaks = 0;       // E_break (a group mate would be lost)
  long other_close = 0;  // another group's robot within r_safe
  long consensus = 0;    // a group mate between r_safe and lambda
};

// "The pair potential Phi".
double phi(double r, double c) {
  const SpecConstants& s = kSpec;
  const double pi = 3.14159265358979323846;
  r += s.floor;
  return s.eps * (6.0 / (s.alpha - 6.0) * std::exp(s.alpha) * (1.0 - r / s.r0) -
                  s.alpha / (s.alpha - 6.0) * std::pow(s.r0 / r, 6)) +
         c / (4.0 * pi * s.eps0 * r);
}

// "Speed limit", reference profile: box limit.
Vec2 boxLimit(Vec2 u, double limit) {
  const double biggest = std::max(std::fabs(u.x), std::fabs(u.y));
  if (biggest <= limit) return u;
  const double s = limit / biggest;
  return {u.x * s, u.y * s};
}

// "Obstacle term", walls only: the four lines y = -W, x = W, y = W, x = -W, each chord
// running towards increasing coordinates.
double wallTerm(Vec2 p, double W, Branches& n) {
  struct WallLine {
    bool horizontal;  // y = c (parameter x), else x = c (parameter y)
    double c;
  };
  const WallLine lines[4] = {{true, -W}, {false, W}, {true, W}, {false, -W}};
  double e = 0.0;
  int chords = 0;
  for (const WallLine& l : lines) {
    const double h = std::fabs(l.horizontal ? p.y - l.c : p.x - l.c);
    if (h > kSpec.r_obs) continue;
    ++chords;
    const double half = std::sqrt(kSpec.r_obs * kSpec.r_obs - h * h);
    const double foot = l.horizontal ? p.x : p.y;
    const double lo = foot - half, hi = foot + half;
    std::vector<double> along = {lo};
    if (hi > lo) along.push_back(hi);
    for (int k = 1; lo + k * kSpec.spacing < hi; ++k) along.push_back(lo + k * kSpec.spacing);
    for (double s : along) {
      const Vec2 o = l.horizontal ? Vec2{s, l.c} : Vec2{l.c, s};
      e += phi(std::hypot(p.x - o.x, p.y - o.y) * kSpec.k_obs, kSpec.c_obs);
    }
  }
  n.wall_chords += chords;
  if (chords >= 2) ++n.corners;
  return e;
}

// "Neighbours": N_i = { j != i : |q_j - q_i| <= lambda }, by increasing id.
std::vector<std::size_t> neighbourSet(const SwarmState& s, std::size_t i) {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < s.robots.size(); ++j) {
    const Vec2 d = s.robots[j].position - s.robots[i].position;
    if (j != i && std::sqrt(d.x * d.x + d.y * d.y) <= kSpec.lambda) out.push_back(j);
  }
  return out;
}

// "The energy of one candidate velocity": obstacle + pair + kinetic terms, or E_break.
double energy(const SwarmState& s, std::size_t i, const std::vector<std::size_t>& nbrs, Vec2 u, double W, Branches& n) {
  const RobotState& me = s.robots[i];
  const Vec2 p = me.position + u * kSpec.dt;
  const double u_obs = wallTerm(p, W, n);
  double pair = 0.0, M = kSpec.m;
  Vec2 G{0.0, 0.0};
  bool broken = false;
  for (std::size_t j : nbrs) {
    const RobotState& o = s.robots[j];
    const Vec2 pj = o.position + o.velocity * kSpec.dt;
    const double d = std::hypot(p.x - pj.x, p.y - pj.y);
    const bool same = o.group == me.group;
    if (!same && d > kSpec.r_safe) continue;
    if (same && d > kSpec.lambda) {
      broken = true;
      continue;
    }
    if (!same) ++n.other_close;
    pair += phi(kSpec.k_pair * d, same ? kSpec.c_same : kSpec.c_other);
    if (same && d > kSpec.r_safe && d < kSpec.lambda) {
      G = G + (o.velocity - u);
      M += kSpec.m;
      ++n.consensus;
    }
  }
  if (broken) {
    ++n.breaks;
    return u_obs + kSpec.e_break;
  }
  // "Kinetic terms".
  G = boxLimit(G, kSpec.g_limit);
  const double consensus = 0.5 * M * (G.x * G.x + G.y * G.y + kSpec.g_floor);
  const double drive = 0.5 * M * (kSpec.vmax - (u.x * u.x + u.y * u.y));
  return u_obs + pair + consensus + drive;
}

// "Sampling": Metropolis over K proposals centred on v_i(t); mean of x_b .. x_K.
// Accepting when E(u) - T xi <= E(x), xi ~ Exp(1), has probability min(1, exp(-dE / T)); the
// draws are the step's keyed batches, as in the sampler.
Vec2 nextVelocity(const SwarmState& s, std::size_t i, std::uint64_t seed, double W, Branches& n) {
  const RobotState& me = s.robots[i];
  const std::vector<std::size_t> nbrs = neighbourSet(s, i);
  std::vector<double> normals(2 * static_cast<std::size_t>(kSpec.K)), xis(static_cast<std::size_t>(kSpec.K));
  drawNormals({seed, me.id, s.step, Purpose::Proposal}, normals.data(), normals.size());
  drawExponentials({seed, me.id, s.step, Purpose::Accept}, xis.data(), xis.size());
  const int b = static_cast<int>(std::floor(kSpec.burn_in * (kSpec.K + 1)));
  Vec2 x = me.velocity;
  double e_x = energy(s, i, nbrs, x, W, n);
  Vec2 sum{0.0, 0.0};
  int count = 0;  // b = 60 > 0: x_0 is never part of the mean
  for (int k = 1; k <= kSpec.K; ++k) {
    const double nx = normals[2 * k - 2];
    const double ny = normals[2 * k - 1];
    const Vec2 u = boxLimit({me.velocity.x + kSpec.sigma * nx, me.velocity.y + kSpec.sigma * ny}, kSpec.vmax);
    const double e_u = energy(s, i, nbrs, u, W, n);
    if (e_u - kSpec.T * xis[k - 1] <= e_x) {
      x = u;
      e_x = e_u;
    }
    if (k >= b) {
      sum = sum + x;
      ++count;
    }
  }
  return boxLimit({sum.x / count, sum.y / count}, kSpec.vmax);
}

// "One step": all robots choose from the step-t state, then all move. Walls are solid: a
// robot the potential did not stop stays on the edge (the project's kinematics).
void referenceStep(SwarmState& s, std::uint64_t seed, double W, Branches& n) {
  std::vector<Vec2> v(s.robots.size());
  for (std::size_t i = 0; i < s.robots.size(); ++i) v[i] = nextVelocity(s, i, seed, W, n);
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    RobotState& r = s.robots[i];
    r.velocity = v[i];
    const Vec2 q = r.position + v[i] * kSpec.dt;
    r.position = {std::clamp(q.x, -W, W), std::clamp(q.y, -W, W)};
  }
  ++s.step;
}

// The scenario must be the spec's reference profile, or the comparison means nothing.
void expectSpecParameters(const Scenario& sc) {
  const ModelParams& m = sc.model;
  ASSERT_EQ(sc.controller, Controller::Grf);
  ASSERT_EQ(m.profile, Profile::Reference);
  ASSERT_EQ(m.speed_limit, SpeedLimit::Box);
  ASSERT_EQ(sc.noise.level, 0.0);
  ASSERT_TRUE(sc.obstacles.empty());
  const double model[][2] = {{m.dt, kSpec.dt},
                             {m.max_speed, kSpec.vmax},
                             {m.sensing_range, kSpec.lambda},
                             {m.potential.epsilon, kSpec.eps},
                             {m.potential.epsilon0, kSpec.eps0},
                             {m.potential.r0, kSpec.r0},
                             {m.potential.alpha, kSpec.alpha},
                             {m.potential.distance_floor, kSpec.floor},
                             {m.obstacle_scale, kSpec.k_obs},
                             {m.charge_obstacle, kSpec.c_obs},
                             {m.obstacle_range, kSpec.r_obs},
                             {m.obstacle_spacing, kSpec.spacing},
                             {m.pair_scale, kSpec.k_pair},
                             {m.charge_same, kSpec.c_same},
                             {m.charge_other, kSpec.c_other},
                             {m.safe_range, kSpec.r_safe},
                             {m.break_energy, kSpec.e_break},
                             {m.mass, kSpec.m},
                             {m.consensus_limit, kSpec.g_limit},
                             {m.kinetic_floor, kSpec.g_floor},
                             {sc.sampler.sigma, kSpec.sigma},
                             {sc.sampler.temperature, kSpec.T},
                             {sc.sampler.burn_in, kSpec.burn_in}};
  for (const auto& pair : model) EXPECT_EQ(pair[0], pair[1]);
  ASSERT_EQ(sc.sampler.proposals, kSpec.K);
  ASSERT_EQ(sc.sampler.schedule, TemperatureSchedule::Constant);
  ASSERT_EQ(sc.sampler.output, SamplerOutput::Mean);
}

// Exact equality of every robot's velocity and position; names the first difference.
::testing::AssertionResult sameState(const SwarmState& ref, const SwarmState& sim, const char* label) {
  if (ref.step != sim.step || ref.robots.size() != sim.robots.size()) {
    return ::testing::AssertionFailure() << label << ": step or robot count differ";
  }
  for (std::size_t i = 0; i < ref.robots.size(); ++i) {
    const RobotState& a = ref.robots[i];
    const RobotState& b = sim.robots[i];
    if (!(a.velocity == b.velocity) || !(a.position == b.position)) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "%s: robot %zu after step %llu: reference v=(%.17g, %.17g) q=(%.17g, %.17g), "
                    "simulation v=(%.17g, %.17g) q=(%.17g, %.17g)",
                    label, i, static_cast<unsigned long long>(ref.step), a.velocity.x, a.velocity.y, a.position.x,
                    a.position.y, b.velocity.x, b.velocity.y, b.position.x, b.position.y);
      return ::testing::AssertionFailure() << buf;
    }
  }
  return ::testing::AssertionSuccess();
}

// Runs the reference beside Simulation with 1 and with 2 threads, comparing after each step.
Branches compareRuns(const Scenario& sc, int steps) {
  Branches n;
  Simulation one(sc, 1);
  Simulation two(sc, 2);
  SwarmState ref = one.state();
  EXPECT_TRUE(sameState(ref, two.state(), "initial state, 2 threads"));
  for (int t = 0; t < steps; ++t) {
    referenceStep(ref, sc.seed, sc.arena_half_width, n);
    one.step();
    two.step();
    const auto r1 = sameState(ref, one.state(), "1 thread");
    const auto r2 = sameState(ref, two.state(), "2 threads");
    EXPECT_TRUE(r1);
    EXPECT_TRUE(r2);
    if (!r1 || !r2) break;  // later steps only repeat the first difference
  }
  std::printf("[ branches ] wall chords %ld, corners %ld, E_break %ld, other group < r_safe %ld, consensus %ld\n",
              n.wall_chords, n.corners, n.breaks, n.other_close, n.consensus);
  return n;
}

// Each branch of the energy ran at least once, so a match cannot come from an untested path.
void expectBranchesExercised(const Branches& n, bool corners) {
  EXPECT_GT(n.wall_chords, 0);
  if (corners) {
    EXPECT_GT(n.corners, 0);
  }
  EXPECT_GT(n.breaks, 0);
  EXPECT_GT(n.other_close, 0);
  EXPECT_GT(n.consensus, 0);
}

TEST(ReferenceModel, PhiMatchesTheSpecTable) {
  // grf-model.md, "Check values": the reference reads the formula right.
  const double d[] = {0.15, 0.20, 0.26, 0.30, 0.50};
  const double same[] = {436.963, -74.048, -127.233, -121.747, -79.131};
  const double other[] = {967.479, 323.839, 178.834, 143.512, 80.024};
  const double wall[] = {12207.47, 2415.348, 679.225, 396.213, 135.824};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(phi(0.8 * d[k], -16.0), same[k], 5e-4) << d[k];
    EXPECT_NEAR(phi(0.8 * d[k], 16.0), other[k], 5e-4) << d[k];
    EXPECT_NEAR(phi(d[k] / 2.0, 16.0), wall[k], 5e-3) << d[k];
  }
}

TEST(ReferenceModel, Segregation15x10MatchesBitForBit) {
  const Scenario sc = loadScenario(std::string(GRF_SOURCE_DIR) + "/deploy/scenarios/segregation-15x10.yaml");
  ASSERT_EQ(sc.robotCount(), 150u);
  ASSERT_EQ(sc.groupCount(), 15u);
  ASSERT_NO_FATAL_FAILURE(expectSpecParameters(sc));
  expectBranchesExercised(compareRuns(sc, 600), /*corners=*/false);
}

TEST(ReferenceModel, CrowdedCornersMatchBitForBit) {
  // 20 robots of 4 groups spread over a 1.6 x 1.6 m arena: walls and corners in range of
  // most robots, other groups within r_safe, group mates drifting apart (E_break).
  const Scenario sc = parseScenario(
      "name: crowded\nseed: 7\nsteps: 600\narena: {half_width: 0.8}\n"
      "groups: {count: 4, size: 5}\ninit: {spread: 1.0}\n",
      "<reference_model_test>");
  ASSERT_NO_FATAL_FAILURE(expectSpecParameters(sc));
  expectBranchesExercised(compareRuns(sc, 600), /*corners=*/true);
}

}  // namespace
}  // namespace grf
