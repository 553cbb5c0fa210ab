#include "grf/random_lanes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "candidate_loop.hpp"
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace grf {
namespace {

constexpr std::size_t kLanes = 8;

// Both ziggurats have 1024 layers: 99.6 % of normal and 99.4 % of exponential draws take the
// fast path (97.2 % and 97.8 % with RandomStream's 128 and 256 layers), and the slow path,
// with its exp and log, is what a draw costs. A word's bits 0-9 pick the layer, bit 10 the
// normal's sign, bits 12-63 the uniform.
constexpr unsigned kLayerBits = 10;
constexpr std::size_t kLayers = std::size_t{1} << kLayerBits;
constexpr std::uint64_t kSignBit = std::uint64_t{1} << kLayerBits;

// r (the base strip's edge) and v (each layer's area) of the 1024-layer constructions, solved
// here so that the top layer closes (residual below 1e-13).
constexpr double kNormalR = 4.038849846109504;
constexpr double kNormalV = 0.0012263246463530893;
constexpr double kExponentialR = 9.256164544265543;
constexpr double kExponentialV = 0.0009796789906620215;

// x[0] the base strip's width, x[1] = r, x[kLayers] = 0; f = the density's shape at x; the
// fast table holds (x[i], x[i+1] / x[i]) side by side, so one 16-byte load serves a lane.
// For the wedge of layer i (1 <= i < kLayers, x in [x[i+1], x[i]]): the slope of the chord
// through its corners, the shape's slope at x[i], and whether the shape is convex (+1) or
// concave (-1) over the whole layer (0: it changes there).
struct Ziggurat {
  double x[kLayers + 1];
  double f[kLayers + 1];
  alignas(64) double fast[2 * kLayers];
  double chord[kLayers];
  double tangent[kLayers];
  int curvature[kLayers];
};

// `inflection`: the shape is concave below it and convex above.
template <typename Shape, typename Inverse, typename Slope>
Ziggurat makeZiggurat(double r, double v, Shape shape, Inverse inverse, Slope slope, double inflection) {
  Ziggurat z{};
  z.x[0] = v / shape(r);
  z.x[1] = r;
  for (std::size_t i = 1; i < kLayers - 1; ++i) z.x[i + 1] = inverse(v / z.x[i] + shape(z.x[i]));
  z.x[kLayers] = 0.0;
  for (std::size_t i = 0; i <= kLayers; ++i) z.f[i] = shape(z.x[i]);
  for (std::size_t i = 0; i < kLayers; ++i) {
    z.fast[2 * i] = z.x[i];
    z.fast[2 * i + 1] = z.x[i + 1] / z.x[i];
    z.chord[i] = (z.f[i + 1] - z.f[i]) / (z.x[i + 1] - z.x[i]);
    z.tangent[i] = slope(z.x[i]);
    z.curvature[i] = z.x[i + 1] >= inflection ? 1 : (z.x[i] <= inflection ? -1 : 0);
  }
  return z;
}

double normalShape(double t) { return std::exp(-0.5 * t * t); }
double exponentialShape(double t) { return std::exp(-t); }

const Ziggurat kNormal = makeZiggurat(
    kNormalR, kNormalV, normalShape, [](double y) { return std::sqrt(-2.0 * std::log(y)); },
    [](double t) { return -t * normalShape(t); }, 1.0);
const Ziggurat kExponential = makeZiggurat(
    kExponentialR, kExponentialV, exponentialShape, [](double y) { return -std::log(y); },
    [](double t) { return -exponentialShape(t); }, -std::numeric_limits<double>::infinity());

// How far outside the chord-tangent band a wedge point must lie to be decided without the
// shape: far beyond the roundings of the band (a few 1e-16: every f <= 1) and of the shape's
// own exp (its argument rounded twice, |-t t / 2| <= 8.2, and exp within an ulp: under 3e-15).
constexpr double kWedgeMargin = 1e-13;

// y < shape(v), for v in layer i's span and y in its wedge. Between x[i+1] and x[i] a convex
// shape lies above its tangent at x[i] and below the chord, a concave one the other way, so a
// point clearly below the lower line or above the upper one is decided from them: the same
// answer as y < shape(v), which is computed for the rest (and with `bounds` off, for all).
template <typename Shape>
bool underShape(const Ziggurat& z, std::size_t i, double v, double y, Shape shape, bool bounds) {
  if (bounds && z.curvature[i] != 0 && v >= z.x[i + 1] && v <= z.x[i]) {
    const double dv = v - z.x[i];
    const double chord = z.f[i] + dv * z.chord[i], tangent = z.f[i] + dv * z.tangent[i];
    const double lower = z.curvature[i] > 0 ? tangent : chord, upper = z.curvature[i] > 0 ? chord : tangent;
    if (y < lower - kWedgeMargin) return true;
    if (y > upper + kWedgeMargin) return false;
  }
  return y < shape(v);
}

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Eight xoshiro256++ states, structure of arrays, and the state of the scalar stream that
// finishes slow draws.
struct Lanes {
  alignas(64) std::uint64_t s0[kLanes], s1[kLanes], s2[kLanes], s3[kLanes];
  std::uint64_t fallback[4];
};

// SplitMix64's outputs z + (i+1) gamma, mixed, for i = 0..35, straight into the lanes: output
// 4 lane + r seeds word r of lane `lane`, outputs 32-35 the fallback stream. Loops the vector
// units take whole (integer arithmetic, the same bits in every instruction set), with no
// transposition after them.
GRF_CANDIDATE_LOOP void splitMixLanes(std::uint64_t z, std::uint64_t* __restrict s0, std::uint64_t* __restrict s1,
                                      std::uint64_t* __restrict s2, std::uint64_t* __restrict s3,
                                      std::uint64_t* __restrict fallback) {
  constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;
  for (std::uint64_t i = 0; i < kLanes; ++i) {
    s0[i] = mix(z + (4 * i + 1) * kGamma);
    s1[i] = mix(z + (4 * i + 2) * kGamma);
    s2[i] = mix(z + (4 * i + 3) * kGamma);
    s3[i] = mix(z + (4 * i + 4) * kGamma);
  }
  for (std::uint64_t i = 0; i < 4; ++i) fallback[i] = mix(z + (4 * kLanes + i + 1) * kGamma);
}

// The key through the mixer part by part (as RandomStream does, with another final constant,
// so a batch is unrelated to the scalar stream of the same key), then 36 SplitMix64 outputs.
// The mixed (seed, robot, step) is kept per thread for the next key: a robot's step draws two
// batches (proposals, then accept draws) whose keys differ only after it, and a chain of
// three dependent mixes is a fifth of a seeding.
std::uint64_t mixedPrefix(const StreamKey& k) {
  struct Prefix {
    std::uint64_t seed = 0, robot = 0, step = 0, mixed = 0;
    bool valid = false;
  };
  thread_local Prefix last;
  if (!last.valid || last.seed != k.seed || last.robot != k.robot || last.step != k.step) {
    std::uint64_t z = mix(k.seed + 0x9e3779b97f4a7c15ULL);
    z = mix(z ^ (k.robot + 0x632be59bd9b4e019ULL));
    z = mix(z ^ (k.step + 0x85157af5a2f2b3d1ULL));
    last = {k.seed, k.robot, k.step, z, true};
  }
  return last.mixed;
}

Lanes seedLanes(const StreamKey& k) {
  std::uint64_t z = mixedPrefix(k);
  z = mix(z ^ (static_cast<std::uint64_t>(k.purpose) + 0xd6e8feb86659fd93ULL));
  z = mix(z ^ (k.extra + 0x3c79ac492ba7b653ULL));
  Lanes l;  // every word written below
  splitMixLanes(z, l.s0, l.s1, l.s2, l.s3, l.fallback);
  return l;
}

inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// The top 52 bits as a double in [0, 1): the exponent of 1.0 with those bits as mantissa,
// minus 1 (exact, and without a 64-bit integer conversion, which AVX2 lacks).
inline double unit52(std::uint64_t w) { return std::bit_cast<double>((w >> 12) | 0x3ff0000000000000ULL) - 1.0; }

inline std::size_t layerOf(std::uint64_t w) { return static_cast<std::size_t>(w & (kLayers - 1)); }

// What a round of eight draws leaves besides its values: which lanes failed the fast test
// (bit i) and their words, for the slow path.
// No initialisers: draw() keeps an array of them on the stack and writes each before use.
struct SlowRound {
  std::size_t round;
  unsigned mask;
  alignas(32) std::uint64_t words[kLanes];
};

// One round: value = u x[layer] (with the sign bit for normals), fast when u < ratio[layer].
template <bool Signed>
unsigned roundScalar(Lanes& l, const double* fast, double* out, std::uint64_t* words) {
  unsigned mask = 0;
  for (std::size_t i = 0; i < kLanes; ++i) {
    const std::uint64_t w = rotl(l.s0[i] + l.s3[i], 23) + l.s0[i];
    const std::uint64_t t = l.s1[i] << 17;
    l.s2[i] ^= l.s0[i];
    l.s3[i] ^= l.s1[i];
    l.s1[i] ^= l.s2[i];
    l.s0[i] ^= l.s3[i];
    l.s2[i] ^= t;
    l.s3[i] = rotl(l.s3[i], 45);
    words[i] = w;
    const std::size_t layer = layerOf(w);
    const double u = unit52(w);
    std::uint64_t v = std::bit_cast<std::uint64_t>(u * fast[2 * layer]);
    if constexpr (Signed) v ^= (w & kSignBit) << (63 - kLayerBits);
    out[i] = std::bit_cast<double>(v);
    mask |= (u < fast[2 * layer + 1] ? 0u : 1u) << i;
  }
  return mask;
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same rounds in AVX2, four lanes per vector: integer operations, one exact subtraction,
// one multiplication and a compare, so the same bits as roundScalar.
__attribute__((target("avx2"))) inline __m256i rotl256(__m256i x, int k) {
  return _mm256_or_si256(_mm256_slli_epi64(x, k), _mm256_srli_epi64(x, 64 - k));
}

template <bool Signed>
__attribute__((target("avx2"))) std::size_t roundsAvx2(Lanes& l, const double* fast, double* out, std::size_t rounds,
                                                       SlowRound* slow) {
  __m256i s0[2], s1[2], s2[2], s3[2];
  for (std::size_t h = 0; h < 2; ++h) {
    s0[h] = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.s0 + 4 * h));
    s1[h] = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.s1 + 4 * h));
    s2[h] = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.s2 + 4 * h));
    s3[h] = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.s3 + 4 * h));
  }
  const __m256i one_bits = _mm256_set1_epi64x(0x3ff0000000000000LL);
  const __m256d one = _mm256_set1_pd(1.0);
  std::size_t slow_rounds = 0;
  for (std::size_t r = 0; r < rounds; ++r) {
    unsigned mask = 0;
    alignas(32) std::uint64_t words[kLanes];
    for (std::size_t h = 0; h < 2; ++h) {
      const __m256i w = _mm256_add_epi64(rotl256(_mm256_add_epi64(s0[h], s3[h]), 23), s0[h]);
      const __m256i t = _mm256_slli_epi64(s1[h], 17);
      s2[h] = _mm256_xor_si256(s2[h], s0[h]);
      s3[h] = _mm256_xor_si256(s3[h], s1[h]);
      s1[h] = _mm256_xor_si256(s1[h], s2[h]);
      s0[h] = _mm256_xor_si256(s0[h], s3[h]);
      s2[h] = _mm256_xor_si256(s2[h], t);
      s3[h] = rotl256(s3[h], 45);
      // The layers through memory: four loads of (x, ratio) pairs are cheaper than gathers.
      std::uint64_t* lw = words + 4 * h;
      _mm256_store_si256(reinterpret_cast<__m256i*>(lw), w);
      const auto entry = [&](std::size_t i) { return _mm_load_pd(fast + 2 * layerOf(lw[i])); };
      const __m256d e02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(entry(0)), entry(2), 1);
      const __m256d e13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(entry(1)), entry(3), 1);
      const __m256d x = _mm256_unpacklo_pd(e02, e13);
      const __m256d ratio = _mm256_unpackhi_pd(e02, e13);
      const __m256d u = _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(w, 12), one_bits)), one);
      __m256d v = _mm256_mul_pd(u, x);
      if constexpr (Signed) {
        const __m256i sign = _mm256_slli_epi64(_mm256_srli_epi64(w, kLayerBits), 63);
        v = _mm256_xor_pd(v, _mm256_castsi256_pd(sign));
      }
      _mm256_storeu_pd(out + r * kLanes + 4 * h, v);
      const unsigned fast_lanes = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(u, ratio, _CMP_LT_OQ)));
      mask |= (~fast_lanes & 0xfu) << (4 * h);
    }
    if (mask != 0) {
      SlowRound& s = slow[slow_rounds++];
      s.round = r;
      s.mask = mask;
      std::memcpy(s.words, words, sizeof words);
    }
  }
  for (std::size_t h = 0; h < 2; ++h) {
    _mm256_store_si256(reinterpret_cast<__m256i*>(l.s0 + 4 * h), s0[h]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(l.s1 + 4 * h), s1[h]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(l.s2 + 4 * h), s2[h]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(l.s3 + 4 * h), s3[h]);
  }
  return slow_rounds;
}

