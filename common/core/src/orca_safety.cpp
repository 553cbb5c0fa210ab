#include "grf/orca_safety.hpp"

#include <algorithm>

namespace grf {

void orcaNeighbourList(const Neighbourhood& nb, double range, std::size_t max, std::vector<std::uint32_t>& out,
                       std::vector<std::pair<double, std::uint32_t>>& scratch) {
  scratch.clear();
  const double range2 = range * range;
  for (std::uint32_t k = 0; k < nb.neighbours.size(); ++k) {
    const Vec2 p = nb.neighbours[k].rel_position;
    const double d2 = p.x * p.x + p.y * p.y;
    if (d2 < range2) scratch.emplace_back(d2, k);
  }
  // nb.neighbours is in increasing id order, so the index breaks distance ties by id.
  const std::size_t keep = std::min(max, scratch.size());
  // (distance, index) pairs are distinct, so any selection then sort gives partial_sort's order;
  // for the few robots a list holds, this is several times faster than its heap.
  const auto kept_end = scratch.begin() + static_cast<std::ptrdiff_t>(keep);
  if (keep < scratch.size()) std::nth_element(scratch.begin(), kept_end, scratch.end());
  std::sort(scratch.begin(), kept_end);
  out.clear();
  for (std::size_t k = 0; k < keep; ++k) out.push_back(scratch[k].second);
}

OrcaSafety::OrcaSafety(std::unique_ptr<VelocityController> inner, const ModelParams& model, const OrcaParams& params)
    : inner_(std::move(inner)),
      solver_{2.0 * params.radius, params.time_horizon, model.dt, model.max_speed},
      range_(params.neighbourDistance(model)),
      max_neighbours_(params.max_neighbours) {}

OrcaSafety::Scratch& OrcaSafety::scratch() {
  thread_local Scratch s;
  return s;
}

Vec2 OrcaSafety::nextVelocity(const Neighbourhood& nb) {
  preferred_ = inner_->nextVelocity(nb);
  Scratch& s = scratch();
  orcaNeighbourList(nb, range_, max_neighbours_, s.list, s.sort);
  s.neighbours.clear();
  for (const std::uint32_t k : s.list) {
    s.neighbours.push_back({nb.neighbours[k].rel_position, nb.neighbours[k].rel_velocity});
  }
  return orcaVelocity(nb.own_velocity, preferred_, s.neighbours, solver_, s.solver).velocity;
}

}  // namespace grf
