#include "grf/sampler.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "grf/potential.hpp"
#include "grf/published_draws.hpp"
#include "grf/random_lanes.hpp"

namespace grf {
namespace {

#if !defined(__SSE2__)
// a ? x : y without a branch (the accept decision is a coin flip the predictor cannot learn).
inline double select(bool a, double x, double y) {
  const std::uint64_t mask = 0 - static_cast<std::uint64_t>(a);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(x) & mask) | (std::bit_cast<std::uint64_t>(y) & ~mask));
}
#endif

std::size_t wholeRounds(std::size_t n) { return (n + kDrawRound - 1) / kDrawRound * kDrawRound; }

}  // namespace

Vec2 runChain(Vec2 x0, double e0, const double* ux, const double* uy, const double* energies, const double* exp_draws,
              int k_max, double temperature, double burn_in, SamplerOutput output) {
  // States x_0 .. x_K; the output averages x_b .. x_K.
  const int b = std::min(static_cast<int>(std::floor(burn_in * (k_max + 1))), k_max);
  double cx = x0.x, cy = x0.y, e_current = e0;
  double sum_x = 0.0, sum_y = 0.0;
  int count = 0;
  if (b == 0) {
    sum_x = x0.x;
    sum_y = x0.y;
    count = 1;
  }
  // Metropolis: accept with probability min(1, exp(-(E(u) - E_{k-1}) / T)). With xi a standard
  // exponential draw, P(xi >= dE / T) is exactly that, and downhill moves (dE <= 0 <= xi)
  // always pass: no exp, no branch. The test is written E(u) - T xi <= E_{k-1}: its left side
  // does not depend on the chain, so the chain's critical path is one compare and a select.
#if defined(__SSE2__)
  // The same selects in SSE2 registers: the chain's critical path (E_{k-1} -> compare ->
  // select) then never leaves the floating-point unit.
  __m128d cur = _mm_set_pd(cy, cx);
  __m128d e_cur = _mm_set_sd(e_current);
  const __m128d t = _mm_set_sd(temperature);
  auto step = [&](int k) {
    const __m128d e = _mm_set_sd(energies[k - 1]);
    const __m128d bar = _mm_sub_sd(e, _mm_mul_sd(t, _mm_set_sd(exp_draws[k - 1])));
    const __m128d accept_sd = _mm_cmple_sd(bar, e_cur);
    const __m128d accept = _mm_unpacklo_pd(accept_sd, accept_sd);  // both lanes
    const __m128d u = _mm_set_pd(uy[k - 1], ux[k - 1]);
    cur = _mm_or_pd(_mm_and_pd(accept, u), _mm_andnot_pd(accept, cur));
    e_cur = _mm_or_pd(_mm_and_pd(accept_sd, e), _mm_andnot_pd(accept_sd, e_cur));
  };
  auto current = [&] {
    cx = _mm_cvtsd_f64(cur);
    cy = _mm_cvtsd_f64(_mm_unpackhi_pd(cur, cur));
  };
  int k = 1;
  for (; k < b; ++k) step(k);  // burn-in
  __m128d sum = _mm_set_pd(sum_y, sum_x);
  for (; k <= k_max; ++k) {
    step(k);
    sum = _mm_add_pd(sum, cur);
    ++count;
  }
  sum_x = _mm_cvtsd_f64(sum);
  sum_y = _mm_cvtsd_f64(_mm_unpackhi_pd(sum, sum));
  current();
#else
  auto step = [&](int k) {
    const double e = energies[k - 1];
    const bool accept = e - temperature * exp_draws[k - 1] <= e_current;
    cx = select(accept, ux[k - 1], cx);
    cy = select(accept, uy[k - 1], cy);
    e_current = select(accept, e, e_current);
  };
  int k = 1;
  for (; k < b; ++k) step(k);  // burn-in
  for (; k <= k_max; ++k) {
    step(k);
    sum_x += cx;
    sum_y += cy;
    ++count;
  }
#endif
  if (output == SamplerOutput::Sample) return {cx, cy};
  return {sum_x / count, sum_y / count};
}

GrfSampler::GrfSampler(const ModelParams& model, const SamplerParams& sampler, std::uint64_t seed)
    : sp_(sampler), seed_(seed), energy_(model) {
  const std::size_t n = static_cast<std::size_t>(sp_.proposals) + 1;
  ux_.resize(n);
  uy_.resize(n);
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
      ux_[k] = freshNormal(engines.x, v.x, sp_.sigma);
      uy_[k] = freshNormal(engines.y, v.y, sp_.sigma);
    }
  } else {
    // Proposal k's offsets are normals 2(k-1) and 2(k-1)+1 of the step's batch.
    drawNormals({seed_, nb.self_id, nb.step, Purpose::Proposal}, normals_.data(), normals_.size());
    for (std::size_t k = 1; k <= k_count; ++k) {
      ux_[k] = v.x + sp_.sigma * normals_[2 * k - 2];
      uy_[k] = v.y + sp_.sigma * normals_[2 * k - 1];
    }
    if (sp_.proposal == ProposalDraws::Mixture) {
      // Stratified, not drawn: exactly one proposal in wide_every is wide, at fixed places.
      const auto every = static_cast<std::size_t>(sp_.wide_every);
      for (std::size_t k = every; k <= k_count; k += every) {
        ux_[k] = v.x + sp_.wide_sigma * normals_[2 * k - 2];
        uy_[k] = v.y + sp_.wide_sigma * normals_[2 * k - 1];
      }
    }
  }
  limitSpeeds(ux_.data() + 1, uy_.data() + 1, k_count, mp.max_speed, mp.speed_limit);
  energy_.energies(ux_.data(), uy_.data(), k_count + 1, e_.data());
  drawExponentials({seed_, nb.self_id, nb.step, Purpose::Accept}, exp_draws_.data(), exp_draws_.size());
  const Vec2 x = runChain(v, e_[0], ux_.data() + 1, uy_.data() + 1, e_.data() + 1, exp_draws_.data(), k_max,
                          temperatureAt(nb.step), sp_.burn_in, sp_.output);
  return limitSpeed(x, mp.max_speed, mp.speed_limit);
}

}  // namespace grf
