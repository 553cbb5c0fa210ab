// What a live view holds and hands to viewers (grf/view/live_view.hpp): frames bounded in rate,
// the latest one to a slow viewer, the end, the history, the viewer bound, the control state.
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "grf/view/live_view.hpp"
#include "grf/view/view_json.hpp"

namespace grf::view {
namespace {

using std::chrono::milliseconds;

SwarmState swarm(std::uint64_t step, std::uint32_t n = 3) {
  SwarmState s;
  s.step = step;
  for (std::uint32_t i = 0; i < n; ++i) s.robots.push_back(RobotState{i, 0, {0.1 * i, 0.01 * step}, {0, 0}});
  return s;
}

SwarmMetrics metrics(std::uint64_t step, int clusters) {
  SwarmMetrics m;
  m.step = step;
  m.clusters = clusters;
  m.group_clusters = {clusters};
  m.group_cohesion = {0.5};
  m.group_velocity_error = {0.1};
  return m;
}

// The frame events in SSE text, as JSON objects.
std::vector<nlohmann::json> frames(const std::string& sse) {
  std::vector<nlohmann::json> out;
  std::size_t pos = 0;
  while ((pos = sse.find("event: frame\ndata: ", pos)) != std::string::npos) {
    pos += 19;
    const std::size_t end = sse.find('\n', pos);
    out.push_back(nlohmann::json::parse(sse.substr(pos, end - pos)));
  }
  return out;
}

std::unique_ptr<LiveView> makeView(milliseconds period = milliseconds(50), unsigned viewers = 2) {
  LiveViewSettings s;
  s.frame_period = period;
  s.max_viewers = viewers;
  s.history_rows = 5;
  auto v = std::make_unique<LiveView>(s);
  v->setScene(R"({"robots":3})", 1);
  return v;
}

TEST(LiveView, FramesFasterThanThePeriodAreCoalescedToTheLatest) {
  const auto view = makeView();
  LiveView& v = *view;
  const Clock::time_point t0 = Clock::now();
  v.onFrame(swarm(0), metrics(0, 3), nullptr, t0);  // the first is sent at once
  for (std::uint64_t k = 1; k <= 9; ++k) v.onFrame(swarm(k), metrics(k, 2), nullptr, t0 + milliseconds(k));
  EXPECT_EQ(v.counters().frames_offered, 10u);
  EXPECT_EQ(v.counters().frames_encoded, 1u);
  v.flush(t0 + milliseconds(20));  // not due yet
  EXPECT_EQ(v.counters().frames_encoded, 1u);
  v.flush(t0 + milliseconds(60));  // due: the latest pending one
  EXPECT_EQ(v.counters().frames_encoded, 2u);
  LiveView::Cursor c;
  std::string out;
  ASSERT_TRUE(v.nextEvents(c, out, milliseconds(0)));
  const auto f = frames(out);
  ASSERT_EQ(f.size(), 1u);  // a viewer that comes now gets the latest frame only
  EXPECT_EQ(f[0]["frame"]["step"], 9);
  EXPECT_EQ(f[0]["metrics"]["clusters"], 2);
}

TEST(LiveView, SlowerFramesAreEachSentAndASlowViewerSkipsToTheLatest) {
  const auto view = makeView(milliseconds(10));
  LiveView& v = *view;
  LiveView::Cursor fast, slow;
  const Clock::time_point t0 = Clock::now();
  std::vector<std::uint64_t> fast_steps;
  for (std::uint64_t k = 0; k < 5; ++k) {
    v.onFrame(swarm(k), metrics(k, 3), nullptr, t0 + milliseconds(20 * k));
    std::string out;
    ASSERT_TRUE(v.nextEvents(fast, out, milliseconds(0)));
    for (const auto& f : frames(out)) fast_steps.push_back(f["frame"]["step"]);
  }
  EXPECT_EQ(fast_steps, (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
  std::string out;
  ASSERT_TRUE(v.nextEvents(slow, out, milliseconds(0)));  // read nothing until now
  const auto f = frames(out);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0]["frame"]["step"], 4);
}

TEST(LiveView, NothingNewWaitsThenReturnsEmpty) {
  const auto view = makeView();
  LiveView& v = *view;
  LiveView::Cursor c;
  std::string out;
  EXPECT_TRUE(v.nextEvents(c, out, milliseconds(20)));
  EXPECT_TRUE(out.empty());
}

TEST(LiveView, EndSendsThePendingFrameThenAnEndEvent) {
  const auto view = makeView();
  LiveView& v = *view;
  const Clock::time_point t0 = Clock::now();
  v.onFrame(swarm(0), metrics(0, 3), nullptr, t0);
  v.onFrame(swarm(1), metrics(1, 1), nullptr, t0 + milliseconds(1));  // pending
  LiveView::Cursor c;
  std::string out;
  ASSERT_TRUE(v.nextEvents(c, out, milliseconds(0)));
  v.end(1);
  out.clear();
  EXPECT_FALSE(v.nextEvents(c, out, milliseconds(0)));  // over
  const auto f = frames(out);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0]["frame"]["step"], 1);
  EXPECT_NE(out.find("event: end\ndata: {\"step\":1}"), std::string::npos) << out;
  EXPECT_TRUE(nlohmann::json::parse(v.stateJson(Clock::now()))["run"]["ended"].get<bool>());
}

