#include "grf/orca.hpp"

#include <algorithm>
#include <cmath>

namespace grf {
namespace {

constexpr double kEpsilon = 1e-5;  // lines closer to parallel than this are treated as parallel

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double det(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double lengthSq(Vec2 a) { return dot(a, a); }
Vec2 normalised(Vec2 a) { return a * (1.0 / std::sqrt(lengthSq(a))); }

// How far x lies on the wrong side of `line` (> 0: violated).
double violation(const OrcaLine& line, Vec2 x) { return det(line.direction, line.point - x); }

// LP1: the best point on line `index` within the disc and the half-planes of the lines before
// it. False when that segment is empty.
bool solveOnLine(std::span<const OrcaLine> lines, std::size_t index, double radius, Vec2 target, bool direction_opt,
                 Vec2& result) {
  const OrcaLine& line = lines[index];
  // The line meets the disc where |point + t direction| = radius.
  const double along = dot(line.point, line.direction);
  const double discriminant = along * along + radius * radius - lengthSq(line.point);
  if (discriminant < 0.0) return false;
  const double root = std::sqrt(discriminant);
  double t_left = -along - root;
  double t_right = -along + root;
  for (std::size_t i = 0; i < index; ++i) {
    const double denominator = det(line.direction, lines[i].direction);
    const double numerator = det(lines[i].direction, line.point - lines[i].point);
    if (std::fabs(denominator) <= kEpsilon) {
      // Parallel: either line i keeps all of this line or none of it.
      if (numerator < 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return false;
  }
  double t;
  if (direction_opt) {
    t = dot(target, line.direction) > 0.0 ? t_right : t_left;
  } else {
    t = std::clamp(dot(line.direction, target - line.point), t_left, t_right);
  }
  result = line.point + line.direction * t;
  return true;
}

}  // namespace

OrcaLine orcaLine(Vec2 own_velocity, const OrcaNeighbour& n, const OrcaSolverParams& p) {
  const Vec2 rel_pos = n.rel_position;
  const Vec2 w0 = Vec2{} - n.rel_velocity;  // v_i - v_j
  const double dist_sq = lengthSq(rel_pos);
  const double r = p.combined_radius;
  const double r_sq = r * r;
  OrcaLine line;
  Vec2 u;  // the smallest change of relative velocity that leaves the velocity obstacle
  if (dist_sq > r_sq) {
    // Apart: the velocity obstacle is the cone to the disc of radius r around rel_pos, cut off
    // by the disc of radius r / tau around rel_pos / tau.
    const Vec2 w = w0 - rel_pos * (1.0 / p.time_horizon);
    const double w_len_sq = lengthSq(w);
    const double w_dot_p = dot(w, rel_pos);
    if (w_dot_p < 0.0 && w_dot_p * w_dot_p > r_sq * w_len_sq) {
      // Nearest the cut-off circle.
      const double w_len = std::sqrt(w_len_sq);
      const Vec2 unit_w = w * (1.0 / w_len);
      line.direction = {unit_w.y, -unit_w.x};
      u = unit_w * (r / p.time_horizon - w_len);
    } else {
      // Nearest one of the cone's legs: project w0 on it.
      const double leg = std::sqrt(dist_sq - r_sq);
      if (det(rel_pos, w) > 0.0) {
        line.direction = Vec2{rel_pos.x * leg - rel_pos.y * r, rel_pos.x * r + rel_pos.y * leg} * (1.0 / dist_sq);
      } else {
        line.direction = Vec2{rel_pos.x * leg + rel_pos.y * r, -rel_pos.x * r + rel_pos.y * leg} * (-1.0 / dist_sq);
      }
      u = line.direction * dot(w0, line.direction) - w0;
    }
  } else {
    // Overlapping: leave the overlap within one step (the cut-off circle of radius r / dt).
    const Vec2 w = w0 - rel_pos * (1.0 / p.dt);
    const double w_len = std::sqrt(lengthSq(w));
    // w = 0 has no direction (the published code divides by zero): push away from the
    // neighbour, or along x for coincident robots.
    Vec2 unit_w{1.0, 0.0};
    if (w_len > 0.0) {
      unit_w = w * (1.0 / w_len);
    } else if (dist_sq > 0.0) {
      unit_w = rel_pos * (-1.0 / std::sqrt(dist_sq));
    }
    line.direction = {unit_w.y, -unit_w.x};
    u = unit_w * (r / p.dt - w_len);
  }
  // Reciprocity: each robot takes half of the change.
  line.point = own_velocity + u * 0.5;
  return line;
}

std::size_t orcaLinearProgram2(std::span<const OrcaLine> lines, double radius, Vec2 target, bool direction_opt,
                               Vec2& result) {
  if (direction_opt) {
    result = target * radius;  // target is a unit vector here
  } else if (lengthSq(target) > radius * radius) {
    result = normalised(target) * radius;
  } else {
    result = target;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (violation(lines[i], result) > 0.0) {
      // The optimum so far misses line i: the new optimum lies on it.
      const Vec2 previous = result;
      if (!solveOnLine(lines, i, radius, target, direction_opt, result)) {
        result = previous;
        return i;
      }
    }
  }
  return lines.size();
}

void orcaLinearProgram3(std::span<const OrcaLine> lines, std::size_t first_failed, double radius, Vec2& result,
                        std::vector<OrcaLine>& projected) {
  double worst = 0.0;  // the largest violation of the lines before i by `result`
  for (std::size_t i = first_failed; i < lines.size(); ++i) {
    if (violation(lines[i], result) <= worst) continue;
    // Line i is violated more than any before it: minimise the largest violation of lines
    // 0..i, a 1-D problem along line i's normal. Each earlier line j becomes the bisector of
    // lines i and j, where both are violated equally.
    const OrcaLine& li = lines[i];
    projected.clear();
    for (std::size_t j = 0; j < i; ++j) {
      const OrcaLine& lj = lines[j];
      OrcaLine bisector;
      const double determinant = det(li.direction, lj.direction);
      if (std::fabs(determinant) <= kEpsilon) {
        if (dot(li.direction, lj.direction) > 0.0) continue;  // same direction: j adds nothing
        bisector.point = (li.point + lj.point) * 0.5;         // opposite: midway between them
      } else {
        bisector.point = li.point + li.direction * (det(lj.direction, li.point - lj.point) / determinant);
      }
      bisector.direction = normalised(lj.direction - li.direction);
      projected.push_back(bisector);
    }
    const Vec2 previous = result;
    // Farthest into line i's feasible side (its inward normal) that the bisectors allow.
    if (orcaLinearProgram2(projected, radius, Vec2{-li.direction.y, li.direction.x}, true, result) < projected.size()) {
      // Not possible in exact arithmetic (the previous result is feasible); keep it on a
      // rounding failure.
      result = previous;
    }
    worst = violation(li, result);
  }
}

OrcaResult orcaVelocity(Vec2 own_velocity, Vec2 preferred, std::span<const OrcaNeighbour> neighbours,
                        const OrcaSolverParams& p, OrcaScratch& scratch) {
  scratch.lines.clear();
  for (const OrcaNeighbour& n : neighbours) scratch.lines.push_back(orcaLine(own_velocity, n, p));
  OrcaResult out;
  const std::size_t met = orcaLinearProgram2(scratch.lines, p.max_speed, preferred, false, out.velocity);
  if (met < scratch.lines.size()) {
    out.feasible = false;
    orcaLinearProgram3(scratch.lines, met, p.max_speed, out.velocity, scratch.projected);
  }
  return out;
}

}  // namespace grf
