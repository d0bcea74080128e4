#!/usr/bin/env python3
"""A small Chrome DevTools Protocol client for headless Chromium, Python 3 standard library only.

It talks to the browser over --remote-debugging-pipe: the browser reads NUL-terminated JSON
messages on its fd 3 and writes them on its fd 4 (no websockets, no HTTP port). Used by
tests/tools/compare_browser_test.py, and from the command line for README screenshots:

    python3 scripts/headless_browser.py screenshot PAGE.html OUT.png [--width 1280]
        [--max-height PX]

The browser is found as `chromium` on PATH, or as $PATHLAB_CHROMIUM. Every wait has a timeout,
and the browser (its whole process group) and its temporary profile directory are removed when
the Browser is closed, at interpreter exit and on SIGTERM/SIGINT/SIGHUP (after
install_signal_handlers). If this process is killed outright, the browser dies with it
(PR_SET_PDEATHSIG, and the closed pipe) and the next Browser removes the orphaned profile.
"""

import argparse
import atexit
import base64
import json
import os
import pathlib
import queue
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

DEFAULT_TIMEOUT = 30.0


class BrowserUnavailable(Exception):
    """No usable browser: the binary is missing, or it would not start or answer."""


class BrowserError(Exception):
    """A protocol error, a timeout or a browser that went away while in use."""


def find_chromium():
    """The browser binary: $PATHLAB_CHROMIUM, else chromium (or chromium-browser) on PATH."""
    env = os.environ.get("PATHLAB_CHROMIUM")
    if env:
        return shutil.which(env) or (env if os.access(env, os.X_OK) else None)
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


# Runs as the browser's first process: moves the two pipe ends to fds 3 and 4 (whatever numbers
# they had here), asks to be killed when its parent dies, and execs the browser.
_TRAMPOLINE = r"""
import fcntl, os, sys
r, w = int(sys.argv[1]), int(sys.argv[2])
hr, hw = fcntl.fcntl(r, fcntl.F_DUPFD, 10), fcntl.fcntl(w, fcntl.F_DUPFD, 10)
os.close(r); os.close(w)
os.dup2(hr, 3); os.dup2(hw, 4)
os.close(hr); os.close(hw)
try:
    import ctypes
    ctypes.CDLL(None, use_errno=True).prctl(1, 9)  # PR_SET_PDEATHSIG, SIGKILL
except Exception:
    pass
if os.getppid() != int(sys.argv[3]):
    os._exit(1)
os.execv(sys.argv[4], sys.argv[4:])
"""

_live_browsers = set()
_PROFILE_PREFIX = "pathlab-chromium-"


def _remove_stale_profiles():
    """Profiles left by a client that was killed (SIGKILL: no clean-up), once their owner is gone."""
    tmp = tempfile.gettempdir()
    try:
        names = [n for n in os.listdir(tmp) if n.startswith(_PROFILE_PREFIX)]
    except OSError:
        return
    for n in names:
        d = os.path.join(tmp, n)
        try:
            with open(os.path.join(d, "owner.pid")) as f:
                pid = int(f.read().strip())
            os.kill(pid, 0)
        except ProcessLookupError:
            shutil.rmtree(d, ignore_errors=True)
        except (OSError, ValueError):
            pass  # not ours to judge (no pid file yet, another user's): leave it


def _close_all_browsers():
    for b in list(_live_browsers):
        b.close()


def _on_signal(signum, frame):
    _close_all_browsers()
    # SystemExit runs the callers' finally blocks (temporary files) on the way out.
    raise SystemExit(128 + signum)


atexit.register(_close_all_browsers)


def install_signal_handlers():
    """On SIGTERM, SIGHUP and SIGINT: closes the browsers, then exits with 128 + the signal."""
    for s in (signal.SIGTERM, signal.SIGHUP, signal.SIGINT):
        try:
            signal.signal(s, _on_signal)
        except (ValueError, OSError):  # not the main thread
            pass


