"""Headless Debian Chromium through Selenium, for the view page's browser tests.

Run with Debian's Python, /usr/bin/python3 (python3-selenium); the pyenv `python3` first on
PATH has no selenium. Chromium (/usr/bin/chromium) and chromedriver (/usr/bin/chromedriver) are
Debian's; the driver is given explicitly so Selenium Manager never downloads anything.

    from browser import chromium, console_errors, wait_for, screenshot
    with chromium() as d:
        d.get("http://127.0.0.1:8765/")
        wait_for(d, "window.grfView && grfView.ready", 20)
        assert not console_errors(d)

The servers (grf-monitor --http, grf-view, fake_view_server.py) answer /favicon.ico with 204 and
the page declares an inline empty icon, so no favicon 404 should ever appear; console_errors()
still ignores one, in case a server in between does not.
"""

import contextlib
import shutil
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"

CHROMIUM_ARGS = [
    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage", "--window-size=1280,900",
]


@contextlib.contextmanager
def chromium(width=1280, height=900, log_path=None):
    """Yields a Selenium driver on a fresh headless Chromium with a temporary profile."""
    profile = tempfile.mkdtemp(prefix="grf-chromium-")
    driver = None
    try:
        opts = webdriver.ChromeOptions()
        opts.binary_location = CHROMIUM
        for a in CHROMIUM_ARGS:
            if a.startswith("--window-size="):
                a = "--window-size=%d,%d" % (width, height)
            opts.add_argument(a)
        opts.add_argument("--user-data-dir=" + profile)
        opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        service = Service(executable_path=CHROMEDRIVER, log_path=log_path) if log_path else \
            Service(executable_path=CHROMEDRIVER)
        driver = webdriver.Chrome(service=service, options=opts)
        driver.set_window_size(width, height)
        driver._grf_log = []
        yield driver
    finally:
        if driver is not None:
            with contextlib.suppress(Exception):
                driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def browser_log(driver):
    """All browser console entries so far (get_log() drains the log; this keeps them)."""
    if not hasattr(driver, "_grf_log"):
        driver._grf_log = []
    driver._grf_log.extend(driver.get_log("browser"))
    return list(driver._grf_log)


def _is_favicon_404(entry):
    m = entry.get("message", "")
    return "favicon.ico" in m and "404" in m


def console_errors(driver):
    """The SEVERE console entries (dicts with level, message, source, timestamp)."""
    return [e for e in browser_log(driver) if e.get("level") == "SEVERE" and not _is_favicon_404(e)]


def console_warnings(driver):
    """The WARNING console entries."""
    return [e for e in browser_log(driver) if e.get("level") == "WARNING"]


def wait_for(driver, js_expression, timeout_s=10.0, poll_s=0.05):
    """Polls `js_expression` in the page until it is truthy; returns its value.
    Raises TimeoutError (with the last value or exception) otherwise."""
    deadline = time.monotonic() + timeout_s
    last = None
    while True:
        try:
            value = driver.execute_script("return (" + js_expression + ");")
            if value:
                return value
            last = value
        except Exception as e:  # e.g. the page is still loading
            last = e
        if time.monotonic() >= deadline:
            raise TimeoutError("timed out after %.1f s waiting for %s (last: %r)" % (timeout_s, js_expression, last))
        time.sleep(poll_s)


def screenshot(driver, path):
    """Saves a PNG of the viewport to `path`."""
    if not driver.save_screenshot(path):
        raise RuntimeError("could not save a screenshot to " + path)
    return path
