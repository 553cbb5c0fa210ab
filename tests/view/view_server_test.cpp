// The view's HTTP server (view_server.hpp) in this process, over loopback: every route's status
// and content type, the SSE stream, the viewer bound, a viewer that reads nothing, the operator
// routes, and an address that cannot be bound.
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <thread>

#include "grf/view/live_view.hpp"
#include "view_server.hpp"

namespace grf::view {
namespace {

using std::chrono::milliseconds;

SwarmState swarm(std::uint64_t step, std::uint32_t robots = 4) {
  SwarmState s;
  s.step = step;
  for (std::uint32_t i = 0; i < robots; ++i) {
    s.robots.push_back(RobotState{i, i % 2, {0.1 * i + 1e-5 * step, 0.001 * step}, {0.3, -0.2}});
  }
  return s;
}

SwarmMetrics metrics(std::uint64_t step) {
  SwarmMetrics m;
  m.step = step;
  m.clusters = 2;
  m.group_clusters = {1, 1};
  m.group_cohesion = {0.5, 0.5};
  m.group_velocity_error = {0.1, 0.1};
  return m;
}

// A live view fed a frame every `period` by a thread of its own, served on a free port.
class Served : public ::testing::Test {
 protected:
  void start(unsigned max_viewers, bool control, std::uint32_t robots = 4, int write_timeout_s = 5) {
    LiveViewSettings s;
    s.frame_period = milliseconds(5);
    s.max_viewers = max_viewers;
    view_ = std::make_unique<LiveView>(s);
    view_->setScene(R"({"robots":4,"groups":2})", 2);
    ViewHandlers h;
    h.state_json = [this] { return view_->stateJson(Clock::now()); };
    h.metrics_csv = [this] { return view_->metricsCsv(); };
    h.live = view_.get();
    if (control) {
      h.control = [this](OperatorAction a, std::optional<std::uint32_t> robot) {
        last_action_ = operatorActionName(a);
        if (robot) last_action_.append(" ").append(std::to_string(*robot));
        return ControlAnswer{200, R"({"ok":true})"};
      };
    }
    server_ = std::make_unique<ViewServer>(HttpEndpoint{"127.0.0.1", 0}, std::move(h), max_viewers, write_timeout_s);
    feeder_ = std::thread([this, robots] {
      for (std::uint64_t k = 0; !stop_; ++k) {
        view_->onFrame(swarm(k, robots), metrics(k), nullptr, Clock::now());
        steps_fed_ = k + 1;
        std::this_thread::sleep_for(milliseconds(2));
      }
    });
  }
  void TearDown() override {
    stop_ = true;
    if (feeder_.joinable()) feeder_.join();
    if (server_) server_->stop();
  }
  httplib::Client client() {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(5, 0);
    return c;
  }
  // Reads `frames` frame events from /events; returns their steps (empty on a refusal).
  std::vector<std::uint64_t> readFrames(int frames, int* status = nullptr) {
    std::vector<std::uint64_t> steps;
    std::string buffer;
    httplib::Client c = client();
    std::string content_type;
    int got_status = -1;
    auto res = c.Get(
        "/events",
        [&](const httplib::Response& r) {
          got_status = r.status;
          content_type = r.get_header_value("Content-Type");
          return true;
        },
        [&](const char* data, std::size_t len) {
          buffer.append(data, len);
          std::size_t pos;
          while ((pos = buffer.find("\n\n")) != std::string::npos) {
            const std::string event = buffer.substr(0, pos);
            buffer.erase(0, pos + 2);
            const std::size_t d = event.find("event: frame\ndata: ");
            if (d != std::string::npos) steps.push_back(nlohmann::json::parse(event.substr(d + 19))["frame"]["step"]);
          }
          return static_cast<int>(steps.size()) < frames;
        });
    (void)res;  // cancelled by the receiver once it has its frames
    if (status) *status = got_status;
    if (got_status == 200) {
      EXPECT_EQ(content_type, "text/event-stream");
    }
    return steps;
  }

  // A raw connection with a 4 KiB receive buffer that asks for /events and never reads: its fd,
  // or -1 when it cannot connect or send.
  int stalledViewer() const {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return -1;
    int small = 4096;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(server_->port());
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const std::string get = "GET /events HTTP/1.1\r\nHost: x\r\n\r\n";
    if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
        ::write(fd, get.data(), get.size()) != static_cast<ssize_t>(get.size())) {
      ::close(fd);
      return -1;
    }
    return fd;
  }

