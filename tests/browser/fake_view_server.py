#!/usr/bin/env python3
"""A stand-in for grf-monitor --http (live) and grf-view RUN_DIR (replay), speaking
view/PROTOCOL.md with synthetic data, for developing and testing view/web/view.html without
the C++.

    python3 fake_view_server.py --mode live --port 8765 [--control]
    python3 fake_view_server.py --mode replay --port 8766 [--gaps]

Synthetic swarm: G groups of R robots; each group circles the arena centre while its robots
orbit the group centre on a shrinking radius, so the cluster count decreases over time.
Robot 1 is stale (pose not updated) every 40 steps for 8 steps; in live mode agent 2 is never
heard ("unknown") and agent 1 reports "stale" while its pose is stale.

Besides the protocol, GET /_fake/posts returns the control POSTs received so far (JSON list),
for tests, and every POST is printed to stderr. With --metrics-log FILE the live server writes
"step,clusters" for every step it publishes (what the C++ side would have received on
grf/metrics), for page_check.py --metrics-log.

/favicon.ico is answered with 204 (no body), so a browser asking for it never logs a 404.
"""

import argparse
import json
import math
import os
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, urlparse

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PAGE = os.path.normpath(os.path.join(HERE, "..", "..", "view", "web", "view.html"))


def r4(v):
    return round(v, 4)


