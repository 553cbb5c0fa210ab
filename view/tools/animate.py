#!/usr/bin/python3
"""Draws a finished run as an animated SVG with the view's own drawing code (the page's
grfExportSvg, in headless Chromium): the pictures of the README and the reports.

    view/tools/animate.py RUN_DIR OUT.svg [--stride N] [--fps F] [--width PX] [--build-dir BUILD]
    view/tools/animate.py RUN_DIR OUT.png --step K ...   (one frame, as a screenshot of the page)

RUN_DIR holds scenario.yaml, trajectory.csv and metrics.csv (grf-sim --trajectory, grf-launch
--trajectory). grf-view serves it on a free port for the time it takes. Needs Debian's chromium,
chromium-driver and python3-selenium (deploy/setup.sh --tests); run with /usr/bin/python3.
"""

import argparse
import os
import re
import signal
import subprocess
import sys
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tests", "browser"))
from browser import chromium, console_errors, screenshot, wait_for  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("out")
    ap.add_argument("--stride", type=int, default=50, help="steps between frames (default 50)")
    ap.add_argument("--fps", type=float, default=10)
    ap.add_argument("--width", type=int, default=420)
    ap.add_argument("--step", type=int, help="PNG: the step to show")
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    a = ap.parse_args()
    view = subprocess.Popen([os.path.join(a.build_dir, "view", "grf-view"), a.run_dir, "--http", "127.0.0.1:0"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        url = None
        for line in view.stdout:  # grf-view logs the address it serves at
            m = re.search(r"(http://127\.0\.0\.1:\d+/)", line)
            if m:
                url = m.group(1)
                break
        if not url:
            sys.exit("grf-view did not start: %s" % (view.stdout.read() if view.stdout else ""))
        with chromium() as d:
            d.get(url)
            wait_for(d, "window.grfView && grfView.ready", 30)
            if a.out.endswith(".png"):
                if a.step is not None:
                    d.execute_script("grfView.seek && grfView.seek(arguments[0])", a.step)
                    time.sleep(0.5)
                screenshot(d, a.out)
            else:
                d.set_script_timeout(120)
                svg = d.execute_async_script(
                    "const done = arguments[arguments.length - 1];"
                    "grfExportSvg({stride: arguments[0], fps: arguments[1], width: arguments[2]})"
                    ".then(done, (e) => done('ERROR ' + e));", a.stride, a.fps, a.width)
                if svg.startswith("ERROR"):
                    sys.exit("grfExportSvg: " + svg)
                with open(a.out, "w") as f:
                    f.write(svg)
            errors = console_errors(d)
            if errors:
                sys.exit("the page logged errors: %s" % errors)
        print("wrote %s (%d bytes)" % (a.out, os.path.getsize(a.out)))
    finally:
        view.send_signal(signal.SIGINT)
        view.wait(10)


if __name__ == "__main__":
    main()
