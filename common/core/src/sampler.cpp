#include "grf/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "candidate_loop.hpp"
#include "grf/potential.hpp"
#include "grf/published_draws.hpp"
#include "grf/random_lanes.hpp"

namespace grf {
namespace {

std::size_t wholeRounds(std::size_t n) { return (n + kDrawRound - 1) / kDrawRound * kDrawRound; }

// Proposals centred on (vx, vy): u_k = v + sigma (normal 2k, normal 2k+1), each limited as
// limitSpeeds() limits it, in the same pass.
GRF_CANDIDATE_LOOP void centredProposals(std::size_t n, double vx, double vy, double sigma,
                                         const double* __restrict normals, double vmax, SpeedLimit kind,
                                         double* __restrict ux, double* __restrict uy) {
  if (kind == SpeedLimit::Box) {
    for (std::size_t k = 0; k < n; ++k) {
      const double x = vx + sigma * normals[2 * k], y = vy + sigma * normals[2 * k + 1];
      const double s = boxLimitScale(x, y, vmax);
      ux[k] = x * s;
      uy[k] = y * s;
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      const double x = vx + sigma * normals[2 * k], y = vy + sigma * normals[2 * k + 1];
      const double s = euclideanLimitScale(x, y, vmax);
      ux[k] = x * s;
      uy[k] = y * s;
    }
  }
}

}  // namespace

#if defined(__GNUC__) && defined(__SSE2__)
namespace {

// The chain in two-lane vectors: E broadcast in both lanes (so a compare gives a mask for
// both coordinates), positions as (x, y). `m ? a : b` on these lowers to one blend where the
// instruction set has it, else and/andnot/or: exact selects, no branch.
using V2 = double __attribute__((vector_size(16)));

struct ChainState {
  V2 e;  // energy, both lanes
  V2 p;  // (x, y)
};

// Proposal k's energy, position and accept bar E(u_k) - T xi_k. A proposal is accepted from
// a state of energy E when bar <= E, which is dE <= T xi (see runChain()).
struct Proposal {
  V2 e, p, bar;
};

inline Proposal proposalAt(const double* ux, const double* uy, const double* energies, const double* exp_draws,
                           double temperature, int k) {
  const double e = energies[k - 1];
  const double bar = e - temperature * exp_draws[k - 1];
  return {V2{e, e}, V2{ux[k - 1], uy[k - 1]}, V2{bar, bar}};
}

inline ChainState stepFrom(const ChainState& s, const Proposal& q) {
  const auto accept = q.bar <= s.e;
  return {accept ? q.e : s.e, accept ? q.p : s.p};
}

// M steps at once. Whatever state the block starts from, the first proposal it accepts
// decides the rest: after accepting proposal i the chain is at (E_i, u_i), and the states
// after[i] it then reaches by the block's end depend on the proposals only. So after[] is
// computed beside the chain, and the chain's own path is M compares against the start energy,
// all at once, then M selects, instead of M compare-and-select steps in a row. The compares
// are the same ones the step-by-step chain makes, so the result is the same, bit for bit.
template <int M>
inline ChainState blockFrom(const ChainState& start, const Proposal* q) {
  ChainState after[M];
  after[M - 1] = {q[M - 1].e, q[M - 1].p};
  for (int i = M - 2; i >= 0; --i) {
    ChainState s{q[i].e, q[i].p};
    for (int j = M - 1; j > i; --j) {
      const auto accept = q[j].bar <= q[i].e;  // first accept after i from (E_i, u_i)
      s = {accept ? after[j].e : s.e, accept ? after[j].p : s.p};
    }
    after[i] = s;
  }
  ChainState s = start;
  for (int j = M - 1; j >= 0; --j) {
    const auto accept = q[j].bar <= start.e;
    s = {accept ? after[j].e : s.e, accept ? after[j].p : s.p};
  }
  return s;
}

}  // namespace
#endif

// Metropolis: accept with probability min(1, exp(-(E(u) - E_{k-1}) / T)). With xi a standard
// exponential draw, P(xi >= dE / T) is exactly that, and downhill moves (dE <= 0 <= xi)
// always pass: no exp, no branch. The test is written E(u) - T xi <= E_{k-1}: its left side
// does not depend on the chain, so the chain's critical path is compares and selects.
GRF_CANDIDATE_LOOP Vec2 runChain(Vec2 x0, double e0, const double* ux, const double* uy, const double* energies,
                                 const double* exp_draws, int k_max, double temperature, double burn_in,
                                 SamplerOutput output) {
  // States x_0 .. x_K; the output averages x_b .. x_K.
  const int b = std::min(static_cast<int>(std::floor(burn_in * (k_max + 1))), k_max);
  const bool start_counts = b == 0;
#if defined(__GNUC__) && defined(__SSE2__)
  ChainState s{V2{e0, e0}, _mm_set_pd(x0.y, x0.x)};
  V2 sum = start_counts ? s.p : V2{0.0, 0.0};
  int count = start_counts ? 1 : 0;
  const auto at = [&](int k) { return proposalAt(ux, uy, energies, exp_draws, temperature, k); };
  int k = 1;
  // Burn-in (steps 1 .. b-1): only the last state counts, four steps per block.
  for (; k + 3 < b; k += 4) {
    const Proposal q[4] = {at(k), at(k + 1), at(k + 2), at(k + 3)};
    s = blockFrom<4>(s, q);
  }
  for (; k < b; ++k) s = stepFrom(s, at(k));
  // Steps b .. K: every state is summed, in order, so blocks of two (the state between them
  // is the first step's select).
  for (; k + 1 <= k_max; k += 2) {
    const Proposal q[2] = {at(k), at(k + 1)};
    sum += stepFrom(s, q[0]).p;
    s = blockFrom<2>(s, q);
    sum += s.p;
    count += 2;
  }
  if (k == k_max) {
    s = stepFrom(s, at(k));
    sum += s.p;
    ++count;
  }
  // Lanes read with intrinsics: subscripts would make GCC keep the chain's state in memory.
  const auto lanes = [](V2 v) { return Vec2{_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v))}; };
  if (output == SamplerOutput::Sample) return lanes(s.p);
  return lanes(sum / V2{static_cast<double>(count), static_cast<double>(count)});
