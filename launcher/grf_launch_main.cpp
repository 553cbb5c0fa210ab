// grf-launch: a whole distributed run on this host (one monitor, one world, one agent process per
// robot). Command line parsed here; the launch itself is grf::launch::runLaunch.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <climits>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "grf/app/app.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"
#include "grf/scenario.hpp"
#include "grf/view/http_endpoint.hpp"
#include "launcher.hpp"

namespace {

std::string selfExe(const char* argv0) {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n > 0) return std::string(buf, static_cast<std::size_t>(n));
  return argv0;
}

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-launch";
  CLI::App app{
      "grf-launch: run a GRF swarm scenario as a distributed system on this host: one grf-monitor, one\n"
      "grf-world and one grf-agent process per robot, talking over Fast DDS. Outputs (metrics.csv,\n"
      "summary.json, trajectory.csv) go to --out, each process's output to OUT/logs/<name>.log. The\n"
      "run's summary line goes to stdout, the launcher's messages and status line to stderr."};
  app.footer(
      "Exit code: 0 all went well, 1 a process failed, 2 bad arguments or scenario, 128 + the signal when\n"
      "stopped by one (130 SIGINT, 143 SIGTERM, 129 SIGHUP), as every grf program. Children the launcher\n"
      "stopped may exit that way too: it is their clean stop.");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  grf::launch::LaunchOptions o;
  std::uint64_t seed = 0, steps = 0;
  std::string mode, agents, log_level;
  std::vector<std::string> only;
  app.add_option("scenario", o.scenario_path, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  auto* seed_opt = grf::cli::addCount(app, "--seed", seed, "Run seed (overrides the scenario's)");
  auto* steps_opt = grf::cli::addCount(app, "--steps", steps, "Number of steps (overrides the scenario's)");
  app.add_option("--out", o.out_dir, "Output directory (default: out)");
  app.add_flag("--trajectory", o.trajectory, "Also write trajectory.csv");
  app.add_option("--set", o.overrides, "Override one scenario key, for every process: --set model.sensing_range=0.3");
  auto* mode_opt = app.add_option("--mode", mode, "Run mode (overrides the scenario's run.mode)")
                       ->check(CLI::IsMember(grf::runModeNames()));
  app.add_option("--bin-dir", o.bin_dir,
                 "Where grf-world, grf-agent and grf-monitor are (or a build tree); default: next to grf-launch, "
                 "its build tree, then PATH");
  app.add_flag("-q,--quiet", o.quiet, "Only errors (no progress line, no messages; --log-level overrides it)");
  grf::app::addLogLevelOption(app, log_level)
      ->description(std::string("The launcher's messages: ") + grf::app::kLogLevelNames +
                    " (default error with --quiet, else $GRF_LOG_LEVEL, else info; the processes follow "
                    "$GRF_LOG_LEVEL)");

  auto* adv = "Distribution and timing";
  app.add_option("--run-id", o.run_id, "Run id (default: <scenario>-<UTC time>-<pid>)")->group(adv);
  app.add_option("--only", only,
                 "Start only these: world, monitor, agents (comma-separated; for runs split over hosts)")
      ->delimiter(',')
      ->check(CLI::IsMember(grf::launch::onlyNames()))
      ->group(adv);
  app.add_option("--robots", o.robots,
                 "run.mode bridge: emulated (start grf-robot-emu, the default) or external (real robots, or robots "
                 "started elsewhere, on their ROS 2 topics)")
      ->check(CLI::IsMember({"emulated", "external"}))
      ->group(adv);
  grf::cli::addCountRange(app, "--agents", agents, "Start only the agents of these robot ids: N or FIRST-LAST",
                          UINT32_MAX)
      ->group(adv);
  app.add_option(
         "--profiles", o.profiles_dir,
         "Folder of the Fast DDS XML profiles, for every child (GRF_FASTDDS_PROFILES; default: inherited, "
         "else each program's own: an installed tree's share/grf-swarm/fastdds or the source tree's deploy/fastdds)")
      ->check(CLI::ExistingDirectory)
      ->group(adv);
  app.add_option("--security", o.security_dir,
                 "run.transport secure: the swarm's credentials, made by grf-security (GRF_SECURITY_DIR for every "
                 "child; each process uses its identity's folder in it)")
      ->check(CLI::ExistingDirectory)
      ->group(adv);
  app.add_option("--source", o.source,
                 "Where agents take their neighbours from, for every process: --set run.source=... (default: the "
                 "scenario's)")
      ->check(CLI::IsMember(grf::neighbourSourceNames()))
      ->group(adv);
  app.add_option("--discovery-timeout", o.discovery_timeout_s, "Seconds the world waits for every agent (default 120)")
      ->check(CLI::Range(1.0, 86400.0))
      ->group(adv);
  app.add_option("--timeout", o.timeout_s, "Stop and fail if the run lasts longer (seconds, 0 = no limit)")
      ->check(CLI::Range(0.0, 1e7))
      ->group(adv);
  app.add_option("--end-grace", o.end_grace_s,
                 "Seconds the others get to end by themselves after the world (default 10)")
      ->check(CLI::Range(0.0, 3600.0))
      ->group(adv);
  app.add_option("--stop-grace", o.int_grace_s,
                 "Seconds from SIGINT to SIGTERM when stopping the children (default 3; SIGKILL at most 2 s later)")
      ->check(CLI::Range(0.1, 600.0))
      ->group(adv);
  app.add_option("--http", o.http,
                 "The monitor serves the live view at [ADDRESS:]PORT (default address 127.0.0.1), e.g. --http 8080")
      ->check([](const std::string& v) {
        try {
          grf::view::parseHttpEndpoint(v);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      });
  app.add_option("--http-max-viewers", o.http_max_viewers, "Live streams the view serves at once (default 8)")
      ->check(CLI::Range(1u, 256u));
  app.add_flag("--http-control", o.http_control,
               "Operator actions from the live view (pause, resume, halt or release a robot, end the run)");
  app.add_option("--ready-regex", o.ready_regex,
                 "POSIX extended regex of the world's log line saying all agents are present")
      ->group(adv);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  // Logging only: the launcher takes its signals through a signalfd (launcher.cpp); until then
  // a Ctrl-C ends it at once. $GRF_LOG_LEVEL is checked even with --quiet: the children get it.
  if (const auto rc = grf::app::startLogging(kProgram, log_level)) return *rc;
  if (o.quiet && log_level.empty()) spdlog::set_level(spdlog::level::err);

  // Same order as grf-sim: --set first, then --seed/--steps (and --mode) on top.
  if (*seed_opt) o.overrides.push_back("seed=" + std::to_string(seed));
  if (*steps_opt) o.overrides.push_back("steps=" + std::to_string(steps));
  if (*mode_opt) o.overrides.push_back("run.mode=" + mode);
  o.term_grace_s = std::min(o.int_grace_s, 2.0);
  if (!only.empty()) grf::launch::selectOnly(o, only);
  if (!agents.empty()) {  // checked by parse()
    const auto [first, last] = grf::cli::parseCountRange(agents, UINT32_MAX).value;
    o.agent_range = std::pair{static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(last)};
  }
  return grf::launch::runLaunch(o, selfExe(argv[0]));
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
