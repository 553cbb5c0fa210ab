// The one table of scenario keys: every key can be given in a file and by --set, reaches the
// Scenario, is written back and read again to the same text; the allowed keys of every section
// are the table's; the shipped scenarios are written stably.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "grf/scenario.hpp"

namespace grf {
namespace {

// A value of one key that differs from its default, and the line the writer gives it.
struct Sample {
  std::string key;
  std::string value;
  std::string written;
  std::vector<std::string> also;  // overrides the value needs to be valid
};

const std::vector<Sample>& samples() {
  static const std::vector<Sample> s = {
      {"name", "other", "name: \"other\"\n", {}},
      {"seed", "7", "seed: 7\n", {}},
      {"steps", "123", "steps: 123\n", {}},
      {"controller", "gradient", "controller: gradient\n", {}},
      {"safety", "orca", "safety: orca\n", {}},
      {"arena.half_width", "3.5", "  half_width: 3.5\n", {}},
      {"arena.obstacles",
       "[{circle: {x: 1, y: 2, radius: 0.5}}]",
       "  obstacles:\n    - circle: {x: 1, y: 2, radius: 0.5}\n",
       {}},
      {"groups.count", "3", "  count: 3\n", {}},
      {"groups.size", "4", "  size: 4\n", {}},
      {"groups.sizes", "[2, 3]", "  sizes: [2, 3]\n", {}},
      {"world.walls", "open", "  walls: open\n", {}},
      {"world.wall_margin", "0.14", "  wall_margin: 0.14\n", {}},
      {"world.contact", "push-out", "  contact: push-out\n", {}},
      {"world.contact_distance", "0.1", "  contact_distance: 0.1\n", {}},
      {"model.profile", "paper", "  profile: paper\n", {}},
      {"model.dt", "0.03", "  dt: 0.03\n", {}},
      {"model.max_speed", "0.7", "  max_speed: 0.7\n", {}},
      {"model.sensing_range", "0.45", "  sensing_range: 0.45\n", {}},
      {"model.potential.epsilon", "0.05", "    epsilon: 0.05\n", {}},
      {"model.potential.epsilon0", "0.03", "    epsilon0: 0.03\n", {}},
      {"model.potential.r0", "0.7", "    r0: 0.7\n", {}},
      {"model.potential.alpha", "2", "    alpha: 2\n", {}},
      {"model.potential.distance_floor", "1e-6", "    distance_floor: 1e-06\n", {}},
      {"model.pair_scale", "0.75", "  pair_scale: 0.75\n", {}},
      {"model.obstacle_scale", "0.6", "  obstacle_scale: 0.6\n", {}},
      {"model.charge_same", "-8", "  charge_same: -8\n", {}},
      {"model.charge_other", "12", "  charge_other: 12\n", {}},
      {"model.charge_obstacle", "20", "  charge_obstacle: 20\n", {}},
      {"model.obstacle_range", "0.35", "  obstacle_range: 0.35\n", {}},
      {"model.obstacle_spacing", "0.05", "  obstacle_spacing: 0.05\n", {}},
      {"model.safe_range", "0.25", "  safe_range: 0.25\n", {}},
      {"model.break_energy", "5000", "  break_energy: 5000\n", {}},
      {"model.mass", "0.2", "  mass: 0.2\n", {}},
      {"model.consensus_limit", "2", "  consensus_limit: 2\n", {}},
      {"model.kinetic_floor", "0", "  kinetic_floor: 0\n", {}},
      {"model.speed_limit", "euclidean", "  speed_limit: euclidean\n", {}},
      {"sampler.proposals", "50", "  proposals: 50\n", {}},
      {"sampler.sigma", "0.1", "  sigma: 0.1\n", {}},
      {"sampler.temperature", "2", "  temperature: 2\n", {}},
      {"sampler.schedule", "geometric", "  schedule: geometric\n", {}},
      {"sampler.cooling_rate", "0.999", "  cooling_rate: 0.999\n", {}},
      {"sampler.temperature_min", "0.01", "  temperature_min: 0.01\n", {}},
      {"sampler.burn_in", "0.5", "  burn_in: 0.5\n", {}},
      {"sampler.output", "sample", "  output: sample\n", {}},
      {"sampler.proposal", "published", "  proposal: published\n", {}},
      {"sampler.wide_sigma", "0.8", "  wide_sigma: 0.8\n", {}},
      {"sampler.wide_every", "5", "  wide_every: 5\n", {}},
      {"sampler.adaptive_target", "0.5", "  adaptive_target: 0.5\n", {}},
      {"sampler.adaptive_gain", "0.1", "  adaptive_gain: 0.1\n", {}},
      {"sampler.adaptive_sigma_min", "0.05", "  adaptive_sigma_min: 0.05\n", {}},
      {"sampler.adaptive_sigma_max", "0.6", "  adaptive_sigma_max: 0.6\n", {}},
      {"noise.level", "0.06", "  level: 0.06\n", {}},
      {"noise.mode", "per_robot", "  mode: per_robot\n", {}},
      {"init.spread", "0.5", "  spread: 0.5\n", {}},
      {"metrics.cluster_range", "0.4", "  cluster_range: 0.4\n", {}},
      {"metrics.robot_radius", "0.05", "  robot_radius: 0.05\n", {}},
      {"run.mode", "realtime", "  mode: realtime\n", {}},
      {"run.rate_hz", "10", "  rate_hz: 10\n", {}},
      {"run.command_timeout_s", "3", "  command_timeout_s: 3\n", {}},
      {"run.command_deadline_s", "0.25", "  command_deadline_s: 0.25\n", {}},
      {"run.source", "peer", "  source: peer\n", {"run.transport=udp"}},
      {"run.transport", "udp", "  transport: \"udp\"\n", {}},
      {"run.domain", "7", "  domain: 7\n", {}},
      {"gradient.energy", "full", "  energy: full\n", {}},
      {"gradient.potential_gain", "0.002", "  potential_gain: 0.002\n", {}},
      {"gradient.step_gain", "0.1", "  step_gain: 0.1\n", {}},
      {"gradient.difference", "1e-5", "  difference: 1e-05\n", {}},
      {"global_potential.same_distance", "0.2", "  same_distance: 0.2\n", {}},
      {"global_potential.other_distance", "1.5", "  other_distance: 1.5\n", {}},
      {"global_potential.gain", "2", "  gain: 2\n", {}},
      {"global_potential.damping", "0", "  damping: 0\n", {}},
      {"orca.radius", "0.1", "  radius: 0.1\n", {}},
      {"orca.time_horizon", "2", "  time_horizon: 2\n", {}},
      {"orca.max_neighbours", "4", "  max_neighbours: 4\n", {}},
      {"orca.neighbour_distance", "0.8", "  neighbour_distance: 0.8\n", {}},
      {"minimal.initial_heading", "velocity", "  initial_heading: velocity\n", {}},
      {"minimal.range", "sensing", "  range: sensing\n", {}},
      {"minimal.wrap", "true", "  wrap: true\n", {}},
      {"pso.update", "sequential", "  update: sequential\n", {}},
      {"pso.clock", "double-step", "  clock: double-step\n", {}},
      {"pso.initial_memory", "uninitialised", "  initial_memory: uninitialised\n", {}},
      {"robots.namespace", "epuck_{id}/base", "  namespace: \"epuck_{id}/base\"\n", {}},
      {"robots.pose_topic", "odom", "  pose_topic: \"odom\"\n", {}},
      {"robots.pose_type", "odometry", "  pose_type: odometry\n", {}},
      {"robots.cmd_topic", "mobile_base/cmd_vel", "  cmd_topic: \"mobile_base/cmd_vel\"\n", {}},
      {"robots.drive", "diff_drive", "  drive: diff_drive\n", {}},
      {"robots.command_frame", "body", "  command_frame: body\n", {}},
      {"robots.lookahead", "0.05", "  lookahead: 0.05\n", {}},
      {"robots.axle_length", "0.1", "  axle_length: 0.1\n", {}},
      {"robots.wheel_max_speed", "0.2", "  wheel_max_speed: 0.2\n", {}},
      {"robots.pose_timeout_s", "0.5", "  pose_timeout_s: 0.5\n", {}},
      {"robots.stop_distance", "0.08", "  stop_distance: 0.08\n", {}},
      {"emulator.pose_rate_hz", "100", "  pose_rate_hz: 100\n", {}},
      {"emulator.integration_hz", "500", "  integration_hz: 500\n", {}},
      {"emulator.position_noise", "0.001", "  position_noise: 0.001\n", {}},
      {"emulator.heading_noise", "0.01", "  heading_noise: 0.01\n", {}},
      {"emulator.latency_s", "0.02", "  latency_s: 0.02\n", {}},
      {"emulator.dropout", "0.1", "  dropout: 0.1\n", {}},
  };
  return s;
}

// "a.b.c" and "v" as a block YAML file: "a:\n  b:\n    c: v\n".
std::string fileFor(const std::string& key, const std::string& value) {
  std::string out, indent;
  std::string::size_type start = 0;
  for (auto dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    out += indent + key.substr(start, dot - start) + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  return out + indent + key.substr(start) + ": " + value + "\n";
}

// The names a section allows, in table order, from the dotted keys.
std::vector<std::string> namesIn(const std::string& section) {
  std::vector<std::string> out;
  const std::string prefix = section.empty() ? "" : section + ".";
  for (const std::string& k : scenarioKeys()) {
    if (k.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

TEST(ScenarioSchema, EverySampleIsAKeyAndEveryKeyHasASample) {
  std::vector<std::string> sampled;
  for (const Sample& s : samples()) sampled.push_back(s.key);
  EXPECT_EQ(sampled, scenarioKeys()) << "a key was added to or removed from the table: give it "
                                        "a sample here";
}

TEST(ScenarioSchema, EveryKeyIsReadFromFileAndSetWrittenAndReadBack) {
  const std::string defaults = scenarioToYaml(parseScenario("", "<test>"));
  for (const Sample& sample : samples()) {
    SCOPED_TRACE(sample.key + "=" + sample.value);
    std::vector<std::string> set = {sample.key + "=" + sample.value};
    set.insert(set.end(), sample.also.begin(), sample.also.end());
    std::string by_set;
    ASSERT_NO_THROW(by_set = scenarioToYaml(parseScenario("", "<test>", set)));
    EXPECT_NE(by_set.find(sample.written), std::string::npos) << by_set;
    EXPECT_EQ(defaults.find(sample.written), std::string::npos) << "the sample is the default";

    std::string by_file;
    ASSERT_NO_THROW(by_file = scenarioToYaml(parseScenario(fileFor(sample.key, sample.value), "<test>", sample.also)));
    EXPECT_EQ(by_file, by_set);

    // What is written reads back to the same text.
    EXPECT_EQ(scenarioToYaml(parseScenario(by_set, "<test>")), by_set);
  }
}

TEST(ScenarioSchema, AllowedKeysOfEverySectionAreTheTables) {
  std::vector<std::string> sections{""};
  for (const std::string& k : scenarioKeys()) {
    for (auto dot = k.find('.'); dot != std::string::npos; dot = k.find('.', dot + 1)) {
      const std::string s = k.substr(0, dot);
      if (std::find(sections.begin(), sections.end(), s) == sections.end()) sections.push_back(s);
    }
  }
  EXPECT_EQ(sections.size(), 18u);
  for (const std::string& s : sections) {
    SCOPED_TRACE(s);
    const std::string key = s.empty() ? "zzz" : s + ".zzz";
    std::string msg;
    try {
      parseScenario("", "<test>", {key + "=1"});
    } catch (const ScenarioError& e) {
      msg = e.what();
    }
    std::string expected = "--set ";
    expected += key;
    expected += "=1: ";
    expected += key;
    expected += ": unknown key (known keys";
    if (!s.empty()) expected += " in " + s;
    expected += ": ";
    expected += joined(namesIn(s));
    expected += ")";
    EXPECT_EQ(msg, expected);
  }
}

TEST(ScenarioSchema, ShippedScenariosAreWrittenStably) {
  const std::filesystem::path dir = std::filesystem::path(GRF_SOURCE_DIR) / "deploy" / "scenarios";
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const std::string yaml = scenarioToYaml(loadScenario(e.path().string()));
    EXPECT_EQ(scenarioToYaml(parseScenario(yaml, e.path().string())), yaml);
    ++files;
  }
  EXPECT_GE(files, 12);
}

}  // namespace
}  // namespace grf
