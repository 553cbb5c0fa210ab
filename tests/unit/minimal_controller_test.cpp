// The minimal baseline (Mitrano et al.'s ternary sensor, baselines.md section 1) and the world
// physics it runs in (world.walls, world.wall_margin, world.contact): the hand checks of
// baselines.md section 3.2, through the real controller, sensing emulation and integrate.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "grf/controller.hpp"
#include "grf/minimal_controller.hpp"
#include "grf/scenario.hpp"
#include "grf/sensing.hpp"
#include "grf/simulation.hpp"
#include "grf/world.hpp"

namespace grf {
namespace {

constexpr double kTol = 1e-6;  // the spec's hand values have six decimals
const double kPi = std::numbers::pi;
const double kHalfBeam = 15.0 * kPi / 180.0;

// The scenario of the checks: the minimal controller in the published arena (W = 5, centres
// clamped 2r inside, push-out contact); every heading starts along the robot's initial velocity.
// `minimal`: more keys of the minimal section.
Scenario minimalScenario(const std::string& minimal = "") {
  return parseScenario(
      "controller: minimal\n"
      "world: {wall_margin: 0.14, contact: push-out}\n"
      "minimal: {initial_heading: velocity" +
          minimal + "}\n",
      "<minimal>");
}

// A robot whose heading starts at `heading` (through minimal.initial_heading: velocity).
RobotState robot(std::uint32_t id, std::uint32_t group, Vec2 position, double heading) {
  return {id, group, position, {std::cos(heading), std::sin(heading)}};
}

// A hand-made swarm stepped by the real pieces: the sensing emulation with the scenario's view,
// one minimal controller per robot (its heading is its own) and the world's integrate.
class HandSwarm {
 public:
  HandSwarm(const Scenario& s, std::vector<RobotState> robots)
      : scenario_(s), sensing_(s.model, s.noise, s.worldObstacles(), s.seed, needsGlobalView(s)) {
    state_.robots = std::move(robots);
    for (std::size_t i = 0; i < state_.robots.size(); ++i) controllers_.emplace_back(s.model, s.minimal);
  }

  void step() {
    sensing_.update(state_);
    std::vector<Vec2> commands(state_.robots.size());
    Neighbourhood nb;
    for (std::uint32_t i = 0; i < state_.robots.size(); ++i) {
      sensing_.sense(i, nb);
      commands[i] = controllers_[i].nextVelocity(nb);
    }
    integrate(state_, commands, scenario_);
  }

  const RobotState& robot(std::size_t i) const { return state_.robots[i]; }
  const MinimalController& controller(std::size_t i) const { return controllers_[i]; }
  const SwarmState& state() const { return state_; }

