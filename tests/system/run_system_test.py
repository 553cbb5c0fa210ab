#!/usr/bin/env python3
"""System tests of the distributed runtime: real grf-world, grf-monitor and grf-agent processes
over shared memory (tests/system/CMakeLists.txt runs one test per ctest entry).

    run_system_test.py TEST --domain D --bin-dir BUILD --source-dir SRC --work-dir DIR

Every process started here dies with this driver (PR_SET_PDEATHSIG), is stopped on every way
out (SIGINT, then SIGKILL after a grace period), and the shared-memory files it used are checked
(a clean exit must leave none) and removed after a kill -9 (only this test's files: see
cleanup_shm).
"""

import argparse
import contextlib
import csv
import ctypes
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

PR_SET_PDEATHSIG = 1
# Every grf program stopped by a signal exits 128 + the signal (grf/app/signals.hpp).
EXIT_SIGINT = 128 + signal.SIGINT
_libc = ctypes.CDLL("libc.so.6", use_errno=True)


def _die_with_parent():
    _libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


class TestFailure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise TestFailure(what)
    print(f"ok: {what}", flush=True)


class Proc:
    def __init__(self, name, argv, log_path):
        self.name = name
        self.argv = argv
        self.log_path = log_path
        self.log = open(log_path, "w")
        self.p = subprocess.Popen(argv, stdout=self.log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                  preexec_fn=_die_with_parent)
        self.killed = False
        self.start_time = time.time()

    @property
    def pid(self):
        return self.p.pid

    def alive(self):
        return self.p.poll() is None

    def wait(self, timeout):
        try:
            return self.p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"{self.name} did not exit within {timeout} s (see {self.log_path})")

    def text(self):
        if not self.log.closed:
            self.log.flush()
        return Path(self.log_path).read_text(errors="replace")


