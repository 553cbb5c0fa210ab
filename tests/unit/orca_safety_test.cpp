// safety: orca (grf/orca_safety.hpp): the scenario keys, the decorator on crafted
// neighbourhoods, and whole runs that stay the same whatever the number of threads.
#include "grf/orca_safety.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "grf/scenario.hpp"
#include "grf/sim_run.hpp"
#include "grf/simulation.hpp"
#include "text_files.hpp"

namespace grf {
namespace {

// A controller that always wants the same velocity, and counts its calls.
class Constant final : public VelocityController {
 public:
  explicit Constant(Vec2 v) : v_(v) {}
  Vec2 nextVelocity(const Neighbourhood&) override {
    ++calls;
    return v_;
  }
  int calls = 0;

 private:
  Vec2 v_;
};

std::unique_ptr<OrcaSafety> behindOrca(Vec2 preferred, const OrcaParams& op = {}) {
  ModelParams mp;
  mp.sensing_range = 1.5;
  return std::make_unique<OrcaSafety>(std::make_unique<Constant>(preferred), mp, op);
}

TEST(OrcaSafety, ScenarioKeysAndDefaults) {
  const Scenario d = parseScenario("", "<orca>");
  EXPECT_EQ(d.safety, Safety::None);
  EXPECT_EQ(d.orca.radius, 0.09);
  EXPECT_EQ(d.orca.time_horizon, 3.0);
  EXPECT_EQ(d.orca.max_neighbours, 10u);
  EXPECT_EQ(d.orca.neighbourDistance(d.model), d.model.sensing_range) << "follows the sensing range";
  const Scenario s = parseScenario(
      "safety: orca\nmodel: {sensing_range: 0.7}\norca: {radius: 0.1, time_horizon: 2, max_neighbours: 4}\n", "<orca>");
  EXPECT_EQ(s.safety, Safety::Orca);
  EXPECT_EQ(s.orca.radius, 0.1);
  EXPECT_EQ(s.orca.max_neighbours, 4u);
  EXPECT_EQ(s.orca.neighbourDistance(s.model), 0.7);
  // Written at the value in effect, read back the same.
  const Scenario back = parseScenario(scenarioToYaml(s), "<orca>");
  EXPECT_EQ(back.safety, Safety::Orca);
  EXPECT_EQ(back.orca.neighbourDistance(back.model), 0.7);
  EXPECT_EQ(scenarioToYaml(back), scenarioToYaml(s));
  const Scenario set = parseScenario("", "<orca>", {"safety=orca", "orca.neighbour_distance=0.4"});
  EXPECT_EQ(set.orca.neighbourDistance(set.model), 0.4);
}

TEST(OrcaSafety, BadKeysNameTheKeyAndLine) {
  auto message = [](const std::string& text) {
    try {
      parseScenario(text, "bad.yaml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("safety: seatbelt\n").find("bad.yaml:1: safety"), std::string::npos)
      << message("safety: seatbelt\n");
  EXPECT_NE(message("seed: 1\norca:\n  radius: -0.1\n").find("bad.yaml:3: orca.radius"), std::string::npos)
      << message("seed: 1\norca:\n  radius: -0.1\n");
  EXPECT_NE(message("orca: {max_neighbours: 0}\n").find("orca.max_neighbours"), std::string::npos);
  EXPECT_NE(message("orca: {neighbour_distance: 0}\n").find("orca.neighbour_distance"), std::string::npos);
  EXPECT_NE(message("orca: {horizon: 3}\n").find("orca.horizon"), std::string::npos);
}

TEST(OrcaSafety, TheChosenVelocityBecomesThePreferredOne) {
  // baselines.md §3.3's pair as robot 0 sees it: robot 1 at rest 1 m ahead.
  auto safe = behindOrca({1.0, 0.0});
  Neighbourhood nb;
  nb.neighbours.push_back({1, 0, {1.0, 0.0}, {0.0, 0.0}});
  const Vec2 v = safe->nextVelocity(nb);
  EXPECT_NEAR(v.x, 0.136667, 1e-6);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
  EXPECT_EQ(safe->lastPreferred().x, 1.0);
  // Nobody around: the chosen velocity itself.
  Neighbourhood alone;
  const Vec2 free = behindOrca({0.3, -0.2})->nextVelocity(alone);
  EXPECT_EQ(free.x, 0.3);
  EXPECT_EQ(free.y, -0.2);
}

TEST(OrcaSafety, RelativeVelocityIsTheNeighboursMinusOwn) {
  // Robot 0 moves at 0.1 m/s towards robot 1, 1 m ahead, which comes back at 0.1 m/s. Sensed:
  // rel_velocity = v_1 - v_0 = (-0.2, 0), so ORCA's w0 = v_0 - v_1 = (0.2, 0) and
  // w = w0 - P/tau = (0.2 - 1/3, 0): the cut-off circle, u = (1/3 - 0.2 - 0.18/3, 0), and the
  // line x <= 0.1 + u/2. (Taking w0 the other way round would give x <= 0.3367.)
  auto safe = behindOrca({1.0, 0.0});
  Neighbourhood nb;
  nb.own_velocity = {0.1, 0.0};
  nb.neighbours.push_back({1, 0, {1.0, 0.0}, {-0.2, 0.0}});
  const Vec2 v = safe->nextVelocity(nb);
  EXPECT_NEAR(v.x, 0.1 + 0.5 * (1.0 / 3.0 - 0.2 - 0.18 / 3.0), 1e-9);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
}

TEST(OrcaSafety, AvoidsOnlyTheNearestWithinTheNeighbourDistance) {
  // Neighbours straight ahead at 0.6 m (ids 3 and 7, both at rest, one above and one below the
  // axis at the same distance) and 0.3 m; with max_neighbours 1 only the nearest counts.
  Neighbourhood nb;
  nb.neighbours.push_back({3, 0, {0.6, 0.05}, {0.0, 0.0}});
  nb.neighbours.push_back({5, 1, {0.3, 0.0}, {0.0, 0.0}});
  nb.neighbours.push_back({7, 2, {0.6, -0.05}, {0.0, 0.0}});
  std::vector<std::uint32_t> list;
  std::vector<std::pair<double, std::uint32_t>> scratch;
  orcaNeighbourList(nb, 1.0, 10, list, scratch);
  EXPECT_EQ(list, (std::vector<std::uint32_t>{1, 0, 2})) << "by distance, the tie to the lower id";
  orcaNeighbourList(nb, 1.0, 2, list, scratch);
  EXPECT_EQ(list, (std::vector<std::uint32_t>{1, 0}));
  orcaNeighbourList(nb, 0.3, 10, list, scratch);
  EXPECT_TRUE(list.empty()) << "strictly within the distance";

  OrcaParams one;
  one.max_neighbours = 1;
  auto nearest_only = behindOrca({1.0, 0.0}, one);
  Neighbourhood just_nearest;
  just_nearest.neighbours.push_back(nb.neighbours[1]);
  const Vec2 a = nearest_only->nextVelocity(nb);
  const Vec2 b = behindOrca({1.0, 0.0})->nextVelocity(just_nearest);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  OrcaParams near;
  near.neighbour_distance = 0.2;
  const Vec2 c = behindOrca({1.0, 0.0}, near)->nextVelocity(nb);
  EXPECT_EQ(c.x, 1.0) << "nobody within 0.2 m";
}

std::string trajectory(const Scenario& s, unsigned threads, const std::string& tag) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("grf_orca_safety_" + tag);
  std::filesystem::remove_all(dir);
  SimRunOptions o;
  o.threads = threads;
  o.out_dir = dir.string();
  o.trajectory = true;
  runSimulation(s, o);
  return test::readFile(dir / "trajectory.csv");
}

TEST(OrcaSafety, ThreadCountDoesNotChangeTheTrajectory) {
  for (const char* controller : {"grf", "gradient"}) {
    const Scenario s = parseScenario(std::string("name: det\nseed: 5\nsteps: 150\ncontroller: ") + controller +
                                         "\nsafety: orca\narena: {half_width: 1.5}\ngroups: {count: 3, size: 8}\n",
                                     "<orca-determinism>");
    const std::string one = trajectory(s, 1, std::string(controller) + "1");
    ASSERT_GT(one.size(), 150u * 24u * 20u);
    EXPECT_EQ(one, trajectory(s, 2, std::string(controller) + "2")) << controller;
    Scenario without = s;
    without.safety = Safety::None;
    EXPECT_NE(one, trajectory(without, 1, std::string(controller) + "none")) << "ORCA changes the run";
  }
}

// Whether every pair of the scenario's initial state is at least `gap` apart.
bool startsApart(const Scenario& s, double gap) {
  Simulation probe(s, 1);
  const auto& r = probe.state().robots;
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (std::hypot(r[i].position.x - r[j].position.x, r[i].position.y - r[j].position.y) < gap) return false;
    }
  }
  return true;
}

TEST(OrcaSafety, KeepsRobotsThatStartApartFromTouching) {
  // Robots of one group in a small arena, all started at least 0.2 m apart (the first such
  // seed), drawn together by the global potential's springs (equilibrium 0.3 m, but they
  // overshoot): with ORCA no pair ever comes within 2 x 0.07 m (the collision metric); without
  // it many do.
  Scenario s = parseScenario(
      "steps: 1500\ncontroller: global-potential\narena: {half_width: 1.0}\ngroups: {count: 1, size: 9}\n",
      "<orca-apart>");
  while (!startsApart(s, 0.2)) ++s.seed;
  ASSERT_LT(s.seed, 1000u);
  auto collisions = [](const Scenario& sc) {
    Simulation sim(sc, 1);
    int sum = 0;
    for (std::uint64_t t = 0; t < sc.steps; ++t) {
      sim.step();
      sum += sim.metrics().collisions;
    }
    return sum;
  };
  s.safety = Safety::Orca;
  EXPECT_EQ(collisions(s), 0) << "seed " << s.seed;
  s.safety = Safety::None;
  EXPECT_GT(collisions(s), 0) << "seed " << s.seed;
}

}  // namespace
}  // namespace grf