 private:
  Scenario scenario_;
  SwarmState state_;
  SensingModel sensing_;
  std::vector<MinimalController> controllers_;
};

void expectPose(const HandSwarm& swarm, std::size_t i, double x, double y, double heading) {
  SCOPED_TRACE("robot " + std::to_string(i));
  EXPECT_NEAR(swarm.robot(i).position.x, x, kTol);
  EXPECT_NEAR(swarm.robot(i).position.y, y, kTol);
  EXPECT_NEAR(swarm.controller(i).heading(), heading, kTol);
}

// ---------------------------------------------------------------------------------------------
// The hand checks of baselines.md 3.2

TEST(MinimalController, AloneReadsNothingAndBacksUpOnASmallCircle) {
  HandSwarm swarm(minimalScenario(), {robot(0, 0, {0.0, 0.0}, 0.0)});
  swarm.step();
  EXPECT_EQ(swarm.controller(0).lastReading(), MinimalReading::Nothing);
  expectPose(swarm, 0, -0.006588, -0.000884, 0.266667);
  // The arcs are exact: every step stays on the 0.025 m circle about the start's centre of
  // curvature (0, -l/4), which an Euler step along the heading would leave.
  for (int t = 1; t < 60; ++t) {
    swarm.step();
    const Vec2 p = swarm.robot(0).position;
    EXPECT_NEAR(std::hypot(p.x, p.y + 0.025), 0.025, 1e-12) << "step " << t;
  }
}

TEST(MinimalController, KinAheadArcsForwardAndTheUnwrappedSensorMissesAcrossPi) {
  HandSwarm swarm(minimalScenario(), {robot(0, 0, {0.0, 0.0}, 0.0), robot(1, 0, {1.0, 0.0}, kPi)});
  swarm.step();
  EXPECT_EQ(swarm.controller(0).lastReading(), MinimalReading::Kin);
  EXPECT_EQ(swarm.controller(1).lastReading(), MinimalReading::Kin);
  expectPose(swarm, 0, 0.013294, 0.000888, 0.133333);
  expectPose(swarm, 1, 0.986706, -0.000888, -3.008259);
  swarm.step();
  EXPECT_EQ(swarm.controller(0).lastReading(), MinimalReading::Kin);
  expectPose(swarm, 0, 0.026352, 0.003535, 0.266667);
  // B heads -3.008 rad and A lies at bearing +3.140: 6.148 rad apart unwrapped (0.135 rad
  // wrapped), so the code's sensor sees nothing.
  EXPECT_EQ(swarm.controller(1).lastReading(), MinimalReading::Nothing);
  expectPose(swarm, 1, 0.993118, 0.000864, -2.741593);
}

TEST(MinimalController, AWrappedSensorSeesAcrossPi) {
  HandSwarm swarm(minimalScenario(", wrap: true"), {robot(0, 0, {0.0, 0.0}, 0.0), robot(1, 0, {1.0, 0.0}, kPi)});
  swarm.step();
  expectPose(swarm, 1, 0.986706, -0.000888, -3.008259);
  swarm.step();
  EXPECT_EQ(swarm.controller(1).lastReading(), MinimalReading::Kin);
  EXPECT_NEAR(swarm.controller(1).heading(), -3.008259 + 0.133333, kTol);
}

TEST(MinimalController, NonKinAheadSpinsInPlace) {
  HandSwarm swarm(minimalScenario(), {robot(0, 0, {0.0, 0.0}, 0.0), robot(1, 1, {1.0, 0.0}, kPi)});
  swarm.step();
  EXPECT_EQ(swarm.controller(0).lastReading(), MinimalReading::NonKin);
  EXPECT_EQ(swarm.controller(1).lastReading(), MinimalReading::NonKin);
  expectPose(swarm, 0, 0.0, 0.0, 0.4);
  expectPose(swarm, 1, 1.0, 0.0, -2.741593);
}

TEST(MinimalController, TheConeIsFifteenDegreesEachSideInclusive) {
  const MinimalController c(ModelParams{}, MinimalParams{});
  Neighbourhood nb;
  nb.neighbours.push_back({1, 0, {1.0, 0.0}, {0.0, 0.0}});  // at bearing 0 exactly
  // The heading puts the robot exactly on the cone's edge (either side), then 0.01 degree past it.
  EXPECT_EQ(c.read(nb, -kHalfBeam), MinimalReading::Kin);
  EXPECT_EQ(c.read(nb, kHalfBeam), MinimalReading::Kin);
  const double past = 15.01 * kPi / 180.0;
  EXPECT_EQ(c.read(nb, -past), MinimalReading::Nothing);
  EXPECT_EQ(c.read(nb, past), MinimalReading::Nothing);
  // A robot behind or beside is not seen.
  EXPECT_EQ(c.read(nb, kPi / 2.0), MinimalReading::Nothing);
}

TEST(MinimalController, TheNearestInTheConeWinsAtAnyRange) {
  const MinimalController c(ModelParams{}, MinimalParams{});
  Neighbourhood nb;
  nb.self_group = 0;
  nb.neighbours.push_back({1, 0, {4.0, 0.0}, {0.0, 0.0}});  // kin 4 m ahead
  nb.neighbours.push_back({2, 1, {1.0, 0.1}, {0.0, 0.0}});  // non-kin 1 m ahead
  EXPECT_EQ(c.read(nb, 0.0), MinimalReading::NonKin);
  nb.neighbours[1].rel_position = {5.0, 0.1};  // now the farther one
  EXPECT_EQ(c.read(nb, 0.0), MinimalReading::Kin);
  nb.neighbours.push_back({3, 1, {0.0, 0.3}, {0.0, 0.0}});  // non-kin nearer still, out of the cone
  EXPECT_EQ(c.read(nb, 0.0), MinimalReading::Kin);
}

TEST(MinimalController, EqualDistancesGoToTheLowestId) {
  const MinimalController c(ModelParams{}, MinimalParams{});
  Neighbourhood nb;
  nb.self_group = 0;
  nb.neighbours.push_back({1, 0, {1.0, 0.1}, {0.0, 0.0}});
  nb.neighbours.push_back({2, 1, {1.0, -0.1}, {0.0, 0.0}});
  EXPECT_EQ(c.read(nb, 0.0), MinimalReading::Kin);
  nb.neighbours[0].group = 1;
  nb.neighbours[1].group = 0;
  EXPECT_EQ(c.read(nb, 0.0), MinimalReading::NonKin);
}

TEST(MinimalController, AnOverlapIsPushedOutByTheWorld) {
  // A proposes (0.000884, -0.006588), 0.099 m from B: the world puts it 0.14 m from B on the
  // ray from B through the proposal. The heading is the arc's, whatever the world did.
  HandSwarm swarm(minimalScenario(), {robot(0, 0, {0.0, 0.0}, kPi / 2.0), robot(1, 1, {0.10, 0.0}, 0.0)});
  swarm.step();
  EXPECT_EQ(swarm.controller(0).lastReading(), MinimalReading::Nothing);
  expectPose(swarm, 0, -0.039692, -0.009285, 1.837463);
}

// ---------------------------------------------------------------------------------------------
// Readings of the published code and the paper

TEST(MinimalController, RangeSensingIgnoresARobotBeyondTheSensingRange) {
  // A group mate 1 m ahead: seen at unlimited range (the code), not with range: sensing and the
  // scenario's 0.5 m (the paper's reading), where the normal sensing leaves it out.
  const std::vector<RobotState> robots = {robot(0, 0, {0.0, 0.0}, 0.0), robot(1, 0, {1.0, 0.0}, kPi)};
  const Scenario unlimited = minimalScenario();
  const Scenario sensing = minimalScenario(", range: sensing");
  EXPECT_TRUE(needsGlobalView(unlimited));
  EXPECT_FALSE(needsGlobalView(sensing));
  HandSwarm far(unlimited, robots), near(sensing, robots);
  far.step();
  near.step();
  EXPECT_EQ(far.controller(0).lastReading(), MinimalReading::Kin);
  EXPECT_EQ(near.controller(0).lastReading(), MinimalReading::Nothing);
  expectPose(near, 0, -0.006588, -0.000884, 0.266667);
  // Within range it is seen.
  HandSwarm closer(sensing, {robot(0, 0, {0.0, 0.0}, 0.0), robot(1, 0, {0.4, 0.0}, kPi)});
  closer.step();
  EXPECT_EQ(closer.controller(0).lastReading(), MinimalReading::Kin);
  // The controller applies the range itself too, for a neighbourhood that holds more.
  MinimalParams mp;
  mp.range = MinimalRange::Sensing;
  const MinimalController c(ModelParams{}, mp);
  Neighbourhood nb;
  nb.neighbours.push_back({1, 0, {1.0, 0.0}, {0.0, 0.0}});
  EXPECT_EQ(c.read(nb, 0.0), MinimalReading::Nothing);
}

TEST(MinimalController, InitialHeadingZeroOrAlongTheInitialVelocity) {
  Neighbourhood alone;
  alone.own_velocity = {0.0, 0.7};  // pointing +y
  MinimalController zero(ModelParams{}, MinimalParams{});
  const Vec2 vz = zero.nextVelocity(alone);
  EXPECT_NEAR(vz.x * 0.02, -0.006588, kTol);
  EXPECT_NEAR(vz.y * 0.02, -0.000884, kTol);
  EXPECT_NEAR(zero.heading(), 0.266667, kTol);
  MinimalParams along;
  along.initial_heading = MinimalHeading::Velocity;
  MinimalController velocity(ModelParams{}, along);
  const Vec2 vv = velocity.nextVelocity(alone);
  // The same arc turned by pi/2.
  EXPECT_NEAR(vv.x * 0.02, 0.000884, kTol);
  EXPECT_NEAR(vv.y * 0.02, -0.006588, kTol);
  EXPECT_NEAR(velocity.heading(), kPi / 2.0 + 0.266667, kTol);
  // Only the first call sets it: later velocities do not.
  alone.own_velocity = {-1.0, 0.0};
  velocity.nextVelocity(alone);
  EXPECT_NEAR(velocity.heading(), kPi / 2.0 + 2.0 * 0.266667, kTol);
}

TEST(MinimalController, MadeByTheScenarioAndKeepsState) {
  const Scenario s = minimalScenario();
  EXPECT_TRUE(controllerKeepsState(s));
  EXPECT_NE(dynamic_cast<MinimalController*>(makeController(s).get()), nullptr);
  EXPECT_FALSE(controllerKeepsState(parseScenario("controller: grf\n", "<minimal>")));
  EXPECT_FALSE(controllerKeepsState(parseScenario("controller: global-potential\n", "<minimal>")));
}

// ---------------------------------------------------------------------------------------------
// The world's physics (integrate), for any controller

SwarmState swarmOf(std::vector<RobotState> robots) {
  SwarmState s;
  s.robots = std::move(robots);
  return s;
}

TEST(WorldPhysics, SolidWallsClampWithTheMargin) {
  const Scenario published = minimalScenario();  // W = 5, margin 0.14
  SwarmState s = swarmOf({{0, 0, {4.89, -4.89}, {}}});
  integrate(s, {{0.5, -0.5}}, published);  // proposes (4.9, -4.9)
  EXPECT_NEAR(s.robots[0].position.x, 4.86, 1e-12);
  EXPECT_NEAR(s.robots[0].position.y, -4.86, 1e-12);
  const Scenario plain = parseScenario("", "<minimal>");  // margin 0: the edge itself
  SwarmState t = swarmOf({{0, 0, {4.89, 4.99}, {}}});
  integrate(t, {{0.5, 1.0}}, plain);
  EXPECT_NEAR(t.robots[0].position.x, 4.9, 1e-12);
  EXPECT_EQ(t.robots[0].position.y, 5.0);
}

TEST(WorldPhysics, OpenWallsDoNotStopARobot) {
  const Scenario open = parseScenario("world: {walls: open, wall_margin: 0.14}\n", "<minimal>");
  SwarmState s = swarmOf({{0, 0, {4.99, 0.0}, {}}});
  integrate(s, {{1.0, 0.0}}, open);
  EXPECT_NEAR(s.robots[0].position.x, 5.01, 1e-12);
  integrate(s, {{1.0, 0.0}}, open);
  EXPECT_NEAR(s.robots[0].position.x, 5.03, 1e-12);
}

TEST(WorldPhysics, PushOutUsesTheLiveStateInIndexOrder) {
  const Scenario s = minimalScenario();
  // Robot 0 moves first, to (0.02, 0); robot 1 proposes (0.15, 0), 0.13 m from where robot 0 is
  // now: put back to 0.14 m from it. Against the start-of-step state (0.15 m) it would stay.
  SwarmState live = swarmOf({{0, 0, {0.0, 0.0}, {}}, {1, 1, {0.17, 0.0}, {}}});
  integrate(live, {{1.0, 0.0}, {-1.0, 0.0}}, s);
  EXPECT_NEAR(live.robots[0].position.x, 0.02, 1e-12);
  EXPECT_NEAR(live.robots[1].position.x, 0.16, 1e-12);
  EXPECT_NEAR(live.robots[1].position.y, 0.0, 1e-12);
}

TEST(WorldPhysics, PushOutChecksOnlyTheNearestAndIsNotClamped) {
  const Scenario s = minimalScenario();
  // Robot 0 overlaps robots 1 (0.10 m) and 2 (0.12 m): pushed off robot 1 only, onto robot 2.
  SwarmState two = swarmOf({{0, 0, {0.0, 0.0}, {}}, {1, 0, {0.10, 0.0}, {}}, {2, 0, {-0.12, 0.0}, {}}});
  integrate(two, {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}}, s);
  EXPECT_NEAR(two.robots[0].position.x, -0.04, 1e-12);
  EXPECT_NEAR(two.robots[0].position.y, 0.0, 1e-12);
  // Robot 0 proposes 4.87, is clamped to 4.86, then pushed off robot 1 (at 4.80) to 4.94, past
  // the clamp, and stays there.
  SwarmState edge = swarmOf({{0, 0, {4.85, 0.0}, {}}, {1, 0, {4.80, 0.0}, {}}});
  integrate(edge, {{1.0, 0.0}, {0.0, 0.0}}, s);
  EXPECT_NEAR(edge.robots[0].position.x, 4.94, 1e-12);
}

TEST(WorldPhysics, ACoincidentRobotGoesToTheMinusXSide) {
  const Scenario s = minimalScenario();
  SwarmState st = swarmOf({{0, 0, {1.0, 1.0}, {}}, {1, 0, {1.0, 1.0}, {}}});
  integrate(st, {{0.0, 0.0}, {0.0, 0.0}}, s);
  // Robot 0 is pushed off robot 1 to (0.86, 1); robot 1 is then 0.14 m from it, at contact.
  EXPECT_NEAR(st.robots[0].position.x, 0.86, 1e-12);
  EXPECT_NEAR(st.robots[0].position.y, 1.0, 1e-12);
  EXPECT_NEAR(std::hypot(st.robots[1].position.x - 0.86, st.robots[1].position.y - 1.0), 0.14, 1e-12);
}

TEST(WorldPhysics, NoContactByDefault) {
  const Scenario plain = parseScenario("", "<minimal>");
  EXPECT_EQ(plain.world.walls, WallMode::Solid);
  EXPECT_EQ(plain.world.wall_margin, 0.0);
  EXPECT_EQ(plain.world.contact, ContactMode::None);
  SwarmState st = swarmOf({{0, 0, {1.0, 1.0}, {}}, {1, 0, {1.0, 1.0}, {}}});
  integrate(st, {{0.0, 0.0}, {0.0, 0.0}}, plain);
  EXPECT_EQ(st.robots[0].position, (Vec2{1.0, 1.0}));
  EXPECT_EQ(st.robots[1].position, (Vec2{1.0, 1.0}));
}

// ---------------------------------------------------------------------------------------------
// grf-sim

Scenario demo() {
  return parseScenario(
      "controller: minimal\nseed: 3\narena: {half_width: 1.5}\ngroups: {count: 3, size: 6}\n"
      "world: {wall_margin: 0.14, contact: push-out}\n",
      "<minimal>");
}

TEST(MinimalSimulation, IsTheHandSwarmWithOneControllerPerRobot) {
  // Simulation must give every robot its own controller: the same run as the hand swarm above.
  const Scenario s = demo();
  Simulation sim(s, 2);
  HandSwarm hand(s, initialState(s).robots);
  for (int t = 0; t < 200; ++t) {
    sim.step();
    hand.step();
  }
  for (std::size_t i = 0; i < s.robotCount(); ++i) {
    EXPECT_EQ(sim.state().robots[i].position, hand.robot(i).position) << "robot " << i;
    EXPECT_EQ(sim.state().robots[i].velocity, hand.robot(i).velocity) << "robot " << i;
  }
}

TEST(MinimalSimulation, ThreadCountDoesNotChangeTheRun) {
  const Scenario s = demo();
  Simulation one(s, 1), two(s, 2);
  for (int t = 0; t < 500; ++t) {
    one.step();
    two.step();
  }
  bool moved = false;
  const SwarmState start = initialState(s);
  for (std::size_t i = 0; i < s.robotCount(); ++i) {
    EXPECT_EQ(one.state().robots[i].position, two.state().robots[i].position) << "robot " << i;
    EXPECT_EQ(one.state().robots[i].velocity, two.state().robots[i].velocity) << "robot " << i;
    moved = moved || !(one.state().robots[i].position == start.robots[i].position);
  }
  EXPECT_TRUE(moved);
}

// ---------------------------------------------------------------------------------------------
// Scenario keys

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "m.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(MinimalScenario, BadValuesNameTheirKey) {
  EXPECT_NE(errorOf("minimal:\n  range: far\n").find("m.yaml:2: minimal.range: unknown value 'far'"),
            std::string::npos);
  EXPECT_NE(errorOf("minimal:\n  initial_heading: north\n").find("m.yaml:2: minimal.initial_heading: unknown value"),
            std::string::npos);
  EXPECT_NE(errorOf("minimal:\n  wrap: 3\n").find("m.yaml:2: minimal.wrap:"), std::string::npos);
  EXPECT_NE(errorOf("world:\n  walls: glass\n").find("m.yaml:2: world.walls: unknown value 'glass'"),
            std::string::npos);
  EXPECT_NE(errorOf("world:\n  contact: bounce\n").find("m.yaml:2: world.contact: unknown value 'bounce'"),
            std::string::npos);
  EXPECT_NE(errorOf("world:\n  wall_margin: -0.1\n").find("m.yaml:2: world.wall_margin:"), std::string::npos);
  EXPECT_NE(errorOf("arena: {half_width: 1.0}\nworld:\n  wall_margin: 1.0\n")
                .find("m.yaml:3: world.wall_margin: must be below arena.half_width (1), got 1"),
            std::string::npos);
  EXPECT_NE(errorOf("world:\n  contact_distance: 0\n").find("m.yaml:2: world.contact_distance:"), std::string::npos);
  EXPECT_NE(errorOf("world:\n  friction: 1\n").find("world.friction: unknown key"), std::string::npos);
  // --set names itself.
  try {
    parseScenario("", "m.yaml", {"minimal.range=near"});
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("--set minimal.range=near: minimal.range: unknown value 'near'"),
              std::string::npos)
        << e.what();
  }
}

