// The energy E(u) of a candidate velocity u for one robot (grf-model.md), both profiles.
// prepare() does the per-step work once (neighbour predictions, charges); energies() then
// evaluates a whole batch of candidates, the inner loops running over candidates so the
// compiler vectorises them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grf/neighbourhood.hpp"
#include "grf/params.hpp"
#include "grf/potential.hpp"

namespace grf {

// Which loop computes the group mates' terms: the fastest this CPU has (AVX-512 intrinsics
// where it has them and the inputs are bounded, else the cloned portable loop), or the
// portable loop always. The same bits either way; tests compare them.
enum class MateLoop { Fastest, Portable };

class EnergyModel {
 public:
  explicit EnergyModel(const ModelParams& params);

  // Per-step preparation from what the robot senses.
  void prepare(const Neighbourhood& nb);

  // out[k] = E(u_k) for the n candidates (ux[k], uy[k]), already speed-limited.
  void energies(const double* ux, const double* uy, std::size_t n, double* out);
  // energies() of arrays readable to paddedSize(n), their entries past n repeating entry
  // n - 1 (the sampler's): read where they are instead of copied.
  void energiesPadded(const double* ux, const double* uy, std::size_t n, double* out);
  // n rounded up to the candidate loops' lanes (8).
  static constexpr std::size_t paddedSize(std::size_t n) { return (n + 7) / 8 * 8; }
  // Pads x[0..n) (n >= 1) to paddedSize(n), repeating x[n - 1]: the padding energiesPadded()
  // asks for, and load()'s own.
  static void padCandidates(double* x, std::size_t n) { std::fill(x + n, x + paddedSize(n), x[n - 1]); }

  double energy(Vec2 u);

  // out[k] = U(u_k): the obstacle and pair potentials only (no kinetic terms, no E_break) at
  // the position the candidate leads to, with the profile's ranges. The gradient baseline
  // descends this field.
  void potentials(const double* ux, const double* uy, std::size_t n, double* out);

  const ModelParams& params() const { return params_; }

  void setMateLoop(MateLoop loop) { mate_loop_ = loop; }
  const Potential& potential() const { return phi_; }

  // Obstacle term alone, for one candidate (exposed for tests).
  double obstacleEnergy(Vec2 u);

 private:
  std::size_t load(const double* ux, const double* uy, std::size_t n, bool padded_input);
  void energiesOfLoaded(std::size_t n, std::size_t padded, double* out);
  void obstacleTerms(std::size_t n, double* out);
  void pairAndKineticReference(std::size_t n, std::size_t padded, double* out);
  // Fills pair_, gx_, gy_, mass_, broken_ (broken_[k] != 0: a mate lost). pair_within_range
  // false lets the pair sum of such a candidate include mates beyond lambda (energies()
  // drops it); potentials() needs it true.
  void pairTermsReference(std::size_t padded, bool pair_within_range);
  void pairTermsPaper(std::size_t padded);  // fills pair_
  void pairAndKineticPaper(std::size_t n, std::size_t padded, double* out);

  ModelParams params_;
  Potential phi_;
  double obstacle_range_;
  PreparedObstacles prepared_obstacles_;

  // Per-neighbour predictions of the current step (structure of arrays).
  std::vector<double> px_, py_, vx_, vy_;
  std::vector<unsigned char> same_;
  std::vector<std::uint32_t> order_;
  double paper_consensus_ = 0.0;  // paper profile: 0.5 m V.V, constant over candidates

  // Per-candidate scratch.
  std::vector<double> pair_, gx_, gy_, mass_, broken_, ox_, oy_, cux_, cuy_;
  const double* cx_ = nullptr;  // the candidates loaded: cux_ / cuy_ or the caller's padded arrays
  const double* cy_ = nullptr;
  double reach_ = 0.0;  // the largest candidate offset |u dt| of the batch loaded
  // Whether every input of the mates' loop is bounded (|neighbour p, v| <= 1e150 and the
  // candidates' |u dt|^2 <= 1e300, none NaN), so that no sum or difference in it overflows.
  bool bounded_neighbours_ = true, bounded_candidates_ = true;
  MateLoop mate_loop_ = MateLoop::Fastest;
  std::vector<double> point_dx_, point_dy_, point_phi_;
  std::vector<std::size_t> point_end_;
};

}  // namespace grf