class Browser:
    """One headless Chromium with its own temporary profile, driven over the DevTools pipe."""

    def __init__(self, width=1280, height=900, timeout=DEFAULT_TIMEOUT, binary=None,
                 extra_args=()):
        self.width, self.height, self.timeout = int(width), int(height), float(timeout)
        self.binary = binary
        self.extra_args = list(extra_args)
        self.proc = None
        self.profile = None
        self.log_path = None
        self._to_browser = None    # our write end (the browser's fd 3)
        self._from_browser = None  # our read end (the browser's fd 4)
        self._messages = queue.Queue()
        self._next_id = 0
        self._pages = {}           # sessionId -> Page
        self._eof = False
        self._closed = False

    # --- life cycle ---
    def start(self):
        binary = self.binary or find_chromium()
        if not binary:
            raise BrowserUnavailable("no chromium binary (install the Debian package chromium, "
                                     "or set PATHLAB_CHROMIUM)")
        self.binary = binary
        _remove_stale_profiles()
        self.profile = tempfile.mkdtemp(prefix=_PROFILE_PREFIX)
        with open(os.path.join(self.profile, "owner.pid"), "w") as f:
            f.write(str(os.getpid()))
        _live_browsers.add(self)
        self.log_path = os.path.join(self.profile, "chromium-stderr.log")
        args = [binary, "--headless=new", "--disable-gpu", "--remote-debugging-pipe",
                "--user-data-dir=" + os.path.join(self.profile, "profile"),
                "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--disable-breakpad", "--disable-default-apps",
                "--disable-dev-shm-usage", "--password-store=basic", "--use-mock-keychain",
                "--mute-audio", "--hide-scrollbars", "--force-device-scale-factor=1",
                "--window-size=%d,%d" % (self.width, self.height)]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            args.append("--no-sandbox")  # Chromium refuses to run its sandbox as root
        args += self.extra_args + ["about:blank"]
        to_r, to_w = os.pipe()      # we write, the browser reads (its fd 3)
        from_r, from_w = os.pipe()  # the browser writes (its fd 4), we read
        try:
            with open(self.log_path, "wb") as log:
                self.proc = subprocess.Popen(
                    [sys.executable, "-S", "-c", _TRAMPOLINE, str(to_r), str(from_w),
                     str(os.getpid())] + args,
                    stdin=subprocess.DEVNULL, stdout=log, stderr=log,
                    pass_fds=(to_r, from_w), start_new_session=True)
        except OSError as e:
            for fd in (to_r, to_w, from_r, from_w):
                os.close(fd)
            self.close()
            raise BrowserUnavailable("cannot run %s: %s" % (binary, e))
        os.close(to_r)
        os.close(from_w)
        self._to_browser, self._from_browser = to_w, from_r
        threading.Thread(target=self._reader, name="cdp-reader", daemon=True).start()
        try:
            version = self.send("Browser.getVersion", timeout=self.timeout)
        except BrowserError as e:
            detail = self.stderr_tail()
            self.close()
            raise BrowserUnavailable("%s did not start or answer: %s%s" % (
                binary, e, ("\nits stderr ends with:\n" + detail) if detail else ""))
        self.version = version.get("product", "?")
        return self

    def close(self):
        """Kills the browser's process group and removes the profile. Safe to call twice."""
        if self._closed:
            return
        self._closed = True
        _live_browsers.discard(self)
        if self.proc is not None and self.proc.poll() is None:
            try:  # polite first: the browser closes its windows and exits
                self._write({"id": -1, "method": "Browser.close"})
            except Exception:
                pass
            try:
                self.proc.wait(timeout=3)
            except subprocess.TimeoutExpired:
                pass
        if self.proc is not None:
            # The group is the one start() made (start_new_session): the browser and its helpers.
            for sig in (signal.SIGTERM, signal.SIGKILL):
                try:
                    os.killpg(self.proc.pid, sig)
                except (ProcessLookupError, PermissionError):
                    break
                try:
                    self.proc.wait(timeout=3)
                    time.sleep(0.05)  # helpers of the group exit right after the main process
                except subprocess.TimeoutExpired:
                    pass
            try:
                self.proc.wait(timeout=3)
            except subprocess.TimeoutExpired:
                pass
        for fd in (self._to_browser, self._from_browser):
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
        self._to_browser = self._from_browser = None
        if self.profile:
            for _ in range(5):  # helpers may still write a file or two while they die
                shutil.rmtree(self.profile, ignore_errors=True)
                if not os.path.exists(self.profile):
                    break
                time.sleep(0.2)

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.close()
        return False

    def stderr_tail(self, lines=15):
        try:
            with open(self.log_path, "rb") as f:
                text = f.read().decode("utf-8", "replace")
            return "\n".join(text.strip().splitlines()[-lines:])
        except (OSError, TypeError):
            return ""

    # --- transport ---
    def _reader(self):
        buf = b""
        fd = self._from_browser
        while True:
            try:
                chunk = os.read(fd, 1 << 16)
            except OSError:
                chunk = b""
            if not chunk:
                self._messages.put(None)
                return
            buf += chunk
            while b"\0" in buf:
                raw, buf = buf.split(b"\0", 1)
                try:
                    self._messages.put(json.loads(raw.decode("utf-8")))
                except ValueError:
                    pass

    def _write(self, msg):
        data = json.dumps(msg).encode("utf-8") + b"\0"
        if self._to_browser is None:
            raise BrowserError("the browser is closed")
        while data:
            try:
                n = os.write(self._to_browser, data)
            except OSError as e:
                raise BrowserError("the browser went away (%s)" % e)
            data = data[n:]

    def _dispatch(self, msg):
        page = self._pages.get(msg.get("sessionId"))
        if page is not None and "method" in msg:
            page._on_event(msg["method"], msg.get("params", {}))

    def pump(self, seconds):
        """Handles events for `seconds` (at most)."""
        deadline = time.monotonic() + seconds
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return
            if not self._get(left):
                return

    def _get(self, timeout):
        """One message from the browser (dispatching events); False on timeout."""
        if self._eof:
            raise BrowserError("the browser closed the pipe (exited?)%s" % self._tail_note())
        try:
            msg = self._messages.get(timeout=max(0.0, timeout))
        except queue.Empty:
            return False
        if msg is None:
            self._eof = True
            raise BrowserError("the browser closed the pipe (exited?)%s" % self._tail_note())
        self._last = msg
        if "id" not in msg:
            self._dispatch(msg)
        return True

    def _tail_note(self):
        tail = self.stderr_tail(5)
        return ("; its stderr ends with:\n" + tail) if tail else ""

    def send(self, method, params=None, session=None, timeout=None):
        """Sends one command and returns its result; raises BrowserError on an error or timeout."""
        self._next_id += 1
        mid = self._next_id
        msg = {"id": mid, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        self._write(msg)
        deadline = time.monotonic() + (self.timeout if timeout is None else timeout)
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError("no answer to %s within %.0f s" % (
                    method, self.timeout if timeout is None else timeout))
            if not self._get(left):
                continue
            reply = self._last
            if reply.get("id") == mid:
                if "error" in reply:
                    raise BrowserError("%s failed: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})

    # --- pages ---
    def new_page(self):
        """A new tab, attached, with Page, Runtime, Log and Network events recorded."""
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})[
            "sessionId"]
        page = Page(self, session, target)
        self._pages[session] = page
        for domain in ("Page", "Runtime", "Log", "Network"):
            page.send(domain + ".enable")
        page.set_viewport(self.width, self.height)
        page.reset()
        return page