class Run:
    """The processes of one test, and their shared-memory files."""

    def __init__(self, args, name):
        self.args = args
        self.bin = Path(args.bin_dir)
        self.src = Path(args.source_dir)
        self.dir = Path(args.work_dir) / name
        shutil.rmtree(self.dir, ignore_errors=True)
        self.dir.mkdir(parents=True)
        self.domain = args.domain
        self.procs = []
        self.shm_seen = set()
        self.sigkilled = False
        self.common = ["--set", f"run.domain={self.domain}"]

    # ---- processes ----------------------------------------------------------------------------
    def start(self, name, argv):
        p = Proc(name, [str(a) for a in argv], self.dir / f"{name}.log")
        self.procs.append(p)
        return p

    def world(self, scenario, *extra, wait_agents_s=60):
        # Processes started without the scenario file take run.transport from their defaults:
        # give them the world's, as every process of a run must use the same.
        m = re.search(r"^\s*transport:\s*(\w+)", Path(scenario).read_text(), re.M)
        if m:
            self.common = [*self.common, "--set", f"run.transport={m.group(1)}"]
        return self.start("world", [self.bin / "world/grf-world", scenario, *self.common, "--wait-agents-s",
                                    wait_agents_s, *extra])

    def monitor(self, *extra, out="dist", name="monitor"):
        return self.start(name, [self.bin / "monitor/grf-monitor", "--out", self.dir / out, "--trajectory",
                                      "--quiet", *self.common, *extra])

    def agent(self, i, *extra, tag=""):
        p = self.start(f"agent{i}{tag}", [self.bin / "agent/grf-agent", "--id", i, *self.common, *extra])
        # Participants created at the very same instant contend for Fast DDS's shared-memory port
        # lock (2 s timeout, then an uncaught exception): start agents 20 ms apart.
        time.sleep(0.02)
        return p

    def robots(self, scenario, *extra, name="robots"):
        """grf-robot-emu: emulated robots on the ROS 2 topics (bridge runs)."""
        return self.start(name, [self.bin / "emulator/grf-robot-emu", scenario, *self.common, *extra])

    def sim(self, scenario, *extra, out="sim"):
        r = subprocess.run([str(self.bin / "sim/grf-sim"), str(scenario), "--out", str(self.dir / out),
                            "--trajectory", "--quiet", *[str(e) for e in extra]],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
        if r.returncode != 0:
            raise TestFailure(f"grf-sim failed: {r.stdout}")
        return self.dir / out

    def kill9(self, p):
        self.note_shm()
        p.p.send_signal(signal.SIGKILL)
        p.p.wait()
        p.killed = True
        self.sigkilled = True

    def stop_all(self, grace=10.0):
        """SIGINT to everything still running, SIGKILL after `grace` seconds."""
        self.note_shm()
        live = [p for p in self.procs if p.alive()]
        for p in live:
            with contextlib.suppress(ProcessLookupError):
                p.p.send_signal(signal.SIGINT)
        deadline = time.time() + grace
        for p in live:
            try:
                p.p.wait(timeout=max(0.1, deadline - time.time()))
            except subprocess.TimeoutExpired:
                print(f"{p.name} ignored SIGINT for {grace} s: SIGKILL", flush=True)
                p.p.kill()
                p.p.wait()
                p.killed = True
                self.sigkilled = True
        for p in self.procs:
            p.log.close()

    def wait_for(self, pred, timeout, what, poll=0.1):
        deadline = time.time() + timeout
        while time.time() < deadline:
            self.note_shm()
            if pred():
                return
            for p in self.procs:
                if not p.alive() and not p.killed and p.p.returncode not in (0, None):
                    raise TestFailure(f"{p.name} exited with {p.p.returncode} while waiting for {what}:\n"
                                      + p.text()[-2000:])
            time.sleep(poll)
        raise TestFailure(f"timeout ({timeout} s) waiting for {what}")

    def wait_exit(self, p, timeout):
        deadline = time.time() + timeout
        while p.alive() and time.time() < deadline:
            self.note_shm()
            time.sleep(0.2)
        return p.wait(max(0.1, deadline - time.time()))

    # ---- shared memory ------------------------------------------------------------------------
    def _domain_ports(self):
        first = 7400 + 250 * self.domain
        return {f"fastrtps_port{p}" for p in range(first, first + 250)}

    def note_shm(self):
        """Records the /dev/shm files our live processes map or hold open."""
        for p in self.procs:
            if not p.alive():
                continue
            with contextlib.suppress(OSError):
                with open(f"/proc/{p.pid}/maps") as f:
                    for line in f:
                        i = line.find("/dev/shm/")
                        if i >= 0:
                            self.shm_seen.add(line[i + 9:].strip().split(" ")[0])
            with contextlib.suppress(OSError):
                for fd in os.listdir(f"/proc/{p.pid}/fd"):
                    with contextlib.suppress(OSError):
                        target = os.readlink(f"/proc/{p.pid}/fd/{fd}")
                        if target.startswith("/dev/shm/"):
                            self.shm_seen.add(target[9:])

    def ours_left(self):
        left = set()
        names = set(os.listdir("/dev/shm"))
        for n in names:
            base = n[4:] if n.startswith("sem.") else n
            stem = re.sub(r"_(el|sl|mutex)$", "", base)
            stem = re.sub(r"_(el|sl|mutex)$", "", stem)
            if n in self.shm_seen or base in self.shm_seen or stem in self.shm_seen or stem in self._domain_ports():
                left.add(n)
        return left

    def in_use(self, name):
        path = "/dev/shm/" + name
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            with contextlib.suppress(OSError):
                with open(f"/proc/{pid}/maps") as f:
                    if path in f.read():
                        return True
        return False

    def cleanup_shm(self):
        """Returns the files a clean exit left behind, and removes what nobody uses any more."""
        # Only files this test's processes used (or of this test's domain): never `fastdds shm
        # clean`, which also removes the zombie ports of other runs still in progress (a live
        # world then keeps writing into the removed port of a dead agent, and the agent restarted
        # on that port never hears from it: seen with ctest -j2).
        time.sleep(0.5)
        left = {n for n in self.ours_left() if not self.in_use(n)}
        for n in left:
            with contextlib.suppress(OSError):
                os.unlink("/dev/shm/" + n)
        return left


def read_summary(path):
    return json.loads(Path(path).read_text())


def metrics_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def trajectory(path):
    """{step: {id: (group, x, y, vx, vy)}} (a real-time run's `stale` column is left out)"""
    out = {}
    with open(path) as f:
        r = csv.reader(f)
        next(r)
        for row in r:
            step, rid, group, x, y, vx, vy = row[:7]
            out.setdefault(int(step), {})[int(rid)] = (int(group), float(x), float(y), float(vx), float(vy))
    return out


def agent_summary(text):
    m = re.findall(r"summary: (id .*)", text)
    if not m:
        return None
    fields = m[-1].split()
    return {fields[i]: fields[i + 1] for i in range(0, len(fields) - 1, 2)}


def log_time(line):
    """Seconds since midnight of a '[HH:MM:SS.mmm]' log line."""
    m = re.match(r"\[(\d+):(\d+):(\d+)\.(\d+)\]", line)
    if not m:
        return None
    h, mi, s, ms = (int(g) for g in m.groups())
    return h * 3600 + mi * 60 + s + ms / 1000.0


def seconds_since_midnight(t):
    lt = time.localtime(t)
    return lt.tm_hour * 3600 + lt.tm_min * 60 + lt.tm_sec + (t % 1.0)


# ---- the tests ------------------------------------------------------------------------------------

def lockstep_parity(run, noise):
    scenario = run.src / "tests/system/scenarios/parity-20.yaml"
    extra = ["--set", f"noise.level={noise}"]
    sim = run.sim(scenario, *extra)
    world = run.world(scenario, "--monitor", *extra)
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(20)]
    t0 = time.time()
    rc = run.wait_exit(world, 180)
    wall = time.time() - t0
    check(rc == 0, f"grf-world exits 0 (it took {wall:.1f} s from launch)")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents:
        check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    w = world.text()
    print("\n".join(l for l in w.splitlines() if "steps/s" in l or "present" in l or "re-sent" in l))
    dist = run.dir / "dist"
    same = (dist / "trajectory.csv").read_bytes() == (sim / "trajectory.csv").read_bytes()
    check(same, f"trajectory.csv of the distributed run is byte-identical to grf-sim's (noise {noise})")
    check((dist / "metrics.csv").read_bytes() == (sim / "metrics.csv").read_bytes(), "metrics.csv identical too")
    s = read_summary(dist / "summary.json")
    check(s["steps"] == 300 and not s["interrupted"], "the monitor recorded all 300 steps")


def test_parity_noise0(run):
    lockstep_parity(run, 0.0)


def test_parity_noise6(run):
    lockstep_parity(run, 0.06)


def test_realtime(run):
    scenario = run.src / "tests/system/scenarios/realtime-2x4.yaml"
    world = run.world(scenario)
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(8)]
    check(run.wait_exit(world, 90) == 0, "grf-world (real time, 20 Hz) exits 0")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents:
        check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    w = world.text()
    m = re.search(r"run \S+: (\d+) steps \(real-time\), \d+ robots, ([\d.]+) s", w)
    check(m is not None, "the world reports its run")
    steps, wall = int(m.group(1)), float(m.group(2))
    rate = steps / wall
    print(f"real time: {steps} ticks in {wall:.2f} s = {rate:.2f} Hz")
    check(steps == 600 and 19.0 <= rate <= 20.5, f"600 ticks at 20 Hz (measured {rate:.2f} Hz)")
    s = read_summary(run.dir / "dist/summary.json")
    print(f"first step at groups: {s['first_step_at_groups']}, final clusters {s['final']['clusters']}")
    check(s["first_step_at_groups"] is not None, "the swarm segregated (clusters == groups) within 600 ticks (30 s)")
    rows = metrics_rows(run.dir / "dist/metrics.csv")
    check(int(rows[-1]["clusters"]) == 2, "and is still segregated at the end")
    check(s["steps"] >= 590, f"the monitor saw (nearly) every tick ({s['steps']})")


