"""Headless Chromium driven over the DevTools protocol on a pipe (Python's
standard library alone): load a file, watch every request, exception and
console error, query the DOM, take a screenshot."""
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time


class BrowserError(RuntimeError):
    pass


class HeadlessBrowser:
    def __init__(self, executable="chromium", timeout=60.0):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="sptune-chromium-")
        ours_read, chrome_write = os.pipe()
        chrome_read, ours_write = os.pipe()

        def child_fds():  # the protocol pipe is fd 3 (commands) and fd 4 (replies)
            a, b = os.dup(chrome_read), os.dup(chrome_write)
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.process = subprocess.Popen(
            [executable, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--remote-debugging-pipe",
             "--user-data-dir=" + self.profile, "--no-first-run", "--no-default-browser-check",
             "--disable-extensions", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--disable-default-apps", "--mute-audio", "about:blank"],
            preexec_fn=child_fds, close_fds=False, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        os.close(chrome_read)
        os.close(chrome_write)
        self.reader = os.fdopen(ours_read, "rb", buffering=0)
        self.writer = ours_write
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _receive(self):
        while b"\0" not in self.buffer:
            chunk = self.reader.read(1 << 20)
            if not chunk:
                err = self.process.stderr.read().decode(errors="replace")[-3000:]
                raise BrowserError("chromium closed its protocol pipe:\n" + err)
            self.buffer += chunk
        raw, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(raw)

    def call(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.writer, json.dumps(message).encode() + b"\0")
        deadline = time.time() + self.timeout
        while time.time() < deadline:
            reply = self._receive()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)
        raise BrowserError(f"{method}: no reply in {self.timeout} s")

    def wait_for(self, method, session):
        deadline = time.time() + self.timeout
        for e in self.events:
            if e.get("method") == method and e.get("sessionId") == session:
                return e
        while time.time() < deadline:
            e = self._receive()
            self.events.append(e)
            if e.get("method") == method and e.get("sessionId") == session:
                return e
        raise BrowserError(f"no {method} in {self.timeout} s")

    def open(self, path, scripts=True, width=1240, height=900):
        """A new tab showing `path`; returns a Page once its load event fired."""
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(domain + ".enable", session=session)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}, session=session)
        if not scripts:
            self.call("Emulation.setScriptExecutionDisabled", {"value": True}, session=session)
        url = "file://" + os.path.abspath(path)
        first = len(self.events)
        self.call("Page.navigate", {"url": url}, session=session)
        self.wait_for("Page.loadEventFired", session)
        return Page(self, session, target, url, first)


class Page:
    def __init__(self, browser, session, target, url, first_event):
        self.browser, self.session, self.target, self.url, self.first = browser, session, target, url, first_event

    def evaluate(self, expression):
        r = self.browser.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                    "awaitPromise": True}, session=self.session)
        if "exceptionDetails" in r:
            raise BrowserError(f"{expression}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def _events(self, method):
        return [e["params"] for e in self.browser.events[self.first:]
                if e.get("sessionId") == self.session and e.get("method") == method]

    def requests(self):
        return [p["request"]["url"] for p in self._events("Network.requestWillBeSent")]

    def errors(self):
        """Uncaught exceptions, console errors and error log entries (CSP violations among them)."""
        found = [p["exceptionDetails"].get("text", "") + " " +
                 str(p["exceptionDetails"].get("exception", {}).get("description", ""))
                 for p in self._events("Runtime.exceptionThrown")]
        found += [" ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
                  for p in self._events("Runtime.consoleAPICalled") if p.get("type") in ("error", "assert")]
        found += [p["entry"].get("text", "") for p in self._events("Log.entryAdded")
                  if p["entry"].get("level") == "error"]
        return found

    def screenshot(self, file, max_height=None):
        height = self.evaluate("document.documentElement.scrollHeight")
        if max_height:
            height = min(height, max_height)
        width = self.evaluate("document.documentElement.scrollWidth")
        shot = self.browser.call("Page.captureScreenshot",
                                 {"format": "png", "captureBeyondViewport": True,
                                  "clip": {"x": 0, "y": 0, "width": width, "height": height, "scale": 1}},
                                 session=self.session)
        with open(file, "wb") as f:
            f.write(base64.b64decode(shot["data"]))

    def close(self):
        self.browser.call("Target.closeTarget", {"targetId": self.target})
