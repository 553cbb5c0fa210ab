#include "grf/world/roster.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace grf::world {

namespace {

Clock::duration toDuration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

bool known(const WriterId& w) {
  return std::any_of(w.begin(), w.end(), [](std::uint8_t b) { return b != 0; });
}

}  // namespace

const char* presenceName(Presence p) {
  switch (p) {
    case Presence::Absent: return "absent";
    case Presence::Active: return "active";
    case Presence::Silent: return "silent";
  }
  return "?";
}

std::string idList(const std::vector<std::uint32_t>& ids, std::size_t max) {
  std::string s;
  for (std::size_t k = 0; k < ids.size() && k < max; ++k) s += (k ? ", " : "") + std::to_string(ids[k]);
  if (ids.size() > max) s += ", ... (" + std::to_string(ids.size()) + " in all)";
  return s;
}

Roster::Roster(const RosterSettings& settings) : n_(settings.robots), settings_(settings), robots_(n_) {}

void Roster::noteWriter(Robot& rb, std::uint32_t id, const WriterId& writer) {
  if (!known(writer) || writer == rb.writer) return;
  if (rb.previous_writer && writer == *rb.previous_writer && !rb.duplicate_reported) {
    rb.duplicate_reported = true;
    ++counters_.duplicate_agents;
    spdlog::error(
        "robot {} is commanded by two agents at once (two grf-agent --id {} running?): its motion "
        "mixes both until one stops",
        id, id);
  }
  rb.previous_writer = rb.writer;
  rb.writer = writer;
}

CommandVerdict Roster::onCommand(const CommandSample& c, std::uint64_t world_step, Clock::time_point now) {
  CommandVerdict v;
  Robot& rb = robots_[c.robot];
  noteWriter(rb, c.robot, c.writer);
  rb.last_heard = now;
  const std::string who = "robot " + std::to_string(c.robot) + " step " + std::to_string(c.step);
  // The answer to the previous step's first transmission, late (its resend was answered
  // first): the link did not lose it. Before the stale check, which drops the sample.
  if (settings_.lockstep && c.transmission == 0 && c.step + 1 == world_step) rb.previous_first_answered = true;
  if (rb.last_cmd_step && c.step < *rb.last_cmd_step) {
    v.kind = CommandVerdict::Kind::StaleStep;
    v.detail = who + " after step " + std::to_string(*rb.last_cmd_step);
    return v;
  }
  if (!settings_.lockstep) {
    rb.last_cmd_step = c.step;
    rb.have_cmd = true;
    rb.cmd = c.velocity;
    rb.cmd_time = now;
    return v;
  }
  const std::uint64_t t = world_step;
  if (c.step > t) {
    v.kind = CommandVerdict::Kind::AheadOfStep;
    v.detail = who + " ahead of the world's step " + std::to_string(t);
    return v;
  }
  rb.last_cmd_step = c.step;
  if (c.step == t) {
    if (c.transmission == 0) rb.first_answered = true;
    if (rb.have_cmd) return v;  // a repeat for the same step: the first one counts
    rb.have_cmd = true;
    v.awaited = true;
    v.first_transmission = c.transmission == 0;
    rb.cmd = c.velocity;
    if (rb.presence != Presence::Active) {
      spdlog::info("robot {} answers again: robot {} rejoins at step {}", c.robot, c.robot, t);
      rb.presence = Presence::Active;
      rb.join_next_step = false;
      ++counters_.rejoins;
    }
  } else if (rb.presence != Presence::Active && !rb.join_next_step) {
    // A late answer from a stopped robot: its agent is back, wait for it from the next step.
    spdlog::info("robot {} answered step {} late (world at step {}): waited for again from the next step", c.robot,
                 c.step, t);
    rb.join_next_step = true;
  }
  return v;
}

void Roster::onStatus(std::uint32_t robot, AgentState state, Clock::time_point now) {
  Robot& rb = robots_[robot];
  rb.last_heard = now;
  if (state == AgentState::Stopping) {
    onAgentGone(robot, "it is stopping");
    return;
  }
  // Stale is alive too: an agent whose inputs stopped (its world was restarted, say) waits for
  // them, and is in the run.
  if (agentIsUp(state) && rb.presence == Presence::Absent && !rb.join_next_step) {
    if (!started_) {
      rb.presence = Presence::Active;
    } else {
      spdlog::info("agent {} is present: its robot is waited for from the next step", robot);
      rb.join_next_step = true;
    }
  }
}

void Roster::onAgentGone(std::uint32_t robot, const char* why) {
  Robot& rb = robots_[robot];
  if (rb.presence == Presence::Absent && !rb.join_next_step) return;
  if (started_) spdlog::warn("agent {} is gone ({}): robot {} is stopped until it returns", robot, why, robot);
  rb.presence = Presence::Absent;
  rb.join_next_step = false;
}

