// Baseline: Inacio et al. (2019), particle swarm optimisation for segregation, as the published
// code runs it (verlab/2021-icra-grf-swarm, pso_swarm; baselines.md section 2). This class is the
// PSO: it chooses the preferred velocity. makeController puts ORCA (OrcaSafety, with orca.*) after
// it, as the published code does; together they are `controller: pso-orca`.
//
// Decisions (each stated in baselines.md's terms):
//  - Global localisation is part of the method: it reads Neighbourhood::own_position, and a
//    neighbour's absolute position is own_position + rel_position.
//  - Gossip: its message() is [n, then per group g: memory[g].count, x, y]; neighbours read it
//    at their next step (Neighbour's message). pso.update: synchronous (default) = the
//    neighbours' n and memory of the previous step, what the code's `omp parallel for` means and
//    the only order a distributed swarm has; sequential = the published build (no OpenMP:
//    agents in index order see lower agents' updates of this step), grf-sim only.
//  - Clock: pso.clock: step (default) t = step dt, the code's intent; double-step = the code's
//    float32 clock, which two calls advance by dt each per iteration.
//  - Initial memory: pso.initial_memory: empty (default) emptyMem = 1 and n = 0, a new agent's
//    memory being empty; uninitialised = what the garbage behaves like (emptyMem = 0: the random
//    initial otherMem is a target).
//  - Otherwise the published rules: integer inertia floor(7/n), the |otherMem - 2p| test, the
//    dead redraws (they still draw), the 1/n scaling, goal bound 16/3.8, near = 0.5/3.8, random
//    coordinates (k - 15)/3.8 with k uniform in 0..29 from the keyed RandomStream (standing in for
//    the unseeded glibc rand(); draws in the code's order within a step). Neighbours: ORCA's list
//    (orca.max_neighbours nearest strictly within orca.neighbour_distance, default the sensing
//    range; by distance, ties to the lower id). Double precision (the code: float32).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "grf/controller.hpp"
#include "grf/params.hpp"

namespace grf {

// The published constants: a scale factor K = 3.8 from a +-15-unit world.
inline constexpr double kPsoScale = 3.8;
inline constexpr double kPsoNear = 0.5 / kPsoScale;        // "near": memory clear, gBest reached
inline constexpr double kPsoGoalBound = 16.0 / kPsoScale;  // goal coordinates beyond it are redrawn

// Where a group was seen, and how many of it.
struct PsoSighting {
  int count = 0;
  Vec2 position;
};

// Doubles in a PSO message: n, then (count, x, y) per group.
inline std::size_t psoMessageSize(std::uint32_t groups) { return 1 + 3 * static_cast<std::size_t>(groups); }

// The clock the timers read at iteration `step` (seconds). Keeps the float sum of the double-step
// clock from one call to the next (a later step costs the steps in between; an earlier one
// starts over).
class PsoClockReader {
 public:
  PsoClockReader(PsoClock mode, double dt) : mode_(mode), dt_(dt), dt_float_(static_cast<float>(dt)) {}
  double at(std::uint64_t step);

 private:
  PsoClock mode_;
  double dt_;
  float dt_float_;
  std::uint64_t step_ = 0;
  float t_ = 0.0f;
};

class PsoController final : public VelocityController {
 public:
  PsoController(const ModelParams& model, const OrcaParams& orca, const PsoParams& pso, std::uint32_t groups,
                std::uint64_t seed);
  // The preferred velocity of robot nb.self_id (before ORCA).
  Vec2 nextVelocity(const Neighbourhood& nb) override;
  std::span<const double> message() const override { return message_; }

  // The state after the last step (for tests).
  int fitness() const { return n_; }
  Vec2 globalBest() const { return gbest_; }
  bool memoryEmpty() const { return empty_memory_; }
  PsoSighting otherMemory() const { return other_memory_; }
  const std::vector<PsoSighting>& memory() const { return memory_; }

 private:
  void start(std::uint32_t self_id);
  // Working space of one step, one per thread (not per robot: a swarm's controllers would
  // each keep their own, and the workers deciding them write all of it).
  struct Scratch {
    std::vector<PsoSighting> local;
    std::vector<PsoSighting> neighbour_memory;
    int neighbour_n = 0;
    std::vector<std::uint32_t> list;
    std::vector<std::pair<double, std::uint32_t>> sort;
  };
  static Scratch& scratch();
  void readMessage(std::span<const double> m, Scratch& s) const;  // into s.neighbour_memory, s.neighbour_n
  void writeMessage();

  double sensing_range_;
  double list_range_;
  std::size_t max_neighbours_;
  PsoParams pso_;
  std::uint32_t groups_;
  std::uint64_t seed_;
  PsoClockReader clock_;

  bool started_ = false;
  int n_ = 0;
  Vec2 gbest_;
  std::vector<PsoSighting> memory_;
  PsoSighting other_memory_;
  bool empty_memory_ = true;
  std::vector<double> message_;
};

}  // namespace grf
