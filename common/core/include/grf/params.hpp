// Every constant of the GRF model as a configuration value (grf-model.md).
// Defaults are the reference profile; applyProfileDefaults() switches to the paper's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace grf {

enum class Profile { Reference, Paper };
enum class SpeedLimit { Box, Euclidean };
enum class SamplerOutput { Mean, Sample };
// Where the proposals' offsets come from: the run's keyed normal batches; an emulation of the
// published code's draws (two clock-seeded minstd_rand0 engines per chain; published_draws.hpp);
// or, beyond the paper, a stratified mixture: every wide_every-th proposal with wide_sigma.
enum class ProposalDraws { Normal, Published, Mixture, Adaptive };
enum class TemperatureSchedule { Constant, Geometric };
enum class NoiseMode { PerObservation, PerRobot };
enum class Controller { Grf, Gradient, GlobalPotential, Minimal, PsoOrca };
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
  ProposalDraws proposal = ProposalDraws::Normal;
  double wide_sigma = 0.5;  // mixture: the wide component's standard deviation
  int wide_every = 10;      // mixture: proposals k = wide_every, 2 wide_every, ... are wide
  // adaptive: each robot's sigma (starting at `sigma`) scaled after every step by
  // exp(gain (accepted share - target)), kept within [sigma_min, sigma_max].
  double adaptive_target = 0.6;
  double adaptive_gain = 0.05;
  double adaptive_sigma_min = 0.1;
  double adaptive_sigma_max = 0.45;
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

// The minimal baseline (Mitrano et al.'s ternary sensor; baselines.md section 1). Each field
// defaults to the published code's behaviour; the other value is the paper's reading.
enum class MinimalHeading { Zero, Velocity };    // initial heading: 0, or atan2 of the initial velocity
enum class MinimalRange { Unlimited, Sensing };  // the cone sees the whole arena, or model.sensing_range
struct MinimalParams {
  MinimalHeading initial_heading = MinimalHeading::Zero;
  MinimalRange range = MinimalRange::Unlimited;
  bool wrap = false;  // wrap the bearing difference to [-pi, pi) (the code does not)
};

// safety: a filter on whatever velocity the controller chose (none, or ORCA's collision
// avoidance: orca.hpp, orca_safety.hpp).
enum class Safety { None, Orca };
struct OrcaParams {
  // Each robot's radius: the model's 0.07 m body plus 0.02 m, the distance it covers in one step
  // at full speed (1 m/s x 0.02 s), so that a command applied one step late (real time) or
  // positions sensed with noise still leave the bodies apart. Also the published PSO's value.
  double radius = 0.09;
  double time_horizon = 3.0;  // tau (s)
  std::uint32_t max_neighbours = 10;
  // Neighbours nearer than this (strictly) are avoided; unset: model.sensing_range. A robot
  // avoids only what it senses, so a larger value acts as the sensing range.
  std::optional<double> neighbour_distance;
  double neighbourDistance(const ModelParams& m) const { return neighbour_distance.value_or(m.sensing_range); }
};

// pso-orca (Inacio et al.'s PSO behind ORCA; pso_controller.hpp, baselines.md section 2). Each
// field defaults to what the published code means to do; the other value is what it does.
enum class PsoUpdate { Synchronous, Sequential };      // neighbours' n and memory: last step's, or this step's
enum class PsoClock { Step, DoubleStep };              // t = step dt, or the code's float clock at 2 dt a step
enum class PsoInitialMemory { Empty, Uninitialised };  // emptyMem = 1 at start, or 0 (the garbage)
struct PsoParams {
  PsoUpdate update = PsoUpdate::Synchronous;
  std::string update_location;  // where a sequential update was asked for (file:line), for errors
  PsoClock clock = PsoClock::Step;
  PsoInitialMemory initial_memory = PsoInitialMemory::Empty;
};

// Switch every profile-dependent default to the paper profile's values.
void applyPaperProfile(ModelParams& m);

}  // namespace grf
