#include "grf/gradient_controller.hpp"

#include "grf/potential.hpp"

namespace grf {

GradientController::GradientController(const ModelParams& model, const GradientParams& params)
    : params_(params), energy_(model) {}

Vec2 GradientController::nextVelocity(const Neighbourhood& nb) {
  const ModelParams& mp = energy_.params();
  energy_.prepare(nb);
  const Vec2 v = nb.own_velocity;
  const double h = params_.difference;
  // Central differences of E around the current velocity, all four in one batch.
  double ux[4] = {v.x + h, v.x - h, v.x, v.x};
  double uy[4] = {v.y, v.y, v.y + h, v.y - h};
  double e[4];
  energy_.energies(ux, uy, 4, e);
  const Vec2 grad{(e[0] - e[1]) / (2.0 * h), (e[2] - e[3]) / (2.0 * h)};
  return limitSpeed(v - grad * params_.step_gain, mp.max_speed, mp.speed_limit);
}

}  // namespace grf