bool haveAvx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

// The same rounds in AVX-512, the eight lanes in one vector: native rotates, the fast test
// straight into a lane mask, and the table's (x, ratio) pairs put together by two permutes
// (eight 16-byte loads: gathers measured slower on this project's AMD EPYC).
template <bool Signed>
__attribute__((target("avx512f,avx512vl,avx512dq"))) std::size_t roundsAvx512(Lanes& l, const double* fast, double* out,
                                                                              std::size_t rounds, SlowRound* slow) {
  __m512i s0 = _mm512_load_si512(l.s0), s1 = _mm512_load_si512(l.s1);
  __m512i s2 = _mm512_load_si512(l.s2), s3 = _mm512_load_si512(l.s3);
  const __m512i one_bits = _mm512_set1_epi64(0x3ff0000000000000LL);
  const __m512d one = _mm512_set1_pd(1.0);
  // Lanes 0-3 of a pair vector hold entries 0-3 (x, ratio, x, ratio ...), the other entries 4-7.
  const __m512i evens = _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0);
  const __m512i odds = _mm512_set_epi64(15, 13, 11, 9, 7, 5, 3, 1);
  const __m512i layer_mask = _mm512_set1_epi64(static_cast<long long>(kLayers - 1));
  // The shifts and rotates in their masked form, all lanes on: GCC 12's plain forms pass an
  // undefined source that -Wmaybe-uninitialized reports.
  constexpr __mmask8 kAll = 0xff;
  std::size_t slow_rounds = 0;
  for (std::size_t r = 0; r < rounds; ++r) {
    const __m512i w = _mm512_add_epi64(_mm512_maskz_rol_epi64(kAll, _mm512_add_epi64(s0, s3), 23), s0);
    const __m512i t = _mm512_maskz_slli_epi64(kAll, s1, 17);
    s2 = _mm512_xor_si512(s2, s0);
    s3 = _mm512_xor_si512(s3, s1);
    s1 = _mm512_xor_si512(s1, s2);
    s0 = _mm512_xor_si512(s0, s3);
    s2 = _mm512_xor_si512(s2, t);
    s3 = _mm512_maskz_rol_epi64(kAll, s3, 45);
    // The lanes' byte offsets into the table (layer times 16, 14 bits) narrowed to eight 16-bit
    // fields of two general registers: one shuffle and two moves take them out of the vector,
    // where taking each 64-bit lane out on its own costs a dozen shuffles, the round's bound.
    const __m128i offsets16 =
        _mm512_maskz_cvtepi64_epi16(kAll, _mm512_maskz_slli_epi64(kAll, _mm512_and_si512(w, layer_mask), 4));
    const std::uint64_t offsets_low = static_cast<std::uint64_t>(_mm_cvtsi128_si64(offsets16));
    const std::uint64_t offsets_high = static_cast<std::uint64_t>(_mm_extract_epi64(offsets16, 1));
    const char* table = reinterpret_cast<const char*>(fast);
    const auto entry = [&](std::size_t i) {
      const std::uint64_t field = (i < 4 ? offsets_low >> (16 * i) : offsets_high >> (16 * (i - 4))) & 0xffffu;
      return _mm_load_pd(reinterpret_cast<const double*>(table + field));
    };
    // (A lambda would not inherit this function's target: the inserts are written out.)
    __m512d lo = _mm512_castpd128_pd512(entry(0)), hi = _mm512_castpd128_pd512(entry(4));
    lo = _mm512_insertf64x2(lo, entry(1), 1);
    hi = _mm512_insertf64x2(hi, entry(5), 1);
    lo = _mm512_insertf64x2(lo, entry(2), 2);
    hi = _mm512_insertf64x2(hi, entry(6), 2);
    lo = _mm512_insertf64x2(lo, entry(3), 3);
    hi = _mm512_insertf64x2(hi, entry(7), 3);
    const __m512d x = _mm512_permutex2var_pd(lo, evens, hi);
    const __m512d ratio = _mm512_permutex2var_pd(lo, odds, hi);
    const __m512d u =
        _mm512_sub_pd(_mm512_castsi512_pd(_mm512_or_si512(_mm512_maskz_srli_epi64(kAll, w, 12), one_bits)), one);
    __m512d v = _mm512_mul_pd(u, x);
    if constexpr (Signed) {
      const __m512i sign = _mm512_maskz_slli_epi64(kAll, _mm512_maskz_srli_epi64(kAll, w, kLayerBits), 63);
      v = _mm512_xor_pd(v, _mm512_castsi512_pd(sign));
    }
    _mm512_storeu_pd(out + r * kLanes, v);
    const unsigned mask = ~static_cast<unsigned>(_mm512_cmp_pd_mask(u, ratio, _CMP_LT_OQ)) & 0xffu;
    // Recorded every round and kept when a lane failed: a branch here would be mispredicted
    // at nearly every slow round.
    SlowRound& s = slow[slow_rounds];
    s.round = r;
    s.mask = mask;
    _mm512_storeu_si512(s.words, w);
    slow_rounds += mask != 0 ? 1 : 0;
  }
  _mm512_store_si512(l.s0, s0);
  _mm512_store_si512(l.s1, s1);
  _mm512_store_si512(l.s2, s2);
  _mm512_store_si512(l.s3, s3);
  return slow_rounds;
}

