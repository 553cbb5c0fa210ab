#include "grf/dds/convert.hpp"

#include <chrono>
#include <span>
#include <string>

#include "grf/controller.hpp"
#include "grf/dds/participant.hpp"

namespace grf::dds {

void toMsg(const Segment& in, grf_msgs::Segment& out) {
  out.ax(in.a.x);
  out.ay(in.a.y);
  out.bx(in.b.x);
  out.by(in.b.y);
  out.line(in.line);
}

Segment fromMsg(const grf_msgs::Segment& in) { return {{in.ax(), in.ay()}, {in.bx(), in.by()}, in.line()}; }

void toMsg(const Circle& in, grf_msgs::Circle& out) {
  out.cx(in.centre.x);
  out.cy(in.centre.y);
  out.radius(in.radius);
}

Circle fromMsg(const grf_msgs::Circle& in) { return {{in.cx(), in.cy()}, in.radius()}; }

namespace {

void checkBound(std::size_t size, std::size_t bound, const char* what, const char* constant) {
  if (size > bound) {
    throw DdsError(std::string(what) + ": " + std::to_string(size) + " elements, more than " + constant + " = " +
                   std::to_string(bound) + " of idl/GrfTypes.idl (raise it there)");
  }
}

template <class Core, class Msg>
void copySeq(const std::vector<Core>& in, std::vector<Msg>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) toMsg(in[i], out[i]);
}

template <class Msg, class Core>
void copySeqBack(const std::vector<Msg>& in, std::vector<Core>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) out[i] = fromMsg(in[i]);
}

}  // namespace

void toMsg(const Neighbourhood& in, grf_msgs::Sensing& out) {
  checkBound(in.neighbours.size(), grf_msgs::MAX_NEIGHBOURS, "sensed neighbours", "MAX_NEIGHBOURS");
  checkBound(in.obstacles.segments.size(), grf_msgs::MAX_SENSED_SEGMENTS, "sensed wall segments",
             "MAX_SENSED_SEGMENTS");
  checkBound(in.obstacles.circles.size(), grf_msgs::MAX_SENSED_CIRCLES, "sensed circles", "MAX_SENSED_CIRCLES");
  out.robot_id(in.self_id);
  out.step(in.step);
  out.vx(in.own_velocity.x);
  out.vy(in.own_velocity.y);
  out.x(in.own_position.x);
  out.y(in.own_position.y);
  auto& ns = out.neighbours();
  ns.resize(in.neighbours.size());
  out.messages().clear();
  for (std::size_t k = 0; k < in.neighbours.size(); ++k) {
    const Neighbour& n = in.neighbours[k];
    grf_msgs::Neighbour& m = ns[k];
    m.id(n.id);
    m.group(n.group);
    m.rx(n.rel_position.x);
    m.ry(n.rel_position.y);
    m.rvx(n.rel_velocity.x);
    m.rvy(n.rel_velocity.y);
    const std::span<const double> message = in.messageOf(n);
    checkBound(message.size(), grf_msgs::MAX_CONTROLLER_MESSAGE, "a neighbour's controller message",
               "MAX_CONTROLLER_MESSAGE");
    checkBound(out.messages().size() + message.size(), grf_msgs::MAX_SENSED_MESSAGES,
               "doubles of the sensed neighbours' messages", "MAX_SENSED_MESSAGES");
    m.message_size(static_cast<std::uint32_t>(message.size()));
    out.messages().insert(out.messages().end(), message.begin(), message.end());
  }
  copySeq(in.obstacles.segments, out.segments());
  copySeq(in.obstacles.circles, out.circles());
}

void fromMsg(const grf_msgs::Sensing& in, std::uint32_t self_group, Neighbourhood& out) {
  out.self_id = in.robot_id();
  out.self_group = self_group;
  out.step = in.step();
  out.own_velocity = {in.vx(), in.vy()};
  out.own_position = {in.x(), in.y()};
  const auto& ns = in.neighbours();
  out.neighbours.resize(ns.size());
  // The messages in the neighbours' order, as Neighbourhood keeps them (checkSensing() has
  // checked that the sizes add up).
  out.messages.assign(in.messages().begin(), in.messages().end());
  std::uint32_t offset = 0;
  for (std::size_t k = 0; k < ns.size(); ++k) {
    const grf_msgs::Neighbour& m = ns[k];
    out.neighbours[k] = {m.id(), m.group(), {m.rx(), m.ry()}, {m.rvx(), m.rvy()}, offset, m.message_size()};
    offset += m.message_size();
  }
  copySeqBack(in.segments(), out.obstacles.segments);
  copySeqBack(in.circles(), out.obstacles.circles);
}

