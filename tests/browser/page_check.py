#!/usr/bin/python3
"""Checks the swarm view page (view/web/view.html) in headless Chromium.

    /usr/bin/python3 page_check.py --url http://127.0.0.1:PORT/ --mode live|replay --expect-robots N
        [--screenshot FILE] [--metrics-log FILE] [--samples K]

Live: waits for grfView.ready, checks canvas#arena data-robots-drawn == N, samples K times
(0.3 s apart) the shown (#step, #clusters) pair, printing "shown STEP CLUSTERS" lines, checks
the step increases, and with --metrics-log (a CSV "step,clusters" written independently of the
page) checks every sampled pair against it (waiting up to 5 s for the file to reach the step; a step
the file skips, as a best-effort reader may, is passed over, but one pair at least must match).
Replay: also clicks play and checks the step advances, pauses, moves the slider and checks the
shown step follows, and exports the animated SVG (grfExportSvg) and checks it parses and has one
frame group per trajectory step every 50 steps.
Both: no console errors (SEVERE) and no console warnings from the page's own code.
Exit status 0 on success, 1 with a "page_check: FAIL: ..." message otherwise.
"""

import argparse
import json
import os
import sys
import time
import urllib.parse
import urllib.request
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser import browser_log, chromium, console_errors, screenshot, wait_for  # noqa: E402

SVG_NS = "{http://www.w3.org/2000/svg}"
READ_PAIR = ("return [document.getElementById('step').textContent,"
             " document.getElementById('clusters').textContent,"
             " document.getElementById('arena').getAttribute('data-step')];")


class Fail(Exception):
    pass


def check(cond, msg):
    if not cond:
        raise Fail(msg)


def get_json(base, path):
    with urllib.request.urlopen(urllib.parse.urljoin(base, path), timeout=30) as r:
        return json.loads(r.read().decode())


def read_metrics_log(path):
    out = {}
    try:
        with open(path) as f:
            for line in f:
                p = line.strip().split(",")
                if len(p) >= 2 and p[0].lstrip("-").isdigit():
                    out[int(p[0])] = p[1].strip()
    except FileNotFoundError:
        pass
    return out


def as_int(text):
    try:
        return int(text.strip())
    except (ValueError, AttributeError):
        return None


def shown_pair(d, timeout_s=2.0):
    """(step, clusters) as shown, both integers; retries briefly while clusters is unknown."""
    deadline = time.monotonic() + timeout_s
    while True:
        step_t, cl_t, canvas_step = d.execute_script(READ_PAIR)
        step, cl = as_int(step_t), as_int(cl_t)
        if step is not None and cl is not None:
            check(canvas_step == str(step), "#step %r but the canvas drew step %r" % (step_t, canvas_step))
            return step, cl
        if time.monotonic() >= deadline:
            raise Fail("the page shows step %r clusters %r (not numbers)" % (step_t, cl_t))
        time.sleep(0.05)


def check_robots(d, n):
    drawn = d.execute_script("return document.getElementById('arena').getAttribute('data-robots-drawn');")
    check(drawn == str(n), "data-robots-drawn is %r, expected %d" % (drawn, n))
    print("robots drawn %s" % drawn)


def live_checks(d, args):
    samples = []
    for k in range(args.samples):
        if k:
            time.sleep(0.3)
        step, cl = shown_pair(d)
        samples.append((step, cl))
        print("shown %d %d" % (step, cl), flush=True)
    if args.metrics_log:
        # grf/metrics is best-effort (architecture.md): the recorder may not hear a step the page
        # shows. Such a step is passed over once the log has a later one; every step both saw
        # must agree, and at least one must be in both.
        agreed, unheard = 0, []
        for step, cl in samples:
            deadline = time.monotonic() + 5.0
            while True:
                log = read_metrics_log(args.metrics_log)
                if step in log or (log and max(log) > step):
                    break
                if time.monotonic() >= deadline:
                    raise Fail("metrics log %s has no step %d or later after 5 s" % (args.metrics_log, step))
                time.sleep(0.1)
            if step not in log:
                unheard.append(step)
                continue
            check(as_int(log[step]) == cl,
                  "step %d: the page shows clusters %d, the metrics log says %s" % (step, cl, log[step]))
            agreed += 1
        check(agreed > 0, "none of the shown steps %s is in the metrics log" % [s for s, _ in samples])
        print("metrics log agrees on %d samples%s" % (agreed, " (not heard by the recorder: %s)" % unheard if unheard else ""))
    steps = [s for s, _ in samples]
    for a, b in zip(steps, steps[1:]):
        check(b >= a, "the shown step went back from %d to %d" % (a, b))
    if len(steps) > 1:
        check(steps[-1] > steps[0], "the shown step did not increase over %d samples (%d)" % (len(steps), steps[0]))


def shown_step(d):
    return as_int(d.execute_script("return document.getElementById('step').textContent;"))


def move_slider(d, value, tstride):
    d.execute_script("const s = document.getElementById('slider'); s.value = String(arguments[0]);"
                     " s.dispatchEvent(new Event('input', {bubbles: true}));", value)
    try:
        wait_for(d, "+document.getElementById('step').textContent === %d" % value, 10)
    except TimeoutError:
        # The trajectory may lack that step: the page then shows the latest earlier frame.
        time.sleep(0.5)
        s = shown_step(d)
        check(s is not None and 0 <= value - s <= 64 * tstride,
              "slider moved to %d but the page shows step %r" % (value, s))
    s = shown_step(d)
    print("slider %d -> shown %d" % (value, s))


