#!/usr/bin/env python3
"""Onboard agents with emulated robots, no world and no monitor (tests/onboard/CMakeLists.txt).

    onboard_test.py TEST --domain D --bin-dir BUILD --source-dir SRC --work-dir DIR

TEST diff_drive or holonomic (robots.drive): four `grf-agent --onboard` processes, one per
robot of tests/onboard/onboard-2x2.yaml, `grf-robot-emu` for their robots and `grf-twist-probe`
listening to the Twists the agents send, over UDP on loopback:
  1. the robots move: every agent takes its robot's pose and sends it non-zero Twists, and every
     robot's true position (the emulator's trajectory) leaves where it started; malformed poses
     (the probe's, on robot 0's topic) are dropped and counted;
  2. the poses stop (the emulator frozen with SIGSTOP): every agent says its pose is stale and
     from then on sends its robot zero Twists only;
  3. the poses come back (SIGCONT): every agent says so and commands its robot again;
  4. SIGINT: every agent exits 130, and the last Twist its robot got is zero.
TEST monitor: the same swarm (diff drive) watched by `grf-monitor --onboard` from "a laptop" (the
robots' own grf/state, no world): it records frames (metrics.csv, trajectory.csv with every robot at
every step, moving), and on SIGINT writes summary.json (interrupted: such a swarm has no end).
Every wait is for an event (a log line, a Twist, a trajectory row), with a generous limit; the
figures printed (CPU and memory of each agent) are not checked.
"""

import argparse
import contextlib
import csv
import ctypes
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

PR_SET_PDEATHSIG = 1
_libc = ctypes.CDLL("libc.so.6", use_errno=True)
ROBOTS = 4
TICK_HZ = 10.0
CLK_TCK = os.sysconf("SC_CLK_TCK")


def _die_with_parent():
    _libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


class TestFailure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise TestFailure(what)
    print(f"ok: {what}", flush=True)


class Proc:
    def __init__(self, name, argv, log_path, stdout_path=None):
        self.name = name
        self.log_path = log_path
        self.log = open(log_path, "w")
        self.out = open(stdout_path, "w") if stdout_path else None
        self.p = subprocess.Popen([str(a) for a in argv], stdout=self.out or self.log, stderr=self.log,
                                  stdin=subprocess.DEVNULL, preexec_fn=_die_with_parent)

    def alive(self):
        return self.p.poll() is None

    def text(self):
        self.log.flush()
        return Path(self.log_path).read_text(errors="replace")

    def cpu_s(self):
        """User + system CPU seconds so far (from /proc)."""
        fields = Path(f"/proc/{self.p.pid}/stat").read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / CLK_TCK

    def rss_mb(self):
        m = re.search(r"^VmRSS:\s+(\d+) kB", Path(f"/proc/{self.p.pid}/status").read_text(), re.M)
        return int(m.group(1)) / 1024.0 if m else 0.0

    def close(self):
        for f in (self.log, self.out):
            if f:
                f.close()