void toMsg(const RobotState& in, std::uint64_t step, std::int64_t stamp_ns, grf_msgs::RobotState& out) {
  out.id(in.id);
  out.group(in.group);
  out.x(in.position.x);
  out.y(in.position.y);
  out.vx(in.velocity.x);
  out.vy(in.velocity.y);
  out.step(step);
  out.stamp_ns(stamp_ns);
}

RobotState fromMsg(const grf_msgs::RobotState& in) {
  return {in.id(), in.group(), {in.x(), in.y()}, {in.vx(), in.vy()}};
}

void toMsgs(const SwarmState& in, std::int64_t stamp_ns, std::vector<grf_msgs::RobotState>& out) {
  out.resize(in.robots.size());
  for (std::size_t i = 0; i < in.robots.size(); ++i) toMsg(in.robots[i], in.step, stamp_ns, out[i]);
}

void fromMsgs(const std::vector<grf_msgs::RobotState>& samples, std::uint64_t step, SwarmState& out) {
  out.step = step;
  out.robots.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) out.robots[i] = fromMsg(samples[i]);
}

void toMsg(const SwarmState& in, std::int64_t stamp_ns, const std::vector<bool>* stale, grf_msgs::SwarmState& out) {
  checkBound(in.robots.size(), grf_msgs::MAX_ROBOTS, "robots of a grf/swarm sample", "MAX_ROBOTS");
  out.step(in.step);
  out.stamp_ns(stamp_ns);
  auto& rs = out.robots();
  rs.resize(in.robots.size());
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    const RobotState& r = in.robots[i];
    auto& m = rs[i];
    m.group(r.group);
    m.x(r.position.x);
    m.y(r.position.y);
    m.vx(r.velocity.x);
    m.vy(r.velocity.y);
    m.stale(stale != nullptr && i < stale->size() && (*stale)[i]);
  }
}

void fromMsg(const grf_msgs::SwarmState& in, SwarmState& out, std::vector<bool>* stale) {
  out.step = in.step();
  const auto& rs = in.robots();
  out.robots.resize(rs.size());
  if (stale) stale->assign(rs.size(), false);
  for (std::size_t i = 0; i < rs.size(); ++i) {
    RobotState& r = out.robots[i];
    r.id = static_cast<std::uint32_t>(i);
    r.group = rs[i].group();
    r.position = {rs[i].x(), rs[i].y()};
    r.velocity = {rs[i].vx(), rs[i].vy()};
    if (stale) (*stale)[i] = rs[i].stale();
  }
}

void toMsg(const SwarmMetrics& in, grf_msgs::SwarmMetrics& out) {
  checkBound(in.group_clusters.size(), grf_msgs::MAX_GROUPS, "per-group metrics", "MAX_GROUPS");
  out.step(in.step);
  out.clusters(static_cast<std::uint32_t>(in.clusters));
  out.cohesion(in.cohesion);
  out.velocity_error(in.velocity_error);
  out.collisions(static_cast<std::uint64_t>(in.collisions));
  out.group_clusters().resize(in.group_clusters.size());
  for (std::size_t g = 0; g < in.group_clusters.size(); ++g) {
    out.group_clusters()[g] = static_cast<std::uint32_t>(in.group_clusters[g]);
  }
  out.group_cohesion() = in.group_cohesion;
  out.group_velocity_error() = in.group_velocity_error;
}

void fromMsg(const grf_msgs::SwarmMetrics& in, SwarmMetrics& out) {
  out.step = in.step();
  out.clusters = static_cast<int>(in.clusters());
  out.cohesion = in.cohesion();
  out.velocity_error = in.velocity_error();
  out.collisions = static_cast<int>(in.collisions());
  out.group_clusters.resize(in.group_clusters().size());
  for (std::size_t g = 0; g < in.group_clusters().size(); ++g) {
    out.group_clusters[g] = static_cast<int>(in.group_clusters()[g]);
  }
  out.group_cohesion = in.group_cohesion();
  out.group_velocity_error = in.group_velocity_error();
}

