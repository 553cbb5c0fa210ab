// fuzz_launch_args: grf-launch's command line up to the processes it would start, without
// starting any: the count and range options (grf/cli_counts.hpp: --seed, --steps, --agents N or
// FIRST-LAST, --http-max-viewers), --only, --set, --source, --robots, --run-id, the durations, --http
// ([ADDR:]PORT, view/core's parseHttpEndpoint), then what runLaunch checks before it spawns
// (the scenario with the overrides, the --agents range against the robots, --robots against the
// mode, the Discovery Server) and the plan of the run (grf::launch::buildPlan).
//
// grf-launch builds its CLI11 app inside run() in grf_launch_main.cpp, which cannot be called
// without starting the run: the options below repeat its table (same names, same checks, the
// project's own validators), so keep them in step with it.
//
// Input: one argument per line (argv[0] excluded; at most 40); optionally, after a line
// "#%scenario", the scenario YAML the positional argument stands for (default: 2 groups of 3).
// Each argument is also given on its own to parseCount, parseCountRange and parseHttpEndpoint.
// Expected: CLI::ParseError (incl. --help), grf::cli::CountError, ScenarioError, the launcher's
// own refusals (a range past the robots, --robots without bridge). A finding: any other
// exception, a crash, UB, a hang, or a broken invariant:
//   - parseCount / parseCountRange accept exactly the plain decimal counts (FIRST <= LAST), with
//     the value the digits say; parseHttpEndpoint gives an address and a port <= 65535;
//   - an --agents value that parse() let through parses with parseCountRange;
//   - the plan starts what --only and --agents say: [discovery server,] [robots,] monitor, world,
//     the agents of the range in order, each agent with its --id; every child gets every --set
//     in order, GRF_RUN_ID once and its log in OUT/logs/<name>.log.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzz_support.hpp"
#include "grf/cli_counts.hpp"
#include "grf/scenario.hpp"
#include "grf/view/http_endpoint.hpp"
#include "launcher.hpp"

