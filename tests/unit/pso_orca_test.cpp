// controller: pso-orca (grf/pso_controller.hpp): baselines.md §3.3's hand checks in both update
// orders, the integer inertia, the timers of both clocks, open walls, the scenario keys, and
// whole runs (thread counts, grf-sim against a step-by-step reference).
#include "grf/pso_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "grf/orca_safety.hpp"
#include "grf/scenario.hpp"
#include "grf/sensing.hpp"
#include "grf/sim_run.hpp"
#include "grf/simulation.hpp"
#include "grf/world.hpp"
#include "text_files.hpp"

namespace grf {
namespace {

Scenario psoScenario(const std::string& groups, const std::string& extra = "") {
  return parseScenario(
      "controller: pso-orca\nworld: {walls: open}\nmodel: {sensing_range: 1.5}\ngroups: " + groups + "\n" + extra,
      "<pso>");
}

SwarmState stateOf(const std::vector<std::pair<Vec2, std::uint32_t>>& robots) {
  SwarmState st;
  for (std::uint32_t i = 0; i < robots.size(); ++i) st.robots.push_back({i, robots[i].second, robots[i].first, {}});
  return st;
}

// A pso-orca swarm from a given state, stepped as grf-sim steps it, in either update order: the
// reference the hand checks read and grf-sim is compared with.
class PsoSwarm {
 public:
  PsoSwarm(const Scenario& s, SwarmState state)
      : s_(s), state_(std::move(state)), sensing_(s.model, s.noise, s.worldObstacles(), s.seed) {
    for (std::size_t i = 0; i < state_.robots.size(); ++i) controllers_.push_back(makeController(s));
    messages_.resize(state_.robots.size());
    for (std::size_t i = 0; i < messages_.size(); ++i) publish(i);
    sensing_.setMessages(&messages_);
  }

  void step() {
    sensing_.update(state_);
    std::vector<Vec2> commands(state_.robots.size());
    Neighbourhood nb;
    for (std::uint32_t i = 0; i < commands.size(); ++i) {
      sensing_.sense(i, nb);
      commands[i] = controllers_[i]->nextVelocity(nb);
      if (s_.pso.update == PsoUpdate::Sequential) publish(i);
    }
    if (s_.pso.update == PsoUpdate::Synchronous) {
      for (std::size_t i = 0; i < messages_.size(); ++i) publish(i);
    }
    integrate(state_, commands, s_);
  }

  const OrcaSafety& orca(std::size_t i) const { return dynamic_cast<const OrcaSafety&>(*controllers_[i]); }
  const PsoController& pso(std::size_t i) const { return dynamic_cast<const PsoController&>(orca(i).inner()); }
  Vec2 preferred(std::size_t i) const { return orca(i).lastPreferred(); }
  const RobotState& robot(std::size_t i) const { return state_.robots[i]; }
  const SwarmState& state() const { return state_; }

 private:
  void publish(std::size_t i) {
    const auto m = controllers_[i]->message();
    messages_[i].assign(m.begin(), m.end());
  }

