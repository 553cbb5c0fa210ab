#include "grf/view/view_json.hpp"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

namespace grf::view {

namespace {

// 4 decimals, no "-0", and null for what JSON cannot hold (a NaN never reaches a frame: the
// inputs are validated; this keeps the document valid whatever happens).
void appendNumber(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  const double scale = decimals == 4 ? 1e4 : 1e6;
  double r = std::round(v * scale) / scale;
  if (r == 0.0) r = 0.0;
  fmt::format_to(std::back_inserter(out), "{}", r);
}

template <class Get>
void appendArray(std::string& out, const char* key, std::size_t n, Get get) {
  out += '"';
  out += key;
  out += "\":[";
  for (std::size_t i = 0; i < n; ++i) {
    if (i) out += ',';
    get(i);
  }
  out += ']';
}

}  // namespace

std::string_view modeName(RunMode m) {
  switch (m) {
    case RunMode::LockStep: return "lockstep";
    case RunMode::RealTime: return "realtime";
    case RunMode::Bridge: return "bridge";
  }
  return "lockstep";
}

void appendJsonString(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(c));
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

std::string sceneJson(const Scenario& s, std::string_view run_id, std::string_view mode) {
  std::string out = "{\"name\":";
  appendJsonString(out, s.name);
  out += ",\"run_id\":";
  appendJsonString(out, run_id);
  out += ",\"mode\":";
  appendJsonString(out, mode);
  fmt::format_to(std::back_inserter(out), ",\"steps\":{},\"dt\":{},\"rate_hz\":{},\"robots\":{},\"groups\":{},",
                 s.steps, s.model.dt, s.run.rate_hz, s.robotCount(), s.groupCount());
  std::vector<std::uint32_t> group_of;
  for (std::uint32_t g = 0; g < s.groupCount(); ++g) group_of.insert(group_of.end(), s.group_sizes[g], g);
  appendArray(out, "group_of", group_of.size(),
              [&](std::size_t i) { fmt::format_to(std::back_inserter(out), "{}", group_of[i]); });
  out += ",\"half_width\":";
  appendNumber(out, s.arena_half_width, 6);
  out += ',';
  appendArray(out, "segments", s.obstacles.segments.size(), [&](std::size_t i) {
    const Segment& g = s.obstacles.segments[i];
    out += '[';
    appendNumber(out, g.a.x, 6);
    out += ',';
    appendNumber(out, g.a.y, 6);
    out += ',';
    appendNumber(out, g.b.x, 6);
    out += ',';
    appendNumber(out, g.b.y, 6);
    out += ']';
  });
  out += ',';
  appendArray(out, "circles", s.obstacles.circles.size(), [&](std::size_t i) {
    const Circle& c = s.obstacles.circles[i];
    out += '[';
    appendNumber(out, c.centre.x, 6);
    out += ',';
    appendNumber(out, c.centre.y, 6);
    out += ',';
    appendNumber(out, c.radius, 6);
    out += ']';
  });
  out += ",\"robot_radius\":";
  appendNumber(out, s.metrics.robot_radius, 6);
  out += ",\"sensing_range\":";
  appendNumber(out, s.model.sensing_range, 6);
  out += '}';
  return out;
}

void appendFrameJson(std::string& out, const SwarmState& s, const std::vector<bool>* stale) {
  const std::size_t n = s.robots.size();
  fmt::format_to(std::back_inserter(out), "{{\"step\":{},", s.step);
  appendArray(out, "x", n, [&](std::size_t i) { appendNumber(out, s.robots[i].position.x, 4); });
  out += ',';
  appendArray(out, "y", n, [&](std::size_t i) { appendNumber(out, s.robots[i].position.y, 4); });
  out += ',';
  appendArray(out, "vx", n, [&](std::size_t i) { appendNumber(out, s.robots[i].velocity.x, 4); });
  out += ',';
  appendArray(out, "vy", n, [&](std::size_t i) { appendNumber(out, s.robots[i].velocity.y, 4); });
  out += ',';
  appendArray(out, "stale", n, [&](std::size_t i) { out += stale && i < stale->size() && (*stale)[i] ? '1' : '0'; });
  out += '}';
}

void appendMetricsJson(std::string& out, const SwarmMetrics& m) {
  fmt::format_to(std::back_inserter(out), "{{\"step\":{},\"clusters\":{},\"cohesion\":", m.step, m.clusters);
  appendNumber(out, m.cohesion, 6);
  out += ",\"velocity_error\":";
  appendNumber(out, m.velocity_error, 6);
  fmt::format_to(std::back_inserter(out), ",\"collisions\":{}}}", m.collisions);
}

}  // namespace grf::view