def test_peer(run):
    scenario = run.src / "tests/system/scenarios/peer-3x6.yaml"
    n = 18
    world = run.world(scenario, "--monitor")
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(n)]
    check(run.wait_exit(world, 200) == 0, "grf-world (peer mode, lock-step) exits 0")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents:
        check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    sums = [agent_summary(a.text()) for a in agents]
    check(all(s is not None for s in sums), "every agent printed its summary")
    published = {i: int(s["states_published"]) for i, s in enumerate(sums)}
    total = sum(published.values())
    worst = 0.0
    for i, s in enumerate(sums):
        received = int(s["peer_received"])
        others = total - published[i]
        frac = received / others if others else 0.0
        worst = max(worst, frac)
        print(f"agent {i}: received {received} of the {others} states the others published ({100 * frac:.1f} %), "
              f"outside its box {s['peer_outside_box']}, within lambda {s['peer_in_range']}, box moved "
              f"{s['box_updates']} times")
    outside = sum(int(s["peer_outside_box"]) for s in sums)
    received_all = sum(int(s["peer_received"]) for s in sums)
    check(received_all > 0 and sum(int(s["peer_in_range"]) for s in sums) > 0, "peers' states arrive, some in range")
    check(outside <= received_all // 1000, f"states outside the receiving agent's box: {outside} of {received_all} "
                                           "(box updates in flight only)")
    # What should have arrived: for every step and agent, the peers inside a box of half side
    # lambda + margin around its pose (the box moves when the pose drifts by half the margin,
    # so this is what it holds on average).
    traj = trajectory(run.dir / "dist/trajectory.csv")
    half = 0.5 + 0.25
    expected = 0
    for t, robots in traj.items():
        for i, (_, xi, yi, _, _) in robots.items():
            expected += sum(1 for j, (_, xj, yj, _, _) in robots.items()
                            if j != i and abs(xj - xi) < half and abs(yj - yi) < half)
    print(f"states delivered through the filters: {received_all}; peers inside the boxes over the run: {expected}; "
          f"published to the topic: {total} (a full mesh would deliver {total * (n - 1)}); "
          f"largest share of the others' states one agent received: {100 * worst:.1f} %")
    check(abs(received_all - expected) <= 0.1 * expected,
          f"the middleware delivered the states of robots in range (box) and no others: {received_all} delivered "
          f"vs {expected} in the boxes (within 10 %)")
    check(received_all < 0.75 * total * (n - 1), "far robots' states are not delivered (fewer than a full mesh)")
    s = read_summary(run.dir / "dist/summary.json")
    print(f"first step at groups: {s['first_step_at_groups']}, final clusters {s['final']['clusters']}")
    check(s["first_step_at_groups"] is not None and s["final"]["clusters"] == 3, "the peer-mode swarm segregates")


def robot_speeds(traj, rid, steps):
    return [abs(traj[t][rid][3]) + abs(traj[t][rid][4]) for t in steps if t in traj and rid in traj[t]]


def test_fault_kill(run):
    """Real time: a killed agent's robot stops within the deadline, the others go on; a restarted
    agent with the same id rejoins."""
    scenario = run.src / "tests/system/scenarios/fault-2x4.yaml"
    victim = 3
    world = run.world(scenario)
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(8)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")
    time.sleep(4.0)
    run.kill9(agents[victim])
    t_kill = time.time()
    print(f"killed agent {victim} (kill -9) at {time.strftime('%H:%M:%S', time.localtime(t_kill))}", flush=True)
    run.wait_for(lambda: f"robot {victim} has no command newer" in world.text(), 5, "the world stopping the robot")
    stop_line = next(l for l in world.text().splitlines() if f"robot {victim} has no command newer" in l)
    delay = log_time(stop_line) - seconds_since_midnight(t_kill)
    print(f"robot {victim} stopped {delay:.3f} s after the kill (deadline 0.5 s, ticks of 0.05 s)")
    check(delay <= 0.5 + 0.15, f"stopped within its deadline ({delay:.3f} s <= 0.5 s + 3 ticks)")
    time.sleep(3.0)
    restarted = run.agent(victim, tag="-restarted")
    run.wait_for(lambda: f"robot {victim} has fresh commands again" in world.text(), 20, "the restarted agent rejoining")
    check(run.wait_exit(world, 60) == 0, "grf-world exits 0")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents + [restarted]:
        if a is not agents[victim]:
            check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    traj = trajectory(run.dir / "dist/trajectory.csv")
    steps = sorted(traj)
    # The robot's last moving step before the stop, the stopped span, and after the rejoin.
    zero = [t for t in steps if robot_speeds(traj, victim, [t]) == [0.0]]
    check(len(zero) > 40, f"robot {victim} stood still for {len(zero)} ticks while its agent was dead")
    first_zero, last_zero = zero[0], zero[-1]
    span = [t for t in steps if first_zero <= t <= last_zero]
    others_moving = sum(1 for t in span for r in range(8) if r != victim and robot_speeds(traj, r, [t])[0] > 0)
    check(others_moving > 0.9 * len(span) * 7, f"the other robots went on meanwhile ({others_moving} of "
                                                f"{len(span) * 7} robot-ticks moving)")
    after = robot_speeds(traj, victim, [t for t in steps if t > last_zero])
    check(len(after) > 20 and sum(1 for v in after if v > 0) > 0.9 * len(after),
          f"robot {victim} moves again after the restart ({len(after)} ticks)")


