// Benchmarks of the core: one robot-step of the sampler by neighbourhood size, against a
// straightforward scalar baseline in the same run, and whole-simulation robot-steps per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "grf/obstacles.hpp"
#include "grf/random.hpp"
#include "grf/random_lanes.hpp"
#include "grf/sampler.hpp"
#include "grf/scenario.hpp"
#include "grf/simulation.hpp"

namespace {

// A neighbourhood as in a dense cluster: n robots within range, half of them group mates.
grf::Neighbourhood cluster(int n, bool wall) {
  grf::Neighbourhood nb;
  nb.self_id = 1000;
  nb.self_group = 0;
  nb.own_velocity = {0.4, 0.3};
  grf::RandomStream rs(1, 0, 0, grf::Purpose::InitialState);
  for (int j = 0; j < n; ++j) {
    const double a = rs.uniform(0, 2 * std::numbers::pi), r = rs.uniform(0.2, 0.45);
    nb.neighbours.push_back({static_cast<std::uint32_t>(j),
                             static_cast<std::uint32_t>(j % 2),
                             {r * std::cos(a), r * std::sin(a)},
                             {rs.uniform(-0.3, 0.3), rs.uniform(-0.3, 0.3)}});
  }
  if (wall) nb.obstacles.segments.push_back({{0.2, -5.0}, {0.2, 5.0}, true});
  return nb;
}

void BM_SamplerRobotStep(benchmark::State& state) {
  const grf::ModelParams mp;
  const grf::SamplerParams sp;
  grf::GrfSampler sampler(mp, sp, 1);
  grf::Neighbourhood nb = cluster(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) {
    nb.step++;
    benchmark::DoNotOptimize(sampler.nextVelocity(nb));
  }
}
// One iteration is one robot-step: the Time column is the cost of a robot-step.
BENCHMARK(BM_SamplerRobotStep)->ArgsProduct({{0, 5, 10, 20}, {0, 1}})->ArgNames({"neighbours", "wall"});

// Baseline: the same model computed the straightforward way, one candidate at a time, with
// std::pow and std::normal_distribution-style Box-Muller draws; the ratio to
// BM_SamplerRobotStep is the gain of batching and vectorising.
double naivePhi(double r, double c) {
  const double eps = 0.04, alpha = 1.0, r0 = 0.8;
  r += 1e-9;
  return eps *
             (6.0 / (alpha - 6.0) * std::exp(alpha) * (1.0 - r / r0) - alpha / (alpha - 6.0) * std::pow(r0 / r, 6.0)) +
         c / (4.0 * std::numbers::pi * 0.04 * r);
}

double naiveEnergy(const grf::Neighbourhood& nb, double ux, double uy) {
  const double dt = 0.02;
  double e = 0.0, gx = 0.0, gy = 0.0, m = 0.3;
  bool broken = false;
  for (const auto& n : nb.neighbours) {
    const double vjx = nb.own_velocity.x + n.rel_velocity.x, vjy = nb.own_velocity.y + n.rel_velocity.y;
    const double d = std::hypot(ux * dt - (n.rel_position.x + vjx * dt), uy * dt - (n.rel_position.y + vjy * dt));
    if (n.group == nb.self_group) {
      if (d > 0.5) broken = true;
      e += naivePhi(0.8 * d, -16.0);
      if (d > 0.3 && d < 0.5) gx += vjx - ux, gy += vjy - uy, m += 0.3;
    } else if (d <= 0.3) {
      e += naivePhi(0.8 * d, 16.0);
    }
  }
  if (broken) return 10000.0;
  const double g = std::max(std::fabs(gx), std::fabs(gy));
  if (g > 1.0) gx /= g, gy /= g;
  return e + 0.5 * m * (gx * gx + gy * gy + 1e-9) + 0.5 * m * (1.0 - (ux * ux + uy * uy));
}

void BM_NaiveBaselineRobotStep(benchmark::State& state) {
  grf::Neighbourhood nb = cluster(static_cast<int>(state.range(0)), false);
  grf::RandomStream rs(2, 0, 0, grf::Purpose::Proposal);
  auto gauss = [&] {
    return std::sqrt(-2.0 * std::log(1.0 - rs.uniform())) * std::cos(2 * std::numbers::pi * rs.uniform());
  };
  for (auto _ : state) {
    const double vx = nb.own_velocity.x, vy = nb.own_velocity.y;
    double cx = vx, cy = vy, ce = naiveEnergy(nb, vx, vy), sx = 0, sy = 0;
    for (int k = 1; k <= 100; ++k) {
      const double ux = std::clamp(vx + 0.2 * gauss(), -1.0, 1.0), uy = std::clamp(vy + 0.2 * gauss(), -1.0, 1.0);
      const double e = naiveEnergy(nb, ux, uy);
      if (rs.uniform() < std::exp(-(e - ce))) cx = ux, cy = uy, ce = e;
      if (k >= 60) sx += cx, sy += cy;
    }
    benchmark::DoNotOptimize(sx + sy);
  }
}
BENCHMARK(BM_NaiveBaselineRobotStep)->Arg(0)->Arg(5)->Arg(10)->Arg(20)->ArgName("neighbours");

// One robot-step's draws: 200 normals (the proposals' offsets) and 100 exponentials (the
// accept variates) of a keyed batch, by code path (0 the fastest this CPU has: AVX-512 where
// present, 1 AVX2, 2 the portable code; all give the same bits).
void BM_RobotStepDraws(benchmark::State& state) {
  const auto path = static_cast<grf::LanePath>(state.range(0));
  std::vector<double> normals(200), exps(104);
  grf::StreamKey key{1, 7, 0, grf::Purpose::Proposal, 0};
  for (auto _ : state) {
    ++key.step;
    key.purpose = grf::Purpose::Proposal;
    grf::drawNormals(key, normals.data(), normals.size(), path);
    key.purpose = grf::Purpose::Accept;
    grf::drawExponentials(key, exps.data(), exps.size(), path);
    benchmark::DoNotOptimize(normals.data());
    benchmark::DoNotOptimize(exps.data());
  }
}
BENCHMARK(BM_RobotStepDraws)->Arg(0)->Arg(1)->Arg(2)->ArgName("path");

// Whole simulation: robots (args 0) in groups of 10 (5 groups for 50), threads (arg 1). The
// swarm starts spread out, as in the paper; 200 warm-up steps are not timed.
void BM_SimulationStep(benchmark::State& state) {
  const auto robots = static_cast<std::uint32_t>(state.range(0));
  grf::Scenario s = grf::parseScenario("groups: {count: 5, size: " + std::to_string(robots / 5) + "}\n", "<bench>");
  grf::Simulation sim(s, static_cast<unsigned>(state.range(1)));
  for (int i = 0; i < 200; ++i) sim.step();
  for (auto _ : state) sim.step();
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * robots, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationStep)->ArgsProduct({{50, 150, 300}, {1, 2}})->ArgNames({"robots", "threads"})->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
