#include "grf/emulator/mocap.hpp"

#include <cmath>
#include <numbers>

#include "grf/random.hpp"

namespace grf::emulator {

bool Mocap::capture(double t, const Pose2& truth) {
  RandomStream rng(seed_, robot_, count_++, Purpose::Emulator);
  if (params_.dropout > 0.0 && rng.uniform() < params_.dropout) {
    ++dropped_;
    return false;
  }
  Capture c{t + params_.latency_s, t, truth};
  c.pose.position.x += params_.position_noise * rng.normal();
  c.pose.position.y += params_.position_noise * rng.normal();
  c.pose.heading = std::remainder(c.pose.heading + params_.heading_noise * rng.normal(), 2.0 * std::numbers::pi);
  pending_.push_back(c);
  return true;
}

std::optional<Capture> Mocap::due(double t) {
  if (pending_.empty() || pending_.front().publish_at_s > t) return std::nullopt;
  Capture c = pending_.front();
  pending_.pop_front();
  return c;
}

}  // namespace grf::emulator