def test_fault_kill_lockstep(run):
    """Lock-step: a killed agent does not stall the run (liveliness lapses, its robot is stopped),
    a restarted agent with the same id is waited for again."""
    scenario = run.src / "tests/system/scenarios/fault-2x4.yaml"
    victim = 5
    # Over the default transport: over shared memory the restarted agent (same participant id,
    # hence the same port as the killed one) found no world in this lock-step run (open: see the
    # closing note of issue 8); the real-time test_fault_kill restarts one over shared memory.
    common = ["--mode", "lockstep", "--steps", "100000", "--set", "run.transport=star"]
    world = run.world(scenario, *common)
    run.common = [*run.common, "--set", "run.transport=star"]
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(8)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")
    time.sleep(2.0)
    run.kill9(agents[victim])
    run.wait_for(lambda: f"agent {victim} is gone" in world.text() or f"robot {victim} gave no sign of life" in world.text(),
                 10, "the world noticing the dead agent")
    time.sleep(2.0)
    restarted = run.agent(victim, tag="-restarted")
    run.wait_for(lambda: f"robot {victim} rejoins at step" in world.text(), 30, "the restarted agent rejoining")
    time.sleep(2.0)
    run.stop_all()
    w = world.text()
    print("\n".join(l for l in w.splitlines() if "steps/s" in l or "gone" in l or "rejoin" in l or "timeouts" in l))
    check(world.p.returncode == EXIT_SIGINT, "grf-world exits 130 on SIGINT")
    check(monitor.p.returncode == EXIT_SIGINT, "grf-monitor exits 130 on SIGINT")
    for a in agents + [restarted]:
        if a is not agents[victim]:
            check(a.p.returncode == EXIT_SIGINT, f"{a.name} exits 130 on SIGINT")
    m = re.search(r"rejoins (\d+)", w)
    check(m and int(m.group(1)) >= 1, "the world counted the rejoin")
    traj = trajectory(run.dir / "dist/trajectory.csv")
    steps = sorted(traj)
    zero = [t for t in steps if robot_speeds(traj, victim, [t]) == [0.0]]
    check(len(zero) > 0, f"robot {victim} was stopped ({len(zero)} steps)")
    after = robot_speeds(traj, victim, [t for t in steps if t > zero[-1]])
    check(len(after) > 20 and sum(1 for v in after if v > 0) > 0.9 * len(after),
          f"robot {victim} moves again after the restart ({len(after)} steps)")
    check(len(steps) > 1000, f"the run went on meanwhile ({len(steps)} steps)")


def test_fault_inject(run):
    """Malformed samples (NaN, unknown group, oversize sequence, duplicate id, unknown id) from a
    test publisher are dropped and counted; the run goes on, unchanged."""
    scenario = run.src / "tests/system/scenarios/parity-20.yaml"
    sim = run.sim(scenario, "--steps", "2500")
    victim = 7
    # More steps than any machine runs in the test's time: the run must still be going when the
    # probe has found agent 7 and injected, however fast the core is (at 1200 lock-step steps/s
    # a run of 2500 steps could end before the probe had discovered the agent). It is stopped
    # once it is past grf-sim's 2500 steps, which it must repeat byte for byte.
    world = run.world(scenario, "--monitor", "--steps", "100000000")
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(20)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")
    probe = run.start("probe", [run.bin / "tests/system/grf-probe", *run.common, "--timeout-s", "40", "inject",
                                "--id", victim, "--rounds", "3"])
    rc = run.wait_exit(probe, 90)
    print(probe.text())
    check(rc == 0, "the probe saw agent 7 count every injected sample as rejected, by kind")
    status = json.loads(probe.text().strip().splitlines()[-1])
    for k in ("rejected_nan", "rejected_unknown_group", "rejected_oversize", "rejected_duplicate",
              "rejected_unknown_id"):
        check(status[k] >= 3, f"AgentStatus.{k} = {status[k]} >= 3")
    check(world.alive(), "the run goes on after the injection")
    run.wait_for(lambda: max(csv_steps(run.dir / "dist/metrics.csv"), default=0) > 2600, 120,
                 "the run past grf-sim's 2500 steps")
    run.stop_all()
    check(world.p.returncode == EXIT_SIGINT, "grf-world exits 130 on SIGINT")
    check(monitor.p.returncode in (0, EXIT_SIGINT), "grf-monitor exits cleanly")
    for a in agents:
        # 130 on the SIGINT, or 0 if the world's end reached it first.
        check(a.p.returncode in (0, EXIT_SIGINT), f"{a.name} exits cleanly")
    # grf/cmd and grf/swarm are best-effort keep-last 1 (per robot for commands): an injected
    # sample can be superseded in the reader's history (by robot 7's own command or the world's
    # next grf/swarm sample) before it is taken,
    # so not all three rounds need arrive; every one that does must be dropped and counted, each
    # kind at least once (the Sensing samples above are checked round by round by the probe).
    w = world.text()
    m = re.search(r"commands: received \d+, rejected (\d+) \(([^)]*)\)", w)
    check(m and int(m.group(1)) >= 2 and re.search(r"non-finite [1-3]\b", m.group(2))
          and re.search(r"unknown-id [1-3]\b", m.group(2)),
          f"the world dropped and counted the bad commands ({m.group(0) if m else 'no report'})")
    mon = monitor.text()
    m = re.search(r"swarm samples: received \d+, rejected (\d+) \(([^)]*)\)", mon)
    check(m and 1 <= int(m.group(1)) <= 3 and "unknown-group" in m.group(2),
          f"the monitor dropped and counted the bad swarm states ({m.group(0) if m else 'no report'})")
    s = agent_summary(agents[victim].text())
    check(s and int(s["non_finite"]) >= 3 and int(s["oversize"]) >= 3 and int(s["duplicate"]) >= 3,
          f"agent {victim}'s own summary counts them too")
    ours = (run.dir / "dist/trajectory.csv").read_bytes()
    theirs = (sim / "trajectory.csv").read_bytes()
    check(len(ours) > len(theirs) and ours.startswith(theirs),
          "and the run is unchanged: its first 2500 steps byte-identical to grf-sim's trajectory")


