#include "grf/energy.hpp"
#include "candidate_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace grf {
namespace {

// One group mate against every candidate k: pair term within lambda, consensus between
// r_safe and lambda, and a count of candidates that would lose it (E_break). Free functions
// with restrict pointers and 0/1 masks so that the loop vectorises.
GRF_CANDIDATE_LOOP void sameGroupTerms(const Potential phi, std::size_t n, const double* __restrict ox,
                                       const double* __restrict oy, const double* __restrict ux,
                                       const double* __restrict uy, double qx, double qy, double wx, double wy,
                                       double lambda, double r_safe, double k_pair, double c, double m,
                                       double* __restrict broken, double* __restrict pair, double* __restrict gx,
                                       double* __restrict gy, double* __restrict mass) {
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = ox[k] - qx, dy = oy[k] - qy;
    const double d = std::sqrt(dx * dx + dy * dy);
    const double e = phi(k_pair * d, c);
    // Masks multiply finite values, so the sums are exactly those of branches.
    const double in_range = d <= lambda ? 1.0 : 0.0;
    const double consensus = (d > r_safe ? 1.0 : 0.0) * (d < lambda ? 1.0 : 0.0);
    broken[k] += 1.0 - in_range;
    pair[k] += in_range * e;
    gx[k] += consensus * (wx - ux[k]);
    gy[k] += consensus * (wy - uy[k]);
    mass[k] += consensus * m;
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
// sameGroupTerms() in AVX-512, where the mates' loop spends most of a run. Compares go to
// lane masks, so the masks' 0/1 multiplications become masked adds and the count of lost
// mates a masked move. For bounded inputs (see bounded_neighbours_) the bits are those of
// sameGroupTerms():
// - every term is finite, so a masked-out term would have added 0 times a finite value, +-0,
//   to a sum that is never -0 (each starts at +0 or m > 0, and x + -x is +0): no change;
// - broken[k] is set to 1 instead of counted up: only broken[k] != 0 is read;
// - with pair_within_range false the pair term is added at every distance, as the portable
//   loop's mask would where no mate is lost (1 e is e), and where one is, the candidate's pair
//   sum is dropped for E_break.
// Potential's arithmetic is written out in the order operator() evaluates it.
// With First the sums are taken as reset (resetSums(): pair, gx, gy and broken 0, mass m)
// instead of loaded, for the first neighbour a batch meets: the same additions to the same
// values, so the same bits, without the reset's stores and this pass's loads.
template <bool First>
__attribute__((target("avx512f,avx512dq"))) void sameGroupTermsAvx512(
    const Potential::Coefficients& pc, bool pair_within_range, std::size_t n, const double* __restrict ox,
    const double* __restrict oy, const double* __restrict ux, const double* __restrict uy, double qx, double qy,
    double wx, double wy, double lambda, double r_safe, double k_pair, double c, double m, double* __restrict broken,
    double* __restrict pair, double* __restrict gx, double* __restrict gy, double* __restrict mass) {
  const __m512d vqx = _mm512_set1_pd(qx), vqy = _mm512_set1_pd(qy), vwx = _mm512_set1_pd(wx);
  const __m512d vwy = _mm512_set1_pd(wy), vlambda = _mm512_set1_pd(lambda), vsafe = _mm512_set1_pd(r_safe);
  const __m512d vk = _mm512_set1_pd(k_pair), vm = _mm512_set1_pd(m), one = _mm512_set1_pd(1.0);
  const __m512d floor = _mm512_set1_pd(pc.floor), r0 = _mm512_set1_pd(pc.r0), inv_r0 = _mm512_set1_pd(pc.inv_r0);
  const __m512d linear = _mm512_set1_pd(pc.linear), repulsive = _mm512_set1_pd(pc.repulsive);
  const __m512d charge_coulomb = _mm512_set1_pd(c * pc.coulomb);  // (charge coulomb) inv, as operator()
  // The square root in its masked form, all lanes on: GCC 12's plain form trips
  // -Wmaybe-uninitialized (an undefined source operand).
  constexpr __mmask8 kAll = 0xff;
  for (std::size_t k = 0; k < n; k += 8) {
    const __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(ox + k), vqx);
    const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(oy + k), vqy);
    const __m512d d = _mm512_maskz_sqrt_pd(kAll, _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)));
    const __m512d rr = _mm512_add_pd(_mm512_mul_pd(vk, d), floor);
    const __m512d inv = _mm512_div_pd(one, rr);
    const __m512d t = _mm512_mul_pd(r0, inv);
    const __m512d t2 = _mm512_mul_pd(t, t);
    const __m512d t6 = _mm512_mul_pd(_mm512_mul_pd(t2, t2), t2);
    const __m512d linear_part = _mm512_mul_pd(linear, _mm512_sub_pd(one, _mm512_mul_pd(rr, inv_r0)));
    const __m512d e =
        _mm512_add_pd(_mm512_sub_pd(linear_part, _mm512_mul_pd(repulsive, t6)), _mm512_mul_pd(charge_coulomb, inv));
    const __mmask8 in_range = _mm512_cmp_pd_mask(d, vlambda, _CMP_LE_OQ);
    const __mmask8 consensus = _mm512_cmp_pd_mask(d, vsafe, _CMP_GT_OQ) & _mm512_cmp_pd_mask(d, vlambda, _CMP_LT_OQ);
    const __m512d zero = _mm512_setzero_pd();
    const __m512d b = First ? zero : _mm512_loadu_pd(broken + k), p = First ? zero : _mm512_loadu_pd(pair + k);
    _mm512_storeu_pd(broken + k, _mm512_mask_mov_pd(b, static_cast<__mmask8>(~in_range), one));
    _mm512_storeu_pd(pair + k, pair_within_range ? _mm512_mask_add_pd(p, in_range, p, e) : _mm512_add_pd(p, e));
    const __m512d sx = First ? zero : _mm512_loadu_pd(gx + k), sy = First ? zero : _mm512_loadu_pd(gy + k);
    const __m512d sm = First ? vm : _mm512_loadu_pd(mass + k);
    _mm512_storeu_pd(gx + k, _mm512_mask_add_pd(sx, consensus, sx, _mm512_sub_pd(vwx, _mm512_loadu_pd(ux + k))));
    _mm512_storeu_pd(gy + k, _mm512_mask_add_pd(sy, consensus, sy, _mm512_sub_pd(vwy, _mm512_loadu_pd(uy + k))));
    _mm512_storeu_pd(mass + k, _mm512_mask_add_pd(sm, consensus, sm, vm));
  }
}

