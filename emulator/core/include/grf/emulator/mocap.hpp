// The motion-capture system of grf-robot-emu: each capture of a robot's true pose is dropped
// with probability `dropout`, else given Gaussian noise and published `latency_s` later (in
// capture order). The random draws are counter-keyed (grf/random.hpp: seed, robot, capture
// number), so a robot's noise does not depend on the other robots or on timing. DDS-free.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "grf/drive.hpp"
#include "grf/robot_interface.hpp"

namespace grf::emulator {

struct Capture {
  double publish_at_s = 0.0;  // emulator time at which it is published
  double captured_at_s = 0.0;
  Pose2 pose;  // with noise
};

class Mocap {
 public:
  Mocap(const EmulatorParams& params, std::uint64_t seed, std::uint32_t robot)
      : params_(params), seed_(seed), robot_(robot) {}

  /// Captures the true pose at emulator time t; false when this capture is dropped.
  bool capture(double t, const Pose2& truth);
  /// The next capture due by time t, if any.
  std::optional<Capture> due(double t);

  std::uint64_t captures() const { return count_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  EmulatorParams params_;
  std::uint64_t seed_;
  std::uint32_t robot_;
  std::uint64_t count_ = 0, dropped_ = 0;
  std::deque<Capture> pending_;
};

}  // namespace grf::emulator