class Sim:
    """Deterministic synthetic run: everything is a function of the step."""

    def __init__(self, groups, per_group, steps, dt, half_width):
        self.groups = groups
        self.per_group = per_group
        self.n = groups * per_group
        self.steps = steps
        self.dt = dt
        self.hw = half_width
        self.group_of = [i // per_group for i in range(self.n)]

    def spread(self, step):
        return 0.08 + 0.3 * math.exp(-step / 600.0)

    def pose(self, i, step):
        t = step * self.dt
        g, k = divmod(i, self.per_group)
        ang_g = 2 * math.pi * g / self.groups + 0.15 * t
        cx, cy = 0.55 * self.hw * math.cos(ang_g), 0.55 * self.hw * math.sin(ang_g)
        rr = self.spread(step) * self.hw
        ang = 2 * math.pi * k / self.per_group + 0.6 * t * (1 if g % 2 == 0 else -1)
        return cx + rr * math.cos(ang), cy + rr * math.sin(ang)

    def stale(self, i, step):
        return 1 if (i == 1 and step % 40 >= 32) else 0

    def frame(self, step, halted=None):
        xs, ys, vxs, vys, st = [], [], [], [], []
        h = 1e-3 / self.dt
        for i in range(self.n):
            s = step
            if halted and i in halted:
                s = halted[i]
            if self.stale(i, step):       # the last pose it sent
                s = step - (step % 40 - 31)
            x, y = self.pose(i, s)
            x2, y2 = self.pose(i, s + h)
            moving = not (halted and i in halted)
            xs.append(r4(x))
            ys.append(r4(y))
            vxs.append(r4((x2 - x) / (h * self.dt)) if moving else 0.0)
            vys.append(r4((y2 - y) / (h * self.dt)) if moving else 0.0)
            st.append(self.stale(i, step))
        return {"step": step, "x": xs, "y": ys, "vx": vxs, "vy": vys, "stale": st}

    def metrics(self, step):
        e = math.exp(-step / 400.0)
        clusters = self.groups + int(round((self.n - self.groups) * e))
        coh = 0.98 - 0.6 * math.exp(-step / 600.0) + 0.01 * math.sin(step / 17.0)
        verr = 0.3 * math.exp(-step / 500.0) + 0.02 * abs(math.sin(step / 23.0))
        per_g = [1 + int(round((self.per_group - 1) * math.exp(-step / (400.0 + 50 * g)))) for g in range(self.groups)]
        return {
            "step": step, "clusters": clusters, "cohesion": round(coh, 6),
            "velocity_error": round(verr, 6), "collisions": 1 if step % 97 == 0 and step < 1500 else 0,
            "group_clusters": per_g,
            "group_cohesion": [round(coh - 0.01 * g, 6) for g in range(self.groups)],
            "group_velocity_error": [round(verr + 0.005 * g, 6) for g in range(self.groups)],
        }

    def csv_header(self):
        cols = ["step", "clusters", "cohesion", "velocity_error", "collisions"]
        for name in ("clusters_g", "cohesion_g", "velocity_error_g"):
            cols += ["%s%d" % (name, g) for g in range(self.groups)]
        return ",".join(cols) + "\n"

    def csv_row(self, step):
        m = self.metrics(step)
        vals = [m["step"], m["clusters"], m["cohesion"], m["velocity_error"], m["collisions"]]
        vals += m["group_clusters"] + m["group_cohesion"] + m["group_velocity_error"]
        return ",".join(repr(v) for v in vals) + "\n"

    @staticmethod
    def public_metrics(m):
        return {k: m[k] for k in ("step", "clusters", "cohesion", "velocity_error", "collisions")}


class World:
    """Live mode: the run advancing in a thread, plus the operator-control state."""

    def __init__(self, args, sim):
        self.args = args
        self.sim = sim
        self.cond = threading.Condition()
        self.step = -1                  # no frame yet
        self.paused = False
        self.ended = False
        self.halted = {}                # robot -> step it was halted at
        self.control_version = 0
        self.frame_id = 0
        self.viewers = 0
        self.started = time.monotonic()
        self.posts = []
        self.mlog = open(args.metrics_log, "w") if args.metrics_log else None
        if self.mlog:
            self.mlog.write("step,clusters\n")
            self.mlog.flush()

    def run(self):
        period = self.args.tick_ms / 1000.0
        while True:
            time.sleep(period)
            with self.cond:
                if self.ended:
                    return
                if self.paused:
                    continue
                self.step += 1
                if self.mlog:
                    self.mlog.write("%d,%d\n" % (self.step, self.sim.metrics(self.step)["clusters"]))
                    self.mlog.flush()
                if self.step >= self.sim.steps:
                    self.ended = True
                self.cond.notify_all()

    def frame_payload(self):
        if self.step < 0:
            return None, None
        return (self.sim.frame(self.step, self.halted),
                Sim.public_metrics(self.sim.metrics(self.step)))

    def control(self):
        acts = ["pause", "resume", "halt", "release", "end"] if self.args.control else []
        return {"enabled": bool(self.args.control), "paused": self.paused,
                "halted": sorted(self.halted), "actions": acts}

    def agents(self):
        now = time.monotonic() - self.started
        out = []
        for i in range(self.sim.n):
            a = {"id": i, "group": self.sim.group_of[i], "state": "running",
                 "last_step": max(self.step - 1, 0), "sampler_mean_us": round(2.5 + 0.1 * (i % 7), 1),
                 "sampler_max_us": round(8.0 + 0.7 * (i % 5), 1), "rejected": (i * 3) % 4 if i % 5 == 0 else 0,
                 "heard_s": round(0.02 + 0.01 * (i % 9), 2)}
            if now < 2.0 and i % 4 == 3:
                a["state"] = "starting"
            if i == 1 and self.sim.stale(1, max(self.step, 0)):
                a["state"] = "stale"
                a["heard_s"] = 1.7
            if i == 2:
                a.update(state="unknown", last_step=None, sampler_mean_us=None, sampler_max_us=None,
                         rejected=0, heard_s=None)
            if self.ended and i != 2:
                a["state"] = "stopping"
            out.append(a)
        return out

    def state(self):
        frame, metrics = self.frame_payload()
        return {"kind": "live", "scene": scene_json(self.args, self.sim), "frame": frame, "metrics": metrics,
                "agents": self.agents(), "control": self.control(),
                "run": {"ended": self.ended, "recorded": self.step + 1, "viewers": self.viewers,
                        "max_viewers": self.args.max_viewers}}

    def csv(self):
        lo = max(0, self.step - 19999)
        return self.sim.csv_header() + "".join(self.sim.csv_row(s) for s in range(lo, self.step + 1))


def scene_json(args, sim):
    return {"name": args.scene, "run_id": args.scene + "-20261217T074412-4242", "mode": args.run_mode,
            "steps": sim.steps, "dt": sim.dt, "rate_hz": round(1000.0 / args.tick_ms, 3),
            "robots": sim.n, "groups": sim.groups, "group_of": sim.group_of, "half_width": sim.hw,
            "segments": [[-0.25 * sim.hw, -0.1 * sim.hw, 0.25 * sim.hw, -0.1 * sim.hw]],
            "circles": [[0.0, 0.45 * sim.hw, 0.08 * sim.hw]],
            "robot_radius": 0.035 * sim.hw, "sensing_range": 0.5}


class Replay:
    def __init__(self, args, sim):
        self.args = args
        self.sim = sim
        self.first = args.first_step
        self.last = sim.steps
        self.stride = args.traj_stride

    def has(self, step):
        if step < self.first or step > self.last or (step - self.first) % self.stride:
            return False
        return not (self.args.gaps and step % 113 == 57)

    def state(self):
        return {"kind": "replay", "scene": scene_json(self.args, self.sim),
                "frame": self.sim.frame(self.first), "metrics": Sim.public_metrics(self.sim.metrics(self.first)),
                "agents": [], "control": {"enabled": False, "paused": False, "halted": [], "actions": []},
                "run": {"ended": True, "recorded": (self.last - self.first) // self.stride + 1, "viewers": 0,
                        "max_viewers": self.args.max_viewers},
                "replay": {"first_step": self.first, "last_step": self.last, "stride": self.stride}}

    def frames(self, frm, count, stride):
        return [self.sim.frame(s) for s in (frm + k * stride for k in range(count)) if self.has(s)]

    def csv(self):
        return self.sim.csv_header() + "".join(self.sim.csv_row(s) for s in range(0, self.last + 1))


class Handler(BaseHTTPRequestHandler):
    server_version = "fake-grf-view/1"

    def log_message(self, fmt, *a):
        if self.server.args.verbose:
            sys.stderr.write("fake_view_server: " + (fmt % a) + "\n")

    def reply(self, code, body, ctype="text/plain; charset=utf-8"):
        if isinstance(body, str):
            body = body.encode()
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def json(self, obj, code=200):
        self.reply(code, json.dumps(obj, separators=(",", ":")), "application/json")

    def do_GET(self):
        srv = self.server
        u = urlparse(self.path)
        q = parse_qs(u.query)
        p = u.path
        if p in ("/", "/index.html", "/view.html"):
            with open(srv.args.page, "rb") as f:
                return self.reply(200, f.read(), "text/html; charset=utf-8")
        if p == "/favicon.ico":
            self.send_response(204)
            self.send_header("Content-Length", "0")
            self.end_headers()
            return
        if p == "/state.json":
            with srv.lock():
                return self.json(srv.model.state())
        if p == "/metrics.csv":
            with srv.lock():
                return self.reply(200, srv.model.csv(), "text/csv; charset=utf-8")
        if p == "/_fake/posts":
            return self.json(srv.posts)
        if p == "/events" and srv.args.mode == "live":
            return self.events()
        if p == "/replay/frames" and srv.args.mode == "replay":
            try:
                frm = int(q["from"][0])
                count = int(q.get("count", ["100"])[0])
                stride = int(q.get("stride", ["1"])[0])
            except (KeyError, ValueError):
                return self.reply(400, "replay/frames needs integer from, count, stride\n")
            if count < 1 or count > 1000 or stride < 1:
                return self.reply(400, "count must be 1..1000 and stride >= 1\n")
            return self.json({"frames": srv.model.frames(frm, count, stride)})
        return self.reply(404, "not found: %s\n" % p)

    def do_POST(self):
        srv = self.server
        u = urlparse(self.path)
        q = parse_qs(u.query)
        p = u.path
        n = int(self.headers.get("Content-Length") or 0)
        if n:
            self.rfile.read(n)
        if not p.startswith("/control/"):
            return self.reply(404, "not found: %s\n" % p)
        action = p[len("/control/"):]
        srv.posts.append({"path": self.path, "action": action, "t": time.time()})
        sys.stderr.write("fake_view_server: POST %s\n" % self.path)
        if srv.args.mode != "live" or not srv.args.control:
            return self.reply(403, "the monitor was started without --http-control\n")
        w = srv.model
        with w.cond:
            if action not in w.control()["actions"]:
                return self.reply(400, "unknown or disallowed action '%s'\n" % action)
            if action in (srv.args.refuse or []):
                return self.reply(400, "action '%s' is not allowed in this run's mode\n" % action)
            robot = None
            if action in ("halt", "release"):
                try:
                    robot = int(q["robot"][0])
                except (KeyError, ValueError):
                    return self.reply(400, "%s needs ?robot=N\n" % action)
                if not 0 <= robot < w.sim.n:
                    return self.reply(400, "bad robot id %d (robots 0..%d)\n" % (robot, w.sim.n - 1))
            if action == "pause":
                w.paused = True
            elif action == "resume":
                w.paused = False
            elif action == "halt":
                w.halted.setdefault(robot, max(w.step, 0))
            elif action == "release":
                w.halted.pop(robot, None)
            elif action == "end":
                w.ended = True
            w.control_version += 1
            w.cond.notify_all()
        sent = action if robot is None else "%s %d" % (action, robot)
        return self.json({"ok": True, "sent": sent})

    def events(self):
        srv = self.server
        w = srv.model
        with w.cond:
            if w.viewers >= srv.args.max_viewers:
                return self.reply(503, "too many viewers (max_viewers %d)\n" % srv.args.max_viewers)
            w.viewers += 1
        try:
            self.send_response(200)
            self.send_header("Content-Type", "text/event-stream")
            self.send_header("Cache-Control", "no-store")
            self.send_header("Connection", "close")
            self.end_headers()
            self.close_connection = True
            period = srv.args.period_ms / 1000.0
            sent_step = None
            last_frame_t = 0.0
            last_agents_t = 0.0
            seen_ctl = None
            while True:
                with w.cond:
                    w.cond.wait(timeout=0.05)
                    now = time.monotonic()
                    msgs = []
                    if w.step >= 0 and w.step != sent_step and now - last_frame_t >= period:
                        frame, metrics = w.frame_payload()
                        w.frame_id += 1
                        msgs.append("id: %d\nevent: frame\ndata: %s\n\n" % (
                            w.frame_id, json.dumps({"frame": frame, "metrics": metrics}, separators=(",", ":"))))
                        sent_step = w.step
                        last_frame_t = now
                    if now - last_agents_t >= 0.5 or seen_ctl != w.control_version:
                        msgs.append("event: agents\ndata: %s\n\n" % json.dumps(
                            {"agents": w.agents(), "control": w.control()}, separators=(",", ":")))
                        last_agents_t = now
                        seen_ctl = w.control_version
                    end = w.ended and sent_step == w.step
                    if end:
                        msgs.append("event: end\ndata: %s\n\n" % json.dumps({"step": w.step}))
                if msgs:
                    self.wfile.write("".join(msgs).encode())
                    self.wfile.flush()
                if end:
                    return
        except (BrokenPipeError, ConnectionResetError):
            return
        finally:
            with w.cond:
                w.viewers -= 1


class Server(ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True

    def lock(self):
        return self.model.cond if isinstance(self.model, World) else _NullLock()


class _NullLock:
    def __enter__(self):
        return self

    def __exit__(self, *a):
        return False


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mode", choices=["live", "replay"], default="live")
    ap.add_argument("--port", type=int, default=8765, help="0: any free port (printed)")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--control", action="store_true", help="live: enable the operator actions")
    ap.add_argument("--groups", type=int, default=3)
    ap.add_argument("--per-group", type=int, default=6)
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--dt", type=float, default=0.02)
    ap.add_argument("--half-width", type=float, default=1.0)
    ap.add_argument("--tick-ms", type=float, default=50.0, help="live: one step every TICK ms")
    ap.add_argument("--period-ms", type=float, default=50.0, help="live: at most one frame per PERIOD ms")
    ap.add_argument("--max-viewers", type=int, default=8)
    ap.add_argument("--refuse", action="append", metavar="ACTION",
                    help="live --control: list ACTION but answer it with 400 (to test error display)")
    ap.add_argument("--first-step", type=int, default=0, help="replay: first trajectory step")
    ap.add_argument("--traj-stride", type=int, default=1, help="replay: trajectory stride")
    ap.add_argument("--gaps", action="store_true", help="replay: the trajectory lacks every step = 57 mod 113")
    ap.add_argument("--scene", default="fake-circles")
    ap.add_argument("--run-mode", default="lockstep")
    ap.add_argument("--metrics-log", help="live: write step,clusters of every published step here")
    ap.add_argument("--page", default=DEFAULT_PAGE)
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()

    sim = Sim(args.groups, args.per_group, args.steps, args.dt, args.half_width)
    srv = Server((args.host, args.port), Handler)
    srv.args = args
    srv.posts = []
    if args.mode == "live":
        srv.model = World(args, sim)
        threading.Thread(target=srv.model.run, daemon=True).start()
    else:
        srv.model = Replay(args, sim)
    print("fake_view_server: %s mode on http://%s:%d/" % (args.mode, args.host, srv.server_address[1]), flush=True)
    try:
        srv.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
