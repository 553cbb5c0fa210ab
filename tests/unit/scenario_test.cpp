// Scenario files: defaults, every kind of error (with file, key and line), overrides, the paper
// profile, groups, obstacles, the YAML round trip, and the shipped scenarios.
#include "grf/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace grf {
namespace {

const std::string kOrigin = "deploy/scenarios/x.yaml";

// The message of the ScenarioError that parsing throws ("" if none is thrown).
std::string errorOf(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parseScenario(yaml, kOrigin, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return {};
}

// Asserts that parsing fails with a message starting "origin:line: key:" and containing `what`.
void expectError(const std::string& yaml, int line, const std::string& key, const std::string& what = "") {
  std::string msg = errorOf(yaml);
  SCOPED_TRACE(yaml);
  ASSERT_FALSE(msg.empty()) << "no error";
  std::string prefix = kOrigin + ":" + std::to_string(line) + ": " + key + ": ";
  EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "message: " << msg << "\nexpected prefix: " << prefix;
  EXPECT_NE(msg.find(what), std::string::npos) << "message: " << msg << "\nexpected: " << what;
}

void expectOverrideError(const std::string& yaml, const std::string& override_text, const std::string& key,
                         const std::string& what = "") {
  std::string msg = errorOf(yaml, {override_text});
  ASSERT_FALSE(msg.empty()) << "no error for " << override_text;
  std::string prefix = "--set " + override_text + ": " + key;
  EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "message: " << msg << "\nexpected prefix: " << prefix;
  EXPECT_NE(msg.find(what), std::string::npos) << "message: " << msg << "\nexpected: " << what;
}

void expectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.arena_half_width, b.arena_half_width);
  ASSERT_EQ(a.obstacles.segments.size(), b.obstacles.segments.size());
  for (std::size_t i = 0; i < a.obstacles.segments.size(); ++i) {
    EXPECT_TRUE(a.obstacles.segments[i].a == b.obstacles.segments[i].a) << i;
    EXPECT_TRUE(a.obstacles.segments[i].b == b.obstacles.segments[i].b) << i;
  }
  ASSERT_EQ(a.obstacles.circles.size(), b.obstacles.circles.size());
  for (std::size_t i = 0; i < a.obstacles.circles.size(); ++i) {
    EXPECT_TRUE(a.obstacles.circles[i].centre == b.obstacles.circles[i].centre) << i;
    EXPECT_EQ(a.obstacles.circles[i].radius, b.obstacles.circles[i].radius) << i;
  }
  EXPECT_EQ(a.group_sizes, b.group_sizes);
  EXPECT_EQ(a.controller, b.controller);
  const ModelParams& m = a.model;
  const ModelParams& n = b.model;
  EXPECT_EQ(m.profile, n.profile);
  EXPECT_EQ(m.dt, n.dt);
  EXPECT_EQ(m.max_speed, n.max_speed);
  EXPECT_EQ(m.sensing_range, n.sensing_range);
  EXPECT_EQ(m.potential.epsilon, n.potential.epsilon);
  EXPECT_EQ(m.potential.epsilon0, n.potential.epsilon0);
  EXPECT_EQ(m.potential.r0, n.potential.r0);
  EXPECT_EQ(m.potential.alpha, n.potential.alpha);
  EXPECT_EQ(m.potential.distance_floor, n.potential.distance_floor);
  EXPECT_EQ(m.pair_scale, n.pair_scale);
  EXPECT_EQ(m.obstacle_scale, n.obstacle_scale);
  EXPECT_EQ(m.charge_same, n.charge_same);
  EXPECT_EQ(m.charge_other, n.charge_other);
  EXPECT_EQ(m.charge_obstacle, n.charge_obstacle);
  EXPECT_EQ(m.obstacle_range, n.obstacle_range);
  EXPECT_EQ(m.obstacle_spacing, n.obstacle_spacing);
  EXPECT_EQ(m.safe_range, n.safe_range);
  EXPECT_EQ(m.break_energy, n.break_energy);
  EXPECT_EQ(m.mass, n.mass);
  EXPECT_EQ(m.consensus_limit, n.consensus_limit);
  EXPECT_EQ(m.kinetic_floor, n.kinetic_floor);
  EXPECT_EQ(m.speed_limit, n.speed_limit);
  EXPECT_EQ(a.sampler.proposals, b.sampler.proposals);
  EXPECT_EQ(a.sampler.sigma, b.sampler.sigma);
  EXPECT_EQ(a.sampler.temperature, b.sampler.temperature);
  EXPECT_EQ(a.sampler.schedule, b.sampler.schedule);
  EXPECT_EQ(a.sampler.cooling_rate, b.sampler.cooling_rate);
  EXPECT_EQ(a.sampler.temperature_min, b.sampler.temperature_min);
  EXPECT_EQ(a.sampler.burn_in, b.sampler.burn_in);
  EXPECT_EQ(a.sampler.output, b.sampler.output);
  EXPECT_EQ(a.noise.level, b.noise.level);
  EXPECT_EQ(a.noise.mode, b.noise.mode);
  EXPECT_EQ(a.init.spread, b.init.spread);
  EXPECT_EQ(a.metrics.cluster_range, b.metrics.cluster_range);
  EXPECT_EQ(a.metrics.robot_radius, b.metrics.robot_radius);
  EXPECT_EQ(a.run.mode, b.run.mode);
  EXPECT_EQ(a.run.rate_hz, b.run.rate_hz);
  EXPECT_EQ(a.run.command_timeout_s, b.run.command_timeout_s);
  EXPECT_EQ(a.run.command_deadline_s, b.run.command_deadline_s);
  EXPECT_EQ(a.run.source, b.run.source);
  EXPECT_EQ(a.run.transport, b.run.transport);
  EXPECT_EQ(a.run.domain, b.run.domain);
  EXPECT_EQ(a.gradient.step_gain, b.gradient.step_gain);
  EXPECT_EQ(a.gradient.difference, b.gradient.difference);
  EXPECT_EQ(a.gradient.energy, b.gradient.energy);
  EXPECT_EQ(a.gradient.potential_gain, b.gradient.potential_gain);
  EXPECT_EQ(a.global_potential.same_distance, b.global_potential.same_distance);
  EXPECT_EQ(a.global_potential.other_distance, b.global_potential.other_distance);
  EXPECT_EQ(a.global_potential.gain, b.global_potential.gain);
  EXPECT_EQ(a.global_potential.damping, b.global_potential.damping);
}

