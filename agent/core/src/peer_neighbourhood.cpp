#include "grf/agent/peer_neighbourhood.hpp"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <utility>

namespace grf::agent {

PeerNeighbourhood::PeerNeighbourhood(const ModelParams& model, ObstacleSet world_obstacles,
                                     const PeerSettings& settings, Vec2 first_guess)
    : model_(model),
      settings_(settings),
      builder_(model, std::move(world_obstacles)),
      half_(model.sensing_range + settings.box_margin),
      box_(boxAround(first_guess)),
      previous_box_(box_),
      peers_(settings.robots) {}

bool PeerNeighbourhood::onOwnPose(const RobotState& own, std::uint64_t step, Clock::time_point now) {
  own_ = own;
  pending_ = step;
  pending_since_ = now;
  const Vec2 c = box_.centre();
  const double drift = std::max(std::fabs(own_.position.x - c.x), std::fabs(own_.position.y - c.y));
  // The box still holds every robot within lambda while the pose is within `margin` of its
  // centre; move it at half of that, leaving the rest for the update to reach the writers.
  if (drift <= 0.5 * settings_.box_margin && box_set_from_pose_) return false;
  previous_box_ = box_;
  box_ = boxAround(own_.position);
  box_set_from_pose_ = true;
  return true;
}

bool PeerNeighbourhood::onPeer(std::uint32_t id, std::uint64_t step, const RobotState& state) {
  Peer& peer = peers_[id];
  if (peer.known && step < peer.step) return false;
  ++counters_.received;
  const double x = state.position.x, y = state.position.y;
  if (!box_.contains(x, y) && !previous_box_.contains(x, y)) ++counters_.outside_box;
  const double dx = x - own_.position.x, dy = y - own_.position.y;
  const double lambda = model_.sensing_range;
  if (dx * dx + dy * dy <= lambda * lambda) ++counters_.in_range;
  peer.known = true;
  peer.state = state;
  peer.step = step;
  return true;
}

// Every peer that can be within lambda now has sent its state of step t: one last seen within
// lambda plus what both robots can have moved since (sqrt 2 vmax dt a step each). Peers farther
// away (or that left the box, whose states no longer reach us) do not matter.
bool PeerNeighbourhood::peersComplete(std::uint64_t t) const {
  const double per_step = 2.0 * std::sqrt(2.0) * model_.max_speed * model_.dt;
  for (std::uint32_t j = 0; j < peers_.size(); ++j) {
    const Peer& peer = peers_[j];
    if (j == settings_.self_id || !peer.known || peer.step >= t || peer.step + kPeerStaleSteps < t) continue;
    const double reach = model_.sensing_range + per_step * static_cast<double>(t - peer.step) + 1e-9;
    const Vec2 d = peer.state.position - own_.position;
    if (d.x * d.x + d.y * d.y <= reach * reach) return false;
  }
  return true;
}

std::optional<std::uint64_t> PeerNeighbourhood::due(Clock::time_point now) {
  if (!pending_) return std::nullopt;
  const std::uint64_t t = *pending_;
  const double waited = std::chrono::duration<double>(now - pending_since_).count();
  const double cap =
      settings_.realtime ? std::min(settings_.peer_wait_s, 0.25 / settings_.rate_hz) : settings_.peer_wait_s;
  // Nothing is known before the first step: give every peer time (its first samples open
  // shared-memory ports, which is slow). In lock-step, half a second once.
  if (first_step_ && waited < (settings_.realtime ? cap : std::max(cap, 0.5))) return std::nullopt;
  if (waited < cap && !peersComplete(t)) return std::nullopt;
  pending_.reset();
  first_step_ = false;
  return t;
}

void PeerNeighbourhood::build(std::uint64_t t, Neighbourhood& out) const {
  builder_.begin(out, settings_.self_id, settings_.self_group, t, own_.velocity);
  for (std::uint32_t j = 0; j < peers_.size(); ++j) {
    const Peer& peer = peers_[j];
    if (j == settings_.self_id || !peer.known || peer.step + kPeerStaleSteps < t) continue;
    builder_.offer(out, j, peer.state.group, peer.state.position - own_.position, peer.state.velocity - own_.velocity);
  }
  builder_.end(out, own_.position);
}

std::vector<std::string> boxFilterParameters(const Box& b) {
  std::vector<std::string> out;
  for (double v : {b.x0, b.x1, b.y0, b.y1}) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6f", v);
    out.emplace_back(text);
  }
  return out;
}

}  // namespace grf::agent