#else
  double cx = x0.x, cy = x0.y, e_current = e0;
  double sum_x = start_counts ? cx : 0.0, sum_y = start_counts ? cy : 0.0;
  int count = start_counts ? 1 : 0;
  auto step = [&](int k) {
    const double e = energies[k - 1];
    if (e - temperature * exp_draws[k - 1] <= e_current) {
      cx = ux[k - 1];
      cy = uy[k - 1];
      e_current = e;
    }
  };
  int k = 1;
  for (; k < b; ++k) step(k);  // burn-in
  for (; k <= k_max; ++k) {
    step(k);
    sum_x += cx;
    sum_y += cy;
    ++count;
  }
  if (output == SamplerOutput::Sample) return {cx, cy};
  return {sum_x / count, sum_y / count};
#endif
}

int acceptedProposals(double e0, const double* energies, const double* exp_draws, int k, double temperature) {
  double e_current = e0;
  int accepted = 0;
  for (int i = 0; i < k; ++i) {
    if (energies[i] - temperature * exp_draws[i] <= e_current) {
      e_current = energies[i];
      ++accepted;
    }
  }
  return accepted;
}

GrfSampler::GrfSampler(const ModelParams& model, const SamplerParams& sampler, std::uint64_t seed)
    : sp_(sampler), seed_(seed), energy_(model), sigma_(sampler.sigma) {
  const std::size_t n = static_cast<std::size_t>(sp_.proposals) + 1;
  // Padded for EnergyModel::energiesPadded(), which then reads them in place.
  ux_.resize(EnergyModel::paddedSize(n));
  uy_.resize(EnergyModel::paddedSize(n));
  e_.resize(n);
  // Whole rounds of draws (a longer batch extends a shorter one: the first K are the same).
  exp_draws_.resize(wholeRounds(n - 1));
  normals_.resize(wholeRounds(2 * (n - 1)));
}