TEST(LiveView, StateJsonIsWhatIsKnownNow) {
  const auto view = makeView();
  LiveView& v = *view;
  auto j = nlohmann::json::parse(v.stateJson(Clock::now()));
  EXPECT_EQ(j["kind"], "live");
  EXPECT_TRUE(j["frame"].is_null());
  EXPECT_EQ(j["scene"]["robots"], 3);
  const Clock::time_point t0 = Clock::now();
  v.onFrame(swarm(0), metrics(0, 3), nullptr, t0);
  std::vector<bool> stale{false, true, false};
  v.onFrame(swarm(1), metrics(1, 2), &stale, t0 + milliseconds(1));  // pending, not yet due
  j = nlohmann::json::parse(v.stateJson(t0 + milliseconds(2)));
  EXPECT_EQ(j["frame"]["step"], 1);  // not the last one sent: the last one known
  EXPECT_EQ(j["frame"]["stale"], (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(j["metrics"]["clusters"], 2);
  EXPECT_EQ(j["run"]["recorded"], 2);
  EXPECT_EQ(j["run"]["max_viewers"], 2);
}

TEST(LiveView, MetricsHistoryKeepsTheLastRowsUnderTheFileHeader) {
  const auto view = makeView();
  LiveView& v = *view;
  for (std::uint64_t k = 0; k < 8; ++k) v.onFrame(swarm(k), metrics(k, 3), nullptr, Clock::now());
  const std::string csv = v.metricsCsv();
  EXPECT_EQ(csv.rfind("step,clusters,cohesion,velocity_error,collisions,clusters_g0,", 0), 0u) << csv;
  int rows = 0;
  for (char ch : csv) rows += ch == '\n' ? 1 : 0;
  EXPECT_EQ(rows, 1 + 5);                            // the header and the last 5 rows
  EXPECT_NE(csv.find("\n3,3,"), std::string::npos);  // steps 3 to 7 kept
  EXPECT_EQ(csv.find("\n2,3,"), std::string::npos);
}

TEST(LiveView, ViewersAreBounded) {
  const auto view = makeView(milliseconds(50), 2);
  LiveView& v = *view;
  EXPECT_TRUE(v.tryOpenViewer());
  EXPECT_TRUE(v.tryOpenViewer());
  EXPECT_FALSE(v.tryOpenViewer());
  EXPECT_EQ(v.counters().viewers_refused, 1u);
  v.closeViewer();
  EXPECT_TRUE(v.tryOpenViewer());
  EXPECT_EQ(v.viewers(), 2u);
}

TEST(LiveView, AgentsEventsAreBoundedInRateButControlChangesGoAtOnce) {
  const auto view = makeView();
  LiveView& v = *view;
  LiveView::Cursor c;
  std::string out;
  const Clock::time_point t0 = Clock::now();
  AgentHealth a;
  a.id = 0;
  a.heard = true;
  a.state = AgentState::Running;
  a.last_step = 7;
  a.heard_at = t0;
  v.onAgents({a}, t0);
  ASSERT_TRUE(v.nextEvents(c, out, milliseconds(0)));
  ASSERT_NE(out.find("event: agents"), std::string::npos);
  out.clear();
  v.onAgents({a}, t0 + milliseconds(100));  // within the agents period: no event
  ASSERT_TRUE(v.nextEvents(c, out, milliseconds(0)));
  EXPECT_TRUE(out.empty()) << out;
  ControlView ctl;
  ctl.enabled = true;
  ctl.paused = true;
  ctl.halted = {0};
  v.onControl(ctl, t0 + milliseconds(150));  // changed: at once
  ASSERT_TRUE(v.nextEvents(c, out, milliseconds(0)));
  const std::size_t data = out.find("data: ");
  ASSERT_NE(data, std::string::npos) << out;
  const auto j = nlohmann::json::parse(out.substr(data + 6, out.find('\n', data) - data - 6));
  EXPECT_TRUE(j["control"]["paused"].get<bool>());
  EXPECT_EQ(j["control"]["halted"], (std::vector<int>{0}));
  EXPECT_EQ(j["agents"][0]["state"], "running");
  EXPECT_EQ(j["agents"][0]["last_step"], 7);
}

TEST(LiveView, CloseEndsEveryStream) {
  const auto view = makeView();
  LiveView& v = *view;
  LiveView::Cursor c;
  std::string out;
  v.close();
  EXPECT_FALSE(v.nextEvents(c, out, milliseconds(1000)));
}

}  // namespace
}  // namespace grf::view