bool haveAvx512() {
  static const bool yes =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
  return yes;
}
#endif

// The slow path of a draw whose fast test failed: the tail beyond r, or the wedge test, and
// on rejection a whole new draw from the fallback stream.
double normalSlow(RandomStream& s, std::uint64_t w, bool bounds) {
  for (;;) {
    const std::size_t layer = layerOf(w);
    const bool negative = (w & kSignBit) != 0;
    double v;
    if (layer == 0) {
      // Marsaglia's tail method.
      double a, b;
      do {
        a = -std::log(1.0 - s.uniform()) / kNormalR;
        b = -std::log(1.0 - s.uniform());
      } while (2.0 * b < a * a);
      v = kNormalR + a;
      return negative ? -v : v;
    }
    v = unit52(w) * kNormal.x[layer];
    const double y = kNormal.f[layer] + s.uniform() * (kNormal.f[layer + 1] - kNormal.f[layer]);
    if (underShape(kNormal, layer, v, y, normalShape, bounds)) return negative ? -v : v;
    w = s.nextU64();
    const double u = unit52(w);
    if (u < kNormal.fast[2 * layerOf(w) + 1]) {
      v = u * kNormal.x[layerOf(w)];
      return (w & kSignBit) != 0 ? -v : v;
    }
  }
}

