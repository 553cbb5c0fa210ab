// Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin and Manocha, "Reciprocal
// n-body collision avoidance", ISRR 2011), for discs among discs, without static obstacles.
// Each neighbour gives one half-plane of velocities (its ORCA line); the new velocity is the one
// closest to the preferred velocity inside the speed disc and every half-plane (a 2-D linear
// program solved incrementally, LP2). When the half-planes leave nothing feasible, the velocity
// that least violates the worst of them is taken instead, from the failing line on (LP3).
//
// The published PSO's copy (RVO2 2.0) runs in float32; this one computes in double, so the two
// agree to about 1e-6 and may part ways at the rare cases that sit on a float32 tie.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "grf/types.hpp"

namespace grf {

// A directed line: the feasible half-plane lies on its left, {x : det(direction, point - x) <= 0}.
struct OrcaLine {
  Vec2 point;
  Vec2 direction;  // unit length
};

struct OrcaNeighbour {
  Vec2 rel_position;  // p_j - p_i
  Vec2 rel_velocity;  // v_j - v_i
};

struct OrcaSolverParams {
  double combined_radius = 0.18;  // r_i + r_j: the distance the centres must keep
  double time_horizon = 3.0;      // tau: collisions later than this are not avoided yet
  double dt = 0.02;               // the step: resolves an existing overlap within one step
  double max_speed = 1.0;         // radius of the speed disc
};

// The half-plane neighbour `n` imposes on a robot whose velocity is `own_velocity`.
OrcaLine orcaLine(Vec2 own_velocity, const OrcaNeighbour& n, const OrcaSolverParams& p);

// Working space of the solver, kept by the caller: once grown, a solve allocates nothing.
struct OrcaScratch {
  std::vector<OrcaLine> lines;
  std::vector<OrcaLine> projected;  // LP3's lines projected onto the one being relaxed
};

// What a solve found: the velocity, and whether every half-plane could be met (false: LP3's
// least-violating velocity).
struct OrcaResult {
  Vec2 velocity;
  bool feasible = true;
};

// The collision-avoiding velocity nearest to `preferred`, within the speed disc.
OrcaResult orcaVelocity(Vec2 own_velocity, Vec2 preferred, std::span<const OrcaNeighbour> neighbours,
                        const OrcaSolverParams& p, OrcaScratch& scratch);

// The linear programs themselves, on given lines (exposed for tests).
// LP2: the point of the disc of `radius` in every half-plane closest to `target` (or, with
// `direction_opt`, farthest along the unit vector `target`). Returns the number of lines met:
// lines.size() on success, else the index of the first line that could not be met, with
// `result` the optimum of the lines before it.
std::size_t orcaLinearProgram2(std::span<const OrcaLine> lines, double radius, Vec2 target, bool direction_opt,
                               Vec2& result);
// LP3: from line `first_failed` on, the point of the disc that minimises the largest violation;
// `result` holds LP2's partial answer on entry.
void orcaLinearProgram3(std::span<const OrcaLine> lines, std::size_t first_failed, double radius, Vec2& result,
                        std::vector<OrcaLine>& projected);

}  // namespace grf
