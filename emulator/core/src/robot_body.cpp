#include "grf/emulator/robot_body.hpp"

#include <cmath>
#include <numbers>

namespace grf::emulator {

void RobotBody::command(const BaseCommand& c) {
  if (params_.drive == DriveKind::DiffDrive) {
    cmd_ = limitWheels({c.vx, 0.0, c.wz}, params_.axle_length, params_.wheel_max_speed);
  } else {
    cmd_ = {c.vx, c.vy, 0.0};
  }
}

void RobotBody::advance(double dt) {
  Pose2& p = pose_;
  if (params_.drive == DriveKind::Holonomic) {
    Vec2 v{cmd_.vx, cmd_.vy};
    if (params_.command_frame == CommandFrame::Body) {
      const double c = std::cos(p.heading), s = std::sin(p.heading);
      v = {c * cmd_.vx - s * cmd_.vy, s * cmd_.vx + c * cmd_.vy};
    }
    p.position = p.position + v * dt;
    return;
  }
  const double v = cmd_.vx, w = cmd_.wz;
  const double th = p.heading;
  if (std::abs(w * dt) < 1e-9) {
    p.position = p.position + Vec2{std::cos(th), std::sin(th)} * (v * dt);
  } else {
    const double th1 = th + w * dt;
    const double r = v / w;
    p.position = p.position + Vec2{r * (std::sin(th1) - std::sin(th)), -r * (std::cos(th1) - std::cos(th))};
    p.heading = std::remainder(th1, 2.0 * std::numbers::pi);
  }
}

Pose2 baseForControlledPoint(const RobotParams& params, Vec2 point, double heading) {
  if (params.drive == DriveKind::Holonomic) return {point, heading};
  return {point - Vec2{std::cos(heading), std::sin(heading)} * params.lookahead, heading};
}

}  // namespace grf::emulator
