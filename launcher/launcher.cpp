#include "launcher.hpp"

#include "grf/app/status_line.hpp"
#include "grf/controller.hpp"
#include "grf/install_paths.hpp"
#include "grf/run_recorder.hpp"
#include "grf/scenario.hpp"
#include "grf/view/http_endpoint.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include <spdlog/spdlog.h>

#include "line_tail.hpp"
#include "shm_cleanup.hpp"

extern char** environ;

namespace grf::launch {

namespace fs = std::filesystem;

// Niceness of agent processes relative to the launcher (see buildPlan).
constexpr int kAgentNice = 5;
using Clock = std::chrono::steady_clock;

// grf-world logs "all N agents and the monitor present after S s" (world_node.cpp).
const char* const kDefaultReadyRegex =
    R"(all [0-9]+ agents( and the monitor)? (are )?(present|discovered|joined|ready))";
// ... and "starting after S s without everyone: ..." when it gave up waiting.
const char* const kIncompleteRegex = R"(starting after .* without everyone)";

namespace {

double secondsSince(Clock::time_point t0, Clock::time_point t1 = Clock::now()) {
  return std::chrono::duration<double>(t1 - t0).count();
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

bool isExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
}

std::string findOne(const std::string& name, const std::string& sub, const std::string& bin_dir,
                    const std::string& self_exe) {
  std::vector<fs::path> candidates;
  if (!bin_dir.empty()) {
    candidates = {fs::path(bin_dir) / name, fs::path(bin_dir) / sub / name};
  } else {
    const fs::path self_dir = fs::path(self_exe).parent_path();
    candidates = {self_dir / name, self_dir / ".." / sub / name};
    if (const char* path = std::getenv("PATH")) {
      std::stringstream ss(path);
      for (std::string d; std::getline(ss, d, ':');)
        if (!d.empty()) candidates.push_back(fs::path(d) / name);
    }
  }
  for (const auto& c : candidates)
    if (isExecutable(c)) return fs::absolute(c).lexically_normal().string();
  std::string looked;
  for (std::size_t i = 0; i < candidates.size() && i < 3; ++i) looked += (i ? ", " : "") + candidates[i].string();
  if (candidates.size() > 3) looked += ", PATH";
  throw std::runtime_error(name + " not found (looked in " + looked + "); build it, or pass --bin-dir");
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

// The last `n` non-empty lines of a file (for reporting a failed child).
std::vector<std::string> lastLines(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::deque<std::string> lines;
  if (!in) return {};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(std::max<std::streamoff>(0, size - 16384));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // A progress line rewritten with '\r' keeps only its last state.
    if (auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    lines.push_back(line);
    if (lines.size() > n) lines.pop_front();
  }
  return {lines.begin(), lines.end()};
}

std::string utcStamp(const char* format) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

// The last row of the monitor's metrics.csv, for the status line.
class MetricsTail {
 public:
  explicit MetricsTail(const std::string& path) : tail_(path) {}
  // Returns true when a new data row was read.
  bool poll() {
    bool row = false;
    tail_.poll([&](std::string_view line) {
      std::vector<std::string> fields;
      std::size_t start = 0;
      for (std::size_t comma; (comma = line.find(',', start)) != std::string_view::npos; start = comma + 1)
        fields.emplace_back(line.substr(start, comma - start));
      fields.emplace_back(line.substr(start));
      if (!header_) {
        header_ = true;
        for (std::size_t i = 0; i < fields.size(); ++i) {
          if (fields[i] == "step") step_col_ = static_cast<int>(i);
          if (fields[i] == "clusters") clusters_col_ = static_cast<int>(i);
          if (fields[i] == "cohesion") cohesion_col_ = static_cast<int>(i);
        }
        return;
      }
      auto get = [&](int col, double& out) {
        if (col < 0 || static_cast<std::size_t>(col) >= fields.size()) return false;
        char* end = nullptr;
        out = std::strtod(fields[static_cast<std::size_t>(col)].c_str(), &end);
        return end && *end == '\0' && end != fields[static_cast<std::size_t>(col)].c_str();
      };
      double step = 0;
      if (!get(step_col_, step)) return;
      get(clusters_col_, clusters_);
      get(cohesion_col_, cohesion_);
      step_ = step;
      ++rows_;
      row = true;
    });
    return row;
  }
  std::uint64_t rows() const { return rows_; }
  double step() const { return step_; }
  double clusters() const { return clusters_; }
  double cohesion() const { return cohesion_; }

 private:
  LineTail tail_;
  bool header_ = false;
  int step_col_ = -1, clusters_col_ = -1, cohesion_col_ = -1;
  std::uint64_t rows_ = 0;
  double step_ = 0, clusters_ = 0, cohesion_ = 0;
};

// The state of one run while it lasts.
class Run {
 public:
  Run(const LaunchOptions& o, const Scenario& sc, std::vector<PlannedChild> plan, std::string run_id)
      : o_(o),
        sc_(sc),
        run_id_(std::move(run_id)),
        status_(!o.quiet),
        shm_(o.shm_dir),
        metrics_((fs::path(o.out_dir) / "metrics.csv").string()),
        ready_re_(o.ready_regex, std::regex::extended) {
    for (auto& p : plan) children_.push_back(Child{std::move(p)});
  }

  int execute();

 private:
  struct Child {
    PlannedChild plan;
    pid_t pid = -1;
    bool running = false;
    int status = 0;
    std::uint32_t sent = 0;  // signals the launcher sent it (signalBit mask)
    bool clean = true;
  };
  enum class Stage { Running, Ending, Interrupting, Terminating, Killing };

  bool setupSignals();
  bool spawnAll();
  void loop();
  void onSignal(int sig);
  void reap();
  void onExit(Child& c);
  void beginStop(const char* why);
  void escalate();
  void signalRunning(int sig);
  void pollReadiness();
  void showStatus();
  std::size_t runningCount() const;
  std::size_t runProcessesLeft() const;  // not counting the services (Discovery Server)
  void finish();
  void writeLaunchJson(std::optional<int> exit_code) const;  // none: still running
  void printSummary() const;
  void checkOutputs();           // a run that was not interrupted here must have reached its last step
  bool endedByOperator() const;  // world.json: an operator ended the run (not a failure)
  Child* world() {
    for (auto& c : children_)
      if (c.plan.role == Role::World) return &c;
    return nullptr;
  }
  std::uint32_t agentCount() const {
    std::uint32_t n = 0;
    for (const auto& c : children_) n += c.plan.role == Role::Agent;
    return n;
  }

  const LaunchOptions& o_;
  const Scenario& sc_;
  std::string run_id_;
  app::StatusLine status_;  // on a terminal: the run's progress (showStatus)
  ShmCleaner shm_;
  MetricsTail metrics_;
  std::regex ready_re_, incomplete_re_{kIncompleteRegex, std::regex::extended};
  std::unique_ptr<LineTail> world_log_;
  std::vector<Child> children_;
  int sigfd_ = -1;
  sigset_t old_mask_{};
  pid_t pgid_ = 0;
  Clock::time_point t0_ = Clock::now(), run_start_{};
  std::optional<double> discovery_s_;
  std::string ready_source_;
  std::optional<double> world_end_s_;
  Stage stage_ = Stage::Running;
  Clock::time_point stage_deadline_{};
  int interrupted_by_ = 0;
  bool failed_ = false;
  std::vector<std::string> failures_;
  std::vector<std::string> shm_removed_, shm_left_;
  double run_start_step_ = 0;
};

bool Run::setupSignals() {
  // The signals arrive through a signalfd; SIGCHLD too, so one poll() waits for everything.
  // Dispositions are reset first: a non-interactive shell starting us with & ignores SIGINT.
  sigset_t mask;
  sigemptyset(&mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGCHLD}) sigaddset(&mask, sig);
  if (sigprocmask(SIG_BLOCK, &mask, &old_mask_) != 0) return false;
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGCHLD}) signal(sig, SIG_DFL);  // blocked: queued, not acted on
  signal(SIGPIPE, SIG_IGN);
  sigfd_ = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  return sigfd_ >= 0;
}