bool haveAvx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  return yes;
}
#endif

// The sums the neighbours' terms add to, before the first (a loop of its own so that it is
// cloned: in the caller it would get the baseline instruction set's 16-byte stores).
GRF_CANDIDATE_LOOP void resetSums(std::size_t n, double m, double* __restrict pair, double* __restrict gx,
                                  double* __restrict gy, double* __restrict mass, double* __restrict broken) {
  for (std::size_t k = 0; k < n; ++k) {
    pair[k] = 0.0;
    gx[k] = 0.0;
    gy[k] = 0.0;
    mass[k] = m;
    broken[k] = 0.0;
  }
}

// One robot of another group: repulsion only within r_safe, skipped beyond.
GRF_CANDIDATE_LOOP void otherGroupTerms(const Potential phi, std::size_t n, const double* __restrict ox,
                                        const double* __restrict oy, double qx, double qy, double r_safe, double k_pair,
                                        double c, double* __restrict pair) {
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = ox[k] - qx, dy = oy[k] - qy;
    const double d = std::sqrt(dx * dx + dy * dy);
    pair[k] += (d <= r_safe ? 1.0 : 0.0) * phi(k_pair * d, c);
  }
}

// Phi of every gathered obstacle point, from its offset to its candidate.
GRF_CANDIDATE_LOOP void obstaclePotentials(const Potential phi, std::size_t m, const double* __restrict dx,
                                           const double* __restrict dy, double k_obs, double c,
                                           double* __restrict out) {
  for (std::size_t i = 0; i < m; ++i) out[i] = phi(std::sqrt(dx[i] * dx[i] + dy[i] * dy[i]) * k_obs, c);
}

