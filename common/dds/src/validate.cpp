#include "grf/dds/validate.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "grf/controller.hpp"

namespace grf::dds {

const char* rejectName(Reject r) {
  switch (r) {
    case Reject::None: return "accepted";
    case Reject::NonFinite: return "non-finite number";
    case Reject::UnknownId: return "unknown robot id";
    case Reject::UnknownGroup: return "unknown or wrong group";
    case Reject::Oversize: return "sequence over its bound";
    case Reject::StaleStep: return "step not going forward";
    case Reject::Duplicate: return "neighbours unsorted, duplicated or self";
    case Reject::Invalid: return "invalid value";
    case Reject::ForeignWriter: return "robot id not its writer's robot";
  }
  return "?";
}

void RejectCounters::add(Reject r) {
  ++received;
  if (r == Reject::None) return;
  ++rejected;
  switch (r) {
    case Reject::NonFinite: ++non_finite; break;
    case Reject::UnknownId: ++unknown_id; break;
    case Reject::UnknownGroup: ++unknown_group; break;
    case Reject::Oversize: ++oversize; break;
    case Reject::StaleStep: ++stale_step; break;
    case Reject::Duplicate: ++duplicate; break;
    case Reject::Invalid: ++invalid; break;
    case Reject::ForeignWriter: ++foreign_writer; break;
    case Reject::None: break;
  }
}

RejectCounters& RejectCounters::operator+=(const RejectCounters& o) {
  received += o.received;
  rejected += o.rejected;
  non_finite += o.non_finite;
  unknown_id += o.unknown_id;
  unknown_group += o.unknown_group;
  oversize += o.oversize;
  stale_step += o.stale_step;
  duplicate += o.duplicate;
  invalid += o.invalid;
  foreign_writer += o.foreign_writer;
  return *this;
}

std::string RejectCounters::summary() const {
  std::string s = "received " + std::to_string(received) + ", rejected " + std::to_string(rejected);
  std::string parts;
  auto part = [&](const char* name, std::uint64_t v) {
    if (v == 0) return;
    if (!parts.empty()) parts += ", ";
    parts += std::string(name) + " " + std::to_string(v);
  };
  part("non-finite", non_finite);
  part("unknown-id", unknown_id);
  part("unknown-group", unknown_group);
  part("oversize", oversize);
  part("stale-step", stale_step);
  part("duplicate", duplicate);
  part("invalid", invalid);
  part("foreign-writer", foreign_writer);
  if (!parts.empty()) s += " (" + parts + ")";
  return s;
}

SwarmShape SwarmShape::of(const Scenario& s) {
  SwarmShape shape;
  shape.robots = s.robotCount();
  shape.groups = s.groupCount();
  shape.group_of = s.groupOfRobots();
  shape.message_size = maxControllerMessage(s);
  return shape;
}

namespace {

bool finite(double v) { return std::isfinite(v); }

bool groupOk(const SwarmShape& shape, std::uint32_t id, std::uint32_t group) {
  return group < shape.groups && id < shape.group_of.size() && shape.group_of[id] == group;
}

Reject checkSegments(const std::vector<grf_msgs::Segment>& segs) {
  for (const auto& g : segs) {
    if (!finite(g.ax()) || !finite(g.ay()) || !finite(g.bx()) || !finite(g.by())) return Reject::NonFinite;
  }
  return Reject::None;
}

// A controller message: within its bound, of the controller's size or empty, finite.
Reject checkMessage(const std::vector<double>& m, const SwarmShape& shape) {
  if (m.size() > grf_msgs::MAX_CONTROLLER_MESSAGE) return Reject::Oversize;
  if (!m.empty() && m.size() != shape.message_size) return Reject::Invalid;
  for (const double v : m) {
    if (!finite(v)) return Reject::NonFinite;
  }
  return Reject::None;
}

Reject checkCircles(const std::vector<grf_msgs::Circle>& circles) {
  for (const auto& c : circles) {
    if (!finite(c.cx()) || !finite(c.cy()) || !finite(c.radius())) return Reject::NonFinite;
    if (c.radius() < 0.0) return Reject::Invalid;
  }
  return Reject::None;
}

}  // namespace

Reject checkSensing(const grf_msgs::Sensing& s, const SwarmShape& shape, std::uint32_t self_id) {
  if (s.neighbours().size() > grf_msgs::MAX_NEIGHBOURS || s.messages().size() > grf_msgs::MAX_SENSED_MESSAGES ||
      s.segments().size() > grf_msgs::MAX_SENSED_SEGMENTS || s.circles().size() > grf_msgs::MAX_SENSED_CIRCLES) {
    return Reject::Oversize;
  }
  if (s.robot_id() != self_id || !shape.knownId(s.robot_id())) return Reject::UnknownId;
  if (s.extra_copies() > grf_msgs::MAX_EXTRA_COPIES) return Reject::Invalid;
  if (!finite(s.vx()) || !finite(s.vy()) || !finite(s.x()) || !finite(s.y())) return Reject::NonFinite;
  std::int64_t previous = -1;
  std::size_t message_doubles = 0;
  for (const auto& n : s.neighbours()) {
    if (!shape.knownId(n.id())) return Reject::UnknownId;
    if (n.id() == self_id || static_cast<std::int64_t>(n.id()) <= previous) return Reject::Duplicate;
    previous = n.id();
    if (!groupOk(shape, n.id(), n.group())) return Reject::UnknownGroup;
    if (!finite(n.rx()) || !finite(n.ry()) || !finite(n.rvx()) || !finite(n.rvy())) return Reject::NonFinite;
    // Each message is empty or of the controller's size, and together they fill messages.
    if (n.message_size() > grf_msgs::MAX_CONTROLLER_MESSAGE) return Reject::Oversize;
    if (n.message_size() != 0 && n.message_size() != shape.message_size) return Reject::Invalid;
    message_doubles += n.message_size();
  }
  if (message_doubles != s.messages().size()) return Reject::Invalid;
  for (const double v : s.messages()) {
    if (!finite(v)) return Reject::NonFinite;
  }
  if (Reject r = checkSegments(s.segments()); r != Reject::None) return r;
  return checkCircles(s.circles());
}

Reject checkCommand(const grf_msgs::VelocityCommand& c, const SwarmShape& shape) {
  if (!shape.knownId(c.robot_id())) return Reject::UnknownId;
  if (!finite(c.vx()) || !finite(c.vy())) return Reject::NonFinite;
  return checkMessage(c.message(), shape);
}

Reject checkRobotState(const grf_msgs::RobotState& r, const SwarmShape& shape) {
  if (!shape.knownId(r.id())) return Reject::UnknownId;
  if (!groupOk(shape, r.id(), r.group())) return Reject::UnknownGroup;
  if (!finite(r.x()) || !finite(r.y()) || !finite(r.vx()) || !finite(r.vy())) return Reject::NonFinite;
  return Reject::None;
}

Reject checkSwarm(const grf_msgs::SwarmState& s, const SwarmShape& shape) {
  const auto& rs = s.robots();
  if (rs.size() > grf_msgs::MAX_ROBOTS) return Reject::Oversize;  // fastcdr does not enforce bounds
  if (rs.size() != shape.robots) return Reject::UnknownId;
  if (s.extra_copies() > grf_msgs::MAX_EXTRA_COPIES) return Reject::Invalid;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    if (!groupOk(shape, static_cast<std::uint32_t>(i), rs[i].group())) return Reject::UnknownGroup;
    if (!finite(rs[i].x()) || !finite(rs[i].y()) || !finite(rs[i].vx()) || !finite(rs[i].vy()))
      return Reject::NonFinite;
  }
  return Reject::None;
}