// ---------------------------------------------------------------------------------------------
// Defaults

TEST(ScenarioDefaults, EmptyTextIsAllDefaults) {
  for (const std::string text : {"", "\n", "# only a comment\n", "---\n"}) {
    Scenario s = parseScenario(text, "<string>");
    expectSameScenario(s, Scenario{});
    EXPECT_EQ(s.source, "<string>");
  }
}

TEST(ScenarioDefaults, StructDefaults) {
  Scenario s = parseScenario("", "<string>");
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.steps, 20000u);
  EXPECT_EQ(s.arena_half_width, 5.0);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_EQ(s.group_sizes, std::vector<std::uint32_t>(5, 10));
  EXPECT_EQ(s.robotCount(), 50u);
  EXPECT_EQ(s.groupCount(), 5u);
  EXPECT_EQ(s.controller, Controller::Grf);
  EXPECT_EQ(s.model.profile, Profile::Reference);
  EXPECT_EQ(s.model.sensing_range, 0.5);
  EXPECT_EQ(s.model.pair_scale, 0.8);
  EXPECT_EQ(s.model.speed_limit, SpeedLimit::Box);
  EXPECT_EQ(s.sampler.proposals, 100);
  EXPECT_EQ(s.noise.level, 0.0);
  EXPECT_EQ(s.run.mode, RunMode::LockStep);
  EXPECT_EQ(s.run.transport, "star");
}

TEST(ScenarioDefaults, EmptySectionsAreDefaults) {
  Scenario s = parseScenario("model:\nsampler:\nrun: {}\narena:\n  obstacles:\n", "<string>");
  expectSameScenario(s, Scenario{});
}

TEST(ScenarioDefaults, GroupOfRobotsIsContiguousBlocks) {
  Scenario s = parseScenario("groups: {sizes: [2, 3, 1]}", "<string>");
  EXPECT_EQ(s.robotCount(), 6u);
  EXPECT_EQ(s.groupCount(), 3u);
  EXPECT_EQ(s.groupOfRobots(), (std::vector<std::uint32_t>{0, 0, 1, 1, 1, 2}));
}

TEST(ScenarioDefaults, WorldObstaclesAreWallsThenScenarioObstacles) {
  Scenario s = parseScenario(
      "arena:\n"
      "  half_width: 2\n"
      "  obstacles:\n"
      "    - circle: {x: 0.5, y: -0.5, radius: 0.25}\n"
      "    - polygon: [[0, 0], [1, 0], [1, 1]]\n",
      "<string>");
  ObstacleSet w = s.worldObstacles();
  std::vector<Segment> walls = arenaWalls(2.0);
  ASSERT_EQ(w.segments.size(), walls.size() + 3);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    EXPECT_TRUE(w.segments[i].a == walls[i].a);
    EXPECT_TRUE(w.segments[i].b == walls[i].b);
  }
  EXPECT_TRUE(w.segments[walls.size()].a == (Vec2{0, 0}));
  ASSERT_EQ(w.circles.size(), 1u);
  EXPECT_EQ(w.circles[0].radius, 0.25);
}

// ---------------------------------------------------------------------------------------------
// Values