namespace {

const char* const kDefaultScenario = "name: fuzz-launch\nsteps: 10\ngroups:\n  count: 2\n  size: 3\n";
constexpr std::size_t kMaxArgs = 40;
constexpr std::uint32_t kMaxPlannedRobots = 512;  // a bigger plan is only slower

// ---- the parsers on their own ------------------------------------------------------------------

void checkCount(const std::string& text) {
  const grf::cli::CountParse c = grf::cli::parseCount(text);
  const bool decimal = grf::cli::isDecimal(text);
  if (c.problem.empty() != decimal) {
    // Only too large a value may be refused among the decimal ones.
    if (c.problem.empty() || c.problem.find("at most") == std::string::npos) {
      grf::fuzz::finding("parseCount('%s'): '%s', isDecimal %d", text.c_str(), c.problem.c_str(), decimal);
    }
    return;
  }
  if (!c.problem.empty()) return;
  std::string digits = text.substr(std::min(text.find_first_not_of('0'), text.size()));
  if (digits.empty()) digits = "0";
  if (std::to_string(c.value) != digits) {
    grf::fuzz::finding("parseCount('%s') = %llu", text.c_str(), static_cast<unsigned long long>(c.value));
  }
  const grf::cli::CountParse bounded = grf::cli::parseCount(text, 1, 1000);
  if (bounded.problem.empty() != (c.value >= 1 && c.value <= 1000)) {
    grf::fuzz::finding("parseCount('%s', 1, 1000): '%s'", text.c_str(), bounded.problem.c_str());
  }
}

void checkRange(const std::string& text) {
  const grf::cli::CountRangeParse r = grf::cli::parseCountRange(text, UINT32_MAX);
  if (!r.problem.empty()) return;
  const auto [first, last] = r.value;
  if (first > last || last > UINT32_MAX) {
    grf::fuzz::finding("parseCountRange('%s') = %llu-%llu", text.c_str(), static_cast<unsigned long long>(first),
                       static_cast<unsigned long long>(last));
  }
  const std::size_t dash = text.find('-');
  const std::string a = text.substr(0, dash), b = dash == std::string::npos ? a : text.substr(dash + 1);
  if (!grf::cli::isDecimal(a) || !grf::cli::isDecimal(b) || grf::cli::parseCount(a).value != first ||
      grf::cli::parseCount(b).value != last) {
    grf::fuzz::finding("parseCountRange('%s') accepted what is not N or FIRST-LAST", text.c_str());
  }
}

void checkEndpoint(const std::string& text) {
  grf::view::HttpEndpoint e;
  try {
    e = grf::view::parseHttpEndpoint(text);
  } catch (const std::invalid_argument& err) {
    if (std::string_view(err.what()).substr(0, 7) != "--http ") {
      grf::fuzz::finding("parseHttpEndpoint('%s'): the error does not name the option: %s", text.c_str(), err.what());
    }
    return;
  }
  if (e.address.empty()) grf::fuzz::finding("parseHttpEndpoint('%s'): an empty address", text.c_str());
  (void)e.url(e.port);
}

// ---- grf-launch's command line -----------------------------------------------------------------

struct Parsed {
  grf::launch::LaunchOptions o;
  std::string agents;
};

// grf_launch_main.cpp's options and post-processing. nullopt: refused (as parse() would).
std::optional<Parsed> parseLaunch(const std::vector<std::string>& args) {
  CLI::App app{"grf-launch (fuzz)"};
  app.set_version_flag("--version", "grf-launch fuzz");
  Parsed p;
  grf::launch::LaunchOptions& o = p.o;
  std::uint64_t seed = 0, steps = 0;
  std::string mode, log_level;
  std::vector<std::string> only;
  // Not CLI::ExistingFile: the scenario is the input's (it is read from no file here).
  app.add_option("scenario", o.scenario_path, "Scenario YAML file")->required();
  auto* seed_opt = grf::cli::addCount(app, "--seed", seed, "Run seed");
  auto* steps_opt = grf::cli::addCount(app, "--steps", steps, "Number of steps");
  app.add_option("--out", o.out_dir, "Output directory");
  app.add_flag("--trajectory", o.trajectory, "Also write trajectory.csv");
  app.add_option("--set", o.overrides, "Override one scenario key");
  auto* mode_opt = app.add_option("--mode", mode, "Run mode")->check(CLI::IsMember(grf::runModeNames()));
  app.add_option("--bin-dir", o.bin_dir, "Where the programs are");
  app.add_flag("-q,--quiet", o.quiet, "Only errors");
  app.add_option("--log-level", log_level, "Log level");
  app.add_option("--run-id", o.run_id, "Run id");
  app.add_option("--only", only, "Start only these")->delimiter(',')->check(CLI::IsMember(grf::launch::onlyNames()));
  app.add_option("--robots", o.robots, "emulated or external")->check(CLI::IsMember({"emulated", "external"}));
  grf::cli::addCountRange(app, "--agents", p.agents, "N or FIRST-LAST", UINT32_MAX);
  // Not CLI::ExistingDirectory, for the same reason.
  app.add_option("--profiles", o.profiles_dir, "Fast DDS XML profiles");
  app.add_option("--source", o.source, "run.source")->check(CLI::IsMember(grf::neighbourSourceNames()));
  app.add_option("--discovery-timeout", o.discovery_timeout_s, "s")->check(CLI::Range(1.0, 86400.0));
  app.add_option("--timeout", o.timeout_s, "s")->check(CLI::Range(0.0, 1e7));
  app.add_option("--end-grace", o.end_grace_s, "s")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--stop-grace", o.int_grace_s, "s")->check(CLI::Range(0.1, 600.0));
  app.add_option("--http", o.http, "[ADDRESS:]PORT")->check([](const std::string& v) {
    try {
      grf::view::parseHttpEndpoint(v);
      return std::string();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  });
  app.add_option("--http-max-viewers", o.http_max_viewers, "Live streams")->check(CLI::Range(1u, 256u));
  app.add_flag("--http-control", o.http_control, "Operator actions");
  app.add_option("--ready-regex", o.ready_regex, "POSIX extended regex");

  std::vector<const char*> argv{"grf-launch"};
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const grf::cli::CountError& e) {
    grf::fuzz::note("count error: %s", e.what());
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    grf::fuzz::note("parse error: %s", e.what());
    return std::nullopt;
  }

  // grf-launch checks the scenario with CLI::ExistingFile: never an empty path (fs::absolute()
  // in buildPlan throws on one).
  if (o.scenario_path.empty()) return std::nullopt;
  if (*seed_opt) o.overrides.push_back("seed=" + std::to_string(seed));
  if (*steps_opt) o.overrides.push_back("steps=" + std::to_string(steps));
  if (*mode_opt) o.overrides.push_back("run.mode=" + mode);
  o.term_grace_s = std::min(o.int_grace_s, 2.0);
  if (!only.empty()) grf::launch::selectOnly(o, only);
  if (!p.agents.empty()) {
    const grf::cli::CountRangeParse r = grf::cli::parseCountRange(p.agents, UINT32_MAX);
    if (!r.problem.empty())
      grf::fuzz::finding("--agents '%s' passed parse() but: %s", p.agents.c_str(), r.problem.c_str());
    o.agent_range = std::pair{static_cast<std::uint32_t>(r.value.first), static_cast<std::uint32_t>(r.value.second)};
  }
  return p;
}

// Every --set of the run, in order, as "--set" "KEY=VALUE" pairs somewhere in `args`.
bool hasSetsInOrder(const std::vector<std::string>& args, const std::vector<std::string>& sets) {
  std::size_t at = 0;
  for (const auto& kv : sets) {
    bool found = false;
    for (; at + 1 < args.size(); ++at) {
      if (args[at] == "--set" && args[at + 1] == kv) {
        at += 2;
        found = true;
        break;
      }
    }
    if (!found) return false;
  }
  return true;
}

void checkPlan(const grf::launch::LaunchOptions& o, const grf::Scenario& sc, const grf::launch::Binaries& bins,
               const std::string& run_id, const std::vector<grf::launch::PlannedChild>& plan) {
  using grf::launch::Role;
  std::size_t k = 0;
  const auto expect = [&](Role role, bool present) {
    if (!present) return;
    if (k >= plan.size() || plan[k].role != role) {
      grf::fuzz::finding("plan: child %zu is not the %s", k, grf::launch::roleName(role));
    }
    ++k;
  };
  expect(Role::DiscoveryServer, !bins.discovery_server.empty());
  expect(Role::Robots, !bins.emulator.empty());
  expect(Role::Monitor, o.start_monitor);
  expect(Role::World, o.start_world);
  if (o.start_agents) {
    std::uint32_t first = 0, last = sc.robotCount() - 1;
    if (o.agent_range) std::tie(first, last) = *o.agent_range;
    for (std::uint64_t id = first; id <= last; ++id, ++k) {
      if (k >= plan.size() || plan[k].role != Role::Agent || plan[k].robot_id != id) {
        grf::fuzz::finding("plan: child %zu is not agent %llu", k, static_cast<unsigned long long>(id));
      }
      const auto& args = plan[k].spec.args;
      const auto at = std::find(args.begin(), args.end(), "--id");
      if (at == args.end() || at + 1 == args.end() || *(at + 1) != std::to_string(id)) {
        grf::fuzz::finding("plan: agent %llu has no --id %llu", static_cast<unsigned long long>(id),
                           static_cast<unsigned long long>(id));
      }
    }
  }
  if (k != plan.size()) grf::fuzz::finding("plan: %zu children, %zu expected", plan.size(), k);
  const std::vector<std::string> sets = grf::launch::runOverrides(o);
  for (const auto& c : plan) {
    if (c.role != Role::DiscoveryServer && !hasSetsInOrder(c.spec.args, sets)) {
      grf::fuzz::finding("plan: %s does not get every --set in order", c.spec.name.c_str());
    }
    if (std::count(c.spec.env.begin(), c.spec.env.end(), "GRF_RUN_ID=" + run_id) != 1) {
      grf::fuzz::finding("plan: %s has not GRF_RUN_ID=%s once", c.spec.name.c_str(), run_id.c_str());
    }
    const std::filesystem::path log = c.spec.log_path;
    if (log.filename() != c.spec.name + ".log" || log.parent_path().filename() != "logs") {
      grf::fuzz::finding("plan: %s logs to %s", c.spec.name.c_str(), c.spec.log_path.c_str());
    }
  }
}

// runLaunch's checks before it starts anything, then the plan.
void launchWithoutProcesses(const grf::launch::LaunchOptions& o, const std::string& scenario_text) {
  grf::Scenario sc;
  try {
    sc = grf::parseScenario(scenario_text, o.scenario_path, grf::launch::runOverrides(o));
  } catch (const grf::ScenarioError& e) {
    grf::fuzz::note("scenario error: %s", e.what());
    return;
  }
  if (o.agent_range) {
    const auto [first, last] = *o.agent_range;
    if (first > last || last >= sc.robotCount()) return;  // "--agents F-L: the scenario has robots 0-N"
  }
  // The regex is compiled as runLaunch does; a long or counted one only costs time (std::regex
  // compiles {n} repetitions by copying), which is the user's own command line.
  if (o.ready_regex.size() <= 64 && o.ready_regex.find('{') == std::string::npos) {
    try {
      std::regex(o.ready_regex, std::regex::extended);
    } catch (const std::regex_error&) {
      return;
    }
  }
  if (!o.robots.empty() && sc.run.mode != grf::RunMode::Bridge) return;  // "--robots ...: only a bridge run"
  if (sc.robotCount() > kMaxPlannedRobots && !o.agent_range) return;
  if (o.agent_range && o.agent_range->second - o.agent_range->first >= kMaxPlannedRobots) return;

  const std::vector<std::string> base_env{"PATH=/usr/bin:/bin", "GRF_RUN_ID=stale", "HOME=/nonexistent"};
  grf::launch::Binaries bins;
  if (o.start_world) bins.world = "/fuzz/bin/grf-world";
  if (o.start_agents) bins.agent = "/fuzz/bin/grf-agent";
  if (o.start_monitor) bins.monitor = "/fuzz/bin/grf-monitor";
  if (grf::launch::needsDiscoveryServer(o, sc, base_env)) bins.discovery_server = "/fuzz/bin/fast-discovery-server";
  if (grf::launch::emulatesRobots(o, sc)) bins.emulator = "/fuzz/bin/grf-robot-emu";
  const std::string run_id = o.run_id.empty() ? sc.name + "-fuzz" : o.run_id;
  const auto plan = grf::launch::buildPlan(o, sc, bins, run_id, base_env);
  checkPlan(o, sc, bins, run_id, plan);
  grf::fuzz::note("planned: %zu children", plan.size());
}

}  // namespace

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer's entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool has_scenario = false;
  auto [arg_text, scenario] = grf::fuzz::splitAtLine(grf::fuzz::asText(data, size), "#%scenario", &has_scenario);
  if (!has_scenario) scenario = kDefaultScenario;
  std::vector<std::string> args;
  std::string_view rest = arg_text;
  while (!rest.empty() && args.size() < kMaxArgs) {
    const std::size_t nl = rest.find('\n');
    args.emplace_back(rest.substr(0, nl));
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
  }
  for (const auto& a : args) {
    checkCount(a);
    checkRange(a);
    checkEndpoint(a);
  }
  if (const auto parsed = parseLaunch(args)) launchWithoutProcesses(parsed->o, scenario);
  return 0;
}