def lockstep_faults(run, *extra):
    """The world of fault-2x4 in lock-step (waiting for the monitor), over the default transport
    (star: UDP; a process restarted over shared memory meets the ports its predecessor left)."""
    scenario = run.src / "tests/system/scenarios/fault-2x4.yaml"
    world = run.world(scenario, "--mode", "lockstep", "--monitor", "--set", "run.transport=star", *extra)
    run.common = [*run.common, "--set", "run.transport=star"]
    return scenario, world


def csv_steps(path):
    """The step numbers of a metrics.csv or trajectory.csv (first column), in file order; only
    whole lines (the file may be being written)."""
    try:
        lines = Path(path).read_text().split("\n")[1:-1]
    except OSError:
        return []
    return [int(line.split(",", 1)[0]) for line in lines if line.strip()]


def test_world_killed(run):
    """kill -9 of the world: every agent notices (in real time it also commands zero), waits
    --world-wait-s for a world to come back, then exits 3 saying so; the monitor writes what it
    has and exits 3 too."""
    _, world = lockstep_faults(run, "--steps", "100000")
    monitor = run.monitor("--world-wait-s", "3")
    agents = [run.agent(i, "--world-wait-s", "3") for i in range(8)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")
    run.wait_for(lambda: len(csv_steps(run.dir / "dist/metrics.csv")) > 20, 60, "some steps recorded")
    run.kill9(world)
    t_kill = time.time()
    for a in agents:
        check(run.wait_exit(a, 60) == 3, f"{a.name} exits 3 after the world was killed")
    check(run.wait_exit(monitor, 60) == 3, "grf-monitor exits 3 after the world was killed")
    waited = time.time() - t_kill
    print(f"every process ended {waited:.1f} s after the kill (world lease 2 s + wait 3 s)")
    check(waited < 40, "within the lease and the wait (and a generous margin)")
    for a in agents:
        t = a.text()
        check("is no longer alive and did not end the run" in t and "lock-step, so nothing moves" in t,
              f"{a.name} noticed the lost world (lock-step: no zero command, which could answer a step)")
        check("did not come back within 3 s: giving up" in t, f"{a.name} says why it gives up")
    s = read_summary(run.dir / "dist/summary.json")
    check(s["interrupted"] and s["steps"] > 0, f"the monitor's summary has the {s['steps']} steps it saw, interrupted")


def test_world_killed_realtime(run):
    """kill -9 of a real-time world: every agent commands zero velocity (a robot must not run on
    its last command without a world), waits --world-wait-s, then exits 3 saying so. A probe
    listens to grf/cmd (over udp: agents over star never meet a tool) and sees each robot's last
    command be zero, after moving ones."""
    scenario = run.src / "tests/system/scenarios/realtime-2x4.yaml"
    world = run.world(scenario, "--set", "run.transport=udp", "--steps", "100000")
    run.common = [*run.common, "--set", "run.transport=udp"]
    monitor = run.monitor("--world-wait-s", "3")
    agents = [run.agent(i, "--world-wait-s", "3") for i in range(8)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")
    probe = run.start("probe", [run.bin / "tests/system/grf-probe", *run.common, "--timeout-s", "60", "commands"])
    def moving():
        return {c["robot_id"] for c in probe_commands(probe) if c["vx"] != 0.0 or c["vy"] != 0.0}
    run.wait_for(lambda: len(moving()) == 8, 60, "the probe seeing every robot commanded to move")
    run.kill9(world)
    for a in agents:
        check(run.wait_exit(a, 60) == 3, f"{a.name} exits 3 after the world was killed")
    check(run.wait_exit(monitor, 60) == 3, "grf-monitor exits 3 after the world was killed")
    time.sleep(0.5)
    probe.p.send_signal(signal.SIGINT)
    check(run.wait_exit(probe, 30) == EXIT_SIGINT, "the probe ends on SIGINT (exit 130)")
    last = {}
    for c in probe_commands(probe):
        last[c["robot_id"]] = c
    for i in range(8):
        check(i in last and last[i]["vx"] == 0.0 and last[i]["vy"] == 0.0,
              f"robot {i}'s last command is zero ({last.get(i)})")
    for a in agents:
        t = a.text()
        check("is no longer alive and did not end the run" in t and "commanding zero velocity" in t,
              f"{a.name} noticed the lost world and commanded zero")
        check("did not come back within 3 s: giving up" in t, f"{a.name} says why it gives up")


def probe_commands(probe):
    """The VelocityCommand JSON lines grf-probe commands printed so far (whole lines only)."""
    out = []
    for line in probe.text().split("\n")[:-1]:
        if line.startswith("{"):
            out.append(json.loads(line))
    return out


def test_monitor_restart(run):
    """kill -9 of the monitor: the lock-step run goes on without it; a new monitor joins, records
    from the step it joins at (summary: recorded.first_step) and the world waits for it again.
    What both monitors recorded is grf-sim's run, byte for byte."""
    scenario, world = lockstep_faults(run, "--steps", "100000")
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(8)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")
    run.wait_for(lambda: len(csv_steps(run.dir / "dist/metrics.csv")) > 20, 60, "some steps recorded")
    run.kill9(monitor)
    run.wait_for(lambda: "no metrics from the monitor within" in world.text(), 30, "the world going on without it")
    second = run.monitor(out="dist2", name="monitor2")
    run.wait_for(lambda: "recording from step" in second.text(), 60, "the new monitor joining")
    run.wait_for(lambda: "the monitor answers again" in world.text(), 60, "the world waiting for it again")
    time.sleep(1.0)
    run.stop_all()
    check(world.p.returncode == EXIT_SIGINT and second.p.returncode == EXIT_SIGINT,
          "world and new monitor exit 130 on SIGINT")
    s = read_summary(run.dir / "dist2/summary.json")
    first = s["recorded"]["first_step"]
    old_steps = csv_steps(run.dir / "dist/trajectory.csv")
    new_steps = csv_steps(run.dir / "dist2/trajectory.csv")
    check(first > old_steps[-1], f"the new monitor recorded from step {first}, after the old one's last ({old_steps[-1]})")
    check(new_steps[0] == first, "its trajectory starts there")
    sim = run.sim(scenario, "--steps", str(new_steps[-1]))
    sim_lines = (sim / "trajectory.csv").read_text().splitlines()[1:]
    for d in ("dist", "dist2"):
        text = (run.dir / d / "trajectory.csv").read_text()
        lines = text.splitlines()[1:]
        # A monitor killed mid-write may leave a partial line (no newline yet) and a partial step;
        # the line first: 7 whole lines and a cut one look like a whole step of 8 (failed once).
        if not text.endswith("\n"):
            lines = lines[:-1]
        lines = lines[:len(lines) - len(lines) % 8]
        start = sim_lines.index(lines[0])
        check(sim_lines[start:start + len(lines)] == lines, f"{d}: {len(lines) // 8} steps byte-identical to grf-sim's")


def test_world_restart(run):
    """kill -9 of the world and a new one with the same run id and --checkpoint: it resumes the
    run at its checkpoint; agents and the monitor carry on; the run is grf-sim's, byte for byte."""
    ckpt = run.dir / "world.checkpoint"
    # Steps enough that the run is still going when its checkpoint passes step 100 (the kill
    # comes then), whatever the core's speed: 3000, 30 times that.
    args = ["--steps", "3000", "--run-id", "restart-test", "--checkpoint", ckpt]
    scenario, world = lockstep_faults(run, *args)
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(8)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")

    def checkpoint_step():
        try:
            return int(re.search(r"^step (\d+)$", ckpt.read_text(), re.M).group(1))
        except (OSError, AttributeError):
            return -1
    run.wait_for(lambda: checkpoint_step() >= 100, 60, "the checkpoint past step 100")
    run.kill9(world)
    world2 = run.start("world2", [run.bin / "world/grf-world", scenario, *run.common, "--wait-agents-s", "60",
                                  "--mode", "lockstep", "--monitor", *args])
    check(run.wait_exit(world2, 180) == 0, "the restarted world finishes the run, exit 0")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents:
        check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    m = re.search(r"resuming run restart-test at step (\d+)", world2.text())
    check(m and int(m.group(1)) >= 100, f"the new world resumed at step {m.group(1) if m else '?'}")
    check(all("resuming" in a.text() for a in agents), "every agent followed the restarted world")
    sim = run.sim(scenario, "--steps", "3000")
    same = (run.dir / "dist/trajectory.csv").read_bytes() == (sim / "trajectory.csv").read_bytes()
    check(same, "the monitor's trajectory.csv is byte-identical to grf-sim's")


def test_world_restart_pso(run):
    """The same with pso-orca, whose agents gossip through the world, and a crash between the
    checkpoint of step 40 and that step's sensing (--crash-after-checkpoint: no agent has
    answered it, so each needs its neighbours' messages of step 39 from the new world): the
    restarted world relays them from its checkpoint, and the run is grf-sim's, byte for byte."""
    ckpt = run.dir / "world.checkpoint"
    args = ["--steps", "3000", "--run-id", "restart-pso", "--checkpoint", ckpt]
    scenario = run.src / "tests/launch/pso-3x3.yaml"
    # Five robots a group and a shorter range than the file's: kin counts differ from robot to
    # robot, so a message (n) missing for one step changes the run.
    size = ["--set", "groups.size=5", "--set", "model.sensing_range=0.8"]
    lockstep = ["--mode", "lockstep", "--monitor", "--set", "run.transport=star", *size]
    world = run.world(scenario, *lockstep, *args, "--crash-after-checkpoint", "40")
    run.common = [*run.common, "--set", "run.transport=star"]
    monitor = run.monitor()
    agents = [run.agent(i) for i in range(15)]
    check(run.wait_exit(world, 120) == 9, "the world dies after the checkpoint of step 40 (exit 9)")
    text = ckpt.read_text()
    check(re.search(r"^step 40$", text, re.M) is not None, "the checkpoint is of step 40")
    check(re.search(r"^\d+ \d+ \S+ \S+ \S+ \S+ 10 ", text, re.M) is not None,
          "the checkpoint holds the agents' messages (1 + 3 x 3 groups = 10 doubles)")
    world2 = run.start("world2", [run.bin / "world/grf-world", scenario, *run.common, "--wait-agents-s", "60",
                                  *lockstep, *args])
    check(run.wait_exit(world2, 180) == 0, "the restarted world finishes the run, exit 0")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents:
        check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    check("resuming run restart-pso at step 40" in world2.text(), "the new world resumed at step 40")
    sim = run.sim(scenario, "--steps", "3000", *size)
    same = (run.dir / "dist/trajectory.csv").read_bytes() == (sim / "trajectory.csv").read_bytes()
    check(same, "the monitor's trajectory.csv is byte-identical to grf-sim's")


def test_duplicate_agent(run):
    """A second agent started with an id already running is reported by the world (two writers
    alternating on one robot's commands), and the run goes on until it is stopped."""
    scenario = run.src / "tests/system/scenarios/parity-20.yaml"
    # More steps than any machine runs in the test's time (lock-step runs at 1500 steps/s here):
    # the run must still be going when the second agent is found, however fast the core is.
    extra = ["--steps", "100000000"]
    world = run.world(scenario, *extra)
    agents = [run.agent(i) for i in range(20)]
    run.wait_for(lambda: "present after" in world.text(), 60, "every agent present")
    dup = run.agent(3, tag="dup")
    run.wait_for(lambda: "commanded by two agents" in world.text(), 60, "the world reports robot 3's two agents")
    check("robot 3 is commanded by two agents" in world.text(), "the report names robot 3")
    check(world.alive(), "the run goes on")
    dup.p.send_signal(signal.SIGINT)
    run.wait_exit(dup, 30)
    check(world.alive(), "the run goes on after the second agent left")
    run.stop_all()
    check(world.p.returncode == EXIT_SIGINT, "grf-world exits 130 on SIGINT")
    check("1 robot(s) were commanded by two agents at once" in world.text(), "the world's summary counts it")
    for a in agents:
        # 130 on the SIGINT, or 0 if the world's end reached it first.
        check(a.p.returncode in (0, EXIT_SIGINT), f"{a.name} exits cleanly")


def world_report(path):
    return json.loads(Path(path).read_text())


def emulated_rows(path):
    """{id: [(t, x, y, heading), ...]} from grf-robot-emu --trajectory"""
    out = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            out.setdefault(int(row["id"]), []).append(
                (float(row["t_s"]), float(row["point_x"]), float(row["point_y"]), float(row["heading"])))
    return out


def test_bridge(run, source="sensing"):
    """Emulated e-pucks through the bridge: the agents drive real-looking robots over ROS 2 topics."""
    scenario = run.src / "deploy/scenarios/epuck-bridge-2x3.yaml"
    # 150 ticks (15 s): this seed segregates by tick 20 (16 in every run here).
    run.common = [*run.common, "--set", f"run.source={source}", "--set", "steps=150"]
    robots = run.robots(scenario, "--trajectory", run.dir / "robots.csv")
    world = run.world(scenario, "--report", run.dir / "world.json")
    monitor = run.monitor("--scenario", scenario)
    agents = [run.agent(i, "--scenario", scenario) for i in range(6)]
    check(run.wait_exit(world, 120) == 0, "grf-world --mode bridge exits 0")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents:
        check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    robots.p.send_signal(signal.SIGINT)
    check(run.wait_exit(robots, 15) == EXIT_SIGINT, "grf-robot-emu stops on SIGINT (130)")
    r = world_report(run.dir / "world.json")
    b = r["bridge"]
    print(json.dumps(b, indent=1))
    check(r["steps"] == 150, "150 ticks")
    check(150 * 6 <= b["commands_sent"] <= 2 * 150 * 6 + 12,
          "a Twist to every robot every tick, and one per command as it comes")
    check(b["poses_accepted"] > 150 * 6, "poses at the mocap rate (more than one per tick)")
    check(b["poses_rejected"] == 0, "no unusable pose")
    check(b["pose_to_command"]["count"] > 0, "the latency from pose to command was measured")
    lat = b["pose_to_command"]
    print(f"pose to command: mean {1e3 * lat['mean_s']:.1f} ms, p95 {1e3 * lat['p95_s']:.1f} ms")
    em = emulated_rows(run.dir / "robots.csv")
    check(sorted(em) == list(range(6)), "the emulator recorded every robot")
    # How far each robot travelled (not start to end: a robot of a small arena can end the run
    # near where it began; one failed so, 0.019 m from its start).
    moved = [sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(rows, rows[1:])) for rows in em.values()]
    turned = [max(x[3] for x in rows) - min(x[3] for x in rows) for rows in em.values()]
    check(all(m > 0.1 for m in moved), f"every robot moved ({min(moved):.2f} m at least)")
    check(all(t > 0.1 for t in turned), "and turned (differential drive)")
    # What the world saw of the robots is what the emulator did (the monitor's trajectory is
    # the controlled points the world built from the poses): its last row matches, within what a
    # robot moves in the tick or so before the world's final zero command reaches it.
    traj = trajectory(run.dir / "dist/trajectory.csv")
    last = traj[max(traj)]
    for i, rows in em.items():
        _, x, y, _, _ = last[i]
        check(abs(x - rows[-1][1]) < 0.03 and abs(y - rows[-1][2]) < 0.03,
              f"robot {i}: the world's last pose is the emulator's ({x:.3f}, {y:.3f})")
    s = read_summary(run.dir / "dist/summary.json")
    print(f"first step at groups: {s['first_step_at_groups']}, final clusters {s['final']['clusters']}")
    rows = metrics_rows(run.dir / "dist/metrics.csv")
    check(int(rows[0]["clusters"]) > 2, f"the swarm starts mixed ({rows[0]['clusters']} clusters)")
    check(s["first_step_at_groups"] is not None, "the emulated swarm segregated through the bridge")
    check(int(rows[-1]["clusters"]) == 2, "and is still segregated at the end")


def test_bridge_peer(run):
    """The same through the bridge in peer mode: agents take their own pose from grf/pose (built
    from the robots' poses) and their neighbours from each other's grf/state."""
    test_bridge(run, source="peer")


def test_bridge_epuck_5x6(run):
    """The acceptance run: 30 emulated e-pucks (5 groups x 6, differential drive) segregate
    through the bridge in real time (1500 ticks at 10 Hz: 2.5 minutes)."""
    scenario = run.src / "deploy/scenarios/epuck-bridge-5x6.yaml"
    robots = run.robots(scenario)
    world = run.world(scenario, "--report", run.dir / "world.json")
    monitor = run.monitor("--scenario", scenario)
    agents = [run.agent(i, "--scenario", scenario) for i in range(30)]
    check(run.wait_exit(world, 400) == 0, "grf-world --mode bridge exits 0")
    check(run.wait_exit(monitor, 30) == 0, "grf-monitor exits 0")
    for a in agents:
        check(run.wait_exit(a, 30) == 0, f"{a.name} exits 0")
    robots.p.send_signal(signal.SIGINT)
    run.wait_exit(robots, 15)
    b = world_report(run.dir / "world.json")["bridge"]
    print(json.dumps(b, indent=1))
    s = read_summary(run.dir / "dist/summary.json")
    rows = metrics_rows(run.dir / "dist/metrics.csv")
    print(f"clusters at the start {rows[0]['clusters']}, first at 5 at step {s['first_step_at_groups']}, "
          f"at the end {rows[-1]['clusters']}")
    check(int(rows[0]["clusters"]) > 5, "the swarm starts mixed")
    check(s["first_step_at_groups"] is not None, "30 emulated e-pucks reach 5 clusters through the bridge")
    check(int(rows[-1]["clusters"]) == 5, "and are segregated at the end")


def test_bridge_safety(run):
    """Each safety stop of the bridge, on real processes: a hung agent, a robot whose poses stop,
    robots outside the arena and robots too close, each stopped and counted."""
    scenario = run.src / "deploy/scenarios/epuck-bridge-2x3.yaml"
    # The emulated robots start in a larger arena than the world's: some begin outside it.
    wide = ["--set", "arena.half_width=0.9", "--set", "init.spread=0.95"]
    robots = run.robots(scenario, *wide, "--ids", "0-4", "--trajectory", run.dir / "robots.csv")
    robot5 = run.robots(scenario, *wide, "--ids", "5", name="robot5")
    world = run.world(scenario, "--report", run.dir / "world.json", "--set", "robots.stop_distance=0.25",
                      "--set", "steps=100000", wait_agents_s=3)
    # Robot 4 never has an agent: the world starts without it after 3 s.
    agents = {i: run.agent(i, "--scenario", scenario) for i in (0, 1, 2, 3, 5)}
    run.wait_for(lambda: "present after" in world.text() or "starting after" in world.text(), 60, "the run to start")
    run.wait_for(lambda: "robot 4 stopped: silent agent" in world.text(), 30, "robot 4 (no agent) stopped")
    # A hung agent: its commands stop, the robot is stopped within the command deadline, and
    # moves again when the agent answers again.
    agents[3].p.send_signal(signal.SIGSTOP)
    run.wait_for(lambda: "robot 3 stopped: silent agent" in world.text(), 30, "robot 3 (hung agent) stopped")
    agents[3].p.send_signal(signal.SIGCONT)
    run.wait_for(lambda: "robot 3 no longer stopped for silent agent" in world.text(), 30, "robot 3 moving again")
    # Robot 5's motion capture dies: its pose goes stale and it is stopped.
    run.kill9(robot5)
    killed_at = time.time()
    run.wait_for(lambda: "robot 5 stopped: stale pose" in world.text(), 30, "robot 5 (no more poses) stopped")
    line = next(l for l in world.text().splitlines() if "robot 5 stopped: stale pose" in l)
    print(f"robot 5 stopped {log_time(line) - seconds_since_midnight(killed_at):.2f} s after its poses stopped "
          "(pose timeout 0.3 s, ticks of 0.1 s)")
    run.wait_for(lambda: "stopped: outside the arena" in world.text(), 60, "a robot outside the arena stopped")
    run.wait_for(lambda: "stopped: too close to another robot" in world.text(), 60, "robots too close stopped")
    world.p.send_signal(signal.SIGINT)
    check(run.wait_exit(world, 30) == EXIT_SIGINT, "grf-world stops on SIGINT (130)")
    b = world_report(run.dir / "world.json")["bridge"]
    print(json.dumps(b, indent=1))
    check(b["silent_agent_stops"] >= 2, "silent agents counted (robots 3 and 4)")
    check(b["stale_pose_stops"] >= 1, "the stale pose counted")
    check(b["arena_stops"] >= 1, "leaving the arena counted")
    check(b["proximity_stops"] >= 1, "robots too close counted")
    # Robot 4 was only ever sent zero: it never moved.
    robots.p.send_signal(signal.SIGINT)
    run.wait_exit(robots, 15)
    rows = emulated_rows(run.dir / "robots.csv")[4]
    check(max(abs(r[1] - rows[0][1]) + abs(r[2] - rows[0][2]) for r in rows) == 0.0,
          "robot 4 (no agent) never moved")


TESTS = {name[5:]: f for name, f in globals().items() if name.startswith("test_")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("test", choices=sorted(TESTS))
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--work-dir", required=True)
    args = ap.parse_args()
    os.environ.setdefault("GRF_FASTDDS_PROFILES", str(Path(args.source_dir) / "deploy/fastdds"))

    run = Run(args, args.test)
    failed = None

    def on_signal(sig, _frame):
        raise KeyboardInterrupt(f"signal {sig}")

    signal.signal(signal.SIGTERM, on_signal)
    t0 = time.time()
    try:
        TESTS[args.test](run)
    except TestFailure as e:
        failed = str(e)
    except KeyboardInterrupt as e:
        failed = f"interrupted ({e})"
    finally:
        run.stop_all()
        left = run.cleanup_shm()
    if left and not run.sigkilled and failed is None:
        failed = f"shared-memory files left after a clean exit: {sorted(left)[:10]}"
    elif left:
        print(f"removed {len(left)} shared-memory files of killed processes", flush=True)
    if failed is None:
        print(f"PASS {args.test} ({time.time() - t0:.1f} s)")
        return 0
    print(f"FAIL {args.test}: {failed}")
    for p in run.procs:
        print(f"---- {p.name} (exit {p.p.returncode}) {p.log_path}")
        print(p.text()[-3000:] if p.log_path.exists() else "")
    return 1


if __name__ == "__main__":
    sys.exit(main())
