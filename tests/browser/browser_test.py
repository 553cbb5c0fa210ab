#!/usr/bin/python3
"""The view in a real browser (ctest view.browser_live, view.browser_replay): Debian's headless
Chromium, through Selenium, on the page of a real run.

    browser_test.py live   --bin-dir BUILD --source-dir SRC --work-dir DIR --domain D --port P
    browser_test.py replay --bin-dir BUILD --source-dir SRC --work-dir DIR --port P

live: grf-launch runs deploy/scenarios/default.yaml (18 robots) in real time with --http and
--http-control, for as long as the check needs; grf-probe records grf/metrics on its own, and
page_check.py checks that the page draws 18 robots, that the step and cluster count it shows
follow grf/metrics, and that the console has no error. The run is then ended with the operator's
End (POST /control/end), and grf-launch must exit 0. A screenshot is saved as DIR/live.png.
replay: grf-view serves the committed tiny run (tests/view/data/tiny-run); page_check.py plays it,
moves the slider and exports the animated SVG (DIR/replay.png, DIR/replay.svg).

Run with Debian's Python (/usr/bin/python3), which has python3-selenium. Exit 0 on success.
"""

import argparse
import ctypes
import json
import os
import signal
import subprocess
import sys
import time
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
PR_SET_PDEATHSIG = 1


def die_with_parent():
    # A killed test leaves no swarm behind: its children get SIGINT when it dies.
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGINT)


def start(cmd, log):
    return subprocess.Popen(cmd, stdout=open(log, "w"), stderr=subprocess.STDOUT, preexec_fn=die_with_parent)


def wait_http(url, proc, what, limit_s=60):
    """Waits until `url` answers 200 (a deadline for a run that never comes up)."""
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise SystemExit("%s exited with %d before serving %s" % (what, proc.returncode, url))
        try:
            with urllib.request.urlopen(url, timeout=2) as r:
                if r.status == 200:
                    return r.read()
        except OSError:
            pass
        time.sleep(0.1)
    raise SystemExit("%s did not serve %s within %d s" % (what, url, limit_s))


def page_check(args):
    cmd = ["/usr/bin/python3", os.path.join(HERE, "page_check.py")] + args
    print("+", " ".join(cmd), flush=True)
    return subprocess.call(cmd)


def stop(proc, sig=signal.SIGINT, limit_s=30):
    if proc.poll() is None:
        proc.send_signal(sig)
    try:
        return proc.wait(limit_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.wait()


def tail(path, n):
    try:
        with open(path, errors="replace") as f:
            return f.readlines()[-n:]
    except OSError as e:
        return ["(cannot read %s: %s)\n" % (path, e)]


def explain_launch(out, launch_log):
    """A failed launch says why on the test's output: its failures, and the end of each failed child's log."""
    print("---- %s (last 40 lines)" % launch_log)
    sys.stdout.writelines(tail(launch_log, 40))
    try:
        with open(os.path.join(out, "launch.json")) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        print("---- no readable launch.json:", e)
        return
    print("---- launch.json failures:", j.get("failures"))
    for c in j.get("children", []):
        if not c.get("clean", True):
            log = os.path.join(out, "logs", c["name"] + ".log")
            print("---- %s: %s, signals sent %s; %s (last 20 lines)" % (c["name"], c.get("exit"), c.get("signals_sent"), log))
            sys.stdout.writelines(tail(log, 20))
    for name in ("summary.json", "world.json"):
        print("---- %s:" % name, "".join(tail(os.path.join(out, name), 60)))


def live(a):
    out = os.path.join(a.work_dir, "live-out")
    launch = start([os.path.join(a.bin_dir, "launcher", "grf-launch"),
                    os.path.join(a.source_dir, "deploy", "scenarios", "default.yaml"), "--out", out,
                    "--mode", "realtime", "--steps", "1000000", "--set", "run.domain=%d" % a.domain,
                    "--http", str(a.port), "--http-control", "--timeout", "300"],
                   os.path.join(a.work_dir, "live-launch.log"))
    probe = None
    try:
        url = "http://127.0.0.1:%d/" % a.port
        metrics_log = os.path.join(a.work_dir, "metrics.csv")
        # grf-probe writes its CSV "step,clusters" to stdout, kept in its own file.
        probe = subprocess.Popen([os.path.join(a.bin_dir, "tests", "system", "grf-probe"), "--set",
                                  "run.domain=%d" % a.domain, "--timeout-s", "300", "metrics"],
                                 stdout=open(metrics_log, "w"), stderr=open(os.path.join(a.work_dir, "probe.log"), "w"),
                                 preexec_fn=die_with_parent)
        wait_http(url + "state.json", launch, "grf-launch")
        # grf-probe hears grf/metrics before the page is looked at (every shown step is then in its log).
        deadline = time.monotonic() + 60
        while sum(1 for _ in open(metrics_log)) < 2:
            if time.monotonic() > deadline or probe.poll() is not None:
                raise SystemExit("grf-probe recorded no grf/metrics (see probe.log)")
            time.sleep(0.1)
        rc = page_check(["--url", url, "--mode", "live", "--expect-robots", "18", "--samples", "6",
                         "--metrics-log", metrics_log, "--screenshot", os.path.join(a.work_dir, "live.png")])
        if rc != 0:
            return rc
        req = urllib.request.Request(url + "control/end", data=b"", method="POST")
        with urllib.request.urlopen(req, timeout=10) as r:
            print("end:", r.read().decode())
        code = launch.wait(60)
        print("grf-launch exited with", code)
        if code != 0:
            explain_launch(out, os.path.join(a.work_dir, "live-launch.log"))
        return 0 if code == 0 else 1
    finally:
        stop(launch)
        if probe:
            stop(probe)


def replay(a):
    view = start([os.path.join(a.bin_dir, "view", "grf-view"),
                  os.path.join(a.source_dir, "tests", "view", "data", "tiny-run"), "--http", str(a.port)],
                 os.path.join(a.work_dir, "grf-view.log"))
    try:
        url = "http://127.0.0.1:%d/" % a.port
        wait_http(url + "state.json", view, "grf-view")
        rc = page_check(["--url", url, "--mode", "replay", "--expect-robots", "6",
                         "--screenshot", os.path.join(a.work_dir, "replay.png"),
                         "--svg-out", os.path.join(a.work_dir, "replay.svg")])
        code = stop(view)
        print("grf-view exited with", code)
        return rc if rc != 0 else (0 if code == 0 else 1)
    finally:
        stop(view)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mode", choices=["live", "replay"])
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--work-dir", required=True)
    ap.add_argument("--domain", type=int, default=109)
    ap.add_argument("--port", type=int, required=True)
    a = ap.parse_args()
    os.makedirs(a.work_dir, exist_ok=True)
    return live(a) if a.mode == "live" else replay(a)


if __name__ == "__main__":
    sys.exit(main())
