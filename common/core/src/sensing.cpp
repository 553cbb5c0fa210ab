#include "grf/sensing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "grf/random.hpp"

namespace grf {

namespace {
// The candidates of one sense() call (reused: no allocation per call once grown; one per thread,
// as sense() runs on every worker).
std::vector<std::uint32_t>& candidateScratch() {
  thread_local std::vector<std::uint32_t> ids;
  return ids;
}

// Sorts distinct ids. A robot's candidates usually span few ids (its group's are consecutive),
// so they are set as bits of a bitmap over their range and read back in order: a few
// mispredicted branches per 64 ids, where std::sort mispredicts about once per id. A sparse
// set (a wide range for its size) is left to std::sort.
void sortDistinct(std::vector<std::uint32_t>& ids) {
  if (ids.size() < 2) return;
  const auto [lo_at, hi_at] = std::minmax_element(ids.begin(), ids.end());
  const std::uint32_t lo = *lo_at;
  const std::size_t words = (static_cast<std::size_t>(*hi_at - lo) >> 6) + 1;
  if (words > ids.size() + 8) {
    std::sort(ids.begin(), ids.end());
    return;
  }
  thread_local std::vector<std::uint64_t> bitmap;
  bitmap.assign(words, 0);
  for (const std::uint32_t id : ids) bitmap[(id - lo) >> 6] |= std::uint64_t{1} << ((id - lo) & 63u);
  std::size_t k = 0;
  for (std::size_t w = 0; w < words; ++w) {
    for (std::uint64_t b = bitmap[w]; b != 0; b &= b - 1) {
      ids[k++] = lo + static_cast<std::uint32_t>(64 * w) + static_cast<std::uint32_t>(std::countr_zero(b));
    }
  }
}
}  // namespace

SensingModel::SensingModel(const ModelParams& model, const NoiseParams& noise, ObstacleSet world_obstacles,
                           std::uint64_t seed, bool global_view)
    : noise_(noise),
      builder_(model, std::move(world_obstacles), global_view),
      seed_(seed),
      global_view_(global_view),
      pos_sigma_(noise.level * model.sensing_range / 3.0),
      vel_sigma_(noise.level * model.max_speed / 3.0) {
  // Neighbours are decided from noisy positions: look a little beyond lambda (6 sigma per
  // axis) so that robots which noise brings into range are considered too.
  search_range_ = model.sensing_range + 6.0 * std::sqrt(2.0) * pos_sigma_;
}

void SensingModel::update(const SwarmState& state) {
  state_ = &state;
  const std::size_t n = state.robots.size();
  positions_.resize(n);
  for (std::size_t i = 0; i < n; ++i) positions_[i] = state.robots[i].position;
  grid_.build(positions_, search_range_);
  if (noise_.level > 0.0 && noise_.mode == NoiseMode::PerRobot) {
    // One noisy copy of each robot per step, shared by every observer.
    noisy_pos_.resize(n);
    noisy_vel_.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const RobotState& r = state.robots[j];
      RandomStream rs(seed_, r.id, state.step, Purpose::NoiseRobot);
      const double a = rs.normal(), b = rs.normal(), c = rs.normal(), d = rs.normal();
      noisy_pos_[j] = r.position + Vec2{a, b} * pos_sigma_;
      noisy_vel_[j] = r.velocity + Vec2{c, d} * vel_sigma_;
    }
  }
}

void SensingModel::sense(std::uint32_t index, Neighbourhood& out) const {
  const RobotState& self = state_->robots[index];
  std::vector<std::uint32_t>& ids = candidateScratch();
  ids.clear();
  if (global_view_) {
    for (std::uint32_t j = 0; j < state_->robots.size(); ++j)
      if (j != index) ids.push_back(j);
  } else {
    grid_.collectWithin(self.position, search_range_, ids);
    sortDistinct(ids);  // the grid's order is by cell (a global view is in id order); each point once
  }
  builder_.begin(out, self.id, self.group, state_->step, self.velocity);
  out.own_position = self.position;
  for (const std::uint32_t j : ids) {
    if (j == index) continue;  // itself (at distance 0, unless its position is NaN)
    const RobotState& other = state_->robots[j];
    Vec2 rel_position, rel_velocity;
    if (noise_.level <= 0.0) {
      rel_position = other.position - self.position;
      rel_velocity = other.velocity - self.velocity;
    } else if (noise_.mode == NoiseMode::PerObservation) {
      RandomStream rs(seed_, self.id, state_->step, Purpose::NoiseObservation, other.id);
      const double a = rs.normal(), b = rs.normal(), c = rs.normal(), d = rs.normal();
      rel_position = (other.position - self.position) + Vec2{a, b} * pos_sigma_;
      rel_velocity = (other.velocity - self.velocity) + Vec2{c, d} * vel_sigma_;
    } else {
      rel_position = noisy_pos_[j] - self.position;
      rel_velocity = noisy_vel_[j] - self.velocity;
    }
    const std::span<const double> message =
        messages_ ? std::span<const double>((*messages_)[j]) : std::span<const double>();
    builder_.offer(out, other.id, other.group, rel_position, rel_velocity, message);
  }
  builder_.end(out, self.position);
}

}  // namespace grf