double exponentialSlow(RandomStream& s, std::uint64_t w, bool bounds) {
  double offset = 0.0;
  for (;;) {
    const std::size_t layer = layerOf(w);
    if (layer == 0) {
      offset += kExponentialR;  // the tail beyond r is r plus another exponential
    } else {
      const double v = unit52(w) * kExponential.x[layer];
      const double y = kExponential.f[layer] + s.uniform() * (kExponential.f[layer + 1] - kExponential.f[layer]);
      if (underShape(kExponential, layer, v, y, exponentialShape, bounds)) return offset + v;
    }
    w = s.nextU64();
    const double u = unit52(w);
    if (u < kExponential.fast[2 * layerOf(w) + 1]) return offset + u * kExponential.x[layerOf(w)];
  }
}

// Whole rounds straight into out, the last partial one through a small buffer; then the slow
// draws are finished in index order, so a longer batch extends a shorter one. Rounds go in
// chunks so that the slow records stay on the stack.
template <bool Signed, typename Slow>
void draw(const StreamKey& key, const Ziggurat& z, double* out, std::size_t n, LanePath path, WedgeTest wedge,
          Slow slow_path) {
  constexpr std::size_t kChunkRounds = 64;
  Lanes lanes = seedLanes(key);
  std::optional<RandomStream> fallback;  // made on the first slow draw
  SlowRound slow[kChunkRounds];          // each written before it is read
  std::size_t done = 0;
  while (done < n) {
    const std::size_t want = std::min(n - done, kChunkRounds * kLanes);
    const std::size_t full = want / kLanes;
    std::size_t slow_rounds = 0;
    std::size_t r = 0;
#if defined(__x86_64__) && defined(__GNUC__)
    if (path == LanePath::Fastest && haveAvx512()) {
      slow_rounds = roundsAvx512<Signed>(lanes, z.fast, out + done, full, slow);
      r = full;
    } else if ((path == LanePath::Fastest || path == LanePath::Avx2) && haveAvx2()) {
      slow_rounds = roundsAvx2<Signed>(lanes, z.fast, out + done, full, slow);
      r = full;
    }
#endif
    const std::size_t rounds = (want + kLanes - 1) / kLanes;
    for (; r < rounds; ++r) {
      alignas(32) double values[kLanes];
      SlowRound& s = slow[slow_rounds];
      s.mask = roundScalar<Signed>(lanes, z.fast, values, s.words);
      s.round = r;
      if (s.mask != 0) ++slow_rounds;
      std::memcpy(out + done + r * kLanes, values, (std::min(want, (r + 1) * kLanes) - r * kLanes) * sizeof(double));
    }
    for (std::size_t k = 0; k < slow_rounds; ++k) {
      // The slow lanes by increasing lane (one or two of eight, usually).
      for (unsigned lanes_left = slow[k].mask; lanes_left != 0; lanes_left &= lanes_left - 1) {
        const std::size_t i = static_cast<std::size_t>(std::countr_zero(lanes_left));
        const std::size_t index = slow[k].round * kLanes + i;
        if (index >= want) break;
        if (!fallback)
          fallback.emplace(
              RandomStream::fromState(lanes.fallback[0], lanes.fallback[1], lanes.fallback[2], lanes.fallback[3]));
        out[done + index] = slow_path(*fallback, slow[k].words[i], wedge == WedgeTest::Bounds);
      }
    }
    done += want;
  }
}

}  // namespace

void drawNormals(const StreamKey& key, double* out, std::size_t n, LanePath path, WedgeTest wedge) {
  draw<true>(key, kNormal, out, n, path, wedge, normalSlow);
}

void drawExponentials(const StreamKey& key, double* out, std::size_t n, LanePath path, WedgeTest wedge) {
  draw<false>(key, kExponential, out, n, path, wedge, exponentialSlow);
}

}  // namespace grf