TEST(ScenarioParse, EveryKey) {
  Scenario s = parseScenario(
      "name: test-run\n"
      "seed: 18446744073709551615\n"
      "steps: 123\n"
      "controller: global-potential\n"
      "arena: {half_width: 3.5}\n"
      "groups: {count: 4, size: 7}\n"
      "model:\n"
      "  dt: 0.01\n"
      "  max_speed: 0.5\n"
      "  sensing_range: 0.4\n"
      "  pair_scale: 0.7\n"
      "  obstacle_scale: 0.6\n"
      "  charge_same: -8\n"
      "  charge_other: 12\n"
      "  charge_obstacle: 20\n"
      "  obstacle_range: 0.35\n"
      "  obstacle_spacing: 0.05\n"
      "  safe_range: 0.25\n"
      "  break_energy: 5000\n"
      "  mass: 0.2\n"
      "  consensus_limit: 2\n"
      "  kinetic_floor: 0\n"
      "  speed_limit: euclidean\n"
      "  potential: {epsilon: 0.05, epsilon0: 0.03, r0: 0.7, alpha: 2, distance_floor: 1e-6}\n"
      "sampler: {proposals: 50, sigma: 0.1, temperature: 2, schedule: geometric,\n"
      "          cooling_rate: 0.999, temperature_min: 0.01, burn_in: 0, output: sample}\n"
      "noise: {level: 0.06, mode: per_robot}\n"
      "init: {spread: 0.5}\n"
      "metrics: {cluster_range: 0.4, robot_radius: 0.05}\n"
      "run: {mode: realtime, rate_hz: 10, command_timeout_s: 3, command_deadline_s: 0.25,\n"
      "      source: peer, transport: udp, domain: 7}\n"
      "gradient: {energy: full, potential_gain: 0.002, step_gain: 0.1, difference: 1e-5}\n"
      "global_potential: {same_distance: 0.2, other_distance: 1.5, gain: 2, damping: 0}\n",
      "<string>");
  EXPECT_EQ(s.name, "test-run");
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_EQ(s.steps, 123u);
  EXPECT_EQ(s.controller, Controller::GlobalPotential);
  EXPECT_EQ(s.arena_half_width, 3.5);
  EXPECT_EQ(s.group_sizes, std::vector<std::uint32_t>(4, 7));
  EXPECT_EQ(s.model.dt, 0.01);
  EXPECT_EQ(s.model.max_speed, 0.5);
  EXPECT_EQ(s.model.sensing_range, 0.4);
  EXPECT_EQ(s.model.pair_scale, 0.7);
  EXPECT_EQ(s.model.obstacle_scale, 0.6);
  EXPECT_EQ(s.model.charge_same, -8.0);
  EXPECT_EQ(s.model.charge_other, 12.0);
  EXPECT_EQ(s.model.charge_obstacle, 20.0);
  EXPECT_EQ(s.model.obstacle_range, 0.35);
  EXPECT_EQ(s.model.obstacle_spacing, 0.05);
  EXPECT_EQ(s.model.safe_range, 0.25);
  EXPECT_EQ(s.model.break_energy, 5000.0);
  EXPECT_EQ(s.model.mass, 0.2);
  EXPECT_EQ(s.model.consensus_limit, 2.0);
  EXPECT_EQ(s.model.kinetic_floor, 0.0);
  EXPECT_EQ(s.model.speed_limit, SpeedLimit::Euclidean);
  EXPECT_EQ(s.model.potential.epsilon, 0.05);
  EXPECT_EQ(s.model.potential.epsilon0, 0.03);
  EXPECT_EQ(s.model.potential.r0, 0.7);
  EXPECT_EQ(s.model.potential.alpha, 2.0);
  EXPECT_EQ(s.model.potential.distance_floor, 1e-6);
  EXPECT_EQ(s.model.profile, Profile::Reference);
  EXPECT_EQ(s.sampler.proposals, 50);
  EXPECT_EQ(s.sampler.sigma, 0.1);
  EXPECT_EQ(s.sampler.temperature, 2.0);
  EXPECT_EQ(s.sampler.schedule, TemperatureSchedule::Geometric);
  EXPECT_EQ(s.sampler.cooling_rate, 0.999);
  EXPECT_EQ(s.sampler.temperature_min, 0.01);
  EXPECT_EQ(s.sampler.burn_in, 0.0);
  EXPECT_EQ(s.sampler.output, SamplerOutput::Sample);
  EXPECT_EQ(s.noise.level, 0.06);
  EXPECT_EQ(s.noise.mode, NoiseMode::PerRobot);
  EXPECT_EQ(s.init.spread, 0.5);
  EXPECT_EQ(s.metrics.cluster_range, 0.4);
  EXPECT_EQ(s.metrics.robot_radius, 0.05);
  EXPECT_EQ(s.run.mode, RunMode::RealTime);
  EXPECT_EQ(s.run.rate_hz, 10.0);
  EXPECT_EQ(s.run.command_timeout_s, 3.0);
  EXPECT_EQ(s.run.command_deadline_s, 0.25);
  EXPECT_EQ(s.run.source, NeighbourSource::Peer);
  EXPECT_EQ(s.run.transport, "udp");
  EXPECT_EQ(s.run.domain, 7u);
  EXPECT_EQ(s.gradient.step_gain, 0.1);
  EXPECT_EQ(s.gradient.difference, 1e-5);
  EXPECT_EQ(s.gradient.energy, GradientEnergy::Full);
  EXPECT_EQ(s.gradient.potential_gain, 0.002);
  EXPECT_EQ(s.global_potential.same_distance, 0.2);
  EXPECT_EQ(s.global_potential.other_distance, 1.5);
  EXPECT_EQ(s.global_potential.gain, 2.0);
  EXPECT_EQ(s.global_potential.damping, 0.0);
}

TEST(ScenarioParse, GroupsCountOrSizeAlone) {
  EXPECT_EQ(parseScenario("groups: {count: 3}", "").group_sizes, std::vector<std::uint32_t>(3, 10));
  EXPECT_EQ(parseScenario("groups: {size: 4}", "").group_sizes, std::vector<std::uint32_t>(5, 4));
  EXPECT_EQ(parseScenario("groups:\n  sizes:\n    - 2\n    - 3\n", "").group_sizes, (std::vector<std::uint32_t>{2, 3}));
}