def replay_checks(d, args, base):
    st = get_json(base, "state.json")
    rp = st.get("replay") or {}
    first, last, tstride = rp["first_step"], rp["last_step"], max(1, rp.get("stride", 1))
    s0 = shown_step(d)
    check(s0 is not None, "no step shown")
    d.find_element("id", "play").click()
    try:
        wait_for(d, "+document.getElementById('step').textContent > %d" % s0, 10)
    except TimeoutError:
        raise Fail("clicked play but the step stayed at %d" % s0)
    time.sleep(0.5)
    s1 = shown_step(d)
    print("play: step %d -> %d" % (s0, s1))
    d.find_element("id", "play").click()          # pause
    time.sleep(0.2)
    for frac in (0.6, 0.25):
        v = first + int(round(frac * (last - first) / tstride)) * tstride
        move_slider(d, v, tstride)
    shown_pair(d)                                  # the header shows that step's metrics

    stride, fps, width = 50, 10, 400
    d.set_script_timeout(180)
    t0 = time.monotonic()
    res = d.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        "grfExportSvg({stride: %d, fps: %d, width: %d}).then((s) => done(s), (e) => done('ERROR: ' + e));"
        % (stride, fps, width))
    check(isinstance(res, str) and not res.startswith("ERROR"), "grfExportSvg failed: %r" % (res or "")[:300])
    try:
        root = ET.fromstring(res)
    except ET.ParseError as e:
        raise Fail("the exported SVG does not parse: %s" % e)
    check(root.tag == SVG_NS + "svg", "the export's root is %s, not svg" % root.tag)
    groups = [g for g in root.iter(SVG_NS + "g") if g.get("class") == "frame"]
    # The frames the server has for first, first+50, ... (the trajectory may lack some).
    expected = []
    for frm in range(first, last + 1, 1000 * stride):
        count = min(1000, (last - frm) // stride + 1)
        expected += [f["step"] for f in get_json(base, "replay/frames?from=%d&count=%d&stride=%d"
                                                 % (frm, count, stride))["frames"]]
    got = [int(g.get("data-step")) for g in groups]
    check(got == expected, "the SVG has %d frame groups (steps %s...), expected %d (%s...)"
          % (len(got), got[:5], len(expected), expected[:5]))
    for g in groups:
        n = len(list(g.iter(SVG_NS + "circle")))
        check(n == args.expect_robots, "SVG frame at step %s draws %d robots, expected %d"
              % (g.get("data-step"), n, args.expect_robots))
    if len(groups) > 1:
        check(all(g.find(SVG_NS + "animate") is not None for g in groups), "an SVG frame group lacks <animate>")
    print("svg export: %d frames, %d bytes, %.1f s" % (len(groups), len(res), time.monotonic() - t0))
    if args.svg_out:
        with open(args.svg_out, "w") as f:
            f.write(res)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--url", required=True)
    ap.add_argument("--mode", choices=["live", "replay"], required=True)
    ap.add_argument("--expect-robots", type=int, required=True)
    ap.add_argument("--screenshot")
    ap.add_argument("--metrics-log")
    ap.add_argument("--samples", type=int, default=5)
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds to wait for grfView.ready")
    ap.add_argument("--svg-out", help="replay: also save the exported SVG here")
    args = ap.parse_args()
    base = args.url if args.url.endswith("/") else args.url + "/"

    try:
        with chromium() as d:
            try:
                d.get(args.url)
                try:
                    wait_for(d, "window.grfView && grfView.ready", args.timeout)
                except TimeoutError:
                    errs = d.execute_script("return window.grfView ? grfView.errors : 'no grfView';")
                    raise Fail("grfView.ready not true after %.0f s (page errors: %s)" % (args.timeout, errs))
                kind = d.execute_script("return grfView.kind;")
                check(kind == args.mode, "the page is in %r mode, expected %r" % (kind, args.mode))
                check_robots(d, args.expect_robots)
                if args.mode == "live":
                    live_checks(d, args)
                else:
                    replay_checks(d, args, base)
                page_errors = d.execute_script("return grfView.errors;")
                if page_errors:
                    print("page reported: %s" % page_errors)
                time.sleep(0.2)
                log = browser_log(d)
                errors = console_errors(d)
                own_warnings = [e for e in log if e.get("level") == "WARNING"
                                and e.get("source") in ("console-api", "javascript")]
                for e in errors + own_warnings:
                    print("console %s: %s" % (e.get("level"), e.get("message")))
                check(not errors, "%d console error(s)" % len(errors))
                check(not own_warnings, "%d console warning(s) from the page" % len(own_warnings))
            finally:
                if args.screenshot:
                    with_ok = True
                    try:
                        screenshot(d, args.screenshot)
                    except Exception as e:  # do not hide the real failure
                        with_ok = False
                        print("page_check: could not save the screenshot: %s" % e)
                    if with_ok:
                        print("screenshot %s" % args.screenshot)
    except Fail as e:
        print("page_check: FAIL: %s" % e, flush=True)
        return 1
    except Exception as e:
        print("page_check: FAIL: %s: %s" % (type(e).__name__, e), flush=True)
        return 1
    print("page_check: OK (%s)" % args.mode)
    return 0


if __name__ == "__main__":
    sys.exit(main())
