#pragma once
// What a live view shows, between the monitor (which records frames, hears agents and the
// world) and the HTTP threads that serve viewers (view/PROTOCOL.md). DDS-free and thread-safe.
//
// The rate is bounded where the monitor hands over: a frame is encoded at most once per
// frame_period (a fast lock-step run is seen at that rate, its latest step), and every viewer
// reads the latest encoded frame when it is ready for one. A slow viewer skips frames; it never
// holds up the monitor, which only ever takes this object's lock for a copy or an encoding.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "grf/agent_state.hpp"
#include "grf/metrics.hpp"
#include "grf/types.hpp"

namespace grf::view {

using Clock = std::chrono::steady_clock;

/// One agent as grf/status last told it.
struct AgentHealth {
  std::uint32_t id = 0;
  std::uint32_t group = 0;
  bool heard = false;  ///< false: never heard (state "unknown")
  AgentState state = AgentState::Starting;
  std::uint64_t last_step = 0;
  double sampler_mean_us = 0.0;
  double sampler_max_us = 0.0;
  std::uint64_t rejected = 0;
  Clock::time_point heard_at{};
};

/// The operator's side: whether actions are enabled here, and what the world says holds.
struct ControlView {
  bool enabled = false;
  bool paused = false;
  std::uint64_t paused_step = 0;  ///< paused: the step the run holds at
  std::vector<std::uint32_t> halted;
  std::vector<std::string> actions;  ///< allowed ([] when not enabled)
  bool operator==(const ControlView&) const = default;
};

struct LiveViewSettings {
  std::chrono::milliseconds frame_period{50};
  std::chrono::milliseconds agents_period{500};
  std::size_t history_rows = 20000;  ///< rows of GET /metrics.csv kept (the file has them all)
  unsigned max_viewers = 8;          ///< open /events streams
};

struct LiveViewCounters {
  std::uint64_t frames_offered = 0;  ///< frames the monitor recorded
  std::uint64_t frames_encoded = 0;  ///< ... encoded for viewers (at most one per frame_period)
  std::uint64_t viewers_refused = 0;
};

class LiveView {
 public:
  explicit LiveView(LiveViewSettings settings);

  /// The scene (view_json.hpp's sceneJson) and the group count (metrics columns); before frames.
  void setScene(std::string scene_json, std::uint32_t groups);
  /// A recorded frame and its metrics: kept in the history; encoded now when a frame is due,
  /// else kept as the pending latest (flush() encodes it once due).
  void onFrame(const SwarmState& s, const SwarmMetrics& m, const std::vector<bool>* stale, Clock::time_point now);
  /// The pending frame, once due (call periodically, e.g. from the monitor's loop).
  void flush(Clock::time_point now);
  /// The agents' health; an agents event goes out every agents_period.
  void onAgents(const std::vector<AgentHealth>& agents, Clock::time_point now);
  /// The operator's state; an agents event goes out at once when it changed.
  void onControl(const ControlView& c, Clock::time_point now);
  /// The run is over at `step`: the last frame goes out, then an end event; streams then close.
  void end(std::uint64_t step);
  /// The server stops: every stream closes.
  void close();

  std::string stateJson(Clock::time_point now);
  std::string metricsCsv() const;

  /// One viewer's position in the event stream.
  struct Cursor {
    std::uint64_t frame = 0;
    std::uint64_t agents = 0;
    bool end_sent = false;
  };
  /// Appends to `out` the SSE text of what is newer than `cursor` (the latest frame, the latest
  /// agents), waiting up to `timeout` for something; an empty `out` then means nothing new.
  /// Returns false when the stream is over (its end event is in `out`, or the view closed).
  bool nextEvents(Cursor& cursor, std::string& out, std::chrono::milliseconds timeout);

  /// A new /events stream, within max_viewers (false: refused); closeViewer when it ends.
  bool tryOpenViewer();
  void closeViewer();
  unsigned viewers() const;
  unsigned maxViewers() const { return settings_.max_viewers; }
  LiveViewCounters counters() const;

 private:
  void encodePendingLocked(Clock::time_point now);
  void encodeAgentsLocked(Clock::time_point now);
  std::string agentsJsonLocked(Clock::time_point now) const;
  std::string controlJsonLocked() const;
  std::string runJsonLocked() const;

  LiveViewSettings settings_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::string scene_ = "null";
  std::uint32_t groups_ = 0;

  // The latest frame: pending (copied, not encoded) until due, then encoded once.
  SwarmState pending_state_;
  SwarmMetrics pending_metrics_;
  std::vector<bool> pending_stale_;
  bool pending_ = false;
  bool any_frame_ = false;
  std::optional<Clock::time_point> last_encoded_;
  std::string frame_json_ = "null", metrics_json_ = "null";
  std::string frame_event_;  // SSE text of the latest encoded frame
  std::uint64_t frame_seq_ = 0;
  std::uint64_t recorded_ = 0;

  std::vector<AgentHealth> agents_;
  ControlView control_;
  std::optional<Clock::time_point> last_agents_;
  std::string agents_event_;
  std::uint64_t agents_seq_ = 0;

  std::deque<std::string> history_;  // metrics.csv rows
  std::optional<std::uint64_t> ended_at_;
  bool closed_ = false;
  unsigned viewers_ = 0;
  LiveViewCounters counters_;
};

}  // namespace grf::view
