#include "grf/resend_timer.hpp"

#include <algorithm>
#include <cmath>

namespace grf {

namespace {

// RFC 6298's smoothing of one figure: value and mean deviation, gains 1/8 and 1/4.
void smooth(double sample, bool first, double& mean, double& dev) {
  if (first) {
    mean = sample;
    dev = sample / 2.0;
  } else {
    dev = 0.75 * dev + 0.25 * std::fabs(mean - sample);
    mean = 0.875 * mean + 0.125 * sample;
  }
}

}  // namespace

ResendTimer::ResendTimer(ResendTimerSettings settings)
    : s_(settings),
      rto_(std::clamp(settings.initial_s, settings.min_timeout_s, settings.max_timeout_s)),
      silence_timeout_(rto_) {}

void ResendTimer::addStep(double round_trip_s, double longest_silence_s) {
  if (!(round_trip_s >= 0.0) || !std::isfinite(round_trip_s)) return;
  if (!(longest_silence_s >= 0.0) || !std::isfinite(longest_silence_s)) return;
  const bool first = samples_ == 0;
  smooth(round_trip_s, first, srtt_, rttvar_);
  smooth(longest_silence_s, first, ssil_, silvar_);
  ++samples_;
  rto_ = std::clamp(srtt_ + 4.0 * rttvar_, s_.min_timeout_s, s_.max_timeout_s);
  // A silence timeout that fires early costs a few cheap repeats; one that fires late stalls
  // the step: two deviations, not four.
  silence_timeout_ = std::clamp(ssil_ + 2.0 * silvar_, s_.min_timeout_s, rto_);
}

double ResendTimer::dueAfter(int k, double since_previous_send_s) const {
  const int doublings = k < s_.steady_resends ? 0 : std::min(k - s_.steady_resends + 1, 30);
  const double cap = std::max(s_.max_timeout_s, rto_);
  const double silence = std::min(silence_timeout_ * std::ldexp(1.0, doublings), cap);
  const double round_trip = std::min(rto_ * std::ldexp(1.0, doublings), cap) - since_previous_send_s;
  return std::max(0.0, s_.on_silence ? std::min(silence, round_trip) : round_trip);
}

}  // namespace grf