TEST(ScenarioParse, Obstacles) {
  Scenario s = parseScenario(
      "arena:\n"
      "  half_width: 5\n"
      "  obstacles:\n"
      "    - polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
      "    - circle: {x: -2, y: 3, radius: 0.5}\n"
      "    - segment: [[-1, -1], [-2, -2]]\n"
      "    - circle: {x: 1, y: 1, radius: 4}\n",
      "");
  std::vector<Segment> square = polygonEdges({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  ASSERT_EQ(s.obstacles.segments.size(), square.size() + 1);
  for (std::size_t i = 0; i < square.size(); ++i) {
    EXPECT_TRUE(s.obstacles.segments[i].a == square[i].a);
    EXPECT_TRUE(s.obstacles.segments[i].b == square[i].b);
  }
  EXPECT_TRUE(s.obstacles.segments.back().a == (Vec2{-1, -1}));
  EXPECT_TRUE(s.obstacles.segments.back().b == (Vec2{-2, -2}));
  ASSERT_EQ(s.obstacles.circles.size(), 2u);
  EXPECT_TRUE(s.obstacles.circles[0].centre == (Vec2{-2, 3}));
  EXPECT_EQ(s.obstacles.circles[0].radius, 0.5);
  EXPECT_EQ(s.obstacles.circles[1].radius, 4.0);
}

// ---------------------------------------------------------------------------------------------
// Errors: each names the file, the dotted key and the (1-based) line

TEST(ScenarioErrors, OutOfRange) {
  expectError("name: a\nmodel:\n  dt: 0.02\n  sensing_range: -1\n", 4, "model.sensing_range", "must be > 0, got -1");
  expectError("noise:\n  level: 1.5\n", 2, "noise.level", "must be in [0, 1], got 1.5");
  expectError("noise: {level: -0.1}\n", 1, "noise.level", "[0, 1]");
  expectError("\n\nsampler:\n  burn_in: 1\n", 4, "sampler.burn_in", "must be in [0, 1), got 1");
  expectError("sampler:\n  proposals: 0\n", 2, "sampler.proposals", "got 0");
  expectError("sampler:\n  proposals: 100001\n", 2, "sampler.proposals", "100000");
  expectError("model:\n  potential:\n    alpha: 6\n", 3, "model.potential.alpha", "must not be 6");
  expectError("model:\n  potential:\n    alpha: 6.0\n", 3, "model.potential.alpha");
  expectError("arena:\n  half_width: 0\n", 2, "arena.half_width", "must be > 0");
  expectError("steps: 0\n", 1, "steps", "got 0");
  expectError("run:\n  rate_hz: 0\n", 2, "run.rate_hz", "> 0");
  expectError("run:\n  command_deadline_s: -2\n", 2, "run.command_deadline_s", "> 0");
  expectError("run:\n  domain: 233\n", 2, "run.domain", "[0, 232]");
  expectError("init: {spread: 1.5}\n", 1, "init.spread", "(0, 1]");
  expectError("sampler: {cooling_rate: 0}\n", 1, "sampler.cooling_rate", "(0, 1]");
  expectError("metrics:\n  robot_radius: 0\n", 2, "metrics.robot_radius");
  expectError("model:\n  dt: .inf\n", 2, "model.dt", "got .inf");
  expectError("model:\n  dt: .nan\n", 2, "model.dt");
  expectError("global_potential: {damping: -1}\n", 1, "global_potential.damping", ">= 0");
}

TEST(ScenarioErrors, Groups) {
  expectError("groups:\n  count: 0\n", 2, "groups.count", "got 0");
  expectError("groups:\n  size: 0\n", 2, "groups.size", "got 0");
  expectError("groups:\n  sizes: [3, 0, 2]\n", 2, "groups.sizes[1]", "got 0");
  expectError("groups:\n  sizes:\n    - 3\n    - 0\n", 4, "groups.sizes[1]", "got 0");
  expectError("groups:\n  sizes: []\n", 2, "groups.sizes", "non-empty");
  expectError("groups:\n  count: 2\n  sizes: [1, 2]\n", 3, "groups.sizes", "cannot be combined");
  expectError("groups:\n  count: 1000\n  size: 101\n", 3, "groups.size", "100000");
  expectError("groups:\n  sizes: [60000, 50000]\n", 2, "groups.sizes[1]", "100000");
  EXPECT_EQ(parseScenario("groups: {count: 1000, size: 100}", "").robotCount(), 100000u);
}

TEST(ScenarioErrors, WrongTypes) {
  expectError("model:\n  sensing_range: abc\n", 2, "model.sensing_range", "expected a number, got 'abc'");
  expectError("model:\n  sensing_range: \"0.5\"\n", 2, "model.sensing_range",
              "expected a number, got the string \"0.5\"");
  expectError("model:\n  sensing_range: {a: 1}\n", 2, "model.sensing_range", "expected a number, got a map");
  expectError("model:\n  sensing_range: [1]\n", 2, "model.sensing_range", "got a list");
  expectError("model:\n  sensing_range:\n", 2, "model.sensing_range", "got null");
  expectError("steps: 1.5\n", 1, "steps", "must be an integer, got 1.5");
  expectError("steps: 2e4\n", 1, "steps", "must be an integer");
  expectError("steps: ten\n", 1, "steps", "expected an integer, got 'ten'");
  expectError("seed: -3\n", 1, "seed", "got -3");
  expectError("groups:\n  count: -1\n", 2, "groups.count", "got -1");
  expectError("seed: 18446744073709551616\n", 1, "seed", "got 18446744073709551616");
  expectError("model: 3\n", 1, "model", "expected a map of keys, got '3'");
  expectError("\nmodel:\n  - dt\n", 2, "model", "got a list");
  expectError("name: [a]\n", 1, "name", "expected a string");
  expectError("name: \"a b\"\n", 1, "name", "must be a non-empty name");
  expectError("arena:\n  obstacles: {circle: 1}\n", 2, "arena.obstacles", "expected a list");
  std::string top = errorOf("- 1\n- 2\n");
  EXPECT_EQ(top.rfind(kOrigin + ":1: ", 0), 0u) << top;
  EXPECT_NE(top.find("must be a map"), std::string::npos) << top;
}

TEST(ScenarioErrors, AdaptiveStepBounds) {
  expectError("name: a\nsampler:\n  adaptive_sigma_min: 0.3\n  adaptive_sigma_max: 0.2\n", 4,
              "sampler.adaptive_sigma_max", "must be >= sampler.adaptive_sigma_min (0.3), got 0.2");
  expectError("name: a\nsampler: {adaptive_target: 1}\n", 2, "sampler.adaptive_target");
  expectError("name: a\nsampler: {adaptive_gain: 0}\n", 2, "sampler.adaptive_gain");
  EXPECT_EQ(errorOf("name: a\nsampler: {proposal: adaptive, adaptive_sigma_min: 0.2, adaptive_sigma_max: 0.2}\n"), "");
}

TEST(ScenarioErrors, UnknownKeys) {
  expectError("name: a\nsensing_range: 0.3\n", 2, "sensing_range", "unknown key");
  expectError("model:\n  dt: 0.02\n  sensing_rang: 0.3\n", 3, "model.sensing_rang", "unknown key");
  expectError("model:\n  potential:\n    beta: 1\n", 3, "model.potential.beta", "unknown key");
  expectError("run: {mode: lockstep, speed: 1}\n", 1, "run.speed", "unknown key");
  expectError("model:\n  dt: 0.02\n  dt: 0.03\n", 3, "model.dt", "duplicate key");
}

TEST(ScenarioErrors, UnknownEnumValues) {
  expectError("controller: magic\n", 1, "controller",
              "unknown value 'magic' (allowed: grf, gradient, global-potential, minimal, pso-orca)");
  expectError("model:\n  profile: fancy\n", 2, "model.profile", "allowed: reference, paper");
  expectError("model:\n  speed_limit: circle\n", 2, "model.speed_limit", "box, euclidean");
  expectError("sampler:\n  schedule: linear\n", 2, "sampler.schedule", "constant, geometric");
  expectError("sampler:\n  output: median\n", 2, "sampler.output", "mean, sample");
  expectError("noise:\n  mode: global\n", 2, "noise.mode", "per_observation, per_robot");
  expectError("run:\n  mode: fast\n", 2, "run.mode", "lockstep, realtime");
  expectError("run:\n  source: radio\n", 2, "run.source", "sensing, peer");
  expectError("run:\n  transport: tcp\n", 2, "run.transport", "shm, udp, star, discovery, secure");
  // Agents of star and secure runs meet only the world and the monitor: no peer mode.
  expectError("run:\n  source: peer\n  transport: secure\n", 3, "run.transport", "'secure' lets agents discover only");
  expectError("run:\n  source: peer\n  transport: star\n", 3, "run.transport", "'star' lets agents discover only");
  expectError("controller: {a: 1}\n", 1, "controller", "expected one of");
}

TEST(ScenarioErrors, Obstacles) {
  const std::string head = "arena:\n  half_width: 2\n  obstacles:\n";
  expectError(head + "    - circle: {x: 1.8, y: 0, radius: 0.5}\n", 4, "arena.obstacles[0].circle", "inside the arena");
  expectError(head + "    - circle: {x: 0, y: 0, radius: -1}\n", 4, "arena.obstacles[0].circle.radius", "> 0");
  expectError(head + "    - circle: {x: 0, y: 0}\n", 4, "arena.obstacles[0].circle", "missing key 'radius'");
  expectError(head + "    - circle: {x: 0, y: 0, r: 1}\n", 4, "arena.obstacles[0].circle.r", "unknown key");
  expectError(head + "    - circle: {x: 0, y: 0, radius: 0.1}\n    - polygon: [[0, 0], [1, 0]]\n", 5,
              "arena.obstacles[1].polygon", "at least 3 points");
  expectError(head + "    - polygon:\n        - [0, 0]\n        - [3, 0]\n        - [1, 1]\n", 6,
              "arena.obstacles[0].polygon[1]", "inside the arena");
  expectError(head + "    - polygon: [[0, 0], [1], [1, 1]]\n", 4, "arena.obstacles[0].polygon[1]",
              "expected a point [x, y]");
  expectError(head + "    - polygon: [[0, 0], [1, x], [1, 1]]\n", 4, "arena.obstacles[0].polygon[1][1]",
              "expected a number");
  expectError(head + "    - polygon: [[0, 0], [1, 0], [1, 1], [0, 0]]\n", 4, "arena.obstacles[0].polygon[3]",
              "closed automatically");
  expectError(head + "    - polygon: [[0, 0], [1, 0], [1, 0]]\n", 4, "arena.obstacles[0].polygon[2]", "zero-length");
  expectError(head + "    - square: [[0, 0], [1, 0], [1, 1]]\n", 4, "arena.obstacles[0].square",
              "unknown obstacle kind");
  expectError(head +
                  "    - circle: {x: 0, y: 0, radius: 1}\n      polygon: [[0, 0], [1, 0], "
                  "[1, 1]]\n",
              4, "arena.obstacles[0]", "exactly one of");
  // The arena check uses the final half width, wherever it appears in the section.
  expectError("arena:\n  obstacles:\n    - circle: {x: 0.9, y: 0, radius: 0.2}\n  half_width: 1\n", 3,
              "arena.obstacles[0].circle", "arena.half_width 1");
}

TEST(ScenarioErrors, InvalidYamlSyntax) {
  std::string msg = errorOf("name: a\nmodel:\n  dt: [0.02\n  mass: 1\n");
  EXPECT_EQ(msg.rfind(kOrigin + ":", 0), 0u) << msg;
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
  msg = errorOf("name: a\nmodel: {dt: 1\n\n");
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
  msg = errorOf("name: a\nsteps: 1\n  bad: indentation\n");
  EXPECT_EQ(msg.rfind(kOrigin + ":3: invalid YAML", 0), 0u) << msg;
  msg = errorOf("name: a\n---\nname: b\n");
  EXPECT_EQ(msg.rfind(kOrigin + ":", 0), 0u) << msg;
  EXPECT_NE(msg.find("one YAML document"), std::string::npos) << msg;
}

TEST(ScenarioErrors, MissingFile) {
  const std::string path = "/nonexistent/dir/scenario.yaml";
  try {
    loadScenario(path);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
  }
  EXPECT_THROW(loadScenario(GRF_SOURCE_DIR), ScenarioError);
}

TEST(ScenarioErrors, LoadScenarioNamesThePath) {
  const auto path = std::filesystem::temp_directory_path() / "grf_scenario_test_bad.yaml";
  {
    std::ofstream out(path);
    out << "name: bad\nseed: 3\n\nmodel:\n  sensing_range: -1\n";
  }
  try {
    loadScenario(path.string());
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":5: model.sensing_range: must be > 0, got -1");
  }
  {
    std::ofstream out(path);
    out << "name: good\nseed: 3\n";
  }
  Scenario s = loadScenario(path.string(), {"seed=4"});
  EXPECT_EQ(s.name, "good");
  EXPECT_EQ(s.seed, 4u);
  EXPECT_EQ(s.source, path.string());
  std::filesystem::remove(path);
}

// ---------------------------------------------------------------------------------------------
// Overrides

TEST(ScenarioOverrides, Apply) {
  Scenario s =
      parseScenario("seed: 3\nmodel:\n  sensing_range: 0.5\n", "<string>",
                    {"model.sensing_range=0.3", "groups.count=3", "seed=7", "model.potential.alpha=2",
                     "run.mode=realtime", "name=other", "arena.obstacles=[{circle: {x: 0, y: 0, radius: 1}}]"});
  EXPECT_EQ(s.model.sensing_range, 0.3);
  EXPECT_EQ(s.group_sizes, std::vector<std::uint32_t>(3, 10));
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.model.potential.alpha, 2.0);
  EXPECT_EQ(s.run.mode, RunMode::RealTime);
  EXPECT_EQ(s.name, "other");
  ASSERT_EQ(s.obstacles.circles.size(), 1u);
}