Reject checkMetrics(const grf_msgs::SwarmMetrics& m, const SwarmShape& shape) {
  const std::size_t g = m.group_clusters().size();
  if (g > grf_msgs::MAX_GROUPS || m.group_cohesion().size() > grf_msgs::MAX_GROUPS ||
      m.group_velocity_error().size() > grf_msgs::MAX_GROUPS) {
    return Reject::Oversize;
  }
  if (g != shape.groups || m.group_cohesion().size() != g || m.group_velocity_error().size() != g) {
    return Reject::UnknownGroup;
  }
  if (!finite(m.cohesion()) || !finite(m.velocity_error())) return Reject::NonFinite;
  for (std::size_t k = 0; k < g; ++k) {
    if (!finite(m.group_cohesion()[k]) || !finite(m.group_velocity_error()[k])) return Reject::NonFinite;
  }
  return Reject::None;
}

Reject checkStatus(const grf_msgs::AgentStatus& a, const SwarmShape& shape) {
  if (!shape.knownId(a.id())) return Reject::UnknownId;
  if (!groupOk(shape, a.id(), a.group())) return Reject::UnknownGroup;
  if (!finite(a.sampler_mean_us()) || !finite(a.sampler_max_us())) return Reject::NonFinite;
  if (static_cast<std::uint32_t>(a.state()) > static_cast<std::uint32_t>(grf_msgs::Stopping)) return Reject::Invalid;
  if (static_cast<std::uint32_t>(a.source()) > static_cast<std::uint32_t>(grf_msgs::SourcePeer)) return Reject::Invalid;
  return Reject::None;
}

