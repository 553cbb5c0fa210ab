// Swarm metrics (grf-model.md, "Metrics"): clusters and collisions through the spatial grid,
// cohesion and velocity error exactly over all same-group pairs, in a fixed order.
#include "grf/metrics.hpp"

#include "candidate_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace grf {

namespace {

// Root of i with path halving; parents always point to smaller-or-equal indices.
std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Joins the sets of a and b; the smaller root index becomes the root (deterministic).
void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a == b) return;
  if (a < b) {
    parent[b] = a;
  } else {
    parent[a] = b;
  }
}

// out[b] = |(xs[b], ys[b]) - (x, y)| for b < n.
GRF_CANDIDATE_LOOP void pairNorms(std::size_t n, double x, double y, const double* __restrict xs,
                                  const double* __restrict ys, double* __restrict out) {
  for (std::size_t b = 0; b < n; ++b) {
    const double dx = xs[b] - x, dy = ys[b] - y;
    out[b] = std::sqrt(dx * dx + dy * dy);
  }
}

}  // namespace

MetricsComputer::MetricsComputer(const MetricsParams& params, std::uint32_t groups)
    : params_(params), groups_(groups), members_(groups), dist_sums_(groups), vel_sums_(groups) {}

SwarmMetrics MetricsComputer::compute(const SwarmState& state) {
  SwarmMetrics m;
  compute(state, m);
  return m;
}

void MetricsComputer::compute(const SwarmState& state, SwarmMetrics& out) {
  begin(state, out);
  clusterPass(state, out);
  for (std::uint32_t g = 0; g < groups_; ++g) groupPairs(state, g, out, scratch_);
  end(out);
}

void MetricsComputer::begin(const SwarmState& state, SwarmMetrics& out) {
  const auto& robots = state.robots;
  const std::size_t n = robots.size();

  out.step = state.step;
  out.clusters = 0;
  out.cohesion = 0.0;
  out.velocity_error = 0.0;
  out.collisions = 0;
  out.group_clusters.assign(groups_, 0);
  out.group_cohesion.assign(groups_, 0.0);
  out.group_velocity_error.assign(groups_, 0.0);

  // Members of each group, by increasing id (robots are normally indexed by id already).
  for (auto& g : members_) g.clear();
  positions_.resize(n);
  parent_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RobotState& r = robots[i];
    if (r.group >= groups_) {
      throw std::invalid_argument("MetricsComputer: robot " + std::to_string(r.id) + " has group " +
                                  std::to_string(r.group) + " but there are " + std::to_string(groups_) + " groups");
    }
    positions_[i] = r.position;
    parent_[i] = static_cast<std::uint32_t>(i);
    members_[r.group].push_back(static_cast<std::uint32_t>(i));
  }
  const auto byId = [&robots](std::uint32_t a, std::uint32_t b) {
    return robots[a].id < robots[b].id || (robots[a].id == robots[b].id && a < b);
  };
  for (auto& g : members_) {
    if (!std::is_sorted(g.begin(), g.end(), byId)) std::sort(g.begin(), g.end(), byId);
  }
}

// Clusters and collisions: one pass over the grid pairs within the larger of the two ranges.
void MetricsComputer::clusterPass(const SwarmState& state, SwarmMetrics& out) {
  const auto& robots = state.robots;
  const std::size_t n = robots.size();
  const double link = params_.cluster_range;
  const double touch = 2.0 * params_.robot_radius;
  const double link2 = link * link;
  const double touch2 = touch * touch;
  const double reach = std::max(link, touch);
  if (n == 0) return;
  // A zero, infinite or NaN range still gets a usable cell; the query radius decides.
  grid_.build(positions_, reach > 0.0 && std::isfinite(reach) ? reach : 1.0);
  int collisions = 0;
  grid_.forEachPairWithin(reach, [&](std::uint32_t i, std::uint32_t j) {
    const Vec2 d = positions_[j] - positions_[i];
    const double d2 = d.x * d.x + d.y * d.y;
    if (d2 <= link2 && link >= 0.0 && robots[i].group == robots[j].group) unite(parent_, i, j);
    if (touch > 0.0 && d2 < touch2) ++collisions;
  });
  out.collisions = collisions;
  for (std::size_t i = 0; i < n; ++i) {
    if (parent_[i] == i) ++out.group_clusters[robots[i].group];
  }
}

// Cohesion and velocity error of one group: all unordered same-group pairs (the mean over
// ordered pairs is the same), summed by increasing id.
void MetricsComputer::groupPairs(const SwarmState& state, std::uint32_t g, SwarmMetrics& out, PairScratch& s) {
  const auto& mem = members_[g];
  const std::size_t k = mem.size();
  dist_sums_[g] = 0.0;
  vel_sums_[g] = 0.0;
  if (k < 2) return;
  // Members' states as arrays; for each a, the distances to every b > a in one vectorised
  // pass, then summed in order b = a+1, a+2, ... (the same sums, bit for bit, as one loop).
  s.px.resize(k);
  s.py.resize(k);
  s.vx.resize(k);
  s.vy.resize(k);
  s.dist.resize(k);
  s.vel.resize(k);
  for (std::size_t a = 0; a < k; ++a) {
    const RobotState& r = state.robots[mem[a]];
    s.px[a] = r.position.x;
    s.py[a] = r.position.y;
    s.vx[a] = r.velocity.x;
    s.vy[a] = r.velocity.y;
  }
  double dist_sum = 0.0, vel_sum = 0.0;
  for (std::size_t a = 0; a + 1 < k; ++a) {
    pairNorms(k - a - 1, s.px[a], s.py[a], s.px.data() + a + 1, s.py.data() + a + 1, s.dist.data());
    pairNorms(k - a - 1, s.vx[a], s.vy[a], s.vx.data() + a + 1, s.vy.data() + a + 1, s.vel.data());
    for (std::size_t b = 0; b + a + 1 < k; ++b) {
      dist_sum += s.dist[b];
      vel_sum += s.vel[b];
    }
  }
  const double pairs = static_cast<double>(k) * static_cast<double>(k - 1) / 2.0;
  out.group_cohesion[g] = dist_sum / pairs;
  out.group_velocity_error[g] = vel_sum / pairs;
  dist_sums_[g] = dist_sum;
  vel_sums_[g] = vel_sum;
}

// The groups pooled in group order.
void MetricsComputer::end(SwarmMetrics& out) {
  double dist_total = 0.0, vel_total = 0.0, pairs_total = 0.0;
  for (std::uint32_t g = 0; g < groups_; ++g) {
    out.clusters += out.group_clusters[g];
    const std::size_t k = members_[g].size();
    if (k < 2) continue;
    dist_total += dist_sums_[g];
    vel_total += vel_sums_[g];
    pairs_total += static_cast<double>(k) * static_cast<double>(k - 1) / 2.0;
  }
  if (pairs_total > 0.0) {
    out.cohesion = dist_total / pairs_total;
    out.velocity_error = vel_total / pairs_total;
  }
}

void RunTracker::add(const SwarmMetrics& m) {
  if (min_clusters_ < 0 || m.clusters < min_clusters_) {
    min_clusters_ = m.clusters;
    first_at_min_ = m.step;
  }
  if (!first_at_groups_ && m.clusters == static_cast<int>(groups_)) first_at_groups_ = m.step;
}

}  // namespace grf
