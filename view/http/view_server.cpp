#include "view_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <charconv>
#include <stdexcept>
#include <thread>

namespace grf::view {

namespace {

constexpr const char* kJson = "application/json";
constexpr const char* kText = "text/plain; charset=utf-8";
constexpr unsigned kRequestThreads = 4;  // beyond the streams: the page, state.json, metrics.csv, a refusal

template <class Int>
bool queryInt(const httplib::Request& req, const char* key, Int& out) {
  if (!req.has_param(key)) return false;
  const std::string v = req.get_param_value(key);
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  return ec == std::errc() && end == v.data() + v.size();
}

}  // namespace

struct ViewServer::Impl {
  HttpEndpoint at;
  ViewHandlers handlers;
  httplib::Server server;
  std::thread thread;
  int port = 0;
};

ViewServer::ViewServer(const HttpEndpoint& at, ViewHandlers handlers, unsigned max_viewers, int write_timeout_s)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.at = at;
  im.handlers = std::move(handlers);
  httplib::Server& svr = im.server;
  const unsigned threads = max_viewers + kRequestThreads;
  svr.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  // SO_REUSEADDR only: httplib's default SO_REUSEPORT would let a second server bind the same
  // port and share its connections, where a clear "address in use" is wanted.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  svr.set_keep_alive_timeout(2);
  svr.set_write_timeout(write_timeout_s, 0);

  svr.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(viewPage(), "text/html; charset=utf-8");
  });
  svr.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  svr.Get("/state.json", [&im](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(im.handlers.state_json(), kJson);
  });
  svr.Get("/metrics.csv", [&im](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(im.handlers.metrics_csv(), "text/csv; charset=utf-8");
  });
  if (im.handlers.live) {
    LiveView* live = im.handlers.live;
    svr.Get("/events", [live](const httplib::Request&, httplib::Response& res) {
      if (!live->tryOpenViewer()) {
        res.status = 503;
        res.set_content("this view already serves its " + std::to_string(live->maxViewers()) +
                            " viewers (grf-monitor --http-max-viewers)\n",
                        kText);
        return;
      }
      res.set_header("Cache-Control", "no-store");
      res.set_header("X-Accel-Buffering", "no");
      auto cursor = std::make_shared<LiveView::Cursor>();
      res.set_chunked_content_provider(
          "text/event-stream",
          [live, cursor](std::size_t, httplib::DataSink& sink) {
            std::string out = "retry: 1000\n\n";
            bool open = true;
            while (open) {
              open = live->nextEvents(*cursor, out, std::chrono::milliseconds(1000));
              if (out.empty()) out = ": keep-alive\n\n";  // notices a viewer that left
              if (!sink.write(out.data(), out.size())) return false;
              out.clear();
            }
            sink.done();
            return true;
          },
          [live](bool) { live->closeViewer(); });
    });
  }
  if (im.handlers.replay_frames) {
    svr.Get("/replay/frames", [&im](const httplib::Request& req, httplib::Response& res) {
      std::uint64_t from = 0, stride = 1;
      std::uint32_t count = 0;
      if (!queryInt(req, "from", from) || !queryInt(req, "count", count) ||
          (req.has_param("stride") && !queryInt(req, "stride", stride)) || count == 0 || count > 1000 || stride == 0) {
        res.status = 400;
        res.set_content("expected from=STEP&count=N&stride=S with 1 <= N <= 1000 and S >= 1\n", kText);
        return;
      }
      res.set_content(im.handlers.replay_frames(from, count, stride), kJson);
    });
  }
  svr.Post(R"(/control/([a-z]+))", [&im](const httplib::Request& req, httplib::Response& res) {
    if (!im.handlers.control) {
      res.status = 403;
      res.set_content("this view is read-only: start grf-monitor with --http-control to allow operator actions\n",
                      kText);
      return;
    }
    const auto action = parseOperatorAction(req.matches[1].str());
    if (!action) {
      res.status = 404;
      res.set_content("no such action '" + req.matches[1].str() + "' (pause, resume, halt, release, end)\n", kText);
      return;
    }
    std::optional<std::uint32_t> robot;
    if (actsOnRobot(*action)) {
      std::uint32_t id = 0;
      if (!queryInt(req, "robot", id)) {
        res.status = 400;
        res.set_content(std::string(operatorActionName(*action)) + " needs ?robot=ID\n", kText);
        return;
      }
      robot = id;
    }
    const ControlAnswer a = im.handlers.control(*action, robot);
    res.status = a.status;
    res.set_content(a.body, a.status == 200 ? kJson : kText);
  });

  im.port = at.port == 0 ? svr.bind_to_any_port(at.address) : (svr.bind_to_port(at.address, at.port) ? at.port : -1);
  if (im.port <= 0) {
    throw std::runtime_error("cannot serve the view at " + at.address + ":" + std::to_string(at.port) +
                             " (address in use, or not one of this host's)");
  }
  im.thread = std::thread([&svr] { svr.listen_after_bind(); });
  // Until it runs, stop() would do nothing (httplib 0.11 checks is_running), and accept() would
  // then block the join forever.
  while (!svr.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

ViewServer::~ViewServer() { stop(); }

void ViewServer::stop() {
  if (!impl_ || !impl_->thread.joinable()) return;
  if (impl_->handlers.live) impl_->handlers.live->close();  // streams end, their threads come back
  impl_->server.stop();
  impl_->thread.join();
}

std::uint16_t ViewServer::port() const { return static_cast<std::uint16_t>(impl_->port); }

std::string ViewServer::url() const { return impl_->at.url(port()); }

}  // namespace grf::view