bool Run::spawnAll() {
  shm_.snapshot();
  t0_ = Clock::now();
  for (auto& c : children_) {
    try {
      c.pid = spawnChild(c.plan.spec, pgid_);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      failures_.push_back(c.plan.spec.name + ": " + e.what());
      return false;
    }
    c.running = true;
    if (pgid_ == 0) pgid_ = c.pid;
  }
  return true;
}

std::size_t Run::runningCount() const {
  std::size_t n = 0;
  for (const auto& c : children_) n += c.running;
  return n;
}

std::size_t Run::runProcessesLeft() const {
  std::size_t n = 0;
  for (const auto& c : children_) n += c.running && !isService(c.plan.role);
  return n;
}

void Run::signalRunning(int sig) {
  for (auto& c : children_) {
    if (!c.running) continue;
    c.sent |= signalBit(sig);
    kill(c.pid, sig);
  }
}

void Run::beginStop(const char* why) {
  if (stage_ >= Stage::Interrupting) return;
  if (runningCount() > 0 && why) spdlog::info("stopping {} processes ({})", runningCount(), why);
  signalRunning(SIGINT);
  stage_ = Stage::Interrupting;
  stage_deadline_ = Clock::now() + seconds(o_.int_grace_s);
}

void Run::escalate() {
  switch (stage_) {
    case Stage::Running:
    case Stage::Ending: beginStop(nullptr); return;
    case Stage::Interrupting:
      if (runningCount()) spdlog::warn("{} processes still running after SIGINT: SIGTERM", runningCount());
      signalRunning(SIGTERM);
      stage_ = Stage::Terminating;
      stage_deadline_ = Clock::now() + seconds(o_.term_grace_s);
      return;
    case Stage::Terminating:
      if (runningCount()) spdlog::warn("{} processes still running after SIGTERM: SIGKILL", runningCount());
      signalRunning(SIGKILL);
      stage_ = Stage::Killing;
      stage_deadline_ = Clock::now() + std::chrono::seconds(10);
      return;
    case Stage::Killing: return;
  }
}

