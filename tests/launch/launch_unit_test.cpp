// The pieces of grf-launch that need no DDS: starting children, judging their end, following
// files, the run's plan, and the shared-memory cleanup (on a scratch directory).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "grf/cli_counts.hpp"
#include "launcher.hpp"
#include "line_tail.hpp"
#include "shm_cleanup.hpp"

namespace fs = std::filesystem;
using namespace grf::launch;

namespace {

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "grf-launch-test-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void touch(const fs::path& p) { std::ofstream(p) << ""; }

int waitFor(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

ChildSpec shell(const std::string& script, const fs::path& log) {
  ChildSpec s;
  s.name = "sh";
  s.exe = "/bin/sh";
  s.args = {"-c", script};
  s.env = {"PATH=/usr/bin:/bin", "FOO=bar"};
  s.log_path = log.string();
  return s;
}

}  // namespace

TEST(ExitIsClean, OnlyZeroOrAnswersToSentSignals) {
  EXPECT_TRUE(exitIsClean(W_EXITCODE(0, 0), 0));
  EXPECT_FALSE(exitIsClean(W_EXITCODE(1, 0), 0));
  EXPECT_FALSE(exitIsClean(W_EXITCODE(130, 0), 0));  // 130 without a SIGINT from us: a failure
  EXPECT_TRUE(exitIsClean(W_EXITCODE(130, 0), signalBit(SIGINT)));
  EXPECT_TRUE(exitIsClean(W_EXITCODE(143, 0), signalBit(SIGINT) | signalBit(SIGTERM)));
  EXPECT_FALSE(exitIsClean(W_EXITCODE(143, 0), signalBit(SIGINT)));
  EXPECT_FALSE(exitIsClean(W_EXITCODE(2, 0), signalBit(SIGINT)));
  EXPECT_FALSE(exitIsClean(W_EXITCODE(0, SIGKILL), 0));  // kill -9 by someone else
  EXPECT_TRUE(exitIsClean(W_EXITCODE(0, SIGKILL), signalBit(SIGKILL)));
  EXPECT_FALSE(exitIsClean(W_EXITCODE(0, SIGSEGV), signalBit(SIGINT) | signalBit(SIGTERM)));
  EXPECT_EQ(describeExit(W_EXITCODE(3, 0)), "exit 3");
  EXPECT_EQ(describeExit(W_EXITCODE(0, SIGKILL)), "killed by SIGKILL");
}

TEST(SpawnChild, LogEnvironmentStatusAndGroup) {
  TempDir dir;
  const fs::path log = dir.path() / "a.log";
  const pid_t a = spawnChild(shell("echo out; echo err >&2; echo \"$FOO\"; read x || echo eof; exit 3", log), 0);
  const pid_t b = spawnChild(shell("exit 0", dir.path() / "b.log"), a);
  EXPECT_EQ(getpgid(b) == a || getpgid(b) < 0, true);  // b may already be gone
  EXPECT_EQ(getpgid(a) == a || getpgid(a) < 0, true);
  const int sa = waitFor(a), sb = waitFor(b);
  ASSERT_TRUE(WIFEXITED(sa));
  EXPECT_EQ(WEXITSTATUS(sa), 3);
  EXPECT_TRUE(exitIsClean(sb, 0));
  EXPECT_EQ(readAll(log), "out\nerr\nbar\neof\n");  // stdin is /dev/null
}

TEST(SpawnChild, ExecFailureIsReported) {
  TempDir dir;
  ChildSpec s = shell("", dir.path() / "x.log");
  s.exe = (dir.path() / "no-such-program").string();
  try {
    spawnChild(s, 0);
    FAIL() << "no exception";
  } catch (const std::system_error& e) {
    EXPECT_EQ(e.code().value(), ENOENT);
    EXPECT_NE(std::string(e.what()).find("no-such-program"), std::string::npos);
  }
}

TEST(SpawnChild, IgnoredSigintIsResetForTheChild) {
  // A shell starting the launcher with & makes it ignore SIGINT; its children must not inherit that.
  TempDir dir;
  auto* old = signal(SIGINT, SIG_IGN);
  const pid_t pid = spawnChild(shell("exec sleep 30", dir.path() / "s.log"), 0);
  signal(SIGINT, old);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  const int status = waitFor(pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGINT);
}

TEST(SpawnChild, DiesWithTheLauncher) {
  // A middle process plays the launcher: it starts a child and is SIGKILLed. This test process is a
  // subreaper, so the orphan comes back to it and its end can be read: SIGTERM from PDEATHSIG.
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  TempDir dir;
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t middle = fork();
  ASSERT_GE(middle, 0);
  if (middle == 0) {
    close(fds[0]);
    pid_t child = -1;
    try {
      child = spawnChild(shell("exec sleep 30", dir.path() / "c.log"), 0);
    } catch (...) {
      _exit(1);
    }
    if (write(fds[1], &child, sizeof child) != static_cast<ssize_t>(sizeof child)) _exit(1);
    pause();
    _exit(0);
  }
  close(fds[1]);
  pid_t child = -1;
  ASSERT_EQ(read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  close(fds[0]);
  kill(middle, SIGKILL);
  waitFor(middle);
  // The orphan is reparented to us; wait for it with a deadline.
  int status = 0;
  pid_t got = 0;
  for (int i = 0; i < 100 && got == 0; ++i) {
    got = waitpid(child, &status, WNOHANG);
    if (got == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (got == 0) {
    kill(child, SIGKILL);
    waitFor(child);
  }
  prctl(PR_SET_CHILD_SUBREAPER, 0);
  ASSERT_EQ(got, child) << "the child outlived its launcher";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
}

TEST(LineTail, CompleteLinesOnlyAndRewrites) {
  TempDir dir;
  const fs::path f = dir.path() / "log";
  LineTail tail(f.string());
  std::vector<std::string> lines;
  auto collect = [&](std::string_view l) { lines.emplace_back(l); };
  EXPECT_FALSE(tail.poll(collect));  // no file yet
  std::ofstream(f) << "one\ntw";
  tail.poll(collect);
  EXPECT_EQ(lines, std::vector<std::string>{"one"});
  std::ofstream(f, std::ios::app) << "o\nthree\n";
  tail.poll(collect);
  EXPECT_EQ(lines, (std::vector<std::string>{"one", "two", "three"}));
  std::ofstream(f) << "new\n";  // truncated and rewritten: read from the start again
  tail.poll(collect);
  EXPECT_EQ(lines.back(), "new");
}

TEST(ShmCleaner, RemovesOnlyTheRunsUnusedFiles) {
  TempDir dir;
  const auto p = [&](const std::string& n) { return dir.path() / n; };
  touch(p("fastrtps_00000000000000aa"));  // before the run: never touched
  touch(p("fastrtps_00000000000000aa_el"));
  touch(p("unrelated"));
  ShmCleaner cleaner(dir.path().string());
  cleaner.snapshot();

  // A killed process's segment, a live one's segment (its lock held), a port of the run's
  // domain 5 (7400 + 250 * 5 = 8650) and a port of domain 6 (another run).
  for (const char* n : {"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_fedcba9876543210",
                        "fastrtps_fedcba9876543210_el", "fastrtps_port8650", "fastrtps_port8650_sl",
                        "sem.fastrtps_port8650_mutex", "fastrtps_port8661", "fastrtps_port8661_el",
                        "sem.fastrtps_port8661_mutex", "fastrtps_port8900", "fastrtps_port8900_el", "fastrtps_other"})
    touch(p(n));
  const int held = open(p("fastrtps_fedcba9876543210_el").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(flock(held, LOCK_EX | LOCK_NB), 0);

  EXPECT_EQ(cleaner.newFiles().size(), 12u);  // "fastrtps_other" is no Fast DDS name
  const auto removed = cleaner.cleanNew({5});
  EXPECT_EQ(removed,
            (std::vector<std::string>{"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_port8650",
                                      "fastrtps_port8650_sl", "fastrtps_port8661", "fastrtps_port8661_el",
                                      "sem.fastrtps_port8650_mutex", "sem.fastrtps_port8661_mutex"}));
  for (const char* kept :
       {"fastrtps_00000000000000aa", "fastrtps_00000000000000aa_el", "unrelated", "fastrtps_fedcba9876543210",
        "fastrtps_fedcba9876543210_el", "fastrtps_port8900", "fastrtps_port8900_el", "fastrtps_other"})
    EXPECT_TRUE(fs::exists(p(kept))) << kept;
  close(held);
  // Once its owner is gone the segment goes too; any domain when none is named.
  const auto more = cleaner.cleanNew({});
  EXPECT_EQ(more, (std::vector<std::string>{"fastrtps_fedcba9876543210", "fastrtps_fedcba9876543210_el",
                                            "fastrtps_port8900", "fastrtps_port8900_el"}));
}

namespace {

grf::Scenario smallScenario(const std::string& transport = "shm") {
  return grf::parseScenario(
      "name: t\nsteps: 10\ngroups:\n  count: 2\n  size: 3\nrun:\n  transport: " + transport + "\n  domain: 7\n",
      "<test>");
}

std::vector<std::string> argsOf(const std::vector<PlannedChild>& plan, const std::string& name) {
  for (const auto& c : plan)
    if (c.spec.name == name) return c.spec.args;
  return {};
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

TEST(BuildPlan, OneMonitorOneWorldOneAgentPerRobot) {
  LaunchOptions o;
  o.scenario_path = "/tmp/s.yaml";
  o.out_dir = "/tmp/out";
  o.trajectory = true;
  o.overrides = {"run.domain=7", "seed=4"};
  const Binaries bins{"/b/grf-world", "/b/grf-agent", "/b/grf-monitor", ""};
  const auto plan = buildPlan(o, smallScenario(), bins, "run-1", {"PATH=/bin", "GRF_RUN_ID=old"});
  ASSERT_EQ(plan.size(), 8u);
  EXPECT_EQ(plan[0].spec.name, "monitor");
  EXPECT_EQ(plan[1].spec.name, "world");
  EXPECT_EQ(plan[2].spec.name, "agent-0");
  EXPECT_EQ(plan[7].spec.name, "agent-5");
  EXPECT_EQ(plan[7].robot_id, 5u);
  const auto world = argsOf(plan, "world");
  EXPECT_EQ(world.front(), "/tmp/s.yaml");
  EXPECT_TRUE(has(world, "--monitor"));
  EXPECT_TRUE(has(world, "run-1"));
  EXPECT_TRUE(has(world, "seed=4"));
  const auto agent = argsOf(plan, "agent-3");
  EXPECT_EQ(std::vector<std::string>(agent.begin(), agent.begin() + 4),
            (std::vector<std::string>{"--id", "3", "--scenario", "/tmp/s.yaml"}));
  EXPECT_TRUE(has(agent, "run.domain=7"));
  const auto monitor = argsOf(plan, "monitor");
  EXPECT_TRUE(has(monitor, "--trajectory"));
  EXPECT_TRUE(has(monitor, "/tmp/out"));
  EXPECT_EQ(plan[3].spec.log_path, "/tmp/out/logs/agent-1.log");
  EXPECT_EQ(plan[3].spec.env, (std::vector<std::string>{"PATH=/bin", "GRF_RUN_ID=run-1"}));

  o.profiles_dir = "/x/fastdds";
  const auto with_profiles = buildPlan(o, smallScenario(), bins, "run-1", {"GRF_FASTDDS_PROFILES=/old"});
  EXPECT_EQ(with_profiles[1].spec.env,
            (std::vector<std::string>{"GRF_RUN_ID=run-1", "GRF_FASTDDS_PROFILES=/x/fastdds"}));
}

// --source is run.source for every process (the world and the monitor too, not only the agents:
// a world that sends sensing to agents that wait for peers never starts), after the --set ones.
TEST(BuildPlan, SourceReachesEveryProcess) {
  LaunchOptions o;
  o.scenario_path = "/tmp/s.yaml";
  o.overrides = {"run.domain=7", "run.source=sensing"};
  o.source = "peer";
  EXPECT_EQ(runOverrides(o), (std::vector<std::string>{"run.domain=7", "run.source=sensing", "run.source=peer"}));
  const Binaries bins{"/b/grf-world", "/b/grf-agent", "/b/grf-monitor", ""};
  const auto plan = buildPlan(o, smallScenario(), bins, "run-1", {});
  ASSERT_EQ(plan.size(), 8u);
  for (const auto& c : plan) {
    const auto& a = c.spec.args;
    auto last_set = std::find(a.rbegin(), a.rend(), "run.source=peer");
    ASSERT_NE(last_set, a.rend()) << c.spec.name << " does not get run.source=peer";
    EXPECT_EQ(*std::next(last_set), "--set") << c.spec.name;
    EXPECT_LT(std::find(a.begin(), a.end(), "run.source=sensing") - a.begin(), a.rend() - last_set - 1)
        << c.spec.name << ": --source comes after the --set ones";
    EXPECT_FALSE(has(a, "--source")) << c.spec.name << " gets an agent-only option";
  }
  o.source.clear();
  EXPECT_EQ(runOverrides(o), o.overrides);
}

// run.mode bridge: the emulated robots start first (the world waits for their poses), with the
// run's overrides, and write their trajectory next to the monitor's; --robots external starts none.
TEST(BuildPlan, BridgeRunsStartTheEmulatedRobotsFirst) {
  LaunchOptions o;
  o.scenario_path = "/tmp/s.yaml";
  o.out_dir = "/tmp/out";
  o.trajectory = true;
  o.overrides = {"run.domain=7"};
  grf::Scenario sc = smallScenario();
  sc.run.mode = grf::RunMode::Bridge;
  EXPECT_TRUE(emulatesRobots(o, sc));
  Binaries bins{"/b/grf-world", "/b/grf-agent", "/b/grf-monitor", ""};
  bins.emulator = "/b/grf-robot-emu";
  const auto plan = buildPlan(o, sc, bins, "run-1", {});
  ASSERT_EQ(plan.size(), 9u);
  EXPECT_EQ(plan[0].spec.name, "robots");
  EXPECT_EQ(plan[0].role, Role::Robots);
  EXPECT_TRUE(isService(Role::Robots));
  EXPECT_FALSE(isService(Role::World));
  const auto robots = argsOf(plan, "robots");
  EXPECT_EQ(robots.front(), "/tmp/s.yaml");
  EXPECT_TRUE(has(robots, "run.domain=7"));
  EXPECT_TRUE(has(robots, "/tmp/out/robots.csv"));
  const auto world = argsOf(plan, "world");
  EXPECT_TRUE(has(world, "--report"));
  EXPECT_TRUE(has(world, "/tmp/out/world.json"));
  o.robots = "external";
  EXPECT_FALSE(emulatesRobots(o, sc));
  sc.run.mode = grf::RunMode::RealTime;
  o.robots.clear();
  EXPECT_FALSE(emulatesRobots(o, sc));
}

// --only names the parts of a run; the processes are named after their roles.
TEST(BuildPlan, RoleAndPartNames) {
  EXPECT_EQ(onlyNames(), (std::vector<std::string>{"world", "monitor", "agents"}));
  LaunchOptions o;
  selectOnly(o, {"agents", "monitor"});
  EXPECT_FALSE(o.start_world);
  EXPECT_TRUE(o.start_monitor);
  EXPECT_TRUE(o.start_agents);
  selectOnly(o, {"world"});
  EXPECT_TRUE(o.start_world);
  EXPECT_FALSE(o.start_monitor || o.start_agents);
  EXPECT_STREQ(roleName(Role::DiscoveryServer), "discovery-server");
  EXPECT_STREQ(roleName(Role::Robots), "robots");
  EXPECT_STREQ(roleName(Role::Agent), "agent");
}

TEST(BuildPlan, SplitOverHostsAndDiscoveryServer) {
  LaunchOptions o;
  o.scenario_path = "/tmp/s.yaml";
  o.start_world = o.start_monitor = false;
  o.agent_range = std::pair{2u, 3u};
  const Binaries agents_only{"", "/b/grf-agent", "", ""};
  auto plan = buildPlan(o, smallScenario(), agents_only, "r", {});
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].spec.name, "agent-2");
  EXPECT_EQ(plan[1].spec.name, "agent-3");

  LaunchOptions all;
  all.scenario_path = "/tmp/s.yaml";
  const auto sc = smallScenario("discovery");
  EXPECT_TRUE(needsDiscoveryServer(all, sc, {"PATH=/bin"}));
  EXPECT_TRUE(needsDiscoveryServer(all, sc, {"ROS_DISCOVERY_SERVER="}));
  EXPECT_FALSE(needsDiscoveryServer(all, sc, {"ROS_DISCOVERY_SERVER=10.0.0.5:11811"}));
  EXPECT_FALSE(needsDiscoveryServer(all, smallScenario("udp"), {}));
  plan =
      buildPlan(all, sc, Binaries{"/w", "/a", "/m", "/usr/bin/fast-discovery-server"}, "r", {"ROS_DISCOVERY_SERVER="});
  ASSERT_EQ(plan.size(), 9u);
  EXPECT_EQ(plan[0].role, Role::DiscoveryServer);
  // The server gets the profile with large socket buffers of the profile folder in use.
  const std::string server_profile = std::string(GRF_FASTDDS_PROFILES_DIR) + "/discovery-server.xml";
  EXPECT_EQ(plan[0].spec.args,
            (std::vector<std::string>{"-i", "0", "-l", "127.0.0.1", "-p", "11818", "-x", server_profile}));
  EXPECT_EQ(plan[3].spec.nice, 5) << "agents run below the hubs";
  EXPECT_EQ(plan[2].spec.nice, 0) << "the world does not";
  EXPECT_TRUE(has(plan[5].spec.env, "ROS_DISCOVERY_SERVER=127.0.0.1:11818"));
  EXPECT_FALSE(has(plan[5].spec.env, "ROS_DISCOVERY_SERVER="));
}

// --agents N or FIRST-LAST (grf/cli_counts.hpp): plain decimal robot ids only; a sign, a
// negative id, a reversed or open range, hex, spaces and ids past 2^32 - 1 are errors.
TEST(AgentRange, ParsesNOrFirstLastOfNonNegativeIds) {
  using grf::cli::parseCountRange;
  const auto ok = [](std::string_view text) {
    const auto r = parseCountRange(text, UINT32_MAX);
    EXPECT_EQ(r.problem, "") << text;
    return r.value;
  };
  EXPECT_EQ(ok("7"), (std::pair<std::uint64_t, std::uint64_t>{7, 7}));
  EXPECT_EQ(ok("3-9"), (std::pair<std::uint64_t, std::uint64_t>{3, 9}));
  EXPECT_EQ(ok("0-0"), (std::pair<std::uint64_t, std::uint64_t>{0, 0}));
  EXPECT_EQ(ok("010-011"), (std::pair<std::uint64_t, std::uint64_t>{10, 11}));  // decimal, not octal
  EXPECT_EQ(ok("4294967295"), (std::pair<std::uint64_t, std::uint64_t>{UINT32_MAX, UINT32_MAX}));
  const std::string syntax = "must be N or FIRST-LAST of non-negative integers";
  for (const char* bad :
       {"-5", "-1-3", "3--5", "3-", "-", "", "+3", " 3", "3- 5", "3-+5", "0x3", "1.5", "a", "1-2-3"}) {
    EXPECT_EQ(parseCountRange(bad, UINT32_MAX).problem, syntax) << bad;
  }
  EXPECT_EQ(parseCountRange("5-3", UINT32_MAX).problem, "FIRST must be <= LAST");
  EXPECT_EQ(parseCountRange("4294967296", UINT32_MAX).problem, "must be at most 4294967295");
  EXPECT_EQ(parseCountRange("0-18446744073709551616", UINT32_MAX).problem, "must be at most 4294967295");
}

// The count options of every command line (grf::cli::addCount): "-5" must not wrap around to
// 2^64 - 5 as CLI11's own conversion does, and the error names the option and the value.
TEST(CountOptions, NegativeFractionalAndOutOfRangeValuesAreErrors) {
  const auto run = [](std::vector<std::string> args, std::uint64_t* steps_out = nullptr,
                      unsigned* threads_out = nullptr, std::string* agents_out = nullptr) -> std::string {
    CLI::App app{"t"};
    std::uint64_t steps = 0;
    unsigned threads = 1;
    std::string agents;
    grf::cli::addCount(app, "-n,--steps", steps, "");
    grf::cli::addCount(app, "--threads", threads, "", 1, 1024);
    grf::cli::addCountRange(app, "--agents", agents, "", UINT32_MAX);
    args.insert(args.begin(), "t");
    std::vector<const char*> argv;
    argv.reserve(args.size());
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const grf::cli::CountError& e) {
      return e.what();
    }
    if (steps_out) *steps_out = steps;
    if (threads_out) *threads_out = threads;
    if (agents_out) *agents_out = agents;
    return "";
  };
  std::uint64_t steps = 0;
  unsigned threads = 0;
  std::string agents;
  EXPECT_EQ(run({"--steps", "18446744073709551615", "--threads", "1024", "--agents", "2-5"}, &steps, &threads, &agents),
            "");
  EXPECT_EQ(steps, 18446744073709551615u);
  EXPECT_EQ(threads, 1024u);
  EXPECT_EQ(agents, "2-5");
  EXPECT_EQ(run({"--steps=010"}, &steps), "");
  EXPECT_EQ(steps, 10u);  // decimal: CLI11 alone reads 010 as octal 8
  EXPECT_EQ(run({"-n", "0"}, &steps), "");
  EXPECT_EQ(steps, 0u);

  EXPECT_EQ(run({"--steps", "-5"}), "--steps: must be a non-negative integer, got '-5'");
  EXPECT_EQ(run({"--steps=-5"}), "--steps: must be a non-negative integer, got '-5'");
  EXPECT_EQ(run({"-n", "-5"}), "--steps: must be a non-negative integer, got '-5'");
  EXPECT_EQ(run({"--steps", "1.5"}), "--steps: must be a non-negative integer, got '1.5'");
  EXPECT_EQ(run({"--steps", "0x10"}), "--steps: must be a non-negative integer, got '0x10'");
  EXPECT_EQ(run({"--steps", "+5"}), "--steps: must be a non-negative integer, got '+5'");
  EXPECT_EQ(run({"--steps", "18446744073709551616"}),
            "--steps: must be at most 18446744073709551615, got '18446744073709551616'");
  EXPECT_EQ(run({"--threads", "-1"}), "--threads: must be a non-negative integer, got '-1'");
  EXPECT_EQ(run({"--threads", "0"}), "--threads: must be from 1 to 1024, got '0'");
  EXPECT_EQ(run({"--threads", "1025"}), "--threads: must be from 1 to 1024, got '1025'");
  EXPECT_EQ(run({"--agents", "-5"}), "--agents: must be N or FIRST-LAST of non-negative integers, got '-5'");
  EXPECT_EQ(run({"--agents", "5-3"}), "--agents: FIRST must be <= LAST, got '5-3'");
}

// An option of a narrower type gets its type's largest value as the limit.
TEST(CountOptions, LimitOfTheOptionsType) {
  CLI::App app{"t"};
  std::uint32_t id = 0;
  int rounds = 0;
  grf::cli::addCount(app, "--id", id, "");
  grf::cli::addCount(app, "--rounds", rounds, "", 1);
  const auto parse = [&](std::vector<const char*> argv) -> std::string {
    argv.insert(argv.begin(), "t");
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const grf::cli::CountError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(parse({"--id", "4294967295", "--rounds", "2147483647"}), "");
  EXPECT_EQ(id, UINT32_MAX);
  EXPECT_EQ(rounds, INT32_MAX);
  EXPECT_EQ(parse({"--id", "4294967296"}), "--id: must be at most 4294967295, got '4294967296'");
  EXPECT_EQ(parse({"--rounds", "0"}), "--rounds: must be from 1 to 2147483647, got '0'");
  EXPECT_EQ(parse({"--rounds", "-1"}), "--rounds: must be a non-negative integer, got '-1'");
}

// run.transport secure: the launcher refuses to start what has no credentials, before starting
// anything, naming what is missing; --security with another transport is an error too.
TEST(Credentials, SecureRunsNeedEveryIdentityAndOnlySecureRunsTakeThem) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("grf-creds-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const char* id : {"world", "monitor", "agent-0", "agent-1", "agent-2", "agent-3", "agent-4"}) {
    fs::create_directories(dir / id);
    std::ofstream(dir / id / "cert.pem") << "x";
  }
  LaunchOptions o;
  const grf::Scenario secure = smallScenario("secure");  // 6 robots
  EXPECT_NE(checkCredentials(o, secure, {}).find("--security DIR"), std::string::npos)
      << checkCredentials(o, secure, {});
  o.security_dir = dir.string();
  const std::string missing = checkCredentials(o, secure, {});
  EXPECT_NE(missing.find("'agent-5'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("grf-security"), std::string::npos) << missing;
  o.agent_range = std::make_pair(0u, 4u);  // --agents 0-4: agent-5 is another host's
  EXPECT_EQ(checkCredentials(o, secure, {}), "");
  o.security_dir.clear();
  EXPECT_EQ(checkCredentials(o, secure, {"GRF_SECURITY_DIR=" + dir.string()}), "");  // inherited
  o.security_dir = dir.string();
  const std::string plain = checkCredentials(o, smallScenario("star"), {});
  EXPECT_NE(plain.find("run.transport=secure"), std::string::npos) << plain;
  EXPECT_EQ(checkCredentials(LaunchOptions{}, smallScenario("star"), {}), "");
  // The children get the folder.
  o.scenario_path = "/tmp/s.yaml";
  o.out_dir = "/tmp/out";
  const Binaries bins{"/b/grf-world", "/b/grf-agent", "/b/grf-monitor", ""};
  const auto plan = buildPlan(o, secure, bins, "run-1", {"GRF_SECURITY_DIR=/elsewhere"});
  for (const auto& c : plan) {
    EXPECT_TRUE(has(c.spec.env, "GRF_SECURITY_DIR=" + fs::absolute(dir).lexically_normal().string())) << c.spec.name;
    EXPECT_FALSE(has(c.spec.env, "GRF_SECURITY_DIR=/elsewhere")) << c.spec.name;
  }
  fs::remove_all(dir);
}
