#include "grf/world_watch.hpp"

#include <cstdio>

namespace grf {

WorldWatch::Change WorldWatch::onWorldInfo(const std::string& run_id, bool ended, Clock::time_point now) {
  if (over()) return Change::None;
  if (run_id_ && *run_id_ != run_id) {
    replaced_ = true;  // another run took the domain: ours is over
    return Change::Replaced;
  }
  const bool first = !run_id_;
  run_id_ = run_id;
  if (ended) {
    ended_ = true;
    return Change::Ended;
  }
  // A sample comes only from a live writer.
  const Change alive = onAlive(true, now);
  return first ? Change::Found : alive;
}

WorldWatch::Change WorldWatch::onAlive(bool alive, Clock::time_point now) {
  if (over() || !run_id_ || alive == alive_) return Change::None;
  alive_ = alive;
  if (!alive) {
    lost_since_ = now;
    return Change::Lost;
  }
  if (lost_since_) {
    lost_since_.reset();
    return Change::Back;
  }
  return Change::None;
}

WorldWatch::Change WorldWatch::poll(Clock::time_point now) {
  if (over() || !lost_since_) return Change::None;
  if (std::chrono::duration<double>(now - *lost_since_).count() >= wait_s_) {
    gave_up_ = true;
    return Change::GaveUp;
  }
  return Change::None;
}

std::string WorldWatch::describe(Change c) const {
  const std::string run = run_id_ ? *run_id_ : std::string("?");
  char wait[32];
  std::snprintf(wait, sizeof wait, "%g", wait_s_);
  switch (c) {
    case Change::None:
    case Change::Found: return "";
    case Change::Lost:
      return "the world of run " + run + " is no longer alive and did not end the run (killed, crashed or cut off); " +
             "waiting up to " + wait + " s for it to come back";
    case Change::Back: return "the world of run " + run + " is alive again: resuming";
    case Change::Ended: return "the world ended run " + run;
    case Change::Replaced: return "a new run replaced run " + run + ": this run is over";
    case Change::GaveUp: return "the world of run " + run + " did not come back within " + wait + " s: giving up";
  }
  return "";
}

double WorldWatch::lostFor(Clock::time_point now) const {
  return lost_since_ ? std::chrono::duration<double>(now - *lost_since_).count() : 0.0;
}

}  // namespace grf