void Roster::start(Clock::time_point now) {
  started_ = true;
  // Every agent has a whole command timeout from the start of the run: the first step is the
  // slowest (every agent wakes at once, discovery's last traffic still going). With half of
  // it, 67 of 300 agents on 2 cores, all alive, were stopped at step 0 (measured).
  for (Robot& rb : robots_) rb.last_heard = std::max(rb.last_heard, now);
}

void Roster::beginStep(std::uint64_t t) {
  for (std::uint32_t i = 0; i < n_; ++i) {
    Robot& rb = robots_[i];
    rb.have_cmd = false;
    rb.previous_first_answered = rb.first_answered;
    rb.first_answered = false;
    if (rb.join_next_step) {
      rb.join_next_step = false;
      if (rb.presence != Presence::Active) {
        ++counters_.rejoins;
        spdlog::info("robot {} rejoins at step {}", i, t);
      }
      rb.presence = Presence::Active;
    }
  }
}

bool Roster::commandsDone() const {
  return std::none_of(robots_.begin(), robots_.end(),
                      [](const Robot& rb) { return rb.presence == Presence::Active && !rb.have_cmd; });
}

void Roster::awaitNothing() {
  for (Robot& rb : robots_) rb.have_cmd = true;
}

LivenessCheck Roster::checkLiveness(std::uint64_t t, Clock::time_point now) {
  const Clock::duration timeout = toDuration(settings_.command_timeout_s);
  LivenessCheck r;
  r.next = now + timeout;
  for (std::uint32_t i = 0; i < n_; ++i) {
    Robot& rb = robots_[i];
    if (rb.presence != Presence::Active || rb.have_cmd) continue;
    if (now - rb.last_heard >= timeout) {
      rb.presence = Presence::Silent;
      r.silent.push_back(i);
      ++counters_.timeouts;
    } else {
      r.alive.push_back(i);
      r.next = std::min(r.next, rb.last_heard + timeout);
    }
  }
  if (!r.silent.empty()) {
    spdlog::warn("step {}: robot{} {} gave no sign of life within {} s: stopped until it answers again", t,
                 r.silent.size() > 1 ? "s" : "", idList(r.silent), settings_.command_timeout_s);
  }
  return r;
}

std::pair<std::uint32_t, std::uint32_t> Roster::firstAnswersOfPreviousStep() {
  std::uint32_t sent = 0, answered = 0;
  for (const Robot& rb : robots_) {
    if (!rb.previous_sent) continue;
    ++sent;
    answered += rb.previous_first_answered ? 1 : 0;
  }
  for (Robot& rb : robots_) rb.previous_sent = rb.presence == Presence::Active;
  return {sent, answered};
}

void Roster::lockStepCommands(std::vector<Vec2>& out) {
  out.resize(n_);
  for (std::uint32_t i = 0; i < n_; ++i) {
    const Robot& rb = robots_[i];
    if (rb.have_cmd) {
      out[i] = rb.cmd;
    } else {
      out[i] = Vec2{0.0, 0.0};
      ++counters_.stopped_robot_steps;
    }
  }
}

void Roster::realTimeCommands(std::uint64_t step, Clock::time_point now, std::vector<Vec2>& out) {
  out.resize(n_);
  const double deadline_s = settings_.command_deadline_s;
  for (std::uint32_t i = 0; i < n_; ++i) {
    Robot& rb = robots_[i];
    const bool fresh = rb.have_cmd && std::chrono::duration<double>(now - rb.cmd_time).count() <= deadline_s;
    if (!fresh && !rb.stopped) {
      rb.stopped = true;
      if (rb.have_cmd) {
        ++counters_.deadline_stops;
        spdlog::warn("step {}: robot {} has no command newer than {} s: stopped until commands return", step, i,
                     deadline_s);
      }
    } else if (fresh && rb.stopped) {
      rb.stopped = false;
      if (rb.last_cmd_step && rb.moved_once) {
        ++counters_.rejoins;
        spdlog::info("step {}: robot {} has fresh commands again: moves", step, i);
      }
    }
    if (fresh) rb.moved_once = true;
    out[i] = fresh ? rb.cmd : Vec2{0.0, 0.0};
    if (!fresh) ++counters_.stopped_robot_steps;
  }
}

void Roster::shiftCommandTimes(Clock::duration paused) {
  for (Robot& rb : robots_) {
    if (rb.have_cmd) rb.cmd_time += paused;
  }
}

bool Roster::allActive(std::vector<std::uint32_t>* missing) const {
  bool all = true;
  for (std::uint32_t i = 0; i < n_; ++i) {
    if (robots_[i].presence != Presence::Active) {
      all = false;
      if (missing) missing->push_back(i);
    }
  }
  return all;
}

std::uint32_t Roster::moving() const {
  return static_cast<std::uint32_t>(
      std::count_if(robots_.begin(), robots_.end(), [](const Robot& rb) { return !rb.stopped; }));
}

}  // namespace grf::world