Reject checkWorldInfo(const grf_msgs::WorldInfo& w) {
  if (w.segments().size() > grf_msgs::MAX_ARENA_SEGMENTS || w.circles().size() > grf_msgs::MAX_ARENA_CIRCLES) {
    return Reject::Oversize;
  }
  if (!finite(w.arena_half_width()) || !(w.arena_half_width() > 0.0)) return Reject::NonFinite;
  if (Reject r = checkSegments(w.segments()); r != Reject::None) return r;
  if (Reject r = checkCircles(w.circles()); r != Reject::None) return r;
  if (w.robot_count() == 0 || w.group_count() == 0 || w.group_count() > grf_msgs::MAX_GROUPS) return Reject::Invalid;
  if (static_cast<std::uint32_t>(w.mode()) > static_cast<std::uint32_t>(grf_msgs::Bridge)) return Reject::Invalid;
  if (w.halted().size() > grf_msgs::MAX_ROBOTS) return Reject::Oversize;
  for (const std::uint32_t id : w.halted()) {
    if (id >= w.robot_count()) return Reject::UnknownId;
  }
  return Reject::None;
}

Reject checkOperatorCommand(const grf_msgs::OperatorCommand& c, const SwarmShape& shape) {
  if (static_cast<std::uint32_t>(c.action()) > static_cast<std::uint32_t>(grf_msgs::ActionEnd)) return Reject::Invalid;
  const bool on_robot = c.action() == grf_msgs::ActionHalt || c.action() == grf_msgs::ActionRelease;
  if (on_robot && !shape.knownId(c.robot_id())) return Reject::UnknownId;
  return Reject::None;
}

bool InputGuard::accept(Reject r, const std::string& detail) {
  counters_.add(r);
  if (r == Reject::None) return true;
  const auto now = std::chrono::steady_clock::now();
  if (!logged_once_ || now - last_log_ >= period_) {
    if (suppressed_ > 0) {
      spdlog::warn("{}: dropped a sample ({}{}{}); {} more dropped since the last report; {}", input_, rejectName(r),
                   detail.empty() ? "" : ": ", detail, suppressed_, counters_.summary());
    } else {
      spdlog::warn("{}: dropped a sample ({}{}{}); {}", input_, rejectName(r), detail.empty() ? "" : ": ", detail,
                   counters_.summary());
    }
    last_log_ = now;
    logged_once_ = true;
    suppressed_ = 0;
  } else {
    ++suppressed_;
  }
  return false;
}

}  // namespace grf::dds
