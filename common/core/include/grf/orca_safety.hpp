// safety: orca. Passes whatever velocity a controller chose through ORCA (orca.hpp) as its
// preferred velocity, with the neighbours of the same Neighbourhood: any controller gains
// collision avoidance, in grf-sim and in grf-agent alike (both build it with makeController).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "grf/controller.hpp"
#include "grf/orca.hpp"
#include "grf/params.hpp"

namespace grf {

// ORCA's neighbour list: the indices into nb.neighbours of the (at most) `max` nearest robots
// strictly within `range`, by increasing distance, ties to the lower id. `scratch` is working
// space (no allocation once grown).
void orcaNeighbourList(const Neighbourhood& nb, double range, std::size_t max, std::vector<std::uint32_t>& out,
                       std::vector<std::pair<double, std::uint32_t>>& scratch);

class OrcaSafety final : public VelocityController {
 public:
  OrcaSafety(std::unique_ptr<VelocityController> inner, const ModelParams& model, const OrcaParams& params);
  Vec2 nextVelocity(const Neighbourhood& nb) override;
  std::span<const double> message() const override { return inner_->message(); }

  // The inner controller, and its choice at the last step before ORCA (for tests).
  const VelocityController& inner() const { return *inner_; }
  Vec2 lastPreferred() const { return preferred_; }

 private:
  std::unique_ptr<VelocityController> inner_;
  OrcaSolverParams solver_;
  double range_;
  std::size_t max_neighbours_;
  Vec2 preferred_;
  // Working space of one step, one per thread (as PsoController's).
  struct Scratch {
    std::vector<std::uint32_t> list;
    std::vector<std::pair<double, std::uint32_t>> sort;
    std::vector<OrcaNeighbour> neighbours;
    OrcaScratch solver;
  };
  static Scratch& scratch();
};

}  // namespace grf
