#pragma once
// The JSON pieces of the view protocol (view/PROTOCOL.md), written with fmt: the scene (what
// does not change during a run), a frame, one step's metrics. Positions and velocities are
// rounded to 0.1 mm: the page draws pixels, and 300 robots at 20 Hz stay under 10 KB a frame.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "grf/metrics.hpp"
#include "grf/scenario.hpp"
#include "grf/types.hpp"

namespace grf::view {

/// The scene object; `mode` is "lockstep", "realtime", "bridge" or "onboard".
std::string sceneJson(const Scenario& s, std::string_view run_id, std::string_view mode);
/// "lockstep", "realtime", "bridge" (the protocol's names).
std::string_view modeName(RunMode m);

/// A frame object (step, x, y, vx, vy, stale); `stale` may be null (none stale).
void appendFrameJson(std::string& out, const SwarmState& s, const std::vector<bool>* stale);
/// A metrics object (step, clusters, cohesion, velocity_error, collisions).
void appendMetricsJson(std::string& out, const SwarmMetrics& m);
/// A JSON string literal of `text` (quotes and escapes included).
void appendJsonString(std::string& out, std::string_view text);

}  // namespace grf::view
