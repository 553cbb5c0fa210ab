// grf-monitor's live view against a running swarm (grf-launch: a world, a monitor, 6 agents, real
// time, over shared memory): the routes' status codes and content types, the SSE frames (steps
// increase, every robot present), the bound on viewers, and each operator action as the world
// applies it: a halted robot stands still, a paused run does not step, and End ends the run
// cleanly (grf-launch exits 0). No step of it waits on a fixed time: each waits for what it checks.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

// ctest runs this twice: in real time (the scenario's mode) and with GRF_VIEW_TEST_MODE=lockstep,
// each on its own port and domain (GRF_VIEW_TEST_PORT, GRF_VIEW_TEST_DOMAIN).
std::string env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}
const std::string kMode = env("GRF_VIEW_TEST_MODE", "realtime");
const int kPort = std::stoi(env("GRF_VIEW_TEST_PORT", "18100"));
const std::string kDomain = env("GRF_VIEW_TEST_DOMAIN", "108");
constexpr int kRobots = 6;

const fs::path kWork = fs::path(GRF_TEST_WORK) / ("live_endpoints_" + kMode);

// Waits until `done` holds, up to `limit` (a deadline for a hung run, not a timing assumption).
bool waitFor(const std::function<bool()>& done, std::chrono::seconds limit = std::chrono::seconds(60)) {
  const auto until = Clock::now() + limit;
  while (Clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

httplib::Client client() {
  httplib::Client c("127.0.0.1", kPort);
  c.set_read_timeout(10, 0);
  c.set_connection_timeout(5, 0);
  return c;
}

std::optional<json> state() {
  auto res = client().Get("/state.json");
  if (!res || res->status != 200) return std::nullopt;
  return json::parse(res->body);
}

// Reads /events until `enough` says so (or the stream ends); returns the frame events' data.
std::vector<json> readFrames(const std::function<bool(const std::vector<json>&)>& enough, int* status = nullptr,
                             bool* ended = nullptr) {
  std::vector<json> frames;
  std::string buffer;
  int got = -1;
  httplib::Client c = client();
  c.Get(
      "/events",
      [&](const httplib::Response& r) {
        got = r.status;
        return true;
      },
      [&](const char* data, std::size_t len) {
        buffer.append(data, len);
        std::size_t pos;
        while ((pos = buffer.find("\n\n")) != std::string::npos) {
          const std::string event = buffer.substr(0, pos);
          buffer.erase(0, pos + 2);
          if (event.find("event: end") != std::string::npos && ended) *ended = true;
          const std::size_t d = event.find("event: frame\ndata: ");
          if (d != std::string::npos) frames.push_back(json::parse(event.substr(d + 19)));
        }
        return !enough(frames);
      });
  if (status) *status = got;
  return frames;
}

std::string post(const std::string& path, int* status) {
  auto res = client().Post(path, "", "text/plain");
  *status = res ? res->status : -1;
  return res ? res->body : std::string();
}

class LiveEndpoints : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(kWork);
    fs::create_directories(kWork);
    const std::string launch = std::string(GRF_BINARY_DIR) + "/launcher/grf-launch";
    const std::string scenario = std::string(GRF_SOURCE_DIR) + "/tests/view/data/live-2x3.yaml";
    std::vector<std::string> args{
        launch,   scenario, "--out",  (kWork / "out").string(), "--set",          "run.domain=" + kDomain,
        "--mode", kMode,    "--http", std::to_string(kPort),    "--http-control", "--timeout",
        "300"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = (kWork / "launch.log").string();
    pid_ = ::fork();
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {
      // The run ends with this test, even when the test dies (a crash leaves no swarm behind).
      ::prctl(PR_SET_PDEATHSIG, SIGINT);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      ::execv(launch.c_str(), argv.data());
      ::_exit(127);
    }
    ASSERT_TRUE(waitFor([] {
      const auto s = state();
      return s && !(*s)["frame"].is_null();
    })) << "the live view never showed a frame; see "
        << log;
  }
  static void TearDownTestSuite() {
    if (pid_ > 0) {  // a test failed before End: stop the run (the launcher stops its children)
      ::kill(pid_, SIGINT);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  static pid_t pid_;
};
pid_t LiveEndpoints::pid_ = -1;

TEST_F(LiveEndpoints, RoutesAnswerWithTheirStatusAndContentType) {
  httplib::Client c = client();
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  auto st = c.Get("/state.json");
  ASSERT_TRUE(st);
  EXPECT_EQ(st->status, 200);
  EXPECT_EQ(st->get_header_value("Content-Type"), "application/json");
  const json j = json::parse(st->body);
  EXPECT_EQ(j["kind"], "live");
  EXPECT_EQ(j["scene"]["robots"], kRobots);
  EXPECT_EQ(j["scene"]["mode"], kMode);
  EXPECT_EQ(j["agents"].size(), static_cast<std::size_t>(kRobots));
  EXPECT_TRUE(j["control"]["enabled"].get<bool>());
  auto csv = c.Get("/metrics.csv");
  ASSERT_TRUE(csv);
  EXPECT_EQ(csv->status, 200);
  EXPECT_EQ(csv->get_header_value("Content-Type"), "text/csv; charset=utf-8");
  EXPECT_EQ(csv->body.rfind("step,clusters,cohesion,velocity_error,collisions,clusters_g0,clusters_g1,", 0), 0u);
  auto none = c.Get("/no/such/thing");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);
  // Every agent is heard from grf/status.
  EXPECT_TRUE(waitFor([] {
    const auto s = state();
    if (!s) return false;
    for (const auto& a : (*s)["agents"]) {
      if (a["state"] != "running") return false;
    }
    return true;
  }));
}

TEST_F(LiveEndpoints, EventsCarryEveryRobotWithIncreasingSteps) {
  int status = 0;
  const auto frames = readFrames([](const std::vector<json>& f) { return f.size() >= 15; }, &status);
  EXPECT_EQ(status, 200);
  ASSERT_EQ(frames.size(), 15u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const json& f = frames[i]["frame"];
    for (const char* k : {"x", "y", "vx", "vy", "stale"}) {
      EXPECT_EQ(f[k].size(), static_cast<std::size_t>(kRobots)) << k;
    }
    EXPECT_EQ(frames[i]["metrics"]["step"], f["step"]);  // a frame and its own metrics
    if (i > 0) {
      EXPECT_GT(f["step"].get<std::uint64_t>(), frames[i - 1]["frame"]["step"].get<std::uint64_t>());
    }
  }
}

TEST_F(LiveEndpoints, ViewersBeyondTheBoundAreRefused) {
  const unsigned max = (*state())["run"]["max_viewers"];
  ASSERT_EQ(max, 8u);  // grf-monitor's default
  // The streams of the tests before have closed (a stream notices its viewer left at its next write).
  ASSERT_TRUE(waitFor([] { return (*state())["run"]["viewers"] == 0; }));
  std::atomic<bool> hold{true};
  std::atomic<unsigned> open{0};
  std::vector<std::thread> viewers;
  for (unsigned k = 0; k < max; ++k) {
    viewers.emplace_back([&] {
      bool counted = false;
      readFrames([&](const std::vector<json>& f) {
        if (!f.empty() && !counted) {
          counted = true;
          ++open;
        }
        return !hold.load();
      });
    });
  }
  const bool all_open = waitFor([&] { return open.load() == max; });
  auto refused = client().Get("/events");
  // The page and its data are still served beside the full set of streams.
  auto st = client().Get("/state.json");
  hold = false;
  for (auto& t : viewers) t.join();
  ASSERT_TRUE(all_open) << open.load() << " of " << max << " streams opened";
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 503);
  EXPECT_NE(refused->body.find("--http-max-viewers"), std::string::npos) << refused->body;
  ASSERT_TRUE(st);
  EXPECT_EQ(st->status, 200);
  EXPECT_EQ(json::parse(st->body)["run"]["viewers"], max);
  EXPECT_TRUE(waitFor([] { return (*state())["run"]["viewers"] == 0; }));
}

TEST_F(LiveEndpoints, OperatorActionsAsTheWorldAppliesThem) {
  int status = 0;
  // Halt robot 2: the world says so on grf/world, and the robot then stands still.
  post("/control/halt?robot=2", &status);
  ASSERT_EQ(status, 200);
  ASSERT_TRUE(waitFor([] { return (*state())["control"]["halted"] == json::array({2}); }));
  // The world said so at its step S, before it integrated S + 1 with the robot at zero; the
  // monitor's frame F then was S or S - 1 (grf/world and grf/swarm are separate topics), so
  // every frame from F + 2 on has the robot still.
  const std::uint64_t seen = (*state())["frame"]["step"];
  std::vector<json> still;
  for (const json& f : readFrames([&](const std::vector<json>& f) {
         std::size_t n = 0;
         for (const json& x : f) n += x["frame"]["step"].get<std::uint64_t>() >= seen + 2 ? 1 : 0;
         return n >= 5;
       })) {
    if (f["frame"]["step"].get<std::uint64_t>() >= seen + 2) still.push_back(f);
  }
  ASSERT_EQ(still.size(), 5u);
  for (const json& f : still) {
    EXPECT_EQ(f["frame"]["vx"][2], 0.0);
    EXPECT_EQ(f["frame"]["vy"][2], 0.0);
  }
  EXPECT_EQ(still.front()["frame"]["x"][2], still.back()["frame"]["x"][2]);
  post("/control/release?robot=2", &status);
  ASSERT_EQ(status, 200);
  ASSERT_TRUE(waitFor([] { return (*state())["control"]["halted"].empty(); }));

  // A bad robot id is refused by the monitor, naming the swarm's ids.
  const std::string bad = post("/control/halt?robot=6", &status);
  EXPECT_EQ(status, 400);
  EXPECT_NE(bad.find("robots 0 to 5"), std::string::npos) << bad;

  // Pause: the step stays where it is; resume: it goes on.
  post("/control/pause", &status);
  ASSERT_EQ(status, 200);
  // The world says it holds, and at which step; the view then shows that step, and no other.
  std::uint64_t held = 0;
  ASSERT_TRUE(waitFor([&] {
    const json s = *state();
    held = s["control"]["paused_step"];
    return s["control"]["paused"].get<bool>() && s["frame"]["step"].get<std::uint64_t>() == held;
  }));
  const std::uint64_t recorded = (*state())["run"]["recorded"];
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // ten ticks of 20 Hz that must not come
  EXPECT_EQ((*state())["frame"]["step"].get<std::uint64_t>(), held);
  EXPECT_EQ((*state())["run"]["recorded"].get<std::uint64_t>(), recorded);
  post("/control/resume", &status);
  ASSERT_EQ(status, 200);
  ASSERT_TRUE(waitFor([&] { return (*state())["frame"]["step"].get<std::uint64_t>() > held + 5; }));

  // End: the stream ends with an end event, and the run ends cleanly.
  ASSERT_TRUE(waitFor([] { return (*state())["run"]["viewers"] == 0; }));
  bool ended = false;
  std::thread watcher([&] { readFrames([](const std::vector<json>&) { return false; }, nullptr, &ended); });
  const bool watching = waitFor([] { return (*state())["run"]["viewers"] == 1; });
  post("/control/end", &status);
  watcher.join();  // the stream ends with the run (or at the launcher's --timeout)
  ASSERT_TRUE(watching);
  ASSERT_EQ(status, 200);
  EXPECT_TRUE(ended);
  int st = 0;
  ASSERT_EQ(::waitpid(pid_, &st, 0), pid_);
  pid_ = -1;
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "grf-launch: " << st << "; see " << (kWork / "launch.log");
  std::ifstream report(kWork / "out" / "world.json");
  const json w = json::parse(report);
  EXPECT_TRUE(w["operator"]["ended_run"].get<bool>());
  EXPECT_EQ(w["operator"]["applied"], 5);  // halt, release, pause, resume, end
  EXPECT_GT(w["operator"]["halted_robot_steps"].get<int>(), 0);
  EXPECT_GT(w["operator"]["paused_s"].get<double>(), 0.4);
}

}  // namespace
