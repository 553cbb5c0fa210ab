#include "grf/pso_controller.hpp"

#include <cmath>

#include "grf/orca_safety.hpp"
#include "grf/random.hpp"

namespace grf {
namespace {

double length(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

// One of the 30 lattice coordinates (k - 15)/K, k uniform in 0..29: the code's rand() % 30.
double latticeDraw(RandomStream& rs) {
  const int k = static_cast<int>(rs.uniform() * 30.0);
  return (k - 15) / kPsoScale;
}

// Whether a timer of `period` seconds fires at clock `t`: (int)t % period == 0.
bool timerFires(double t, int period) { return static_cast<long long>(std::floor(t)) % period == 0; }

}  // namespace

double PsoClockReader::at(std::uint64_t step) {
  if (mode_ == PsoClock::Step) return static_cast<double>(step) * dt_;
  if (step < step_) {
    step_ = 0;
    t_ = 0.0f;
  }
  // PSODoStep and orcaDoStep each add dt to the one float clock: two additions per iteration.
  for (; step_ < step; ++step_) {
    t_ += dt_float_;
    t_ += dt_float_;
  }
  return static_cast<double>(t_);
}

PsoController::PsoController(const ModelParams& model, const OrcaParams& orca, const PsoParams& pso,
                             std::uint32_t groups, std::uint64_t seed)
    : sensing_range_(model.sensing_range),
      list_range_(orca.neighbourDistance(model)),
      max_neighbours_(orca.max_neighbours),
      pso_(pso),
      groups_(groups),
      seed_(seed),
      clock_(pso.clock, model.dt),
      memory_(groups),
      empty_memory_(pso.initial_memory == PsoInitialMemory::Empty),
      message_(psoMessageSize(groups), 0.0) {}

PsoController::Scratch& PsoController::scratch() {
  thread_local Scratch s;
  return s;
}

void PsoController::start(std::uint32_t self_id) {
  // Drawn at creation in the code (x, then y); keyed by the robot, so the same whenever drawn.
  RandomStream rs(seed_, self_id, 0, Purpose::PsoInitialMemory);
  other_memory_.count = 0;
  other_memory_.position.x = latticeDraw(rs);
  other_memory_.position.y = latticeDraw(rs);
  started_ = true;
}

void PsoController::readMessage(std::span<const double> m, Scratch& s) const {
  // A neighbour that has published nothing yet (or not a PSO message) is a new agent: n = 0,
  // memory empty.
  const bool ok = m.size() == psoMessageSize(groups_);
  s.neighbour_n = ok ? static_cast<int>(m[0]) : 0;
  for (std::uint32_t g = 0; g < groups_; ++g) {
    s.neighbour_memory[g] =
        ok ? PsoSighting{static_cast<int>(m[1 + 3 * g]), {m[2 + 3 * g], m[3 + 3 * g]}} : PsoSighting{};
  }
}

void PsoController::writeMessage() {
  message_[0] = n_;
  for (std::uint32_t g = 0; g < groups_; ++g) {
    message_[1 + 3 * g] = memory_[g].count;
    message_[2 + 3 * g] = memory_[g].position.x;
    message_[3 + 3 * g] = memory_[g].position.y;
  }
}

Vec2 PsoController::nextVelocity(const Neighbourhood& nb) {
  if (!started_) start(nb.self_id);
  RandomStream rs(seed_, nb.self_id, nb.step, Purpose::PsoStep);
  const Vec2 p = nb.own_position;
  const Vec2 v_prev = nb.own_velocity;
  const std::uint32_t f = nb.self_group;

  // 1-2. Fitness (kin among the nearest), the fittest kin as gBest, sightings and gossip.
  n_ = 0;
  Vec2 rep;
  int n_rep = 0;
  int best = 0;
  Scratch& s = scratch();
  s.local.assign(groups_, PsoSighting{});
  s.neighbour_memory.resize(groups_);
  orcaNeighbourList(nb, list_range_, max_neighbours_, s.list, s.sort);
  for (const std::uint32_t k : s.list) {
    const Neighbour& j = nb.neighbours[k];
    const Vec2 pj = p + j.rel_position;
    readMessage(nb.messageOf(j), s);
    const bool known_group = j.group < groups_;
    if (j.group == f) {
      ++n_;
      if (s.neighbour_n >= best) {  // ties to the farther neighbour
        best = s.neighbour_n;
        gbest_ = pj;
      }
    } else {
      if (known_group) {
        ++s.local[j.group].count;
        s.local[j.group].position = pj;
      }
      rep = rep + (p - pj);
      ++n_rep;
      const PsoSighting& reported = s.neighbour_memory[f];
      if (reported.count > other_memory_.count && length(reported.position - p) > sensing_range_) {
        other_memory_ = reported;
        empty_memory_ = false;
      }
    }
    if (known_group && s.local[j.group].count > memory_[j.group].count) memory_[j.group] = s.local[j.group];
    for (std::uint32_t g = 0; g < groups_; ++g) {
      if (s.neighbour_memory[g].count > memory_[g].count) memory_[g] = s.neighbour_memory[g];
    }
  }

  // 3. Memory clear: the reported place of the group is reached.
  if (length(other_memory_.position - p) <= kPsoNear) {
    empty_memory_ = true;
    other_memory_.count = 0;
    other_memory_.position = p;
  }

  // 4. gBest refresh: on the 50 s timer or near gBest, when no kin is around.
  const double t = clock_.at(nb.step);
  if ((timerFires(t, 50) || length(gbest_ - p) <= kPsoNear) && n_ == 0) {
    gbest_.x = latticeDraw(rs);
    gbest_.y = latticeDraw(rs);
  }

  // 5. The goal: gBest, each coordinate out of bounds redrawn (not written back to gBest).
  Vec2 goal = gbest_;
  if (goal.x < -kPsoGoalBound || goal.x > kPsoGoalBound) goal.x = latticeDraw(rs);
  if (goal.y < -kPsoGoalBound || goal.y > kPsoGoalBound) goal.y = latticeDraw(rs);

  // 6.
  const Vec2 gv = goal - p;
  if (n_rep > 0) rep = rep * (1.0 / n_rep);
  const Vec2 m = other_memory_.position - p;

  // 7. The preferred velocity.
  Vec2 pref;
  if (s.list.empty()) {
    // A: alone. The goal redraw is dead (gv is already computed) but draws.
    if (length(goal - p) < kPsoNear) {
      latticeDraw(rs);
      latticeDraw(rs);
    }
    pref = (empty_memory_ ? gv : m) + v_prev;
  } else if (n_ == 0) {
    // B: only other groups around. |m - p| is |otherMem - 2p| (the code's slip).
    if (length(m - p) > sensing_range_ && m.x != 0.0 && m.y != 0.0) {
      const Vec2 target = empty_memory_ ? gv : m;
      pref = n_rep < 5 ? target : target + rep;
    } else {
      // The 10 s goal redraw assigns a shadowing local: dead, but draws.
      if (timerFires(t, 10)) {
        latticeDraw(rs);
        latticeDraw(rs);
      }
      if (empty_memory_) {
        pref = n_rep < 5 ? gv + v_prev : gv + v_prev + rep;
      } else {
        pref = gv + m + v_prev + rep;
      }
    }
  } else {
    // C: kin around. Integer inertia weight 7/n: 7, 3, 2, 1, 1, 1, 1, then 0.
    const Vec2 social = gv + (empty_memory_ ? Vec2{} : m) + rep;
    const int inertia = 7 / n_;  // integer division, as published
    pref = social * (1.0 / n_) + v_prev * static_cast<double>(inertia);
    if (n_ <= 2) {
      // The "noise" block: rand() % 1 is 0, so it adds (0, 0) after four draws.
      for (int d = 0; d < 4; ++d) rs.nextU64();
    }
  }

  // 8.
  const double len2 = pref.x * pref.x + pref.y * pref.y;
  if (len2 > 1.0) pref = pref * (1.0 / std::sqrt(len2));
  writeMessage();
  return pref;
}

}  // namespace grf
