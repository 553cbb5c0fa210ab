// Swarm metrics from true states (grf-model.md, "Metrics"): clusters, cohesion, velocity
// error, collisions, and the run's steps-to-minimum tracking.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "grf/spatial_grid.hpp"
#include "grf/types.hpp"

namespace grf {

struct MetricsParams {
  double cluster_range = 0.3;  // same-group robots within this distance (<=) are linked
  double robot_radius = 0.07;  // collision: closer than twice this
};

struct SwarmMetrics {
  std::uint64_t step = 0;
  int clusters = 0;
  double cohesion = 0.0;        // mean same-group distance over all ordered pairs
  double velocity_error = 0.0;  // mean same-group |v_i - v_j| over the same pairs
  int collisions = 0;
  std::vector<int> group_clusters;
  std::vector<double> group_cohesion;
  std::vector<double> group_velocity_error;
};

class MetricsComputer {
 public:
  MetricsComputer(const MetricsParams& params, std::uint32_t groups);
  SwarmMetrics compute(const SwarmState& state);
  // Same, into `out`, reusing its vectors: no heap allocation once the buffers have grown.
  void compute(const SwarmState& state, SwarmMetrics& out);

  // The same computation in parts, for several threads (Simulation): begin() alone; then
  // clusterPass() once and groupPairs() once for every group, in any order and from any
  // threads at once (each part writes only its own outputs; a thread brings its own scratch);
  // then end() alone. The result is compute()'s, bit for bit: every sum keeps its order.
  struct PairScratch {
    std::vector<double> px, py, vx, vy, dist, vel;  // one group's states and pair norms
  };
  void begin(const SwarmState& state, SwarmMetrics& out);
  void clusterPass(const SwarmState& state, SwarmMetrics& out);
  void groupPairs(const SwarmState& state, std::uint32_t group, SwarmMetrics& out, PairScratch& scratch);
  void end(SwarmMetrics& out);
  std::uint32_t groups() const { return groups_; }

 private:
  MetricsParams params_;
  std::uint32_t groups_;
  std::vector<Vec2> positions_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::vector<std::uint32_t>> members_;
  std::vector<double> dist_sums_, vel_sums_;  // per group, pooled in group order by end()
  PairScratch scratch_;                       // compute()'s own
  SpatialGrid grid_;
};

// Minimum cluster count of a run and the steps at which it was first reached.
class RunTracker {
 public:
  explicit RunTracker(std::uint32_t groups) : groups_(groups) {}
  void add(const SwarmMetrics& m);
  int minClusters() const { return min_clusters_; }
  std::optional<std::uint64_t> firstStepAtMin() const { return first_at_min_; }
  std::optional<std::uint64_t> firstStepAtGroups() const { return first_at_groups_; }
  bool reachedGroups() const { return first_at_groups_.has_value(); }

 private:
  std::uint32_t groups_;
  int min_clusters_ = -1;
  std::optional<std::uint64_t> first_at_min_;
  std::optional<std::uint64_t> first_at_groups_;
};

}  // namespace grf