  Scenario s_;
  SwarmState state_;
  SensingModel sensing_;
  std::vector<std::unique_ptr<VelocityController>> controllers_;
  std::vector<std::vector<double>> messages_;
};

bool onLattice(double c) {
  const double k = c * kPsoScale + 15.0;
  return std::fabs(k - std::round(k)) < 1e-9 && k >= -1e-9 && k <= 29.0 + 1e-9;
}

// §3.3: two kin at rest 1 m apart (emptyMem = 1, n = 0: the defaults), in both orders.
TEST(PsoOrca, TwoKinFindEachOtherAndOrcaHoldsThemBack) {
  for (const char* update : {"sequential", "synchronous"}) {
    SCOPED_TRACE(update);
    PsoSwarm swarm(psoScenario("{sizes: [2]}", std::string("pso: {update: ") + update + "}"),
                   stateOf({{{0.0, 0.0}, 0}, {{1.0, 0.0}, 0}}));
    swarm.step();
    // Agent 0: n = 1, gBest = agent 1, case C: pref = gv/1 + 7 v_prev = (1, 0).
    EXPECT_EQ(swarm.pso(0).fitness(), 1);
    EXPECT_EQ(swarm.pso(0).globalBest().x, 1.0);
    EXPECT_EQ(swarm.pso(0).globalBest().y, 0.0);
    EXPECT_NEAR(swarm.preferred(0).x, 1.0, 1e-12);
    EXPECT_NEAR(swarm.preferred(0).y, 0.0, 1e-12);
    // Agent 1: gBest = agent 0 (whose n it reads as 1 in sequential order, 0 in synchronous:
    // either way n_0 >= 0 picks it), pref = (-1, 0).
    EXPECT_EQ(swarm.pso(1).fitness(), 1);
    EXPECT_EQ(swarm.pso(1).globalBest().x, 0.0);
    EXPECT_NEAR(swarm.preferred(1).x, -1.0, 1e-12);
    // ORCA: the cut-off circle, lines at +-(0.136667, 0).
    EXPECT_NEAR(swarm.robot(0).velocity.x, 0.136667, 1e-6);
    EXPECT_NEAR(swarm.robot(1).velocity.x, -0.136667, 1e-6);
    EXPECT_NEAR(swarm.robot(0).velocity.y, 0.0, 1e-12);
    EXPECT_NEAR(swarm.robot(0).position.x, 0.0027333, 1e-7);
    EXPECT_NEAR(swarm.robot(1).position.x, 0.9972667, 1e-7);
    EXPECT_NEAR(swarm.robot(0).position.y, 0.0, 1e-12);
    // Next step: (gv + 7 v)/1 = (0.99453 + 7 x 0.136667, 0), normalised to (1, 0).
    swarm.step();
    EXPECT_NEAR(swarm.preferred(0).x, 1.0, 1e-12);
    EXPECT_NEAR(swarm.preferred(1).x, -1.0, 1e-12);
  }
}

TEST(PsoOrca, SequentialOrderShowsThisStepsFitnessSynchronousTheLast) {
  // Three kin on a line at x = 0, 0.5, 1.2. Agent 1's nearest is agent 0, then agent 2. In
  // sequential order agent 0 has just counted n = 2 and agent 2 still has n = 0: gBest = agent
  // 0. In synchronous order both read n = 0 (the step before): the tie goes to the farther,
  // agent 2.
  const auto state = stateOf({{{0.0, 0.0}, 0}, {{0.5, 0.0}, 0}, {{1.2, 0.0}, 0}});
  PsoSwarm sequential(psoScenario("{sizes: [3]}", "pso: {update: sequential}"), state);
  PsoSwarm synchronous(psoScenario("{sizes: [3]}"), state);
  sequential.step();
  synchronous.step();
  EXPECT_EQ(sequential.pso(1).globalBest().x, 0.0);
  EXPECT_EQ(synchronous.pso(1).globalBest().x, 1.2);
  // Agent 2 (nearest: agent 1, then 0): sequential, both have n = 2 and the farther wins.
  EXPECT_EQ(sequential.pso(2).globalBest().x, 0.0);
  EXPECT_EQ(sequential.pso(0).fitness(), 2);
}

// §3.3: two robots of different groups 1 m apart.
TEST(PsoOrca, TwoNonKinHeadForARandomLatticeGoal) {
  for (const char* update : {"sequential", "synchronous"}) {
    SCOPED_TRACE(update);
    PsoSwarm swarm(psoScenario("{count: 2, size: 1}", std::string("pso: {update: ") + update + "}"),
                   stateOf({{{0.0, 0.0}, 0}, {{1.0, 0.0}, 1}}));
    swarm.step();
    for (std::size_t i = 0; i < 2; ++i) {
      // Case B with n_rep = 1 < 5 (no repulsion), v = 0: pref = gv towards gBest, which the
      // 50 s timer (step 0, no kin) has just drawn on the lattice.
      const PsoController& a = swarm.pso(i);
      EXPECT_EQ(a.fitness(), 0);
      const Vec2 g = a.globalBest();
      EXPECT_TRUE(onLattice(g.x) && onLattice(g.y)) << g.x << ", " << g.y;
      const Vec2 p = i == 0 ? Vec2{0.0, 0.0} : Vec2{1.0, 0.0};
      Vec2 gv = g - p;
      const double len = std::hypot(gv.x, gv.y);
      if (len > 1.0) gv = gv * (1.0 / len);
      EXPECT_NEAR(swarm.preferred(i).x, gv.x, 1e-12);
      EXPECT_NEAR(swarm.preferred(i).y, gv.y, 1e-12);
    }
    // Agent 0 saw agent 1: memory[1] = (1, (1, 0)).
    EXPECT_EQ(swarm.pso(0).memory()[1].count, 1);
    EXPECT_EQ(swarm.pso(0).memory()[1].position.x, 1.0);
    if (std::string(update) == "sequential") {
      // Agent 1 inherits it within the step, but rejects it as otherMem: it is within range.
      EXPECT_EQ(swarm.pso(1).memory()[1].count, 1);
      EXPECT_EQ(swarm.pso(1).memory()[1].position.x, 1.0);
    } else {
      EXPECT_EQ(swarm.pso(1).memory()[1].count, 0) << "agent 0's memory of the step before was empty";
    }
    EXPECT_EQ(swarm.pso(1).otherMemory().count, 0);
    EXPECT_EQ(swarm.pso(1).memory()[0].count, 1) << "its own sighting of agent 0";
  }
}

TEST(PsoOrca, InertiaWeightIsSevenOverNInIntegers) {
  // n kin at 0.2 m around a robot moving slowly: pref = (gBest - p)/n + floor(7/n) v_prev,
  // small enough not to be normalised.
  const Scenario s = psoScenario("{sizes: [11]}");
  for (int n = 1; n <= 10; ++n) {
    SCOPED_TRACE(n);
    PsoController pso(s.model, s.orca, s.pso, 1, s.seed);
    Neighbourhood nb;
    nb.own_position = {0.3, -0.4};
    nb.own_velocity = {0.05, 0.02};
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * k / n + 0.1;
      nb.neighbours.push_back({static_cast<std::uint32_t>(k + 1), 0, {0.2 * std::cos(a), 0.2 * std::sin(a)}, {}});
    }
    const Vec2 pref = pso.nextVelocity(nb);
    EXPECT_EQ(pso.fitness(), n);
    const Vec2 gv = pso.globalBest() - nb.own_position;
    const double weight = n == 3 ? 2.0 : n >= 8 ? 0.0 : static_cast<double>(7 / n);
    EXPECT_NEAR(pref.x, gv.x / n + weight * nb.own_velocity.x, 1e-12);
    EXPECT_NEAR(pref.y, gv.y / n + weight * nb.own_velocity.y, 1e-12);
    if (n == 3) {
      EXPECT_GT(std::fabs(pref.x - (gv.x / n + 7.0 / 3.0 * nb.own_velocity.x)), 1e-3) << "not 7/3";
    }
  }
}

bool fires(PsoClockReader& clock, std::uint64_t step) { return static_cast<long long>(clock.at(step)) % 50 == 0; }

TEST(PsoOrca, TimerWindowsOfBothClocks) {
  // t = step dt: the 50 s timer holds for steps 0-49, 2500-2549, 5000-5049, ...
  PsoClockReader step_clock(PsoClock::Step, 0.02);
  // The code's clock: 2 dt a step in float32: 0-25, 1250-1274, 2501-2525, 3751-3775,
  // 5000-5024 (baselines.md §2.3 step 4).
  PsoClockReader double_clock(PsoClock::DoubleStep, 0.02);
  auto in = [](std::uint64_t k, std::initializer_list<std::pair<std::uint64_t, std::uint64_t>> windows) {
    for (auto [a, b] : windows) {
      if (k >= a && k <= b) return true;
    }
    return false;
  };
  for (std::uint64_t k = 0; k <= 5100; ++k) {
    EXPECT_EQ(fires(step_clock, k), in(k, {{0, 49}, {2500, 2549}, {5000, 5049}})) << "step clock, step " << k;
    EXPECT_EQ(fires(double_clock, k), in(k, {{0, 25}, {1250, 1274}, {2501, 2525}, {3751, 3775}, {5000, 5024}}))
        << "double-step clock, step " << k;
  }
  // Read out of order, the double-step clock starts over and agrees.
  PsoClockReader again(PsoClock::DoubleStep, 0.02);
  EXPECT_EQ(again.at(2525), double_clock.at(2525));
  EXPECT_EQ(again.at(26), double_clock.at(26));
}

TEST(PsoOrca, TheTimerRedrawsGBestOnlyInItsWindows) {
  for (const char* clock : {"step", "double-step"}) {
    SCOPED_TRACE(clock);
    const Scenario s = psoScenario("{count: 2, size: 1}", std::string("pso: {clock: ") + clock + "}");
    PsoController pso(s.model, s.orca, s.pso, 2, s.seed);
    Neighbourhood nb;  // robot 0 with a robot of the other group 1 m away: n = 0
    nb.self_id = 0;
    nb.own_position = {0.0, 0.0};
    nb.neighbours.push_back({1, 1, {1.0, 0.0}, {}});
    auto at = [&](std::uint64_t step) {
      nb.step = step;
      pso.nextVelocity(nb);
      return pso.globalBest();
    };
    const Vec2 first = at(0);
    ASSERT_GT(std::hypot(first.x, first.y), kPsoNear) << "not the near-gBest redraw";
    const Vec2 later = at(100);
    EXPECT_EQ(later.x, first.x);
    EXPECT_EQ(later.y, first.y);
    const std::uint64_t window = std::string(clock) == "step" ? 2500 : 1250;
    EXPECT_EQ(at(window - 1).x, first.x) << "just before the window";
    const Vec2 redrawn = at(window);
    EXPECT_TRUE(redrawn.x != first.x || redrawn.y != first.y);
  }
}

Vec2 unit(Vec2 a) {
  const double n = std::hypot(a.x, a.y);
  return n > 1.0 ? a * (1.0 / n) : a;
}

TEST(PsoOrca, CaseBComparesOtherMemoryWithTwiceThePosition) {
  // emptyMem = 0, only another group around (n_rep = 1). The code tests |m - p| =
  // |otherMem - 2p| > sensing: true heads for m; false takes gv + m + v_prev + rep. A robot
  // whose random otherMem q is far from the origin, put at p = q/2 + (0.1, 0.1): |q - p| is
  // over 1.5 m but |q - 2p| is not.
  const Scenario s = psoScenario("{count: 2, size: 1}", "pso: {initial_memory: uninitialised}");
  for (std::uint32_t id = 0;; ++id) {
    ASSERT_LT(id, 200u);
    PsoController pso(s.model, s.orca, s.pso, 2, s.seed);
    Neighbourhood nb;
    nb.self_id = id;
    nb.own_position = {10.0, 10.0};  // alone and far: the first step only draws
    pso.nextVelocity(nb);
    const Vec2 q = pso.otherMemory().position;
    if (std::hypot(q.x, q.y) < 3.3 || q.x == 0.0 || q.y == 0.0) continue;
    nb.neighbours.push_back({id + 1, 1, {0.5, 0.0}, {}});
    nb.step = 100;  // outside the timers' windows
    nb.own_position = q * 0.5 + Vec2{0.1, 0.1};
    const Vec2 p = nb.own_position;
    ASSERT_GT(std::hypot(q.x - p.x, q.y - p.y), 1.5);
    const Vec2 near_half = pso.nextVelocity(nb);
    const Vec2 gv = pso.globalBest() - p, m = q - p, rep = p - (p + Vec2{0.5, 0.0});
    const Vec2 expected = unit(gv + m + rep);
    EXPECT_NEAR(near_half.x, expected.x, 1e-12) << "the else branch, as |q - 2p| <= 1.5";
    EXPECT_NEAR(near_half.y, expected.y, 1e-12);
    // Moved so that |q - 2p| > 1.5: straight for m.
    nb.own_position = q * 0.5 + Vec2{1.2, 1.2};
    const Vec2 far_half = pso.nextVelocity(nb);
    const Vec2 m2 = q - nb.own_position;
    EXPECT_NEAR(far_half.x, unit(m2).x, 1e-12);
    EXPECT_NEAR(far_half.y, unit(m2).y, 1e-12);
    return;
  }
}

TEST(PsoOrca, InitialMemoryEmptyOrUninitialised) {
  const Scenario empty = psoScenario("{count: 2, size: 1}");
  const Scenario garbage = psoScenario("{count: 2, size: 1}", "pso: {initial_memory: uninitialised}");
  PsoController a(empty.model, empty.orca, empty.pso, 2, 1), b(garbage.model, garbage.orca, garbage.pso, 2, 1);
  EXPECT_TRUE(a.memoryEmpty());
  EXPECT_FALSE(b.memoryEmpty());
  EXPECT_EQ(a.fitness(), 0);
  // Alone (case A), v = 0: empty heads for gBest, uninitialised for its random otherMem.
  Neighbourhood nb;
  nb.own_position = {2.0, 2.0};
  const Vec2 va = a.nextVelocity(nb), vb = b.nextVelocity(nb);
  const Vec2 to_gbest = a.globalBest() - nb.own_position, to_memory = b.otherMemory().position - nb.own_position;
  EXPECT_TRUE(onLattice(b.otherMemory().position.x) && onLattice(b.otherMemory().position.y));
  EXPECT_NEAR(va.x * to_gbest.y - va.y * to_gbest.x, 0.0, 1e-12) << "along gv";
  EXPECT_NEAR(vb.x * to_memory.y - vb.y * to_memory.x, 0.0, 1e-12) << "along m";
  EXPECT_GT(va.x * to_gbest.x + va.y * to_gbest.y, 0.0);
  EXPECT_GT(vb.x * to_memory.x + vb.y * to_memory.y, 0.0);
  EXPECT_EQ(a.message().size(), psoMessageSize(2));
}

TEST(PsoOrca, OpenWallsDoNotStopARobot) {
  Scenario s = psoScenario("{sizes: [1]}");
  SwarmState st = stateOf({{{4.99, 0.0}, 0}});
  integrate(st, {{1.0, 0.0}}, s);
  EXPECT_NEAR(st.robots[0].position.x, 5.01, 1e-12) << "no clamp at the arena's edge";
  s.world.walls = WallMode::Solid;
  SwarmState solid = stateOf({{{4.99, 0.0}, 0}});
  integrate(solid, {{1.0, 0.0}}, s);
  EXPECT_EQ(solid.robots[0].position.x, 5.0);
}

TEST(PsoOrca, ScenarioKeysAndErrors) {
  const Scenario d = parseScenario("controller: pso-orca\n", "<pso>");
  EXPECT_EQ(d.controller, Controller::PsoOrca);
  EXPECT_EQ(d.pso.update, PsoUpdate::Synchronous);
  EXPECT_EQ(d.pso.clock, PsoClock::Step);
  EXPECT_EQ(d.pso.initial_memory, PsoInitialMemory::Empty);
  EXPECT_TRUE(controllerKeepsState(d));
  EXPECT_TRUE(controllerSendsMessages(d));
  EXPECT_EQ(maxControllerMessage(d), psoMessageSize(5));
  EXPECT_NO_THROW(checkDistributedController(d));
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string peer =
      message([] { parseScenario("controller: pso-orca\nrun:\n  transport: udp\n  source: peer\n", "peer.yaml"); });
  EXPECT_NE(peer.find("peer.yaml:4: run.source: peer is not available for controller pso-orca"), std::string::npos)
      << peer;
  const Scenario seq = parseScenario("controller: pso-orca\npso:\n  update: sequential\n", "seq.yaml");
  const std::string distributed = message([&] { checkDistributedController(seq); });
  EXPECT_NE(distributed.find("seq.yaml:3: pso.update: sequential runs only in grf-sim"), std::string::npos)
      << distributed;
  const Scenario set = parseScenario("controller: pso-orca\n", "x.yaml", {"pso.update=sequential"});
  EXPECT_NE(message([&] { checkDistributedController(set); }).find("--set pso.update=sequential: pso.update"),
            std::string::npos);
  EXPECT_NE(message([] { parseScenario("pso: {clock: sundial}\n", "c.yaml"); }).find("c.yaml:1: pso.clock"),
            std::string::npos);
}

std::string trajectory(const Scenario& s, unsigned threads, const std::string& tag) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("grf_pso_orca_" + tag);
  std::filesystem::remove_all(dir);
  SimRunOptions o;
  o.threads = threads;
  o.out_dir = dir.string();
  o.trajectory = true;
  runSimulation(s, o);
  return test::readFile(dir / "trajectory.csv");
}

