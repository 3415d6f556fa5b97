"""Headless Chromium driven over the DevTools protocol (Debian python3-websocket): one page,
JavaScript evaluated in it, real mouse and key events, screenshots; and a `hardpoint studio`
server started and stopped. Used by the studio's browser test (tests/studio/studio_check.py)
and its benchmark (bench/studio/live)."""
import base64
import json
import os
import re
import shutil
import signal
import struct
import subprocess
import urllib.error
import urllib.request
import tempfile
import time

import websocket

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         # WebGL on the CPU (SwiftShader): the machine has no GPU.
         "--enable-unsafe-swiftshader"]


def chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


class Page:
    def __init__(self, width=1600, height=1100):
        self.profile = tempfile.mkdtemp(prefix="hp-chromium-")
        self.proc = subprocess.Popen(
            [chromium(), *FLAGS, f"--user-data-dir={self.profile}", "--remote-debugging-port=0",
             f"--window-size={width},{height}", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        url = None
        deadline = time.monotonic() + 30
        while url is None and time.monotonic() < deadline:
            line = self.proc.stderr.readline()
            if not line and self.proc.poll() is not None:
                raise RuntimeError("chromium exited before it listened")
            m = re.search(r"DevTools listening on (ws://\S+)", line)
            url = m and m.group(1)
        if url is None:
            raise RuntimeError("chromium did not print its DevTools address")
        self.ws = websocket.create_connection(url, timeout=60)
        self.next_id = 0
        self.session = None
        self.events = []
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        self.session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)
        self.call("Runtime.enable")
        self.call("Page.enable")

    def call(self, method, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if self.session:
            message["sessionId"] = self.session
        self.ws.send(json.dumps(message))
        while True:
            reply = json.loads(self.ws.recv())
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def js(self, expression):
        """The value of a JavaScript expression (a promise is awaited)."""
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression}: {r['exceptionDetails'].get('exception', {}).get('description', r)}")
        return r["result"].get("value")

    def wait(self, expression, timeout=20):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            value = self.js(expression)
            if value:
                return value
            time.sleep(0.02)
        raise TimeoutError(f"waited {timeout} s for {expression}")

    def open(self, url):
        self.call("Page.navigate", url=url)

    def mouse(self, kind, x, y, button="left"):
        """A real mouse event: kind mousePressed, mouseMoved (the button held) or mouseReleased."""
        held = {"none": 0, "left": 1, "right": 2}[button]
        self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button=button,
                  buttons=0 if kind == "mouseReleased" else held, clickCount=0 if kind == "mouseMoved" else 1)

    def wheel(self, x, y, dy):
        self.call("Input.dispatchMouseEvent", type="mouseWheel", x=x, y=y, deltaX=0, deltaY=dy)

    def key(self, text):
        for kind in ("keyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent", type=kind, key=text, text=text if kind == "keyDown" else "")

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def problems(self):
        """Console errors and warnings, and uncaught exceptions, seen so far."""
        out = []
        for e in self.events:
            if e.get("method") == "Runtime.exceptionThrown":
                out.append(e["params"]["exceptionDetails"].get("exception", {}).get("description", "exception"))
            elif e.get("method") == "Runtime.consoleAPICalled" and e["params"]["type"] in ("error", "warning", "assert"):
                out.append(" ".join(str(a.get("value", a.get("description"))) for a in e["params"]["args"]))
        return out

    def close(self):
        self.session = None
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


class Studio:
    """`hardpoint studio ARGS...` running: its address, port and token, and the API."""

    def __init__(self, hardpoint, *args):
        self.proc = subprocess.Popen([hardpoint, "studio", *args], stdin=subprocess.DEVNULL,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.output = []
        while True:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError("hardpoint studio exited: " + self.proc.stderr.read())
            self.output.append(line)
            m = re.search(r"(http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]+))", line)
            if m:
                self.address, self.port, self.token = m.group(1), int(m.group(2)), m.group(3)
                self.base = f"http://127.0.0.1:{self.port}"
                return

    def request(self, path, body=None, token=True, raw=None):
        """(status, headers, body bytes); body is sent as JSON, raw as it is."""
        data = raw if raw is not None else None if body is None else json.dumps(body).encode()
        headers = {"Content-Type": "application/json"}
        if token:
            headers["X-Hardpoint-Token"] = self.token
        try:
            with urllib.request.urlopen(urllib.request.Request(self.base + path, data=data, headers=headers), timeout=30) as r:
                return r.status, r.headers, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.headers, e.read()

    @staticmethod
    def decode(body):
        """An answer's header and values (studio/session.hpp encode)."""
        n = struct.unpack_from("<I", body)[0]
        start = (4 + n + 7) // 8 * 8
        return json.loads(body[4:4 + n]), struct.unpack_from(f"<{(len(body) - start) // 8}d", body, start)

    def stop(self):
        """Ctrl-C: SIGINT, then its exit status and what it printed."""
        self.proc.send_signal(signal.SIGINT)
        try:
            out, err = self.proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            out, err = self.proc.communicate()
            return None, out, err
        return self.proc.returncode, "".join(self.output) + out, err