void Run::onSignal(int sig) {
  if (sig == SIGCHLD) {
    reap();
    return;
  }
  if (!interrupted_by_) {
    interrupted_by_ = sig;
    spdlog::info("{} received", signalName(sig));
    beginStop("interrupted");
    return;
  }
  escalate();  // a second Ctrl-C does not wait for the grace period
}

void Run::reap() {
  for (;;) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) return;
    for (auto& c : children_) {
      if (c.pid != pid || !c.running) continue;
      c.running = false;
      c.status = status;
      onExit(c);
    }
  }
}

void Run::onExit(Child& c) {
  c.clean = exitIsClean(c.status, c.sent);
  const std::string what = describeExit(c.status);
  const auto& name = c.plan.spec.name;
  if (!c.clean) {
    failed_ = true;
    failures_.push_back(name + ": " + what);
    spdlog::error("{} (pid {}) failed: {}; log {}", name, static_cast<int>(c.pid), what, c.plan.spec.log_path);
    for (const auto& line : lastLines(c.plan.spec.log_path, 3)) spdlog::error("  {}: {}", name, line);
  }
  switch (c.plan.role) {
    case Role::World:
      world_end_s_ = secondsSince(t0_);
      if (!c.clean) {
        beginStop("the world failed");
      } else if (stage_ == Stage::Running) {
        if (!c.sent) spdlog::info("world finished after {:.2f} s", *world_end_s_);
        stage_ = Stage::Ending;
        stage_deadline_ = Clock::now() + seconds(o_.end_grace_s);
      }
      break;
    case Role::Monitor:
      if (!c.clean) beginStop("the monitor failed");
      break;
    case Role::DiscoveryServer:
      if (!c.clean) beginStop("the Discovery Server failed");
      break;
    case Role::Robots:
      if (!c.clean) beginStop("the robot emulator failed");
      break;
    case Role::Agent: break;  // the world stops that robot and goes on; the launch fails at its end
  }
}

void Run::pollReadiness() {
  if (discovery_s_ || !world_log_) return;
  const auto now = Clock::now();
  bool incomplete = false;
  world_log_->poll([&](std::string_view line) {
    if (discovery_s_ || incomplete) return;
    if (std::regex_search(line.begin(), line.end(), ready_re_)) {
      discovery_s_ = secondsSince(t0_, now);
      ready_source_ = "world log";
    } else if (std::regex_search(line.begin(), line.end(), incomplete_re_)) {
      incomplete = true;
      failed_ = true;
      failures_.push_back("the world started without every agent");
      spdlog::error("the world started without every agent: {}", line);
    }
  });
  // Without the world's line (another world, another log format), the monitor's first row: the
  // world is stepping, so it waited for the agents (a later bound than the world's own line).
  if (!discovery_s_ && !incomplete && metrics_.rows() > 0) {
    discovery_s_ = secondsSince(t0_, now);
    ready_source_ = "first metrics row";
  }
  if (incomplete) {
    world_log_.reset();  // no discovery time to report
    run_start_ = now;
    run_start_step_ = metrics_.step();
  } else if (discovery_s_) {
    run_start_ = now;
    run_start_step_ = metrics_.step();
    spdlog::info("all {} agents discovered after {:.2f} s ({})", sc_.robotCount(), *discovery_s_, ready_source_);
  }
}

void Run::showStatus() {
  if (!status_.due()) return;
  const auto now = Clock::now();
  char buf[256];
  if (stage_ >= Stage::Interrupting) {
    std::snprintf(buf, sizeof buf, "stopping: %zu processes left", runningCount());
  } else if (!discovery_s_ && world_log_) {
    std::snprintf(buf, sizeof buf, "waiting for %u agents to be discovered  %.1f s", sc_.robotCount(),
                  secondsSince(t0_, now));
  } else if (metrics_.rows() > 0) {
    const double elapsed = secondsSince(run_start_, now);
    const double rate = elapsed > 0.5 ? (metrics_.step() - run_start_step_) / elapsed : 0.0;
    const double left = rate > 0 ? (static_cast<double>(sc_.steps) - metrics_.step()) / rate : 0.0;
    std::snprintf(buf, sizeof buf,
                  "step %.0f/%llu  clusters %.0f  cohesion %.3f  %.0f steps/s  %.1f s left  [%zu processes]",
                  metrics_.step(), static_cast<unsigned long long>(sc_.steps), metrics_.clusters(), metrics_.cohesion(),
                  rate, left, runningCount());
  } else {
    std::snprintf(buf, sizeof buf, "running: %zu processes  %.1f s", runningCount(), secondsSince(t0_, now));
  }
  status_.show(buf);
}

