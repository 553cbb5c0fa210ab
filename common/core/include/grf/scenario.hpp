// A run described by one YAML file (architecture.md, "Scenario files"). Every key has a
// default; unknown keys, wrong types and out-of-range values raise ScenarioError naming the
// file, the key and the line.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "grf/metrics.hpp"
#include "grf/obstacles.hpp"
#include "grf/params.hpp"
#include "grf/robot_interface.hpp"
#include "grf/scenario_error.hpp"

namespace grf {

// Bridge: real time with real robots (or grf-robot-emu): the world integrates nothing, it
// takes the robots' poses from their ROS 2 topics and sends their commands there.
enum class RunMode { LockStep, RealTime, Bridge };
// Real time and bridge runs tick at run.rate_hz; lock-step runs wait for every answer.
inline bool isRealTime(RunMode m) { return m != RunMode::LockStep; }
enum class NeighbourSource { Sensing, Peer };

/// The run.transport names: the Fast DDS profiles deploy/fastdds/<name>.xml. A name, not an enum:
/// the profile file is what a transport is (transportNames() lists the ones the reader accepts).
namespace transport {
inline constexpr std::string_view kShm = "shm";
inline constexpr std::string_view kUdp = "udp";
inline constexpr std::string_view kStar = "star";
inline constexpr std::string_view kDiscovery = "discovery";
inline constexpr std::string_view kSecure = "secure";
/// Transports whose discovery is the star's (unicast only: an agent announces itself to its
/// block's world and monitor participants, agents never meet): star, and secure (why:
/// deploy/fastdds/README.md, "DDS-Security").
inline bool isStar(std::string_view t) { return t == kStar || t == kSecure; }
}  // namespace transport

// The arena's physics (integrate): what the walls and the robots' bodies do to a position.
// Any controller may use them; the defaults are the GRF runs' (solid walls at W, no contact).
enum class WallMode { Solid, Open };       // solid: positions clamped to the arena; open: no clamp at all
enum class ContactMode { None, PushOut };  // push-out: an overlapping robot is put back at contact distance
struct WorldParams {
  WallMode walls = WallMode::Solid;
  double wall_margin = 0.0;  // solid walls clamp positions to [-(W - margin), W - margin]
  ContactMode contact = ContactMode::None;
  double contact_distance = 0.14;  // centre distance at which two bodies touch (2 x 0.07 m)
};

struct InitParams {
  double spread = 0.9;  // positions and velocities uniform in [-spread W, spread W]^2
};

struct RunParams {
  RunMode mode = RunMode::LockStep;
  double rate_hz = 20.0;            // real-time tick rate
  double command_timeout_s = 2.0;   // lock-step: a silent robot is stopped after this
  double command_deadline_s = 0.5;  // real-time: an older command stops the robot
  NeighbourSource source = NeighbourSource::Sensing;
  // deploy/fastdds profile: star (the default: UDP, agents discover only the world and the
  // monitor) | udp | shm | discovery | secure (the names in `transport` below). See
  // deploy/fastdds/README.md for which to use.
  std::string transport = "star";
  std::uint32_t domain = 0;
};

struct Scenario {
  std::string name = "default";
  std::string source;  // file the scenario came from ("" if built in code)
  std::uint64_t seed = 1;
  std::uint64_t steps = 20000;
  double arena_half_width = 5.0;  // W: the arena is [-W, W]^2
  ObstacleSet obstacles;          // scenario obstacles (the walls are added by worldObstacles())
  std::vector<std::uint32_t> group_sizes = std::vector<std::uint32_t>(5, 10);
  Controller controller = Controller::Grf;
  Safety safety = Safety::None;
  ModelParams model;
  SamplerParams sampler;
  NoiseParams noise;
  WorldParams world;
  InitParams init;
  MetricsParams metrics;
  RunParams run;
  GradientParams gradient;
  GlobalPotentialParams global_potential;
  OrcaParams orca;
  PsoParams pso;
  MinimalParams minimal;
  RobotParams robots;       // run.mode bridge, grf-robot-emu and onboard agents
  EmulatorParams emulator;  // grf-robot-emu

  std::uint32_t robotCount() const;
  std::uint32_t groupCount() const { return static_cast<std::uint32_t>(group_sizes.size()); }
  // Group of each robot id: contiguous blocks in group order.
  std::vector<std::uint32_t> groupOfRobots() const;
  // Walls plus scenario obstacles.
  ObstacleSet worldObstacles() const;
};

// Parses YAML text; `origin` names it in errors (a file path, or "<string>").
// `overrides` are "dotted.key=value" strings applied on top (errors name "--set").
Scenario parseScenario(const std::string& yaml_text, const std::string& origin,
                       const std::vector<std::string>& overrides = {});

// Reads and parses a scenario file.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

// The scenario-file name of a controller ("grf", "gradient", "global-potential"), and all of them
// in table order (the experiment runner's methods).
const char* controllerName(Controller c);
std::vector<std::string> controllerNames();

// The scenario as YAML with every key (what a run actually used), for run outputs.
std::string scenarioToYaml(const Scenario& s);

// Every key a scenario file (or --set) may give, dotted ("model.potential.alpha"), in the
// order scenarioToYaml() writes them: the one table that reading, writing and --set share.
std::vector<std::string> scenarioKeys();

/// The scenario file's names of run.mode and run.source values ("lockstep", "realtime";
/// "sensing", "peer"), from the one table the reader and the writer use: for command lines
/// (CLI::IsMember) and reports.
const char* runModeName(RunMode m);
const char* neighbourSourceName(NeighbourSource s);
std::vector<std::string> runModeNames();
std::vector<std::string> neighbourSourceNames();
std::vector<std::string> transportNames();
/// How messages and logs spell a run mode: "lock-step", "real-time" (tests read them there).
const char* runModeLabel(RunMode m);
/// The value named `name`, or false (the value untouched) when no value has that name.
bool neighbourSourceFromName(const std::string& name, NeighbourSource& out);

}  // namespace grf