// Whether any candidate's consensus gradient is over its limit. Most often none is, and then
// kineticTerms() skips the division that would scale it (s = 1 multiplies exactly: the same
// values either way).
GRF_CANDIDATE_LOOP bool anyOverLimit(std::size_t n, const double* __restrict gx, const double* __restrict gy,
                                     double g_limit, SpeedLimit kind) {
  unsigned over = 0;
  if (kind == SpeedLimit::Box) {
    for (std::size_t k = 0; k < n; ++k)
      over |= (std::fabs(gx[k]) > g_limit ? 1u : 0u) | (std::fabs(gy[k]) > g_limit ? 1u : 0u);
  } else {
    for (std::size_t k = 0; k < n; ++k) over |= gx[k] * gx[k] + gy[k] * gy[k] > g_limit * g_limit ? 1u : 0u;
  }
  return over != 0;
}

// Adds pair and kinetic terms to the obstacle term in out[k] (E = U_obs + pair + consensus +
// drive), or E_break where a group mate would be lost; branch-free, as limitSpeeds(). With
// scale false no gradient is over its limit (anyOverLimit()).
GRF_CANDIDATE_LOOP void kineticTerms(std::size_t n, const double* __restrict pair, const double* __restrict gx,
                                     const double* __restrict gy, const double* __restrict mass,
                                     const double* __restrict broken, const double* __restrict ux,
                                     const double* __restrict uy, double g_limit, SpeedLimit kind, bool scale,
                                     double vmax, double floor, double e_break, double* __restrict out) {
  // Two loops rather than a test inside one: each vectorises.
  const auto finish = [&](std::size_t k, double g_x, double g_y) {
    const double consensus = 0.5 * mass[k] * (g_x * g_x + g_y * g_y + floor);
    const double drive = 0.5 * mass[k] * (vmax - (ux[k] * ux[k] + uy[k] * uy[k]));
    const double normal = out[k] + pair[k] + consensus + drive;
    out[k] = broken[k] != 0.0 ? out[k] + e_break : normal;
  };
  if (!scale) {
    for (std::size_t k = 0; k < n; ++k) finish(k, gx[k], gy[k]);
    return;
  }
  // One loop per kind of limit: with the test inside, GCC computes both scalings for every
  // candidate (a division, and a square root and a division) and selects one.
  if (kind == SpeedLimit::Box) {
    for (std::size_t k = 0; k < n; ++k) {
      const double g_x = gx[k], g_y = gy[k];
      const double ax = std::fabs(g_x), ay = std::fabs(g_y);
      const double m = ax > ay ? ax : ay;
      const double s = m > g_limit ? g_limit / m : 1.0;
      finish(k, g_x * s, g_y * s);
    }
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double g_x = gx[k], g_y = gy[k];
    const double n2 = g_x * g_x + g_y * g_y;
    const double s = n2 > g_limit * g_limit ? g_limit / std::sqrt(n2) : 1.0;
    finish(k, g_x * s, g_y * s);
  }
}

// Eight doubles as one GCC vector: per lane, `a > b ? a : b` is the scalar select (lowered to
// maxpd or a blend in each instruction set, exact either way).
using V8 = double __attribute__((vector_size(64)));