void Run::loop() {
  while (runningCount() > 0) {
    const bool waiting = !discovery_s_ && world_log_;
    pollfd p{sigfd_, POLLIN, 0};
    const int r = ::poll(&p, 1, waiting ? 20 : 100);
    if (r > 0) {
      signalfd_siginfo si;
      while (read(sigfd_, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) onSignal(static_cast<int>(si.ssi_signo));
    }
    reap();  // SIGCHLDs coalesce: always look
    metrics_.poll();
    pollReadiness();
    const auto now = Clock::now();
    if (stage_ == Stage::Running) {
      if (o_.timeout_s > 0 && now - t0_ > seconds(o_.timeout_s)) {
        failed_ = true;
        failures_.push_back("run timed out");
        spdlog::error("the run did not end within --timeout {:.0f} s", o_.timeout_s);
        beginStop("timeout");
      } else if (waiting && now - t0_ > seconds(o_.discovery_timeout_s + 15)) {
        failed_ = true;
        failures_.push_back("agents not discovered");
        spdlog::error("the world did not see every agent within {:.0f} s", o_.discovery_timeout_s + 15);
        beginStop("discovery timeout");
      }
    }
    if (stage_ != Stage::Running && now >= stage_deadline_ && runningCount() > 0) {
      if (stage_ == Stage::Ending) {
        std::vector<std::string> names;
        for (const auto& c : children_)
          if (c.running) names.push_back(c.plan.spec.name);
        spdlog::warn("still running {:.0f} s after the world ended: {}", o_.end_grace_s,
                     join(names.size() > 6 ? std::vector<std::string>(names.begin(), names.begin() + 6) : names, ", "));
      }
      if (stage_ == Stage::Killing) {
        spdlog::error("{} processes survive SIGKILL; giving up on them", runningCount());
        failed_ = true;
        break;
      }
      escalate();
    }
    // The run's processes are over: the services go too (quietly, it is their normal end).
    if (runProcessesLeft() == 0 && runningCount() > 0 && stage_ < Stage::Interrupting) beginStop(nullptr);
    showStatus();
  }
  status_.clear();
}

void Run::finish() {
  // The run's children are all gone: their shared-memory files either went with them or are
  // left by one that was killed. Remove the latter (only this run's, see shm_cleanup.hpp).
  std::vector<std::uint32_t> domains{sc_.run.domain};
  for (const auto& c : children_)
    if (c.plan.role == Role::DiscoveryServer) domains.push_back(0);  // the server's own ports
  shm_removed_ = shm_.cleanNew(domains);
  if (!shm_removed_.empty())
    spdlog::warn("removed {} shared-memory files left by killed processes", shm_removed_.size());
  shm_left_ = shm_.newFiles();  // in use by processes of other runs, or of ours that survived
}

// The world's report says an operator ended the run (grf/control): an early end, not a failure.
bool Run::endedByOperator() const {
  std::ifstream in(fs::path(o_.out_dir) / "world.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.contains("operator") && j["operator"].value("ended_run", false);
  } catch (const std::exception&) {
    return false;
  }
}

void Run::checkOutputs() {
  // Every process ended well, but did the run reach its end? (A world stopped by someone else
  // exits 130 and fails the launch already; this catches what ends early with exit 0.) The
  // monitor's summary says whether it saw the last step.
  if (interrupted_by_ || failed_ || !o_.start_monitor) return;
  const fs::path path = fs::path(o_.out_dir) / "summary.json";
  std::ifstream in(path);
  std::string why;
  if (!in) {
    why = "the monitor wrote no " + path.string();
  } else {
    try {
      const auto j = nlohmann::json::parse(in);
      if (j.value("interrupted", false) && !endedByOperator()) {
        why = "the run stopped early (summary.json: interrupted, " + std::to_string(j.value("steps", 0ull)) + " of " +
              std::to_string(sc_.steps) + " steps)";
      } else if (j.value("interrupted", false)) {
        spdlog::info("an operator ended the run after {} of {} steps (world.json: operator.ended_run)",
                     j.value("steps", 0ull), sc_.steps);
      }
    } catch (const std::exception& e) {
      why = path.string() + " is not valid JSON (" + e.what() + ")";
    }
  }
  if (why.empty()) return;
  failed_ = true;
  failures_.push_back(why);
  spdlog::error("{}", why);
}

void Run::printSummary() const {
  const fs::path path = fs::path(o_.out_dir) / "summary.json";
  if (!fs::exists(path)) return;
  try {
    std::printf("%s\n", summaryLine(readSummaryJson(path.string()), false).c_str());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

void Run::writeLaunchJson(std::optional<int> exit_code) const {
  using Json = nlohmann::ordered_json;
  Json j;
  j["run_id"] = run_id_;
  j["scenario"] = sc_.name;
  j["scenario_file"] = fs::absolute(o_.scenario_path).string();
  j["overrides"] = runOverrides(o_);
  j["robots"] = sc_.robotCount();
  j["groups"] = sc_.groupCount();
  j["agents_here"] = agentCount();
  j["domain"] = sc_.run.domain;
  j["transport"] = sc_.run.transport;
  j["mode"] = runModeName(sc_.run.mode);
  j["process_group"] = pgid_;
  j["launcher_pid"] = getpid();
  j["discovery_s"] = discovery_s_ ? Json(*discovery_s_) : Json(nullptr);
  j["ready_from"] = ready_source_;
  j["world_end_s"] = world_end_s_ ? Json(*world_end_s_) : Json(nullptr);
  j["wall_s"] = secondsSince(t0_);
  j["interrupted_by"] = interrupted_by_ ? Json(signalName(interrupted_by_)) : Json(nullptr);
  j["failures"] = failures_;
  j["shm_removed"] = shm_removed_;
  j["shm_new_still_present"] = shm_left_;
  j["exit_code"] = exit_code ? Json(*exit_code) : Json(nullptr);
  Json kids = Json::array();
  for (const auto& c : children_) {
    Json k;
    k["name"] = c.plan.spec.name;
    k["pid"] = c.pid;
    k["exit"] = c.pid > 0 && !c.running ? describeExit(c.status) : std::string(c.pid > 0 ? "running" : "not started");
    k["clean"] = c.clean;
    std::vector<std::string> sent;
    for (int sig : {SIGINT, SIGTERM, SIGKILL})
      if (c.sent & signalBit(sig)) sent.push_back(signalName(sig));
    k["signals_sent"] = sent;
    kids.push_back(std::move(k));
  }
  j["children"] = std::move(kids);
  // Written whole then renamed: a reader never sees half a file.
  const fs::path path = fs::path(o_.out_dir) / "launch.json", tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
}

int Run::execute() {
  if (!setupSignals()) {
    spdlog::error("cannot set up signal handling: {}", std::strerror(errno));
    return 2;
  }
  if (o_.start_world) world_log_ = std::make_unique<LineTail>(world()->plan.spec.log_path);

  const bool started = spawnAll();
  if (!children_.empty() && started) {
    std::string what;
    for (const auto& c : children_)
      if (c.plan.role != Role::Agent) what += c.plan.spec.name + " (pid " + std::to_string(c.pid) + "), ";
    const std::uint32_t agents = agentCount();
    if (agents) {
      pid_t first = 0, last = 0;
      for (const auto& c : children_)
        if (c.plan.role == Role::Agent) {
          if (!first) first = c.pid;
          last = c.pid;
        }
      what += std::to_string(agents) + " agents (pids " + std::to_string(first) + "-" + std::to_string(last) + "), ";
    }
    spdlog::info("started {}process group {}; logs in {}", what, static_cast<int>(pgid_),
                 (fs::path(o_.out_dir) / "logs").string());
    if (!o_.http.empty() && o_.start_monitor) {
      const view::HttpEndpoint at = view::parseHttpEndpoint(o_.http);
      if (at.port != 0) {
        spdlog::info("live view: {}{}", at.url(at.port), o_.http_control ? " (operator actions allowed)" : "");
      } else {
        spdlog::info("live view: on a free port, which the monitor's log names");
      }
    }
  }
  writeLaunchJson(std::nullopt);  // the pids, for whoever watches the run
  if (!started) {
    failed_ = true;
    beginStop("a process could not start");
  }
  loop();
  reap();
  finish();
  checkOutputs();

  int code = 0;
  if (interrupted_by_)
    code = 128 + interrupted_by_;
  else if (failed_)
    code = 1;
  if (!o_.quiet || code != 0) printSummary();  // the result: stdout
  if (failed_ && !interrupted_by_) spdlog::error("run failed: {}", join(failures_, "; "));
  writeLaunchJson(code);
  spdlog::info("outputs in {}/ (exit {})", o_.out_dir, code);
  sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
  close(sigfd_);
  return code;
}

}  // namespace

namespace {
struct OnlyPart {
  const char* name;
  bool LaunchOptions::*start;
};
constexpr OnlyPart kOnlyParts[] = {{roleName(Role::World), &LaunchOptions::start_world},
                                   {roleName(Role::Monitor), &LaunchOptions::start_monitor},
                                   {"agents", &LaunchOptions::start_agents}};
}  // namespace

std::vector<std::string> runOverrides(const LaunchOptions& o) {
  std::vector<std::string> out = o.overrides;
  if (!o.source.empty()) out.push_back("run.source=" + o.source);
  return out;
}

std::vector<std::string> onlyNames() {
  std::vector<std::string> out;
  for (const auto& p : kOnlyParts) out.emplace_back(p.name);
  return out;
}

void selectOnly(LaunchOptions& o, const std::vector<std::string>& only) {
  for (const auto& p : kOnlyParts) {
    o.*p.start = false;
    for (const auto& name : only) o.*p.start = o.*p.start || name == p.name;
  }
}

bool emulatesRobots(const LaunchOptions& o, const Scenario& sc) {
  return sc.run.mode == RunMode::Bridge && o.robots != "external";
}

Binaries findBinaries(const std::string& bin_dir, const std::string& self_exe, const LaunchOptions& o,
                      bool discovery_server, bool emulator) {
  Binaries b;
  if (emulator) b.emulator = findOne("grf-robot-emu", "emulator", bin_dir, self_exe);
  if (discovery_server) b.discovery_server = findOne("fast-discovery-server", "", "", "/usr/bin/fast-discovery-server");
  if (o.start_world) b.world = findOne("grf-world", "world", bin_dir, self_exe);
  if (o.start_agents) b.agent = findOne("grf-agent", "agent", bin_dir, self_exe);
  if (o.start_monitor) b.monitor = findOne("grf-monitor", "monitor", bin_dir, self_exe);
  return b;
}

bool needsDiscoveryServer(const LaunchOptions& o, const Scenario& sc, const std::vector<std::string>& base_env) {
  if (sc.run.transport != transport::kDiscovery || !o.start_world) return false;
  for (const auto& e : base_env)
    if (e.rfind("ROS_DISCOVERY_SERVER=", 0) == 0 && e.size() > std::strlen("ROS_DISCOVERY_SERVER=")) return false;
  return true;
}

std::string freshRunId(const Scenario& scenario) {
  return scenario.name + "-" + utcStamp("%Y%m%dT%H%M%S") + "-" + std::to_string(getpid());
}

std::string checkCredentials(const LaunchOptions& o, const Scenario& sc, const std::vector<std::string>& base_env) {
  const bool secure = sc.run.transport == transport::kSecure;
  if (!secure) {
    if (o.security_dir.empty()) return {};
    return "--security " + o.security_dir + ": the credentials are for run.transport secure, and this run's is '" +
           sc.run.transport + "' (add --set run.transport=secure)";
  }
  std::string dir = o.security_dir;
  if (dir.empty())
    for (const auto& e : base_env)
      if (e.rfind("GRF_SECURITY_DIR=", 0) == 0) dir = e.substr(std::strlen("GRF_SECURITY_DIR="));
  if (dir.empty()) {
    return "run.transport secure needs the swarm's credentials: --security DIR (made by grf-security DIR --robots " +
           std::to_string(sc.robotCount()) + ") or GRF_SECURITY_DIR";
  }
  std::error_code ec;
  std::vector<std::string> identities;
  if (o.start_world) identities.emplace_back("world");
  if (o.start_monitor) identities.emplace_back("monitor");
  if (o.start_agents) {
    const std::uint32_t first = o.agent_range ? o.agent_range->first : 0;
    const std::uint32_t last =
        o.agent_range ? std::min(o.agent_range->second, sc.robotCount() - 1) : sc.robotCount() - 1;
    for (std::uint32_t r = first; r <= last && sc.robotCount() > 0; ++r)
      identities.push_back("agent-" + std::to_string(r));
  }
  for (const std::string& id : identities) {
    const fs::path cert = fs::path(dir) / id / "cert.pem";
    if (!fs::is_regular_file(cert, ec)) {
      std::string why = "run.transport secure: no credentials for identity '" + id + "' (";
      why += cert.string();
      why += " does not exist): make them with grf-security ";
      why += dir;
      why += " --robots " + std::to_string(sc.robotCount());
      return why;
    }
  }
  return {};
}

std::vector<PlannedChild> buildPlan(const LaunchOptions& o, const Scenario& sc, const Binaries& bins,
                                    const std::string& run_id, const std::vector<std::string>& base_env) {
  const std::string scenario = fs::absolute(o.scenario_path).lexically_normal().string();
  const fs::path logs = fs::path(o.out_dir) / "logs";
  std::vector<std::string> env;
  for (const auto& e : base_env)
    if (e.rfind("GRF_RUN_ID=", 0) != 0) env.push_back(e);
  env.push_back("GRF_RUN_ID=" + run_id);
  if (!o.profiles_dir.empty()) {
    std::erase_if(env, [](const std::string& e) { return e.rfind("GRF_FASTDDS_PROFILES=", 0) == 0; });
    env.push_back("GRF_FASTDDS_PROFILES=" + fs::absolute(o.profiles_dir).lexically_normal().string());
  }
  if (!o.security_dir.empty()) {
    std::erase_if(env, [](const std::string& e) { return e.rfind("GRF_SECURITY_DIR=", 0) == 0; });
    env.push_back("GRF_SECURITY_DIR=" + fs::absolute(o.security_dir).lexically_normal().string());
  }
  const std::string ds_port = std::to_string(discoveryServerPort(sc.run.domain));
  if (!bins.discovery_server.empty()) {
    std::erase_if(env, [](const std::string& e) { return e.rfind("ROS_DISCOVERY_SERVER=", 0) == 0; });
    env.push_back("ROS_DISCOVERY_SERVER=127.0.0.1:" + ds_port);
  }
  std::vector<std::string> sets;
  for (const auto& kv : runOverrides(o)) {
    sets.push_back("--set");
    sets.push_back(kv);
  }

  std::vector<PlannedChild> plan;
  if (!bins.discovery_server.empty()) {
    PlannedChild c{Role::DiscoveryServer, 0, {}};
    c.spec.name = roleName(Role::DiscoveryServer);
    c.spec.exe = bins.discovery_server;
    c.spec.args = {"-i", "0", "-l", "127.0.0.1", "-p", ds_port};
    // Large socket buffers for the server (deploy/fastdds/discovery-server.xml): the default
    // ones overflowed when 300 clients started together.
    std::string profiles = o.profiles_dir;
    for (const auto& e : env)
      if (profiles.empty() && e.rfind("GRF_FASTDDS_PROFILES=", 0) == 0)
        profiles = e.substr(std::strlen("GRF_FASTDDS_PROFILES="));
    if (profiles.empty()) {
      try {
        profiles = grf::fastddsProfileDirectory().string();
      } catch (const grf::InstallPathError&) {
        // Without it the server runs on its defaults (smaller socket buffers).
      }
    }
    const fs::path server_xml = fs::path(profiles) / "discovery-server.xml";
    std::error_code ec;
    if (fs::is_regular_file(server_xml, ec)) {
      c.spec.args.push_back("-x");
      c.spec.args.push_back(server_xml.string());
    }
    plan.push_back(std::move(c));
  }
  if (!bins.emulator.empty()) {
    // First: the world waits for every robot's pose before it starts the run.
    PlannedChild c{Role::Robots, 0, {}};
    c.spec.name = roleName(Role::Robots);
    c.spec.exe = bins.emulator;
    c.spec.args = {scenario};
    c.spec.args.insert(c.spec.args.end(), sets.begin(), sets.end());
    if (o.trajectory)
      c.spec.args.insert(c.spec.args.end(), {"--trajectory", (fs::path(o.out_dir) / "robots.csv").string()});
    plan.push_back(std::move(c));
  }
  if (o.start_monitor) {
    PlannedChild c{Role::Monitor, 0, {}};
    c.spec.name = roleName(Role::Monitor);
    c.spec.exe = bins.monitor;
    c.spec.args = {"--out", o.out_dir, "--scenario", scenario, "--quiet"};
    if (o.trajectory) c.spec.args.push_back("--trajectory");
    if (!o.http.empty()) c.spec.args.insert(c.spec.args.end(), {"--http", o.http});
    if (o.http_control) c.spec.args.push_back("--http-control");
    if (o.http_max_viewers > 0) {
      c.spec.args.insert(c.spec.args.end(), {"--http-max-viewers", std::to_string(o.http_max_viewers)});
    }
    c.spec.args.insert(c.spec.args.end(), sets.begin(), sets.end());
    plan.push_back(std::move(c));
  }
  if (o.start_world) {
    PlannedChild c{Role::World, 0, {}};
    c.spec.name = roleName(Role::World);
    c.spec.exe = bins.world;
    c.spec.args = {scenario};
    c.spec.args.insert(c.spec.args.end(), sets.begin(), sets.end());
    char wait[32];
    std::snprintf(wait, sizeof wait, "%g", o.discovery_timeout_s);
    c.spec.args.insert(c.spec.args.end(), {"--run-id", run_id, "--wait-agents-s", wait, "--report",
                                           (fs::path(o.out_dir) / "world.json").string()});
    if (o.start_monitor) c.spec.args.push_back("--monitor");
    plan.push_back(std::move(c));
  }
  if (o.start_agents) {
    std::uint32_t first = 0, last = sc.robotCount() ? sc.robotCount() - 1 : 0;
    if (o.agent_range) std::tie(first, last) = *o.agent_range;
    for (std::uint32_t id = first; sc.robotCount() > 0 && id <= last; ++id) {
      PlannedChild c{Role::Agent, id, {}};
      c.spec.name = std::string(roleName(Role::Agent)) + "-" + std::to_string(id);
      // The world, the monitor and the Discovery Server are the hubs every agent waits on: with
      // hundreds of agents on a few cores they must not queue behind them (at 300 agents on 2
      // cores the server's socket overflowed and discovery stalled, measured).
      c.spec.nice = kAgentNice;
      c.spec.exe = bins.agent;
      c.spec.args = {"--id", std::to_string(id), "--scenario", scenario};
      c.spec.args.insert(c.spec.args.end(), sets.begin(), sets.end());
      plan.push_back(std::move(c));
    }
  }
  for (auto& c : plan) {
    c.spec.env = env;
    c.spec.log_path = (logs / (c.spec.name + ".log")).string();
  }
  return plan;
}

int runLaunch(const LaunchOptions& o, const std::string& self_exe) {
  Scenario sc;
  try {
    sc = loadScenario(o.scenario_path, runOverrides(o));
    checkDistributedController(sc);  // what only grf-sim can run
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  if (o.agent_range) {
    const auto [first, last] = *o.agent_range;
    if (first > last || last >= sc.robotCount()) {
      spdlog::error("--agents {}-{}: the scenario has robots 0-{}", first, last,
                    sc.robotCount() ? sc.robotCount() - 1 : 0);
      return 2;
    }
  }
  try {
    std::regex(o.ready_regex, std::regex::extended);
  } catch (const std::regex_error& e) {
    spdlog::error("bad ready pattern '{}': {}", o.ready_regex, e.what());
    return 2;
  }
  std::vector<std::string> base_env;
  for (char** e = environ; e && *e; ++e) base_env.emplace_back(*e);
  Binaries bins;
  try {
    if (!o.robots.empty() && sc.run.mode != RunMode::Bridge) {
      throw std::runtime_error("--robots " + o.robots +
                               ": only a run.mode bridge run has robots to emulate (this run is " +
                               runModeLabel(sc.run.mode) + "; use --mode bridge)");
    }
    bins = findBinaries(o.bin_dir, self_exe, o, needsDiscoveryServer(o, sc, base_env), emulatesRobots(o, sc));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }

  // The output folder: this run's files only. Outputs of an earlier run in the same folder are
  // removed first, so nothing stale is mistaken for this run's (progress, readiness, results).
  const fs::path out = o.out_dir, logs = out / "logs";
  std::error_code ec;
  fs::create_directories(logs, ec);
  if (ec) {
    spdlog::error("cannot create {}: {}", logs.string(), ec.message());
    return 2;
  }
  for (const char* f : {"metrics.csv", "summary.json", "trajectory.csv", "launch.json", "scenario.yaml", "snapshot.svg",
                        "world.json", "robots.csv"})
    fs::remove(out / f, ec);
  for (const auto& e : fs::directory_iterator(logs, ec))
    if (e.path().extension() == ".log") fs::remove(e.path(), ec);

  const std::string run_id = o.run_id.empty() ? freshRunId(sc) : o.run_id;
  // The profile the children will load, when its folder is known here (--profiles or
  // GRF_FASTDDS_PROFILES; otherwise each child uses the folder compiled into it).
  std::string profiles = o.profiles_dir;
  if (profiles.empty())
    for (const auto& e : base_env)
      if (e.rfind("GRF_FASTDDS_PROFILES=", 0) == 0) profiles = e.substr(std::strlen("GRF_FASTDDS_PROFILES="));
  if (!profiles.empty() && !fs::exists(fs::path(profiles) / (sc.run.transport + ".xml"), ec)) {
    spdlog::error("no Fast DDS profile {} for run.transport '{}'",
                  (fs::path(profiles) / (sc.run.transport + ".xml")).string(), sc.run.transport);
    return 2;
  }
  if (const std::string why = checkCredentials(o, sc, base_env); !why.empty()) {
    spdlog::error("{}", why);
    return 2;
  }
  auto plan = buildPlan(o, sc, bins, run_id, base_env);
  if (plan.empty()) {
    spdlog::error("nothing to start");
    return 2;
  }

  spdlog::info("run {}: {}, {} robots in {} groups, {}, transport {}, domain {}; {} processes here", run_id, sc.name,
               sc.robotCount(), sc.groupCount(), runModeLabel(sc.run.mode), sc.run.transport, sc.run.domain,
               plan.size());
  Run run(o, sc, std::move(plan), run_id);
  return run.execute();
}

}  // namespace grf::launch
