// grf-agent: one robot's controller process (architecture.md). Command line parsed here; the
// agent itself is grf::agent::runAgent (agent_node.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "agent_node.hpp"
#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"
#include "grf/scenario.hpp"

namespace {

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-agent";
  CLI::App app{"grf-agent: the GRF controller of one robot over DDS"};
  app.footer(
      "On the robot (--onboard): no world; the agent takes its own pose from the robot's ROS 2 topic "
      "(robots.namespace,\n"
      "robots.pose_topic), its neighbours from its peers, sends its command as a Twist on robots.cmd_topic, and ticks\n"
      "at run.rate_hz on the wall clock (step = floor(unix time x rate): keep the robots' clocks in sync).\n"
      "Exit code: 0 the run ended, 2 bad arguments, scenario or setup (or a world that takes neighbours from\n"
      "elsewhere), 3 the world was lost (--world-wait-s), 130 or 143 stopped by SIGINT or SIGTERM.");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  grf::agent::AgentOptions o;
  std::string source, log_level;
  grf::cli::addCount(app, "--id", o.id, "Robot id (0 .. robots-1)")->required();
  app.add_option("--scenario", o.scenario_file,
                 "Scenario YAML file (default: the one the world publishes on grf/world; required with --onboard)")
      ->check(CLI::ExistingFile);
  app.add_flag("--onboard", o.onboard,
               "On the robot's companion computer, with no world: own pose from the robot's ROS 2 pose topic, "
               "neighbours from the peers (peer mode), command as a Twist to the robot's driver; runs until stopped");
  app.add_option("--source", source, "Where neighbours come from (default: the scenario's run.source)")
      ->check(CLI::IsMember(grf::neighbourSourceNames()));
  app.add_option("--set", o.overrides, "Override one scenario key: --set run.domain=7");
  app.add_option("--status-lease-s", o.status_lease_s, "Liveliness lease offered on grf/status")
      ->check(CLI::PositiveNumber);
  app.add_option("--status-period-s", o.status_period_s, "AgentStatus period")->check(CLI::PositiveNumber);
  app.add_flag("--state-reliable", o.state_reliable, "Peer mode: publish grf/state reliably (default best-effort)");
  app.add_option("--box-margin", o.box_margin, "Peer mode: filter box half side is lambda + this (m)")
      ->check(CLI::PositiveNumber);
  app.add_option("--world-wait-s", o.world_wait_s,
                 "How long a lost world (killed, cut off) may take to come back before this agent exits 3")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--peer-wait-s", o.peer_wait_s, "Peer mode: longest wait for the step's peer states")
      ->check(CLI::NonNegativeNumber);
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  const std::string logger = std::string(kProgram) + " " + std::to_string(o.id);  // one log line per robot
  if (const auto rc = grf::app::start(kProgram, log_level, logger)) return *rc;
  grf::NeighbourSource chosen{};
  if (grf::neighbourSourceFromName(source, chosen)) o.source = chosen;
  try {
    return grf::app::exitCode(o.onboard ? grf::agent::runOnboard(o) : grf::agent::runAgent(o));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