std::unique_ptr<grf_msgs::WorldInfo> makeWorldInfo(const Scenario& s, const std::string& run_id) {
  auto info = std::make_unique<grf_msgs::WorldInfo>();  // ~66 KB: not on the stack
  const ObstacleSet world = s.worldObstacles();
  checkBound(world.segments.size(), grf_msgs::MAX_ARENA_SEGMENTS, "arena segments", "MAX_ARENA_SEGMENTS");
  checkBound(world.circles.size(), grf_msgs::MAX_ARENA_CIRCLES, "arena circles", "MAX_ARENA_CIRCLES");
  checkBound(s.groupCount(), grf_msgs::MAX_GROUPS, "groups", "MAX_GROUPS");
  // A controller with a global view senses every other robot in one grf/sensing sample.
  if (needsGlobalView(s)) {
    checkBound(s.robotCount() - 1, grf_msgs::MAX_NEIGHBOURS, "neighbours of a global view (every other robot)",
               "MAX_NEIGHBOURS");
  }
  const std::string yaml = scenarioToYaml(s);
  checkBound(yaml.size(), grf_msgs::MAX_SCENARIO_YAML, "scenario YAML characters", "MAX_SCENARIO_YAML");
  checkBound(run_id.size(), grf_msgs::MAX_RUN_ID, "run id characters", "MAX_RUN_ID");
  info->arena_half_width(s.arena_half_width);
  copySeq(world.segments, info->segments());
  copySeq(world.circles, info->circles());
  info->scenario_yaml(yaml);
  info->run_id(run_id);
  info->seed(s.seed);
  info->mode(s.run.mode == RunMode::Bridge     ? grf_msgs::Bridge
             : s.run.mode == RunMode::RealTime ? grf_msgs::RealTime
                                               : grf_msgs::LockStep);
  info->robot_count(s.robotCount());
  info->group_count(s.groupCount());
  info->ended(false);
  return info;
}

Scenario scenarioFromWorldInfo(const grf_msgs::WorldInfo& info, const std::vector<std::string>& overrides) {
  return parseScenario(info.scenario_yaml().to_string(), "grf/world (run " + info.run_id().to_string() + ")",
                       overrides);
}

ObstacleSet obstaclesFromWorldInfo(const grf_msgs::WorldInfo& info) {
  ObstacleSet set;
  copySeqBack(info.segments(), set.segments);
  copySeqBack(info.circles(), set.circles);
  return set;
}

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

grf_msgs::AgentState toMsg(AgentState s) {
  switch (s) {
    case AgentState::Starting: return grf_msgs::Starting;
    case AgentState::Running: return grf_msgs::Running;
    case AgentState::Stale: return grf_msgs::Stale;
    case AgentState::Stopping: return grf_msgs::Stopping;
  }
  return grf_msgs::Stopping;
}

AgentState fromMsg(grf_msgs::AgentState s) {
  switch (s) {
    case grf_msgs::Starting: return AgentState::Starting;
    case grf_msgs::Running: return AgentState::Running;
    case grf_msgs::Stale: return AgentState::Stale;
    case grf_msgs::Stopping: return AgentState::Stopping;
  }
  return AgentState::Stopping;  // checkStatus rejects values outside the enum before this
}

grf_msgs::NeighbourSource toMsg(NeighbourSource s) {
  return s == NeighbourSource::Peer ? grf_msgs::SourcePeer : grf_msgs::SourceSensing;
}

NeighbourSource fromMsg(grf_msgs::NeighbourSource s) {
  return s == grf_msgs::SourcePeer ? NeighbourSource::Peer : NeighbourSource::Sensing;  // checkStatus: in range
}

grf_msgs::OperatorAction toMsg(OperatorAction a) {
  switch (a) {
    case OperatorAction::Pause: return grf_msgs::ActionPause;
    case OperatorAction::Resume: return grf_msgs::ActionResume;
    case OperatorAction::Halt: return grf_msgs::ActionHalt;
    case OperatorAction::Release: return grf_msgs::ActionRelease;
    case OperatorAction::End: return grf_msgs::ActionEnd;
  }
  return grf_msgs::ActionPause;
}

OperatorAction fromMsg(grf_msgs::OperatorAction a) {  // checkOperatorCommand: in range
  switch (a) {
    case grf_msgs::ActionResume: return OperatorAction::Resume;
    case grf_msgs::ActionHalt: return OperatorAction::Halt;
    case grf_msgs::ActionRelease: return OperatorAction::Release;
    case grf_msgs::ActionEnd: return OperatorAction::End;
    default: return OperatorAction::Pause;
  }
}

void toMsg(const OperatorRequest& in, grf_msgs::OperatorCommand& out) {
  checkBound(in.run_id.size(), grf_msgs::MAX_RUN_ID, "run id characters", "MAX_RUN_ID");
  checkBound(in.issuer.size(), grf_msgs::MAX_ISSUER, "issuer characters", "MAX_ISSUER");
  out.request(in.sequence);
  out.action(toMsg(in.action));
  out.robot_id(in.robot);
  out.run_id(in.run_id);
  out.issuer(in.issuer);
}

OperatorRequest fromMsg(const grf_msgs::OperatorCommand& in) {
  OperatorRequest r;
  r.action = fromMsg(in.action());
  r.robot = in.robot_id();
  r.run_id = in.run_id().to_string();
  r.sequence = in.request();
  r.issuer = in.issuer().to_string();
  return r;
}

}  // namespace grf::dds
