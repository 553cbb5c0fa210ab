// The whole swarm in one process (grf-sim): sensing emulation, one controller per robot and
// the kinematics, with robots updated in parallel. Every robot's update depends only on the
// step-t state, its own keyed random streams and its own controller's state (if it keeps any),
// so the result is the same bit for bit for any number of threads.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "grf/controller.hpp"
#include "grf/metrics.hpp"
#include "grf/scenario.hpp"
#include "grf/sensing.hpp"
#include "grf/spin_barrier.hpp"
#include "grf/spin_signal.hpp"
#include "grf/types.hpp"

namespace grf {

class Simulation {
 public:
  Simulation(const Scenario& scenario, unsigned threads);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Advances one step: every robot chooses its velocity from the current state, then all move;
  // then the metrics of the new state, unless with_metrics is false (large swarms that need
  // them only every k steps: metrics() then keeps an earlier step's until computeMetrics()).
  // The velocities of the step after are chosen in the same parallel phase as those metrics
  // (both read the new state only), so the metrics cost no serial time; they are what the next
  // step() would have chosen, bit for bit.
  void step(bool with_metrics = true);
  // The metrics of the current state, if step() left them out.
  void computeMetrics();

  const SwarmState& state() const { return state_; }
  // Metrics of the last state they were computed for (metrics().step says which): at
  // construction and after every step(true).
  const SwarmMetrics& metrics() const { return metrics_; }
  const Scenario& scenario() const { return scenario_; }

 private:
  void work(unsigned worker);
  void workMetrics(unsigned worker);
  void workerLoop(unsigned worker);
  // One parallel phase over the current state: its metrics into metrics_ (MetricsComputer's
  // parts shared by the workers: the same bits for any number of threads) and/or every
  // robot's velocity for the next step into commands_.
  void runPhase(bool metrics, bool decide);

  Scenario scenario_;
  SwarmState state_;
  SensingModel sensing_;
  MetricsComputer metrics_computer_;
  SwarmMetrics metrics_;
  // The velocities decided for step s are in commands_[s & 1]: a worker integrating its own
  // copy of the state (WorkerBuffer::view) reads step s - 1's while others write step s's.
  std::vector<Vec2> commands_[2];
  std::vector<Vec2>& commandsFor(std::uint64_t step) { return commands_[threads_ > 1 ? step & 1 : 0]; }

  // Per worker: its controller and its neighbourhood buffer (controllers keep scratch space);
  // per robot instead when the controller keeps state of its robot (controllerKeepsState).
  std::vector<std::unique_ptr<VelocityController>> controllers_;
  bool controller_per_robot_ = false;
  // Controllers that gossip (controllerSendsMessages): each robot's last message, by index,
  // read by the sensing; sequential_: robots updated one by one, reading this step's messages.
  // Otherwise each worker copies a robot's new message into next_messages_ as it decides it,
  // and the two swap after the phase (the copies made in parallel, none after it).
  std::vector<std::vector<double>> messages_, next_messages_;
  bool sequential_ = false;
  bool copies_messages_ = false;  // into next_messages_ (set before the workers start, then only read)
  static void copyMessage(const VelocityController& controller, std::vector<double>& to);
  // Each worker's own, made in its thread (as its controller): workers write their
  // neighbourhood buffer constantly, and the allocator's per-thread arenas keep two workers'
  // buffers, and what they grow, off each other's cache lines. (Side by side in one array,
  // even a cache line apart, they cost a 10 000-robot run 6 % on two threads.)
  // Workers other than the main thread's also keep their own copy of the swarm state and of
  // the sensing's index, brought to the current step at the start of each phase by integrating
  // the last step's velocities themselves (the same function of the same inputs: the same
  // bits). Redundant work (about 1 % of a step), but every array a worker reads in the phase is
  // then in its own core's cache: with one shared copy, written by the main thread, the
  // workers' reads of it and the main thread's serial integration and indexing after the
  // workers' writes were cache misses, and the serial part of a two-thread step cost 2-3
  // times its one-thread cost.
  struct WorkerView {
    SwarmState state;
    std::optional<SensingModel> sensing;
    std::optional<std::uint64_t> sensed_step;  // the step sensing was last updated for
  };
  struct alignas(64) WorkerBuffer {
    Neighbourhood nb;
    MetricsComputer::PairScratch pairs;
    std::unique_ptr<WorkerView> view;  // made by the worker's first phase; none for the main thread
  };
  // Brings worker's view to step `now` (state_'s, or the next one when it starts early), and
  // its sensing too if `sense`.
  void syncView(unsigned worker, std::uint64_t now, bool sense);
  const SwarmState& stateOf(unsigned worker) const;
  const SensingModel& sensingOf(unsigned worker) const;
  std::vector<std::unique_ptr<WorkerBuffer>> buffers_;

  unsigned threads_;
  // What the workers do between the barriers (written before start_, read after it): the
  // metrics' parts first (task 0 the cluster pass, task 1 + g the pairs of group g, from
  // next_task_), then the robots' velocities (takeRobots()).
  bool phase_metrics_ = false, phase_decide_ = false;
  // The robots split into one range per worker, each range's unclaimed part [front, back) in
  // one word: its worker takes chunks from the front, a worker whose range is done takes
  // chunks from the back of another's. So a robot is mostly decided by the same worker step
  // after step, and what its controller keeps (per-robot controllers) stays in that core's
  // cache. Each word and the task counter on a cache line of their own: an update by one worker
  // then costs the others nothing on the fields they only read (on one line, the robot
  // counter's updates alone cost a 10 000-robot run 4 % on two threads).
  struct alignas(64) RobotRangeWord {
    std::atomic<std::uint64_t> word{0};
  };
  std::unique_ptr<RobotRangeWord[]> ranges_;
  alignas(64) std::atomic<std::uint32_t> next_task_{0};
  struct RobotRange {
    std::uint32_t begin, end;
  };
  RobotRange takeRobots(unsigned worker);
  void resetRange(unsigned worker);  // its initial share of the robots: n w / T to n (w + 1) / T
  // The robots' velocities for `step` (state_'s, or the next in an early start), from the
  // ranges, into commandsFor(step).
  void decideRobots(unsigned worker, std::uint64_t step);
  // Early start: after a phase that decided step t, the workers other than the main thread do
  // not wait for it to integrate, index and record. Each brings its own view to t + 1 and starts
  // deciding its own range of step t + 1 at once, while the main thread does its serial part; the
  // next phase then resets only the main thread's range. The worker filled that wait (4 % of a
  // 300-robot step on two threads) with nothing before. Whether the workers started early is
  // decided by the same rule on both sides, from what both know (decidesEarly).
  bool decidesEarly(std::uint64_t decided_step) const;
  void decideEarly(unsigned worker, std::uint64_t step);
  bool early_start_ = false;
  std::optional<std::uint64_t> last_decided_phase_;  // the step the last phase decided, if it did
  // The step whose velocities commands_ holds (decided ahead, at the end of the step before).
  std::optional<std::uint64_t> decided_step_;
  alignas(64) std::atomic<bool> stopping_{false};
  SpinSignal start_;  // the main thread posts a phase; the workers take it when they are free
  SpinBarrier done_;
  std::vector<std::thread> workers_;
};

}  // namespace grf
