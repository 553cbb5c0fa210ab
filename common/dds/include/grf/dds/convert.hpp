#pragma once
// Conversions between the DDS types (idl/GrfTypes.idl, module grf_msgs) and the core's types.
// Every double is copied, never recomputed: a Neighbourhood sent as a Sensing sample and read
// back is the same value bit for bit (what makes a lock-step run identical to grf-sim).
// The *Msg functions reuse the output's buffers (no allocation once they have grown).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "GrfTypes.h"
#include "grf/agent_state.hpp"
#include "grf/metrics.hpp"
#include "grf/neighbourhood.hpp"
#include "grf/obstacles.hpp"
#include "grf/operator.hpp"
#include "grf/scenario.hpp"
#include "grf/types.hpp"

namespace grf::dds {

// ---- obstacles ---------------------------------------------------------------------------------
void toMsg(const Segment& in, grf_msgs::Segment& out);
Segment fromMsg(const grf_msgs::Segment& in);
void toMsg(const Circle& in, grf_msgs::Circle& out);
Circle fromMsg(const grf_msgs::Circle& in);

// ---- Neighbourhood <-> Sensing ---------------------------------------------------------------
/// Throws DdsError when a sequence would exceed its IDL bound (never truncates).
void toMsg(const Neighbourhood& in, grf_msgs::Sensing& out);
/// The Sensing sample does not carry the robot's own group: `self_group` (from the scenario).
void fromMsg(const grf_msgs::Sensing& in, std::uint32_t self_group, Neighbourhood& out);

// ---- SwarmState (grf/swarm) ----------------------------------------------------------------------
/// Throws DdsError past MAX_ROBOTS. `stale` (optional, by robot id) marks poses not updated.
void toMsg(const SwarmState& in, std::int64_t stamp_ns, const std::vector<bool>* stale, grf_msgs::SwarmState& out);
/// Robot ids are the indices; `stale` (optional) receives the flags.
void fromMsg(const grf_msgs::SwarmState& in, SwarmState& out, std::vector<bool>* stale);

// ---- RobotState (grf/pose, grf/state) ----------------------------------------------------------
void toMsg(const RobotState& in, std::uint64_t step, std::int64_t stamp_ns, grf_msgs::RobotState& out);
RobotState fromMsg(const grf_msgs::RobotState& in);

/// One sample per robot of the swarm state, all with the state's step.
void toMsgs(const SwarmState& in, std::int64_t stamp_ns, std::vector<grf_msgs::RobotState>& out);
/// A swarm state from one sample per robot, indexed by id (samples[i].id() == i expected).
void fromMsgs(const std::vector<grf_msgs::RobotState>& samples, std::uint64_t step, SwarmState& out);

// ---- SwarmMetrics ------------------------------------------------------------------------------
void toMsg(const SwarmMetrics& in, grf_msgs::SwarmMetrics& out);
void fromMsg(const grf_msgs::SwarmMetrics& in, SwarmMetrics& out);

// ---- AgentState (grf/status) --------------------------------------------------------------------
grf_msgs::AgentState toMsg(AgentState s);
AgentState fromMsg(grf_msgs::AgentState s);
grf_msgs::NeighbourSource toMsg(NeighbourSource s);
grf_msgs::OperatorAction toMsg(OperatorAction a);
OperatorAction fromMsg(grf_msgs::OperatorAction a);
/// An operator request (grf/operator.hpp); throws std::length_error past the IDL's bounds.
void toMsg(const OperatorRequest& in, grf_msgs::OperatorCommand& out);
OperatorRequest fromMsg(const grf_msgs::OperatorCommand& in);
NeighbourSource fromMsg(grf_msgs::NeighbourSource s);

// ---- WorldInfo ---------------------------------------------------------------------------------
/// Everything a late joiner needs: the arena's obstacles (walls as lines), the scenario as YAML
/// (scenarioToYaml: every key), the run id. Throws DdsError when something exceeds its bound.
std::unique_ptr<grf_msgs::WorldInfo> makeWorldInfo(const Scenario& scenario, const std::string& run_id);
/// The scenario of a WorldInfo (parseScenario of its YAML; `overrides` applied on top).
/// Throws ScenarioError when the YAML is invalid.
Scenario scenarioFromWorldInfo(const grf_msgs::WorldInfo& info, const std::vector<std::string>& overrides = {});
/// The arena's obstacles as the WorldInfo describes them.
ObstacleSet obstaclesFromWorldInfo(const grf_msgs::WorldInfo& info);

/// Wall-clock stamp for samples (system clock, nanoseconds since the epoch).
std::int64_t nowNs();

}  // namespace grf::dds
