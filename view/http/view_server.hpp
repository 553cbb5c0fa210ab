#pragma once
// The view's HTTP server (view/PROTOCOL.md) on cpp-httplib, shared by grf-monitor --http (live)
// and grf-view (replay): the page, /state.json, /metrics.csv, and either /events (live) or
// /replay/frames (replay), and the operator's /control/* routes when given a handler.
// It runs in threads of its own (one per connection, from a pool sized for max_viewers streams
// and a few requests besides); nothing it does waits on the process it serves.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "grf/operator.hpp"
#include "grf/view/http_endpoint.hpp"
#include "grf/view/live_view.hpp"

namespace grf::view {

/// An operator request's answer: HTTP status and its text.
struct ControlAnswer {
  int status = 200;
  std::string body;
};

struct ViewHandlers {
  std::function<std::string()> state_json;
  std::function<std::string()> metrics_csv;
  LiveView* live = nullptr;  ///< set: GET /events streams it
  /// Set (replay): GET /replay/frames?from=&count=&stride=.
  std::function<std::string(std::uint64_t from, std::uint32_t count, std::uint64_t stride)> replay_frames;
  /// Set: POST /control/<action>[?robot=N] calls it; unset: 403.
  std::function<ControlAnswer(OperatorAction action, std::optional<std::uint32_t> robot)> control;
};

/// The page (view/web/view.html), compiled in.
const std::string& viewPage();

class ViewServer {
 public:
  /// Binds to `at` now (throws std::runtime_error naming the address when it cannot) and serves
  /// from a thread of its own until stop() or destruction.
  /// `write_timeout_s`: a viewer whose socket takes nothing for this long loses its stream (and
  /// its thread comes back to the pool).
  ViewServer(const HttpEndpoint& at, ViewHandlers handlers, unsigned max_viewers, int write_timeout_s = 5);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  std::uint16_t port() const;
  std::string url() const;
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grf::view