TEST(ScenarioOverrides, LaterOverrideWins) {
  Scenario s = parseScenario("", "", {"seed=7", "seed=9"});
  EXPECT_EQ(s.seed, 9u);
}

TEST(ScenarioOverrides, FlowValues) {
  Scenario s = parseScenario("", "", {"groups.sizes=[2, 3]", "model.potential={r0: 0.7}"});
  EXPECT_EQ(s.group_sizes, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(s.model.potential.r0, 0.7);
}

TEST(ScenarioOverrides, GroupShapeReplacesTheFilesOtherShape) {
  Scenario a = parseScenario("groups:\n  sizes: [2, 3]\n", "", {"groups.count=4"});
  EXPECT_EQ(a.group_sizes, std::vector<std::uint32_t>(4, 10));
  Scenario b = parseScenario("groups:\n  count: 3\n  size: 4\n", "", {"groups.sizes=[1,2]"});
  EXPECT_EQ(b.group_sizes, (std::vector<std::uint32_t>{1, 2}));
  Scenario c = parseScenario("groups:\n  count: 3\n  size: 4\n", "", {"groups.size=6"});
  EXPECT_EQ(c.group_sizes, std::vector<std::uint32_t>(3, 6));
  // Two overrides that contradict each other are still an error.
  std::string msg = errorOf("", {"groups.count=2", "groups.sizes=[1,2]"});
  EXPECT_NE(msg.find("cannot be combined"), std::string::npos) << msg;
}

TEST(ScenarioOverrides, ErrorsNameTheOverride) {
  const std::string file = "model:\n  sensing_range: 0.5\n";
  expectOverrideError(file, "model.sensing_range=abc", "model.sensing_range", "expected a number, got 'abc'");
  expectOverrideError(file, "model.sensing_range=-1", "model.sensing_range", "must be > 0");
  expectOverrideError(file, "model.sensing_rang=0.3", "model.sensing_rang", "unknown key");
  expectOverrideError(file, "modle.dt=0.3", "modle", "unknown key");
  expectOverrideError(file, "groups.count=1.5", "groups.count", "must be an integer");
  expectOverrideError(file, "noise.mode=loud", "noise.mode", "allowed: per_observation");
  expectOverrideError(file, "model.sensing_range=", "model.sensing_range", "got null");
  expectOverrideError(file, "model.potential={alpha: 6}", "model.potential.alpha", "must not be 6");
  expectOverrideError(file, "model.sensing_range.x=1", "model.sensing_range", "not a map");
  expectOverrideError(file, "model.sensing_range", "expected dotted.key=value");
  expectOverrideError(file, "model..dt=1", "invalid key");
  expectOverrideError(file, "=1", "invalid key");
  expectOverrideError(file, "groups.sizes=[1, 2", "invalid YAML value");
  // An error in the file is still reported at its line when an override touches another key.
  std::string msg = errorOf("model:\n  sensing_range: -1\n", {"model.dt=0.01"});
  EXPECT_EQ(msg.rfind(kOrigin + ":2: model.sensing_range:", 0), 0u) << msg;
  // An override can fix a bad value of the file.
  EXPECT_EQ(parseScenario("model:\n  sensing_range: -1\n", "", {"model.sensing_range=0.4"}).model.sensing_range, 0.4);
}

// A negative value of an unsigned key (grf-sim --steps -5 becomes steps=-5 ... or the user's own
// --set) is an error naming the key and the value, never wrapped around to 2^64 - 5.
TEST(ScenarioOverrides, NegativeCountsAreErrors) {
  const std::string u64 = "18446744073709551615";
  expectOverrideError("", "steps=-5", "steps", "must be in [1, " + u64 + "], got -5");
  expectOverrideError("", "seed=-1", "seed", "must be in [0, " + u64 + "], got -1");
  expectOverrideError("", "seed=-18446744073709551615", "seed", "got -18446744073709551615");
  expectOverrideError("", "groups.count=-2", "groups.count", "must be in [1, 100000], got -2");
  expectOverrideError("", "groups.size=-3", "groups.size", "must be in [1, 100000], got -3");
  expectOverrideError("", "groups.sizes=[3, -1]", "groups.sizes[1]", "must be in [1, 100000], got -1");
  expectOverrideError("", "run.domain=-1", "run.domain", "must be in [0, 232], got -1");
  expectOverrideError("", "sampler.proposals=-4", "sampler.proposals", "must be in [1, 100000], got -4");
  expectOverrideError("", "steps=-0", "steps", "got -0");
  expectOverrideError("", "steps=-1.5", "steps", "must be an integer, got -1.5");
  expectOverrideError("", "steps=0x10", "steps", "expected an integer");
  expectOverrideError("", "steps=18446744073709551616", "steps", "got 18446744073709551616");
  // The same in a file, at the key's line.
  expectError("steps: -5\n", 1, "steps", "must be in [1, " + u64 + "], got -5");
  expectError("name: a\nseed: -1\n", 2, "seed", "got -1");
  expectError("groups:\n  count: -2\n", 2, "groups.count", "got -2");
  expectError("groups:\n  size: -1\n", 2, "groups.size", "got -1");
  expectError("groups:\n  sizes: [-1, 2]\n", 2, "groups.sizes[0]", "got -1");
  expectError("run:\n  domain: -7\n", 2, "run.domain", "got -7");
  expectError("sampler:\n  proposals: -1\n", 2, "sampler.proposals", "got -1");
  // Leading zeros are decimal, and an explicit + is allowed.
  EXPECT_EQ(parseScenario("", "", {"steps=010", "seed=+5"}).steps, 10u);
  EXPECT_EQ(parseScenario("", "", {"seed=+5"}).seed, 5u);
}

TEST(ScenarioOverrides, IntoEmptyOrNullSections) {
  Scenario s = parseScenario("model:\n", "", {"model.dt=0.05", "sampler.sigma=0.3"});
  EXPECT_EQ(s.model.dt, 0.05);
  EXPECT_EQ(s.sampler.sigma, 0.3);
}

// ---------------------------------------------------------------------------------------------
// Paper profile

TEST(ScenarioPaperProfile, ApplyPaperProfile) {
  ModelParams m;
  m.sensing_range = 0.7;
  applyPaperProfile(m);
  EXPECT_EQ(m.profile, Profile::Paper);
  EXPECT_EQ(m.pair_scale, 1.0);
  EXPECT_EQ(m.obstacle_scale, 1.0);
  EXPECT_EQ(m.obstacle_range, 0.7);
  EXPECT_EQ(m.speed_limit, SpeedLimit::Euclidean);
  EXPECT_EQ(m.dt, ModelParams{}.dt);
}

TEST(ScenarioPaperProfile, Defaults) {
  Scenario s = parseScenario("model:\n  profile: paper\n", "");
  EXPECT_EQ(s.model.profile, Profile::Paper);
  EXPECT_EQ(s.model.pair_scale, 1.0);
  EXPECT_EQ(s.model.obstacle_scale, 1.0);
  EXPECT_EQ(s.model.obstacle_range, s.model.sensing_range);
  EXPECT_EQ(s.model.speed_limit, SpeedLimit::Euclidean);
}

TEST(ScenarioPaperProfile, ExplicitKeysWin) {
  Scenario s =
      parseScenario("model:\n  pair_scale: 0.9\n  profile: paper\n  speed_limit: box\n  sensing_range: 0.3\n", "");
  EXPECT_EQ(s.model.profile, Profile::Paper);
  EXPECT_EQ(s.model.pair_scale, 0.9);
  EXPECT_EQ(s.model.obstacle_scale, 1.0);
  EXPECT_EQ(s.model.speed_limit, SpeedLimit::Box);
  EXPECT_EQ(s.model.sensing_range, 0.3);
  EXPECT_EQ(s.model.obstacle_range, 0.3);  // lambda: follows the explicit sensing range
  Scenario t = parseScenario("model: {profile: paper, obstacle_range: 0.2}", "");
  EXPECT_EQ(t.model.obstacle_range, 0.2);
  Scenario u = parseScenario("", "", {"model.profile=paper", "model.obstacle_scale=0.5"});
  EXPECT_EQ(u.model.pair_scale, 1.0);
  EXPECT_EQ(u.model.obstacle_scale, 0.5);
}

TEST(ScenarioPaperProfile, ReferenceIgnoresPaperDefaults) {
  Scenario s = parseScenario("model: {profile: reference}", "");
  expectSameScenario(s, Scenario{});
}

// ---------------------------------------------------------------------------------------------
// Round trip

TEST(ScenarioRoundTrip, Defaults) {
  Scenario s;
  s.source = "<string>";
  Scenario back = parseScenario(scenarioToYaml(s), "<string>");
  expectSameScenario(back, s);
}

TEST(ScenarioRoundTrip, EveryFieldChanged) {
  Scenario s;
  s.name = "round.trip-1";
  s.seed = 18446744073709551615ull;
  s.steps = 987654321;
  s.arena_half_width = 3.3;
  s.obstacles.circles.push_back({{0.1, -0.2}, 0.3});
  for (const auto& e : polygonEdges({{0.1, 0.1}, {1.0 / 3.0, 0.2}, {0.5, 2.0 / 3.0}})) {
    s.obstacles.segments.push_back(e);
  }
  s.obstacles.segments.push_back({{-1, -1}, {-1.5, -1.25}});
  for (const auto& e : polygonEdges({{-2, 2}, {-1, 2}, {-1, 3}, {-2, 3}})) {
    s.obstacles.segments.push_back(e);
  }
  s.group_sizes = {3, 1, 4, 1, 5};
  s.controller = Controller::Gradient;
  s.model.profile = Profile::Paper;
  s.model.dt = 0.1 + 0.2;  // not the shortest decimal of anything simple
  s.model.max_speed = 0.7;
  s.model.sensing_range = 1.0 / 3.0;
  s.model.potential = {0.041, 0.039, 0.81, 1.5, 1e-12};
  s.model.pair_scale = 0.85;
  s.model.obstacle_scale = 0.55;
  s.model.charge_same = -15.5;
  s.model.charge_other = 15.25;
  s.model.charge_obstacle = 17;
  s.model.obstacle_range = 0.31;  // differs from the paper default (sensing_range)
  s.model.obstacle_spacing = 0.11;
  s.model.safe_range = 0.29;
  s.model.break_energy = 1e4 + 0.5;
  s.model.mass = 0.31;
  s.model.consensus_limit = 1.1;
  s.model.kinetic_floor = 2e-9;
  s.model.speed_limit = SpeedLimit::Box;  // differs from the paper default
  s.sampler = {77, 0.21, 1.1, TemperatureSchedule::Geometric, 0.9995, 2e-3, 0.55, SamplerOutput::Sample};
  s.noise = {0.02, NoiseMode::PerRobot};
  s.init.spread = 0.8;
  s.metrics = {0.31, 0.071};
  s.run.mode = RunMode::RealTime;
  s.run.rate_hz = 12.5;
  s.run.command_timeout_s = 2.5;
  s.run.command_deadline_s = 0.4;
  s.run.source = NeighbourSource::Peer;
  s.run.transport = "udp";  // not the default; peer mode needs a transport where agents meet
  s.run.domain = 42;
  s.gradient = {GradientEnergy::Full, 0.004, 0.06, 2e-4};
  s.global_potential = {0.35, 1.25, 1.5, 0.25};
  s.source = "somewhere.yaml";

  const std::string yaml = scenarioToYaml(s);
  Scenario back = parseScenario(yaml, "somewhere.yaml");
  SCOPED_TRACE(yaml);
  expectSameScenario(back, s);
  EXPECT_NE(yaml.find("polygon:"), std::string::npos);
  EXPECT_NE(yaml.find("segment:"), std::string::npos);
  // And it is stable: writing the parsed scenario gives the same text.
  EXPECT_EQ(scenarioToYaml(back), yaml);
}

TEST(ScenarioRoundTrip, EqualGroupsAndNoObstacles) {
  Scenario s = parseScenario("groups: {count: 30, size: 10}", "x");
  std::string yaml = scenarioToYaml(s);
  EXPECT_NE(yaml.find("count: 30"), std::string::npos) << yaml;
  expectSameScenario(parseScenario(yaml, "x"), s);
}

// ---------------------------------------------------------------------------------------------
// The shipped scenarios

TEST(ScenarioFiles, EveryDeployScenarioLoads) {
  const std::filesystem::path dir = std::filesystem::path(GRF_SOURCE_DIR) / "deploy" / "scenarios";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 12u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    Scenario s;
    ASSERT_NO_THROW(s = loadScenario(f.string())) << [&] {
      try {
        loadScenario(f.string());
      } catch (const std::exception& e) {
        return std::string(e.what());
      }
      return std::string();
    }();
    EXPECT_EQ(s.name, f.stem().string()) << "the name should match the file name";
    EXPECT_GE(s.robotCount(), 1u);
    expectSameScenario(parseScenario(scenarioToYaml(s), f.string()), s);
  }
}

