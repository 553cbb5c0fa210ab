// Every constant of the GRF model as a configuration value (grf-model.md).
// Defaults are the reference profile; applyProfileDefaults() switches to the paper's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grf {

enum class Profile { Reference, Paper };
enum class SpeedLimit { Box, Euclidean };
enum class SamplerOutput { Mean, Sample };
enum class TemperatureSchedule { Constant, Geometric };
enum class NoiseMode { PerObservation, PerRobot };
enum class Controller { Grf, Gradient, GlobalPotential };
// What the gradient baseline descends: the potential field of positions (pair and obstacle
// potentials, the classic potential-field method) or the whole energy E(u) of the velocity.
enum class GradientEnergy { Potential, Full };

// Coulomb-Buckingham pair potential Phi(r, c).
struct PotentialParams {
  double epsilon = 0.04;
  double epsilon0 = 0.04;
  double r0 = 0.8;
  double alpha = 1.0;
  double distance_floor = 1e-9;  // r + floor keeps Phi finite at r = 0
};

struct ModelParams {
  Profile profile = Profile::Reference;
  double dt = 0.02;
  double max_speed = 1.0;
  double sensing_range = 0.5;  // lambda
  PotentialParams potential;
  double pair_scale = 0.8;        // k_pair
  double obstacle_scale = 0.5;    // k_obs
  double charge_same = -16.0;     // charge product, same group (attraction)
  double charge_other = 16.0;     // charge product, other group (repulsion)
  double charge_obstacle = 16.0;  // c_obs
  double obstacle_range = 0.3;    // r_obs (paper profile: lambda)
  double obstacle_spacing = 0.1;  // spacing of sampled obstacle points
  double safe_range = 0.3;        // r_safe
  double break_energy = 10000.0;  // E_break
  double mass = 0.3;              // m
  double consensus_limit = 1.0;   // |G| limit
  double kinetic_floor = 1e-9;    // added to |G|^2
  SpeedLimit speed_limit = SpeedLimit::Box;
};

struct SamplerParams {
  int proposals = 100;  // K
  double sigma = 0.2;
  double temperature = 1.0;  // T
  TemperatureSchedule schedule = TemperatureSchedule::Constant;
  double cooling_rate = 1.0;  // geometric schedule: T_t = max(T_min, T * rate^t)
  double temperature_min = 1e-3;
  double burn_in = 0.6;  // b = floor(burn_in * (K + 1))
  SamplerOutput output = SamplerOutput::Mean;
};

struct NoiseParams {
  double level = 0.0;  // eps_n, a fraction (0.02 = 2 %)
  NoiseMode mode = NoiseMode::PerObservation;
};

// Parameters of the baseline controllers (experiments.md).
struct GradientParams {
  GradientEnergy energy = GradientEnergy::Potential;
  // potential: u = -potential_gain * grad_p U(p), U the pair and obstacle potentials where the
  // robot is (m/s per J/m), then speed-limited. Two group mates both descending converge to the
  // minimum of Phi (U'' = 1.1e4 J/m^2 there) for gains up to about 0.002 and oscillate at full
  // speed at 0.005: 0.001 keeps a factor 2 of margin.
  double potential_gain = 0.001;
  // full: u = v - step_gain * grad_u E(u) at the current velocity v, then speed-limited.
  double step_gain = 0.05;
  double difference = 1e-4;  // central-difference step for the gradient (m/s)
};
struct GlobalPotentialParams {
  double same_distance = 0.3;   // equilibrium distance to the same group (m)
  double other_distance = 1.2;  // equilibrium distance to other groups (m)
  double gain = 1.0;
  double damping = 0.5;
};

// Switch every profile-dependent default to the paper profile's values.
void applyPaperProfile(ModelParams& m);

}  // namespace grf