TEST(MinimalScenario, KeysAreWrittenAndSettable) {
  const Scenario s = parseScenario(
      "", "<minimal>",
      {"controller=minimal", "minimal.wrap=true", "minimal.range=sensing", "minimal.initial_heading=velocity",
       "world.walls=open", "world.wall_margin=0.14", "world.contact=push-out", "world.contact_distance=0.1"});
  EXPECT_EQ(s.controller, Controller::Minimal);
  EXPECT_TRUE(s.minimal.wrap);
  EXPECT_EQ(s.minimal.range, MinimalRange::Sensing);
  EXPECT_EQ(s.minimal.initial_heading, MinimalHeading::Velocity);
  EXPECT_EQ(s.world.walls, WallMode::Open);
  EXPECT_EQ(s.world.wall_margin, 0.14);
  EXPECT_EQ(s.world.contact, ContactMode::PushOut);
  EXPECT_EQ(s.world.contact_distance, 0.1);
  const std::string yaml = scenarioToYaml(s);
  EXPECT_NE(yaml.find("controller: minimal\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("world:\n  walls: open\n  wall_margin: 0.14\n  contact: push-out\n  contact_distance: 0.1\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("minimal:\n  initial_heading: velocity\n  range: sensing\n  wrap: true\n"), std::string::npos)
      << yaml;
}

}  // namespace
}  // namespace grf