TEST(ScenarioFiles, PaperConfigurations) {
  const std::string dir = std::string(GRF_SOURCE_DIR) + "/deploy/scenarios/";
  struct Expect {
    const char* file;
    std::uint32_t groups;
    std::uint32_t size;
    std::uint64_t steps;
    double noise;
  };
  for (const Expect& e :
       {Expect{"segregation-5x10", 5, 10, 20000, 0.0}, Expect{"segregation-5x30", 5, 30, 20000, 0.0},
        Expect{"segregation-5x60", 5, 60, 20000, 0.0}, Expect{"segregation-15x10", 15, 10, 20000, 0.0},
        Expect{"segregation-30x10", 30, 10, 20000, 0.0}, Expect{"flocking-5x30-noise0", 5, 30, 20000, 0.0},
        Expect{"flocking-5x30-noise2", 5, 30, 20000, 0.02}, Expect{"flocking-5x30-noise6", 5, 30, 20000, 0.06},
        Expect{"flocking-5x30-noise10", 5, 30, 20000, 0.10}, Expect{"snapshot-5x100", 5, 100, 3500, 0.0}}) {
    SCOPED_TRACE(e.file);
    Scenario s = loadScenario(dir + e.file + ".yaml");
    EXPECT_EQ(s.group_sizes, std::vector<std::uint32_t>(e.groups, e.size));
    EXPECT_EQ(s.steps, e.steps);
    EXPECT_EQ(s.noise.level, e.noise);
    EXPECT_EQ(s.arena_half_width, 5.0);
    EXPECT_EQ(s.model.profile, Profile::Reference);
    EXPECT_EQ(s.model.sensing_range, 0.5);
    EXPECT_EQ(s.controller, Controller::Grf);
  }
  Scenario epuck = loadScenario(dir + "epuck-5.yaml");
  EXPECT_EQ(epuck.group_sizes, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(epuck.arena_half_width, 1.0);
  EXPECT_EQ(epuck.model.sensing_range, 0.3);
  EXPECT_EQ(epuck.run.mode, RunMode::RealTime);
  EXPECT_EQ(epuck.run.rate_hz, 10.0);
  Scenario def = loadScenario(dir + "default.yaml");
  EXPECT_LE(def.robotCount(), 30u);
}

// The names the command lines offer are the ones scenario files use, read and written.
TEST(ScenarioEnumNames, CommandLineNamesAreTheFileNames) {
  EXPECT_EQ(runModeNames(), (std::vector<std::string>{"lockstep", "realtime", "bridge"}));
  EXPECT_EQ(neighbourSourceNames(), (std::vector<std::string>{"sensing", "peer"}));
  for (const std::string& m : runModeNames()) {
    const Scenario s = parseScenario("run: {mode: " + m + "}\n", "<test>", {});
    EXPECT_EQ(runModeName(s.run.mode), m);
    EXPECT_NE(scenarioToYaml(s).find("mode: " + m), std::string::npos) << m;
  }
  for (const std::string& n : neighbourSourceNames()) {
    NeighbourSource v{};
    ASSERT_TRUE(neighbourSourceFromName(n, v)) << n;
    EXPECT_EQ(neighbourSourceName(v), n);
  }
  NeighbourSource untouched = NeighbourSource::Peer;
  EXPECT_FALSE(neighbourSourceFromName("peers", untouched));
  EXPECT_EQ(untouched, NeighbourSource::Peer);
}

// Controllers and transports: the names the reader accepts, from its own tables; the labels the
// logs use for run modes (tests read "steps (lock-step)" in the world's log).
TEST(ScenarioEnumNames, ControllersTransportsAndModeLabels) {
  EXPECT_EQ(controllerNames(),
            (std::vector<std::string>{"grf", "gradient", "global-potential", "minimal", "pso-orca"}));
  for (const std::string& c : controllerNames()) {
    const Scenario s = parseScenario("controller: " + c + "\n", "<test>", {});
    EXPECT_EQ(controllerName(s.controller), c);
  }
  EXPECT_EQ(transportNames(), (std::vector<std::string>{"shm", "udp", "star", "discovery", "secure"}));
  for (const std::string& t : transportNames()) {
    EXPECT_EQ(parseScenario("run: {transport: " + t + "}\n", "<test>", {}).run.transport, t);
  }
  EXPECT_EQ(Scenario{}.run.transport, transport::kStar);
  EXPECT_STREQ(runModeLabel(RunMode::LockStep), "lock-step");
  EXPECT_STREQ(runModeLabel(RunMode::RealTime), "real-time");
}

}  // namespace
}  // namespace grf