  std::unique_ptr<LiveView> view_;
  std::unique_ptr<ViewServer> server_;
  std::thread feeder_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> steps_fed_{0};
  std::string last_action_;
};

TEST_F(Served, RoutesAnswerWithTheirContentTypes) {
  start(2, false);
  httplib::Client c = client();
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(page->body, viewPage());
  EXPECT_NE(page->body.find("<canvas"), std::string::npos);
  // Nothing from elsewhere: no absolute URL is fetched by the page.
  EXPECT_EQ(page->body.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page->body.find("href=\"http"), std::string::npos);
  auto state = c.Get("/state.json");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 200);
  EXPECT_EQ(state->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(nlohmann::json::parse(state->body)["kind"], "live");
  auto csv = c.Get("/metrics.csv");
  ASSERT_TRUE(csv);
  EXPECT_EQ(csv->get_header_value("Content-Type"), "text/csv; charset=utf-8");
  EXPECT_EQ(csv->body.rfind("step,clusters,", 0), 0u);
  auto icon = c.Get("/favicon.ico");
  ASSERT_TRUE(icon);
  EXPECT_EQ(icon->status, 204);
  auto missing = c.Get("/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST_F(Served, EventsStreamFramesWithIncreasingSteps) {
  start(2, false);
  int status = 0;
  const auto steps = readFrames(10, &status);
  EXPECT_EQ(status, 200);
  ASSERT_EQ(steps.size(), 10u);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_GT(steps[i], steps[i - 1]);
}

TEST_F(Served, ViewersBeyondTheBoundAreRefused) {
  start(2, false);
  std::atomic<bool> hold{true};
  std::atomic<int> open{0};
  auto viewer = [&] {
    httplib::Client c = client();
    c.Get("/events", [&](const char*, std::size_t) {
      static thread_local bool counted = false;
      if (!counted) {
        counted = true;
        ++open;
      }
      return hold.load();
    });
  };
  std::thread a(viewer), b(viewer);
  while (open < 2) std::this_thread::sleep_for(milliseconds(5));
  EXPECT_EQ(view_->viewers(), 2u);
  httplib::Client c = client();
  auto refused = c.Get("/events");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 503);
  EXPECT_NE(refused->body.find("2 viewers"), std::string::npos) << refused->body;
  hold = false;
  a.join();
  b.join();
  EXPECT_EQ(view_->counters().viewers_refused, 1u);
}

TEST_F(Served, AViewerThatReadsNothingDoesNotHoldUpFramesOrOtherViewers) {
  start(3, false);
  const int fd = stalledViewer();  // asks for the stream and never reads a byte
  ASSERT_GE(fd, 0);
  const std::uint64_t fed_before = steps_fed_;
  const auto steps = readFrames(20);  // another viewer meanwhile
  ASSERT_EQ(steps.size(), 20u);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_GT(steps[i], steps[i - 1]);
  EXPECT_GT(steps_fed_.load(), fed_before + 20);  // the producer kept going
  ::close(fd);
}

TEST_F(Served, AViewerWhoseSocketIsFullLosesItsStreamAndNothingElseWaits) {
  // 4000 robots: frames of ~200 KB every 5 ms fill any socket buffer within a second.
  start(3, false, 4000, 1);
  const int fd = stalledViewer();
  ASSERT_GE(fd, 0);
  // Its stream opens, its writes block once the buffers are full, and after the write timeout
  // (1 s here) the server gives it up: the viewer count goes back to zero by itself.
  const auto until = Clock::now() + std::chrono::seconds(30);
  while (view_->viewers() == 0 && Clock::now() < until) std::this_thread::sleep_for(milliseconds(5));
  ASSERT_EQ(view_->viewers(), 1u);
  const std::uint64_t fed_before = steps_fed_;
  const auto steps = readFrames(5);  // another viewer is served meanwhile
  EXPECT_EQ(steps.size(), 5u);
  while (view_->viewers() > 0 && Clock::now() < until) std::this_thread::sleep_for(milliseconds(10));
  EXPECT_EQ(view_->viewers(), 0u) << "the stuck stream was never given up";
  EXPECT_GT(steps_fed_.load(), fed_before + 50);  // the producer never waited for it
  ::close(fd);
}

TEST_F(Served, ControlIsForbiddenWithoutAHandler) {
  start(1, false);
  httplib::Client c = client();
  auto res = c.Post("/control/pause", "", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 403);
  EXPECT_NE(res->body.find("--http-control"), std::string::npos);
}

TEST_F(Served, ControlRoutesReachTheHandler) {
  start(1, true);
  httplib::Client c = client();
  auto res = c.Post("/control/halt?robot=3", "", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(last_action_, "halt 3");
  res = c.Post("/control/halt", "", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(res->body.find("?robot=ID"), std::string::npos);
  res = c.Post("/control/explode", "", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404);
  res = c.Post("/control/end", "", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(last_action_, "end");
}

TEST(ViewServer, AnAddressInUseIsAClearError) {
  ViewHandlers h;
  h.state_json = [] { return std::string("{}"); };
  h.metrics_csv = [] { return std::string(); };
  ViewServer first(HttpEndpoint{"127.0.0.1", 0}, h, 1);
  try {
    ViewServer second(HttpEndpoint{"127.0.0.1", first.port()}, h, 1);
    ADD_FAILURE() << "a second server bound port " << first.port();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grf::view
