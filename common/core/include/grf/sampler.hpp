// Metropolis-Hastings over velocities (grf-model.md, "Sampling"): K proposals drawn around
// the current velocity, all K energies computed as one batch, then the accept pass.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "grf/controller.hpp"
#include "grf/energy.hpp"
#include "grf/params.hpp"

namespace grf {

// The accept pass over precomputed proposal energies, and the chain output. Exposed apart
// from the sampler so it can be tested on crafted energies.
// Proposals (ux, uy)[k] with their energies; x0 / e0 the chain start; exp_draws[k] the accept
// draws, standard exponential variates: proposal k is accepted when dE <= T * exp_draws[k],
// which happens with probability min(1, exp(-dE / T)).
Vec2 runChain(Vec2 x0, double e0, const double* ux, const double* uy, const double* energies, const double* exp_draws,
              int k, double temperature, double burn_in, SamplerOutput output);
// How many of the k proposals the chain runChain() runs accepts (the same test).
int acceptedProposals(double e0, const double* energies, const double* exp_draws, int k, double temperature);

class GrfSampler final : public VelocityController {
 public:
  GrfSampler(const ModelParams& model, const SamplerParams& sampler, std::uint64_t seed);
  Vec2 nextVelocity(const Neighbourhood& nb) override;

  double temperatureAt(std::uint64_t step) const;
  EnergyModel& energyModel() { return energy_; }
  // The proposals' sigma at the next step: sampler.sigma, or with sampler.proposal adaptive
  // this robot's, as its past steps' acceptance has scaled it.
  double sigma() const { return sigma_; }

 private:
  SamplerParams sp_;
  std::uint64_t seed_;
  EnergyModel energy_;
  double sigma_;
  // adaptive: the one robot whose sigma this is (its first step's), so a sampler shared by
  // robots is caught instead of mixing their histories.
  std::optional<std::uint32_t> adaptive_robot_;
  std::vector<double> ux_, uy_, e_, exp_draws_, normals_;
};

}  // namespace grf