class Page:
    """One attached tab. Records console errors, exceptions and failed requests as they come."""

    def __init__(self, browser, session, target):
        self.browser, self.session, self.target = browser, session, target
        self.reset()

    def reset(self):
        self.console_errors = []   # strings: console.error, uncaught exceptions, error log entries
        self.console_other = []    # the other console messages (not failures)
        self.failed_requests = []  # strings: URL and reason
        self.requests = {}         # requestId -> URL, for the requests not finished yet
        self.responses = {}        # URL -> HTTP-ish status
        self.load_fired = False

    def send(self, method, params=None, timeout=None):
        return self.browser.send(method, params, session=self.session, timeout=timeout)

    def _on_event(self, method, p):
        if method == "Page.loadEventFired":
            self.load_fired = True
        elif method == "Runtime.consoleAPICalled":
            text = " ".join(_remote_text(a) for a in p.get("args", []))
            where = _stack_where(p.get("stackTrace"))
            if p.get("type") in ("error", "assert"):
                self.console_errors.append("console.%s: %s%s" % (p.get("type"), text, where))
            else:
                self.console_other.append("console.%s: %s" % (p.get("type"), text))
        elif method == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            text = d.get("text", "exception")
            exc = d.get("exception") or {}
            if exc.get("description"):
                text += " " + exc["description"].splitlines()[0]
            self.console_errors.append("uncaught exception: %s (%s:%s:%s)" % (
                text, d.get("url", "?"), d.get("lineNumber", "?"), d.get("columnNumber", "?")))
        elif method == "Log.entryAdded":
            e = p.get("entry", {})
            if e.get("level") == "error":
                self.console_errors.append("log (%s): %s%s" % (
                    e.get("source", "?"), e.get("text", ""),
                    (" " + e["url"]) if e.get("url") else ""))
        elif method == "Network.requestWillBeSent":
            self.requests[p["requestId"]] = p.get("request", {}).get("url", "?")
        elif method == "Network.responseReceived":
            r = p.get("response", {})
            status = r.get("status", 0)
            self.responses[r.get("url", "?")] = status
            if isinstance(status, (int, float)) and status >= 400:
                self.failed_requests.append("%s: HTTP status %s" % (r.get("url", "?"), status))
        elif method == "Network.loadingFinished":
            self.requests.pop(p.get("requestId"), None)
        elif method == "Network.loadingFailed":
            url = self.requests.pop(p.get("requestId"), "?")
            reason = p.get("errorText", "failed")
            if p.get("canceled"):
                reason += " (canceled)"
            if p.get("blockedReason"):
                reason += " (blocked: %s)" % p["blockedReason"]
            self.failed_requests.append("%s: %s" % (url, reason))

    def pending_requests(self):
        return sorted(self.requests.values())

    def set_viewport(self, width, height):
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": int(width), "height": int(height), "deviceScaleFactor": 1,
                   "mobile": False})

    def navigate(self, url, timeout=None):
        """Loads url and waits for its load event, then for the network to go quiet."""
        timeout = self.browser.timeout if timeout is None else timeout
        self.load_fired = False
        r = self.send("Page.navigate", {"url": url}, timeout=timeout)
        if r.get("errorText"):
            raise BrowserError("navigation to %s failed: %s" % (url, r["errorText"]))
        deadline = time.monotonic() + timeout
        while not self.load_fired:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError("%s: no load event within %.0f s" % (url, timeout))
            self.browser._get(min(left, 0.5))
        self.wait_network_idle(timeout=max(1.0, deadline - time.monotonic()))

    def wait_network_idle(self, quiet=0.2, timeout=10.0):
        """Waits until no request has been open for `quiet` seconds; False if it never was."""
        deadline = time.monotonic() + timeout
        quiet_since = None
        while time.monotonic() < deadline:
            now = time.monotonic()
            if self.requests:
                quiet_since = None
            elif quiet_since is None:
                quiet_since = now
            elif now - quiet_since >= quiet:
                return True
            self.browser._get(0.05)
        return not self.requests

    def evaluate(self, expression, await_promise=False, timeout=None):
        """The JSON value of a JS expression; raises BrowserError if it throws."""
        r = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                           "awaitPromise": await_promise,
                                           "userGesture": True}, timeout=timeout)
        if "exceptionDetails" in r:
            d = r["exceptionDetails"]
            desc = (d.get("exception") or {}).get("description") or d.get("text")
            raise BrowserError("evaluating %r threw: %s" % (expression[:80], desc))
        return r.get("result", {}).get("value")

    def wait_for_images(self, timeout=None):
        """Waits (at most timeout) until every <img> has loaded or failed; True if all settled."""
        timeout = self.browser.timeout if timeout is None else timeout
        ms = int(timeout * 1000 * 0.8)
        return self.evaluate(
            "Promise.race([Promise.all(Array.from(document.images).map(i => i.complete ? 1 :"
            " new Promise(r => { i.addEventListener('load', r); i.addEventListener('error', r);"
            " }))).then(() => true), new Promise(r => setTimeout(() => r(false), %d))])" % ms,
            await_promise=True, timeout=timeout)

    def content_size(self):
        m = self.send("Page.getLayoutMetrics")
        size = m.get("cssContentSize") or m.get("contentSize")
        return size["width"], size["height"]

    def full_page_screenshot(self, max_height=16384):
        """A PNG of the whole page. Resizes the viewport to the page's height first (and leaves
        it so: element rectangles then match the picture, scrolled to the top)."""
        width = self.browser.width
        for _ in range(3):  # the content height can change with the viewport height
            _, h = self.content_size()
            h = max(1, min(int(h + 0.999), max_height))
            self.set_viewport(width, h)
            _, h2 = self.content_size()
            if int(h2 + 0.999) == h or h >= max_height:
                break
        self.evaluate("window.scrollTo(0, 0)")
        self.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))",
                      await_promise=True)
        r = self.send("Page.captureScreenshot", {"format": "png", "fromSurface": True},
                      timeout=max(self.browser.timeout, 60))
        return base64.b64decode(r["data"])

    def mouse(self, kind, x, y, button="none", buttons=0, click_count=0):
        self.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": button,
                                               "buttons": buttons, "clickCount": click_count})

    def click(self, x, y):
        """A real left click at viewport CSS pixel (x, y): move, press, release."""
        self.mouse("mouseMoved", x, y)
        self.mouse("mousePressed", x, y, "left", 1, 1)
        self.mouse("mouseReleased", x, y, "left", 0, 1)

    def close(self):
        try:
            self.browser.send("Target.closeTarget", {"targetId": self.target}, timeout=10)
        except BrowserError:
            pass
        self.browser._pages.pop(self.session, None)


