#include "grf/gradient_controller.hpp"

#include "grf/potential.hpp"

namespace grf {

GradientController::GradientController(const ModelParams& model, const GradientParams& params)
    : params_(params), energy_(model) {}

Vec2 GradientController::nextVelocity(const Neighbourhood& nb) {
  const ModelParams& mp = energy_.params();
  energy_.prepare(nb);
  const double h = params_.difference;
  if (params_.energy == GradientEnergy::Potential) {
    // U at p + u dt for u = (+-h, 0), (0, +-h): central differences of U over positions h dt
    // apart, all four in one batch.
    double ux[4] = {h, -h, 0.0, 0.0};
    double uy[4] = {0.0, 0.0, h, -h};
    double e[4];
    energy_.potentials(ux, uy, 4, e);
    const double step = 2.0 * h * mp.dt;
    const Vec2 grad{(e[0] - e[1]) / step, (e[2] - e[3]) / step};
    return limitSpeed(grad * -params_.potential_gain, mp.max_speed, mp.speed_limit);
  }
  const Vec2 v = nb.own_velocity;
  // Central differences of E around the current velocity, all four in one batch.
  double ux[4] = {v.x + h, v.x - h, v.x, v.x};
  double uy[4] = {v.y, v.y, v.y + h, v.y - h};
  double e[4];
  energy_.energies(ux, uy, 4, e);
  const Vec2 grad{(e[0] - e[1]) / (2.0 * h), (e[2] - e[3]) / (2.0 * h)};
  return limitSpeed(v - grad * params_.step_gain, mp.max_speed, mp.speed_limit);
}

}  // namespace grf