double GrfSampler::temperatureAt(std::uint64_t step) const {
  if (sp_.schedule == TemperatureSchedule::Constant) return sp_.temperature;
  return std::max(sp_.temperature_min, sp_.temperature * std::pow(sp_.cooling_rate, static_cast<double>(step)));
}

Vec2 GrfSampler::nextVelocity(const Neighbourhood& nb) {
  const ModelParams& mp = energy_.params();
  energy_.prepare(nb);
  const int k_max = sp_.proposals;
  const Vec2 v = nb.own_velocity;
  // Slot 0 is the chain start x_0 = v_i(t); slots 1..K are the proposals, all centred on v.
  ux_[0] = v.x;
  uy_[0] = v.y;
  const auto k_count = static_cast<std::size_t>(k_max);
  if (sp_.proposal == ProposalDraws::Published) {
    // x from one engine, y from the other, each through a fresh distribution (published_draws.hpp).
    PublishedEngines engines = publishedEngines(seed_, nb.self_id, nb.step);
    for (std::size_t k = 1; k <= k_count; ++k) {
      ux_[k] = freshNormal(engines.x, v.x, sigma_);
      uy_[k] = freshNormal(engines.y, v.y, sigma_);
    }
    limitSpeeds(ux_.data() + 1, uy_.data() + 1, k_count, mp.max_speed, mp.speed_limit);
  } else {
    // Proposal k's offsets are normals 2(k-1) and 2(k-1)+1 of the step's batch.
    drawNormals({seed_, nb.self_id, nb.step, Purpose::Proposal}, normals_.data(), normals_.size());
    centredProposals(k_count, v.x, v.y, sigma_, normals_.data(), mp.max_speed, mp.speed_limit, ux_.data() + 1,
                     uy_.data() + 1);
    if (sp_.proposal == ProposalDraws::Mixture) {
      // Stratified, not drawn: exactly one proposal in wide_every is wide, at fixed places
      // (limited as the others are).
      const auto every = static_cast<std::size_t>(sp_.wide_every);
      for (std::size_t k = every; k <= k_count; k += every) {
        const Vec2 wide =
            limitSpeed({v.x + sp_.wide_sigma * normals_[2 * k - 2], v.y + sp_.wide_sigma * normals_[2 * k - 1]},
                       mp.max_speed, mp.speed_limit);
        ux_[k] = wide.x;
        uy_[k] = wide.y;
      }
    }
  }
  EnergyModel::padCandidates(ux_.data(), k_count + 1);
  EnergyModel::padCandidates(uy_.data(), k_count + 1);
  energy_.energiesPadded(ux_.data(), uy_.data(), k_count + 1, e_.data());
  drawExponentials({seed_, nb.self_id, nb.step, Purpose::Accept}, exp_draws_.data(), exp_draws_.size());
  const double temperature = temperatureAt(nb.step);
  const Vec2 x = runChain(v, e_[0], ux_.data() + 1, uy_.data() + 1, e_.data() + 1, exp_draws_.data(), k_max,
                          temperature, sp_.burn_in, sp_.output);
  if (sp_.proposal == ProposalDraws::Adaptive) {
    // A Robbins-Monro step on log sigma towards the target acceptance: each step's chain is a
    // Metropolis chain with the sigma its robot's past set, and the scale follows the robot's
    // energy landscape (narrower in a group's steep well, wider where it is flat).
    if (!adaptive_robot_) adaptive_robot_ = nb.self_id;
    if (*adaptive_robot_ != nb.self_id) {
      throw std::logic_error("GrfSampler: sampler.proposal adaptive keeps one robot's sigma; robot " +
                             std::to_string(*adaptive_robot_) + "'s sampler was asked for robot " +
                             std::to_string(nb.self_id));
    }
    const double share =
        acceptedProposals(e_[0], e_.data() + 1, exp_draws_.data(), k_max, temperature) / static_cast<double>(k_max);
    sigma_ = std::clamp(sigma_ * std::exp(sp_.adaptive_gain * (share - sp_.adaptive_target)), sp_.adaptive_sigma_min,
                        sp_.adaptive_sigma_max);
  }
  return limitSpeed(x, mp.max_speed, mp.speed_limit);
}

}  // namespace grf
