// grf-launch: one whole distributed run on this host (architecture.md, "launcher"): one monitor,
// one world and one agent process per robot; waits until the world has seen every agent, lets
// the run go to its end, and stops everything cleanly on the way out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "grf/scenario.hpp"

namespace grf::launch {

// DiscoveryServer: a fast-discovery-server this launch starts for run.transport "discovery"
// (when ROS_DISCOVERY_SERVER is not set); Robots: grf-robot-emu, the emulated robots of a
// run.mode bridge run. Both are services: stopped once the run's other processes ended.
enum class Role { DiscoveryServer, Robots, Monitor, World, Agent };

constexpr bool isService(Role role) { return role == Role::DiscoveryServer || role == Role::Robots; }

// The name of a role's process: "discovery-server", "monitor", "world", "agent" (an agent's is
// "agent-<id>"). It names the log (OUT/logs/<name>.log), the launch.json entry and the messages.
constexpr const char* roleName(Role role) {
  switch (role) {
    case Role::DiscoveryServer: return "discovery-server";
    case Role::Robots: return "robots";
    case Role::Monitor: return "monitor";
    case Role::World: return "world";
    case Role::Agent: break;
  }
  return "agent";
}

// The default ready_regex: matches what grf-world logs once every expected agent is present.
extern const char* const kDefaultReadyRegex;

struct LaunchOptions {
  std::string scenario_path;
  std::vector<std::string> overrides;  // "key=value", in order (--seed/--steps/--mode become ones)
  std::string out_dir = "out";
  bool trajectory = false;
  bool quiet = false;
  std::string bin_dir;  // where grf-world/-agent/-monitor are; "" = next to grf-launch
  std::string run_id;   // "" = a fresh one
  bool start_world = true, start_monitor = true, start_agents = true;  // --only
  std::optional<std::pair<std::uint32_t, std::uint32_t>> agent_range;  // --agents FIRST-LAST
  std::string source;  // run.source for every process; "" = the scenario's
  // run.mode bridge: "emulated" (the default) starts grf-robot-emu for the robots, "external"
  // expects real robots (or another emulator) on their ROS 2 topics.
  std::string robots;
  std::string profiles_dir;          // GRF_FASTDDS_PROFILES for the children; "" = inherited
  std::string security_dir;          // GRF_SECURITY_DIR for the children (run.transport secure); "" = inherited
  double discovery_timeout_s = 120;  // the world gives up waiting for agents after this
  double end_grace_s = 10;           // after the world's end, for the others to end by themselves
  double int_grace_s = 3;            // after SIGINT, before SIGTERM
  double term_grace_s = 2;           // after SIGTERM, before SIGKILL
  double timeout_s = 0;              // the whole run; 0 = none
  std::string ready_regex = kDefaultReadyRegex;  // a line of the world's log: all agents are there
  std::string shm_dir = "/dev/shm";
  std::string http;               // the monitor's live view, "[ADDR:]PORT" ("" = none)
  bool http_control = false;      // ... with operator actions
  unsigned http_max_viewers = 0;  // ... its bound on open streams (0 = the monitor's default)
};

// The scenario overrides every process of the run gets (and the launcher reads the scenario
// with): `options.overrides`, then "run.source=<source>" when options.source is set. One option
// means one thing for every process: --source reaches the world and the monitor as well as the
// agents (a world that sends sensing to agents that wait for peers never starts).
std::vector<std::string> runOverrides(const LaunchOptions& options);

// --only: the parts of a run to start here ("world", "monitor", "agents"), and setting
// start_world, start_monitor and start_agents of `o` to the ones in `only` (names from onlyNames()).
std::vector<std::string> onlyNames();
void selectOnly(LaunchOptions& o, const std::vector<std::string>& only);

struct Binaries {
  std::string world, agent, monitor;
  std::string discovery_server;  // only for run.transport "discovery" without ROS_DISCOVERY_SERVER
  std::string emulator = {};     // grf-robot-emu, only when the launch emulates the robots
};

// The UDP port of the Discovery Server a launch starts for `domain`: 11811 (the profile's
// default) + domain, so runs on different domains do not collide.
constexpr unsigned discoveryServerPort(std::uint32_t domain) { return 11811 + domain; }

// Finds grf-world, grf-agent and grf-monitor: in `bin_dir` (or its world/, agent/, monitor/
// subfolders, a build tree) when given; else next to `self_exe`, in the build tree it lies in
// (BUILD/launcher/grf-launch), then on PATH. Throws std::runtime_error naming what is
// missing and where it looked. Only the binaries of `roles` are required; fast-discovery-server
// (on PATH) only when `discovery_server`.
Binaries findBinaries(const std::string& bin_dir, const std::string& self_exe, const LaunchOptions& roles,
                      bool discovery_server = false, bool emulator = false);

// Whether the launch starts grf-robot-emu: run.mode bridge, unless --robots external.
bool emulatesRobots(const LaunchOptions& options, const Scenario& scenario);

// True when the launch starts its own Discovery Server: run.transport "discovery", the world is
// started here, and ROS_DISCOVERY_SERVER is unset or empty in `base_env`.
bool needsDiscoveryServer(const LaunchOptions& options, const Scenario& scenario,
                          const std::vector<std::string>& base_env);

// "<scenario name>-<UTC yyyymmddThhmmss>-<pid>".
std::string freshRunId(const Scenario& scenario);

// The processes of the run in start order ([discovery server,] monitor, world, agents), each with
// its arguments, environment (`base_env` plus GRF_RUN_ID, plus ROS_DISCOVERY_SERVER when a server
// is started here) and log file (OUT/logs/<name>.log).
struct PlannedChild {
  Role role;
  std::uint32_t robot_id = 0;  // agents only
  ChildSpec spec;
};
// run.transport secure: the reason the credentials cannot serve this launch (no --security and
// no GRF_SECURITY_DIR, or an identity folder missing for a process to start), or "" when they
// can; --security with another transport is an error too.
std::string checkCredentials(const LaunchOptions& options, const Scenario& scenario,
                             const std::vector<std::string>& base_env);

std::vector<PlannedChild> buildPlan(const LaunchOptions& options, const Scenario& scenario, const Binaries& bins,
                                    const std::string& run_id, const std::vector<std::string>& base_env);

// Runs the whole launch; returns the process exit code: 0 when every child ended well, 1 when one
// failed (or discovery or the run timed out), 2 for a bad scenario or setup, 128 + signal when
// the launcher was stopped by SIGINT (130), SIGTERM (143) or SIGHUP (129).
int runLaunch(const LaunchOptions& options, const std::string& self_exe);

}  // namespace grf::launch