Scenario smallSwarm(const std::string& extra = "") {
  return parseScenario(
      "name: pso\nseed: 4\nsteps: 200\ncontroller: pso-orca\nworld: {walls: open}\nmodel: {sensing_range: 1.5}\n"
      "arena: {half_width: 3}\ngroups: {count: 3, size: 8}\n" +
          extra,
      "<pso-run>");
}

TEST(PsoOrca, ThreadCountDoesNotChangeTheTrajectory) {
  const Scenario s = smallSwarm();
  const std::string one = trajectory(s, 1, "t1");
  ASSERT_GT(one.size(), 200u * 24u * 20u);
  EXPECT_EQ(one, trajectory(s, 2, "t2"));
  EXPECT_EQ(one, trajectory(s, 3, "t3"));
  const Scenario seq = smallSwarm("pso: {update: sequential}\n");
  const std::string seq_one = trajectory(seq, 1, "s1");
  EXPECT_EQ(seq_one, trajectory(seq, 2, "s2"));
  EXPECT_NE(seq_one, one) << "the two orders give different runs";
}

TEST(PsoOrca, GrfSimStepsLikeTheReference) {
  // grf-sim's Simulation (threads, message buffers) against PsoSwarm, bit for bit, both orders
  // and both clocks.
  for (const char* extra :
       {"", "pso: {update: sequential}\n", "pso: {clock: double-step, initial_memory: uninitialised}\n"}) {
    SCOPED_TRACE(extra);
    const Scenario s = smallSwarm(extra);
    Simulation sim(s, 2);
    PsoSwarm reference(s, initialState(s));
    for (int t = 0; t < 60; ++t) {
      sim.step();
      reference.step();
    }
    for (std::size_t i = 0; i < s.robotCount(); ++i) {
      EXPECT_EQ(sim.state().robots[i].position.x, reference.robot(i).position.x) << i;
      EXPECT_EQ(sim.state().robots[i].position.y, reference.robot(i).position.y) << i;
      EXPECT_EQ(sim.state().robots[i].velocity.x, reference.robot(i).velocity.x) << i;
    }
  }
}

TEST(PsoOrca, SegregatesASmallSwarmWithoutCollisions) {
  // 3 groups of 8 in a 6 x 6 m arena: the clusters fall from about N towards G, and after the
  // start's overlaps are resolved no pair comes within 2 x 0.07 m.
  Scenario s = smallSwarm();
  s.steps = 3000;
  Simulation sim(s, 1);
  const int start = sim.metrics().clusters;
  int late_collisions = 0;
  for (std::uint64_t t = 0; t < s.steps; ++t) {
    sim.step();
    if (t >= 50) late_collisions += sim.metrics().collisions;
  }
  EXPECT_EQ(late_collisions, 0);
  EXPECT_LT(sim.metrics().clusters, start / 2) << "from " << start;
}

}  // namespace
}  // namespace grf