class Test:
    def __init__(self, args):
        self.args = args
        self.bin = Path(args.bin_dir)
        self.dir = Path(args.work_dir) / args.test
        shutil.rmtree(self.dir, ignore_errors=True)
        self.dir.mkdir(parents=True)
        self.scenario = Path(args.source_dir) / "tests/onboard/onboard-2x2.yaml"
        drive = "diff_drive" if args.test == "monitor" else args.test
        self.sets = ["--set", f"run.domain={args.domain}", "--set", f"robots.drive={drive}"]
        self.procs = []

    def start(self, name, argv, stdout_path=None):
        p = Proc(name, argv, self.dir / f"{name}.log", stdout_path)
        self.procs.append(p)
        return p

    def stop_all(self):
        for p in self.procs:
            if p.alive():
                with contextlib.suppress(ProcessLookupError):
                    p.p.send_signal(signal.SIGCONT)
                    p.p.send_signal(signal.SIGINT)
        for p in self.procs:
            try:
                p.p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                print(f"{p.name} ignored SIGINT for 10 s: SIGKILL", flush=True)
                p.p.kill()
                p.p.wait()
            p.close()

    def wait_for(self, pred, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if pred():
                return
            for p in self.procs:
                if not p.alive():
                    raise TestFailure(f"{p.name} exited with {p.p.returncode} while waiting for {what}:\n"
                                      + p.text()[-3000:])
            time.sleep(0.1)
        raise TestFailure(f"timeout ({timeout} s) waiting for {what}")

    # ---- what the processes said ------------------------------------------------------------------
    def twists(self):
        """[(t, id, vx, vy, wz)] as the probe received them, in order."""
        out = []
        path = self.dir / "twists.jsonl"
        for line in path.read_text().splitlines() if path.exists() else []:
            with contextlib.suppress(ValueError):
                j = json.loads(line)
                out.append((j["t"], j["id"], j["vx"], j["vy"], j["wz"]))
        return out

    def trajectory(self):
        """{id: [(t, point_x, point_y)]} of the emulator's true poses."""
        out = {}
        path = self.dir / "robots.csv"
        if not path.exists():
            return out
        with open(path) as f:
            for row in csv.DictReader(f):
                with contextlib.suppress(ValueError, TypeError, KeyError):
                    out.setdefault(int(row["id"]), []).append(
                        (float(row["t_s"]), float(row["point_x"]), float(row["point_y"])))
        return out

    def count(self, agent, text):
        return agent.text().count(text)


def moving(t):
    return abs(t[2]) + abs(t[3]) + abs(t[4]) > 0.0


def summary(text):
    m = re.findall(r"summary: (id .*)", text)
    if not m:
        return None
    f = m[-1].split()
    return {f[i]: f[i + 1] for i in range(0, len(f) - 1, 2)}


def run(t):
    probe = t.start("probe", [t.bin / "tests/onboard/grf-twist-probe", t.scenario, *t.sets, "--bad-poses", 0],
                    stdout_path=t.dir / "twists.jsonl")
    agents = [t.start(f"agent{i}", [t.bin / "agent/grf-agent", "--id", i, "--onboard", "--scenario", t.scenario,
                                    *t.sets]) for i in range(ROBOTS)]
    emu = t.start("robots", [t.bin / "emulator/grf-robot-emu", t.scenario, *t.sets, "--trajectory",
                             t.dir / "robots.csv", "--trajectory-period-s", "0.2"])

    # 1. The robots move, commanded by their agents (nothing else sends them anything).
    t.wait_for(lambda: all("first pose of robot" in a.text() for a in agents), 60, "every agent's first pose")
    t.wait_for(lambda: {x[1] for x in t.twists() if moving(x)} == set(range(ROBOTS)), 60,
               "a non-zero Twist to every robot")

    def moved(min_m):
        traj = t.trajectory()
        return len(traj) == ROBOTS and all(
            ((r[-1][1] - r[0][1]) ** 2 + (r[-1][2] - r[0][2]) ** 2) ** 0.5 > min_m for r in traj.values())

    t.wait_for(lambda: moved(0.02), 60, "every robot to move 2 cm from its start")
    t.wait_for(lambda: "malformed poses sent" in probe.text(), 60, "the probe's malformed poses")
    check(True, "every agent commands its robot and every robot moved more than 2 cm, with no world and no monitor")
    cpu0 = [a.cpu_s() for a in agents]
    wall0 = time.time()
    time.sleep(5.0)  # a window for the CPU figures only; nothing below depends on it
    cpu = [(a.cpu_s() - c0) / (time.time() - wall0) * 100.0 for a, c0 in zip(agents, cpu0)]
    rss = [a.rss_mb() for a in agents]
    print(f"per onboard agent at {TICK_HZ:.0f} Hz: CPU {min(cpu):.2f}-{max(cpu):.2f} % of a core "
          f"(mean {sum(cpu) / len(cpu):.2f} %), RSS {min(rss):.1f}-{max(rss):.1f} MB", flush=True)

    # 2. The poses stop: zero Twists only, from every agent.
    stale_before = [t.count(a, "zero Twist until a fresh one comes") for a in agents]
    fresh_before = [t.count(a, "fresh again: commanding") for a in agents]
    emu.p.send_signal(signal.SIGSTOP)
    t_stop = time.time()
    t.wait_for(lambda: all(t.count(a, "zero Twist until a fresh one comes") > n for a, n in zip(agents, stale_before)),
               30, "every agent to say its pose is stale")

    def stopped(rid, since, zeros=5):
        """At least `zeros` Twists to robot rid since `since`, the last non-zero one followed by only zeros."""
        after = [x for x in t.twists() if x[1] == rid and x[0] >= since]
        last_moving = max((k for k, x in enumerate(after) if moving(x)), default=-1)
        return len(after) - 1 - last_moving >= zeros

    t.wait_for(lambda: all(stopped(i, t_stop) for i in range(ROBOTS)), 30,
               "5 zero Twists in a row to every robot after its poses stopped")
    # Read again: the Twists that came meanwhile must be zeros too.
    after_stop = [x for x in t.twists() if x[0] >= t_stop]
    check(all(stopped(i, t_stop) for i in range(ROBOTS)),
          f"poses stopped: every robot is sent zero Twists only ({len(after_stop)} Twists since the stop, "
          f"{sum(1 for x in after_stop if not moving(x))} zero)")

    # 3. The poses come back: commanding again.
    emu.p.send_signal(signal.SIGCONT)
    t_cont = time.time()
    t.wait_for(lambda: all(t.count(a, "fresh again: commanding") > n for a, n in zip(agents, fresh_before)), 30,
               "every agent to take fresh poses again")
    t.wait_for(lambda: {x[1] for x in t.twists() if x[0] >= t_cont and moving(x)} == set(range(ROBOTS)), 30,
               "a non-zero Twist to every robot after its poses came back")
    check(True, "poses back: every agent commands its robot again")

    # 4. The agents leave: each robot's last Twist is zero.
    for a in agents:
        a.p.send_signal(signal.SIGINT)
    for a in agents:
        try:
            rc = a.p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"{a.name} did not exit within 20 s of SIGINT")
        check(rc == 130, f"{a.name} exits 130 after SIGINT")
    last = {}
    for x in t.twists():
        last[x[1]] = x
    check(len(last) == ROBOTS and all(not moving(x) for x in last.values()),
          "the last Twist every robot got is zero (sent as its agent left)")
    sums = [summary(a.text()) for a in agents]
    check(all(s is not None for s in sums), "every agent printed its summary")
    for i, s in enumerate(sums):
        print(f"agent {i}: ticks {s['ticks']} commands {s['commands']} stops {s['stops']} pose_timeouts "
              f"{s['pose_timeouts']} poses {s['poses']} states_published {s['states_published']} peer_received "
              f"{s['peer_received']} peer_in_range {s['peer_in_range']} proximity_stops {s['proximity_stops']} "
              f"arena_stops {s['arena_stops']} sampler_mean_us {s['sampler_mean_us']}", flush=True)
        check(int(s["commands"]) > 0 and int(s["pose_timeouts"]) >= 1 and int(s["stops"]) >= 5,
              f"agent {i} counted its commands, its pose timeout and its zero Twists")
        if i == 0:
            check(int(s["non_finite"]) >= 1 and int(s["invalid"]) >= 1,
                  f"agent 0 dropped and counted the malformed poses (non-finite {s['non_finite']}, invalid "
                  f"{s['invalid']})")
        else:
            check(int(s["rejected"]) == 0, f"agent {i} rejected no sample")
    check(sum(int(s["peer_received"]) for s in sums) > 0, "the agents heard each other's grf/state")