def _remote_text(obj):
    if "value" in obj:
        return str(obj["value"])
    return obj.get("description") or obj.get("type", "?")


def _stack_where(stack):
    frames = (stack or {}).get("callFrames") or []
    if not frames:
        return ""
    f = frames[0]
    return " (%s:%s)" % (f.get("url", "?"), f.get("lineNumber", "?"))


def file_url(path):
    return pathlib.Path(path).resolve().as_uri()


def screenshot_main(argv):
    ap = argparse.ArgumentParser(prog="headless_browser.py screenshot",
                                 description="write a full-page PNG of a local HTML page")
    ap.add_argument("page")
    ap.add_argument("out")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=900, help="initial viewport height")
    ap.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT)
    ap.add_argument("--max-height", type=int, default=16384,
                    help="cut the page off below this many CSS pixels (README screenshots)")
    a = ap.parse_args(argv)
    if not os.path.exists(a.page):
        print("headless_browser: no such page: %s" % a.page, file=sys.stderr)
        return 2
    install_signal_handlers()
    try:
        with Browser(width=a.width, height=a.height, timeout=a.timeout) as b:
            page = b.new_page()
            page.navigate(file_url(a.page))
            if not page.wait_for_images():
                print("headless_browser: warning: not every image settled", file=sys.stderr)
            png = page.full_page_screenshot(max_height=a.max_height)
            for msg in page.console_errors + page.failed_requests:
                print("headless_browser: warning: %s" % msg, file=sys.stderr)
    except BrowserUnavailable as e:
        print("headless_browser: %s" % e, file=sys.stderr)
        return 3
    except BrowserError as e:
        print("headless_browser: %s" % e, file=sys.stderr)
        return 1
    with open(a.out, "wb") as f:
        f.write(png)
    print("wrote %s (%d bytes)" % (a.out, len(png)))
    return 0


def main(argv):
    if len(argv) >= 1 and argv[0] == "screenshot":
        return screenshot_main(argv[1:])
    print(__doc__.strip(), file=sys.stderr)
    print("\nusage: headless_browser.py screenshot PAGE.html OUT.png [--width 1280]",
          file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