// The candidates' offsets u dt, and the largest |u dt|^2 among them (NaN ignored: r2 > m ? r2
// : m keeps m), in one pass over n, a multiple of 8; any_nan tells whether an |u dt|^2 was NaN.
// A max is exact and order-free, so eight running maxima give the value of one.
GRF_CANDIDATE_LOOP double candidateOffsets(std::size_t n, const double* __restrict ux, const double* __restrict uy,
                                           double dt, double* __restrict ox, double* __restrict oy, bool& any_nan) {
  V8 m8 = {};
  using L8 = long __attribute__((vector_size(64)));
  L8 nan8 = {};
  for (std::size_t k = 0; k < n; k += 8) {
    // (memcpy, not helpers: a vector passed to or from a function would change the ABI.)
    V8 x, y;
    __builtin_memcpy(&x, ux + k, sizeof x);
    __builtin_memcpy(&y, uy + k, sizeof y);
    const V8 dx = x * dt, dy = y * dt;
    __builtin_memcpy(ox + k, &dx, sizeof dx);
    __builtin_memcpy(oy + k, &dy, sizeof dy);
    const V8 r2 = dx * dx + dy * dy;
    m8 = r2 > m8 ? r2 : m8;
    nan8 |= r2 != r2;
  }
  double m = 0.0;
  bool nan = false;
  for (int i = 0; i < 8; ++i) {
    m = m8[i] > m ? m8[i] : m;
    nan = nan || nan8[i] != 0;
  }
  any_nan = nan;
  return m;
}

// The bounds of the AVX-512 mates' loop (see sameGroupTermsAvx512()): within them no square,
// sum or difference of the loop overflows.
constexpr double kBoundedValue = 1e150;
constexpr double kBoundedOffsetSquare = 1e300;

}  // namespace

EnergyModel::EnergyModel(const ModelParams& params)
    : params_(params), phi_(params.potential), obstacle_range_(params.obstacle_range) {}

// The candidates as the loops read them: padded to a multiple of 8 lanes (no scalar
// remainder), the padding repeating the last candidate (so it leaves the largest offset as it
// is). Copied into scratch arrays, unless the caller's arrays are padded so already.
std::size_t EnergyModel::load(const double* ux, const double* uy, std::size_t n, bool padded_input) {
  const std::size_t padded = paddedSize(n);
  if (pair_.size() < padded) {
    for (auto* v : {&pair_, &gx_, &gy_, &mass_, &broken_, &ox_, &oy_, &cux_, &cuy_}) v->resize(padded);
  }
  if (padded_input) {
    cx_ = ux;
    cy_ = uy;
  } else {
    std::copy(ux, ux + n, cux_.begin());
    std::copy(uy, uy + n, cuy_.begin());
    padCandidates(cux_.data(), n);
    padCandidates(cuy_.data(), n);
    cx_ = cux_.data();
    cy_ = cuy_.data();
  }
  bool any_nan = false;
  const double reach2 = candidateOffsets(padded, cx_, cy_, params_.dt, ox_.data(), oy_.data(), any_nan);
  reach_ = std::sqrt(reach2);
  bounded_candidates_ = !any_nan && reach2 <= kBoundedOffsetSquare;
  return padded;
}

void EnergyModel::prepare(const Neighbourhood& nb) {
  prepared_obstacles_.prepare(nb.obstacles);
  const std::size_t n = nb.neighbours.size();
  px_.resize(n);
  py_.resize(n);
  vx_.resize(n);
  vy_.resize(n);
  same_.resize(n);
  // Sums run over neighbours by increasing id whatever order they arrived in.
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  const auto& ns = nb.neighbours;
  if (!std::is_sorted(ns.begin(), ns.end(), [](const Neighbour& a, const Neighbour& b) { return a.id < b.id; })) {
    std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) { return ns[a].id < ns[b].id; });
  }
  const double dt = params_.dt;
  double sum_vx = 0.0, sum_vy = 0.0;
  bool bounded = true;
  for (std::size_t k = 0; k < n; ++k) {
    const Neighbour& nj = ns[order_[k]];
    // Absolute neighbour velocity from the sensed relative one; constant-velocity prediction.
    const Vec2 v = nb.own_velocity + nj.rel_velocity;
    const Vec2 p = nj.rel_position + v * dt;
    px_[k] = p.x;
    py_[k] = p.y;
    vx_[k] = v.x;
    vy_[k] = v.y;
    same_[k] = nj.group == nb.self_group ? 1 : 0;
    // (NaN fails every <=.)
    bounded = bounded && std::fabs(p.x) <= kBoundedValue && std::fabs(p.y) <= kBoundedValue &&
              std::fabs(v.x) <= kBoundedValue && std::fabs(v.y) <= kBoundedValue;
    if (same_[k]) {
      sum_vx += v.x;
      sum_vy += v.y;
    }
  }
  paper_consensus_ = 0.5 * params_.mass * (sum_vx * sum_vx + sum_vy * sum_vy);
  bounded_neighbours_ = bounded;
}