def run_monitor(t):
    agents = [t.start(f"agent{i}", [t.bin / "agent/grf-agent", "--id", i, "--onboard", "--scenario", t.scenario,
                                    *t.sets]) for i in range(ROBOTS)]
    t.start("robots", [t.bin / "emulator/grf-robot-emu", t.scenario, *t.sets])
    out = t.dir / "monitor"
    monitor = t.start("monitor", [t.bin / "monitor/grf-monitor", "--onboard", "--scenario", t.scenario, *t.sets,
                                  "--out", out, "--trajectory", "--quiet"])
    metrics = out / "metrics.csv"

    def rows(n):
        return metrics.exists() and len(metrics.read_text().splitlines()) > n

    t.wait_for(lambda: rows(50), 90, "50 frames in the monitor's metrics.csv")
    monitor.p.send_signal(signal.SIGINT)
    try:
        rc = monitor.p.wait(timeout=20)
    except subprocess.TimeoutExpired:
        raise TestFailure("grf-monitor did not exit within 20 s of SIGINT")
    check(rc == 130, f"grf-monitor --onboard exits 130 after SIGINT (got {rc})")
    s = json.loads((out / "summary.json").read_text())
    check(s["robots"] == ROBOTS and s["groups"] == 2 and s["interrupted"] is True,
          "summary.json: 4 robots in 2 groups, interrupted (onboard agents have no end)")
    steps = [int(r["step"]) for r in csv.DictReader(open(metrics))]
    check(steps[0] == 0 and all(b > a for a, b in zip(steps, steps[1:])) and len(steps) > 50,
          f"metrics.csv: {len(steps)} frames from step 0, in order")
    traj = list(csv.DictReader(open(out / "trajectory.csv")))
    by_step = {}
    for r in traj:
        by_step.setdefault(int(r["step"]), []).append(r)
    check(all(sorted(int(r["id"]) for r in rs) == list(range(ROBOTS)) for rs in by_step.values()),
          "trajectory.csv: every robot at every step")
    fresh = [r for r in traj if r["stale"] == "0"]
    print(f"frames {len(by_step)}, robot-frames from the step's own state {len(fresh)} of {len(traj)}", flush=True)
    check(len(fresh) > 0, "some robot-frames are of the step's own states")
    first, last = by_step[min(by_step)], by_step[max(by_step)]
    moved = [i for i in range(ROBOTS) if abs(float(first[i]["x"]) - float(last[i]["x"])) +
             abs(float(first[i]["y"]) - float(last[i]["y"])) > 1e-3]
    check(len(moved) == ROBOTS, "every robot moved between the first and the last frame")
    check(all(abs(float(r["x"])) < 1.2 and abs(float(r["y"])) < 1.2 for r in traj), "every position in the arena")
    m = re.search(r"onboard: frames (\d+) complete (\d+)", monitor.text())
    check(m is not None and int(m.group(1)) >= len(steps), "the monitor reports its frames")
    print(f"monitor: {m.group(0)}", flush=True)
    for a in agents:
        a.p.send_signal(signal.SIGINT)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("test", choices=["diff_drive", "holonomic", "monitor"])
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--work-dir", required=True)
    t = Test(ap.parse_args())
    ok = False
    try:
        run_monitor(t) if t.args.test == "monitor" else run(t)
        ok = True
    except TestFailure as e:
        print(f"FAIL: {e}", flush=True)
    finally:
        t.stop_all()
    if not ok:
        for p in t.procs:
            print(f"---- {p.name} (last lines of {p.log_path})")
            print("\n".join(p.text().splitlines()[-8:]))
        return 1
    shutil.rmtree(t.dir, ignore_errors=True)
    print("-- ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
