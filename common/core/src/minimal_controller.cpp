#include "grf/minimal_controller.hpp"

#include <cmath>
#include <numbers>

namespace grf {
namespace {

// The published code's constants (min_swarm.cpp): wheel separation l and the cone's half-angle.
constexpr double kWheelSeparation = 0.1;                       // m
constexpr double kHalfBeam = 15.0 * std::numbers::pi / 180.0;  // rad
constexpr double kDistanceFloor = 1e-9;                        // added to every distance, as the code does

// One reading's arc: turn rate and signed radius of curvature (positive: centre on the left).
// From the paper's controller C, wheel speeds (v_l, v_r)/V of (-1, 1/3), (1/3, 1), (-1, 1):
// omega = V (v_r - v_l) / l, R = (l / 2) (v_r + v_l) / (v_r - v_l).
struct Arc {
  double omega;
  double radius;
};

Arc arcOf(MinimalReading s, double speed) {
  const double l = kWheelSeparation;
  switch (s) {
    case MinimalReading::Nothing: return {4.0 * speed / (3.0 * l), -l / 4.0};  // backs up on a small circle
    case MinimalReading::Kin: return {2.0 * speed / (3.0 * l), l};             // arcs forward
    case MinimalReading::NonKin: return {2.0 * speed / l, 0.0};                // spins in place
  }
  return {0.0, 0.0};
}

// To [-pi, pi) for any angle (the sensor's optional wrap; the bearing difference can reach 2 pi).
double wrapAny(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return a - kTwoPi * std::floor((a + std::numbers::pi) / kTwoPi);
}

}  // namespace

MinimalController::MinimalController(const ModelParams& model, const MinimalParams& params)
    : model_(model), params_(params) {}

MinimalReading MinimalController::read(const Neighbourhood& nb, double heading) const {
  const double range2 = model_.sensing_range * model_.sensing_range;
  const Vec2 ahead{std::cos(heading), std::sin(heading)};
  const Neighbour* nearest = nullptr;
  double nearest_distance = 0.0;
  for (const Neighbour& n : nb.neighbours) {  // canonical order: increasing id, so ties go to the lowest
    const Vec2 r = n.rel_position;
    const double d2 = r.x * r.x + r.y * r.y;
    if (params_.range == MinimalRange::Sensing && d2 > range2) continue;
    const double d = std::sqrt(d2) + kDistanceFloor;
    // Two cheap exits before the bearing, neither of which changes the reading: a robot no
    // nearer than the nearest in the cone so far cannot win, and one at or behind the robot's
    // side (90 degrees or more off the heading, wrapped or not) is far outside the cone.
    if (nearest != nullptr && !(d < nearest_distance)) continue;
    if (r.x * ahead.x + r.y * ahead.y <= 0.0) continue;
    double bearing = std::atan2(r.y, r.x) - heading;  // the code leaves this unwrapped
    if (params_.wrap) bearing = wrapAny(bearing);
    if (bearing < -kHalfBeam || bearing > kHalfBeam) continue;
    nearest = &n;
    nearest_distance = d;
  }
  if (nearest == nullptr) return MinimalReading::Nothing;
  return nearest->group == nb.self_group ? MinimalReading::Kin : MinimalReading::NonKin;
}

Vec2 MinimalController::nextVelocity(const Neighbourhood& nb) {
  if (!started_) {
    const Vec2 v = nb.own_velocity;
    heading_ = params_.initial_heading == MinimalHeading::Velocity ? std::atan2(v.y, v.x) : 0.0;
    started_ = true;
  }
  last_reading_ = read(nb, heading_);
  const Arc arc = arcOf(last_reading_, model_.max_speed);
  const double turn = arc.omega * model_.dt;
  // The robot is at the origin; its centre of curvature c = R (-sin th, cos th). It ends at
  // c + Rot(turn) (0 - c).
  const Vec2 c{-arc.radius * std::sin(heading_), arc.radius * std::cos(heading_)};
  const double ct = std::cos(turn), st = std::sin(turn);
  const Vec2 end{c.x - (ct * c.x - st * c.y), c.y - (st * c.x + ct * c.y)};
  // turn > 0 and the heading in [-pi, pi), so C's fmod wraps correctly (as the code does).
  heading_ = std::fmod(heading_ + turn + std::numbers::pi, 2.0 * std::numbers::pi) - std::numbers::pi;
  return end * (1.0 / model_.dt);
}

}  // namespace grf