double EnergyModel::obstacleEnergy(Vec2 u) {
  double e = 0.0;
  const double x = u.x, y = u.y;
  load(&x, &y, 1, false);
  obstacleTerms(1, &e);
  return e;
}

// The obstacle term of candidates 0..n-1 (positions already in ox_/oy_): every candidate's
// points are gathered first, their potentials computed in one vectorised pass, then summed
// per candidate in point order.
void EnergyModel::obstacleTerms(std::size_t n, double* out) {
  if (prepared_obstacles_.empty()) {
    for (std::size_t k = 0; k < n; ++k) out[k] = 0.0;
    return;
  }
  point_dx_.clear();
  point_dy_.clear();
  point_end_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 p{ox_[k], oy_[k]};
    prepared_obstacles_.sample(p, obstacle_range_, params_.obstacle_spacing, [&](Vec2 o) {
      point_dx_.push_back(p.x - o.x);
      point_dy_.push_back(p.y - o.y);
    });
    point_end_[k] = point_dx_.size();
  }
  const std::size_t m = point_dx_.size();
  point_phi_.resize(m);
  obstaclePotentials(phi_, m, point_dx_.data(), point_dy_.data(), params_.obstacle_scale, params_.charge_obstacle,
                     point_phi_.data());
  std::size_t begin = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double e = 0.0;
    for (std::size_t i = begin; i < point_end_[k]; ++i) e += point_phi_[i];
    out[k] = e;
    begin = point_end_[k];
  }
}

void EnergyModel::energies(const double* ux, const double* uy, std::size_t n, double* out) {
  if (n == 0) return;
  energiesOfLoaded(n, load(ux, uy, n, false), out);
}

void EnergyModel::energiesPadded(const double* ux, const double* uy, std::size_t n, double* out) {
  if (n == 0) return;
  energiesOfLoaded(n, load(ux, uy, n, true), out);
}

void EnergyModel::energiesOfLoaded(std::size_t n, std::size_t padded, double* out) {
  obstacleTerms(n, out);
  if (params_.profile == Profile::Reference) {
    pairAndKineticReference(n, padded, out);
  } else {
    pairAndKineticPaper(n, padded, out);
  }
}

void EnergyModel::potentials(const double* ux, const double* uy, std::size_t n, double* out) {
  if (n == 0) return;
  const std::size_t padded = load(ux, uy, n, false);
  obstacleTerms(n, out);
  if (params_.profile == Profile::Reference) {
    pairTermsReference(padded, true);
  } else {
    pairTermsPaper(padded);
  }
  for (std::size_t k = 0; k < n; ++k) out[k] += pair_[k];
}

double EnergyModel::energy(Vec2 u) {
  double e = 0.0;
  energies(&u.x, &u.y, 1, &e);
  return e;
}

// Reference profile. Inner loops run over candidates and are branch-free, so they vectorise.
void EnergyModel::pairAndKineticReference(std::size_t n, std::size_t padded, double* out) {
  pairTermsReference(padded, false);
  const bool scale = anyOverLimit(n, gx_.data(), gy_.data(), params_.consensus_limit, params_.speed_limit);
  kineticTerms(n, pair_.data(), gx_.data(), gy_.data(), mass_.data(), broken_.data(), cx_, cy_, params_.consensus_limit,
               params_.speed_limit, scale, params_.max_speed, params_.kinetic_floor, params_.break_energy, out);
}

