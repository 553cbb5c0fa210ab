// grf-view RUN_DIR: replays a finished run (its scenario.yaml, trajectory.csv and metrics.csv)
// in the same page as the live view of grf-monitor --http, until stopped.
#include <CLI/CLI.hpp>
#include <chrono>
#include <exception>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>

#include "grf/app/app.hpp"
#include "grf/app/signals.hpp"
#include "grf/cli_counts.hpp"
#include "grf/install_paths.hpp"
#include "grf/view/http_endpoint.hpp"
#include "grf/view/recorded_run.hpp"
#include "grf/view/view_json.hpp"
#include "view_server.hpp"

namespace {

std::string replayState(const grf::view::RecordedRun& run, const std::string& scene) {
  std::string frame;
  run.appendFrame(frame, 0);
  return "{\"kind\":\"replay\",\"scene\":" + scene + ",\"frame\":" + frame +
         ",\"metrics\":null,\"agents\":[],\"control\":{\"enabled\":false,\"paused\":false,\"halted\":[],\"actions\":[]}"
         ",\"run\":{\"ended\":true,\"recorded\":" +
         std::to_string(run.frameCount()) +
         ",\"viewers\":0,\"max_viewers\":0},\"replay\":{\"first_step\":" + std::to_string(run.firstStep()) +
         ",\"last_step\":" + std::to_string(run.lastStep()) + ",\"stride\":" + std::to_string(run.stride()) + "}}";
}

int run(int argc, char** argv) {
  constexpr const char* kProgram = "grf-view";
  CLI::App app{"grf-view: replay a finished run in a browser (the page of grf-monitor --http)"};
  app.footer("Exit code: 0 stopped by SIGINT or SIGTERM, 2 bad arguments or a run directory that cannot be read.");
  app.set_version_flag("--version", grf::versionLine(kProgram));
  std::string dir, http = "127.0.0.1:8081", log_level;
  double duration_s = 0.0;
  app.add_option("run_dir", dir, "A run's output directory (scenario.yaml, trajectory.csv, metrics.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--http", http, "Serve at [ADDRESS:]PORT (default 127.0.0.1:8081; port 0: any free port)");
  app.add_option("--duration-s", duration_s, "Stop after this many seconds (0: until SIGINT or SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  grf::app::addLogLevelOption(app, log_level);
  if (const auto rc = grf::cli::parse(app, argc, argv, kProgram)) return *rc;
  if (const auto rc = grf::app::start(kProgram, log_level)) return *rc;
  try {
    const grf::view::HttpEndpoint at = grf::view::parseHttpEndpoint(http);
    const grf::view::RecordedRun recorded = grf::view::RecordedRun::load(dir);
    const std::string scene = grf::view::sceneJson(recorded.scenario(), recorded.scenario().name,
                                                   grf::view::modeName(recorded.scenario().run.mode));
    const std::string state = replayState(recorded, scene);
    grf::view::ViewHandlers h;
    h.state_json = [&state] { return std::string(state); };
    h.metrics_csv = [&] { return recorded.metricsCsv(); };
    h.replay_frames = [&](std::uint64_t from, std::uint32_t count, std::uint64_t stride) {
      return recorded.framesJson(from, count, stride);
    };
    grf::view::ViewServer server(at, std::move(h), 0);
    spdlog::info("replay of {} ({} robots, steps {} to {}, {} frames): {}", dir, recorded.robots(),
                 recorded.firstStep(), recorded.lastStep(), recorded.frameCount(), server.url());
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    while (!grf::app::stopRequested() && (duration_s == 0.0 || std::chrono::steady_clock::now() < until)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    server.stop();
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return grf::app::guardedMain(argc, argv, run); }