// A robot of another group adds only within r_safe of a candidate's position, so one farther
// than r_safe plus the largest candidate offset from every candidate would add exactly 0 (a
// mask of 0 times a finite potential) and is left out: the same bits, fewer evaluations.
void EnergyModel::pairTermsReference(std::size_t padded, bool pair_within_range) {
  const double lambda = params_.sensing_range, r_safe = params_.safe_range;
  const double k_pair = params_.pair_scale, m = params_.mass;
  double* __restrict pair = pair_.data();
  double* __restrict gx = gx_.data();
  double* __restrict gy = gy_.data();
  double* __restrict mass = mass_.data();
  double* __restrict broken = broken_.data();
  const double* __restrict ox = ox_.data();
  const double* __restrict oy = oy_.data();
  const double* __restrict ux = cx_;
  const double* __restrict uy = cy_;
  // The sums are reset by the first group mate's AVX-512 pass (sameGroupTermsAvx512<true>), or
  // here, before the first other pass or when no neighbour adds anything.
  bool reset = false;
  const auto resetOnce = [&] {
    if (!reset) resetSums(padded, m, pair, gx, gy, mass, broken);
    reset = true;
  };
  // The relative margin covers the roundings of both distances.
  const double cutoff = (r_safe + reach_) * (1.0 + 1e-9) + 1e-12;
  const Potential phi = phi_;
#if defined(__x86_64__) && defined(__GNUC__)
  const bool avx512 = mate_loop_ == MateLoop::Fastest && bounded_neighbours_ && bounded_candidates_ && haveAvx512();
  const Potential::Coefficients coefficients = phi_.coefficients();
#else
  (void)pair_within_range;
#endif
  for (std::size_t j = 0; j < px_.size(); ++j) {
    const double qx = px_[j], qy = py_[j], wx = vx_[j], wy = vy_[j];
    if (!same_[j] && qx * qx + qy * qy > cutoff * cutoff) continue;
    if (same_[j]) {
      const double c = params_.charge_same;
#if defined(__x86_64__) && defined(__GNUC__)
      if (avx512) {
        const auto terms = reset ? sameGroupTermsAvx512<false> : sameGroupTermsAvx512<true>;
        terms(coefficients, pair_within_range, padded, ox, oy, ux, uy, qx, qy, wx, wy, lambda, r_safe, k_pair, c, m,
              broken, pair, gx, gy, mass);
        reset = true;
        continue;
      }
#endif
      resetOnce();
      sameGroupTerms(phi, padded, ox, oy, ux, uy, qx, qy, wx, wy, lambda, r_safe, k_pair, c, m, broken, pair, gx, gy,
                     mass);
    } else {
      resetOnce();
      const double c = params_.charge_other;
      otherGroupTerms(phi, padded, ox, oy, qx, qy, r_safe, k_pair, c, pair);
    }
  }
  resetOnce();
}

// Paper profile: every neighbour at every distance, constant consensus term, E_k(vmax - |u|).
void EnergyModel::pairAndKineticPaper(std::size_t n, std::size_t padded, double* out) {
  pairTermsPaper(padded);
  const double* __restrict pair = pair_.data();
  const double* __restrict ux = cx_;
  const double* __restrict uy = cy_;
  const double vmax = params_.max_speed, m = params_.mass;
  for (std::size_t k = 0; k < n; ++k) {
    const double speed_gap = vmax - std::sqrt(ux[k] * ux[k] + uy[k] * uy[k]);
    out[k] += pair[k];
    out[k] += paper_consensus_;
    out[k] += 0.5 * m * speed_gap * speed_gap;
  }
}

GRF_CANDIDATE_LOOP void EnergyModel::pairTermsPaper(std::size_t padded) {
  const double k_pair = params_.pair_scale;
  double* __restrict pair = pair_.data();
  const double* __restrict ox = ox_.data();
  const double* __restrict oy = oy_.data();
  for (std::size_t k = 0; k < padded; ++k) pair[k] = 0.0;
  const Potential phi = phi_;
  for (std::size_t j = 0; j < px_.size(); ++j) {
    const double qx = px_[j], qy = py_[j];
    const double c = same_[j] ? params_.charge_same : params_.charge_other;
    for (std::size_t k = 0; k < padded; ++k) {
      const double dx = ox[k] - qx, dy = oy[k] - qy;
      pair[k] += phi(k_pair * std::sqrt(dx * dx + dy * dy), c);
    }
  }
}

}  // namespace grf
