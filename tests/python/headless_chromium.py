"""A page in Debian's headless Chromium, driven over the DevTools protocol
(a WebSocket, with the venv's `websockets`): navigate, evaluate JavaScript
in the page, take a screenshot. WebGL renders in software (SwiftShader),
which Chromium enables only when asked (--enable-unsafe-swiftshader)."""
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time

from websockets.sync.client import connect

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu-sandbox", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--no-first-run", "--no-default-browser-check",
         "--disable-extensions", "--disable-background-timer-throttling", "--remote-debugging-port=0"]


class BrowserError(Exception):
    pass


class Page:
    def __init__(self, width=1280, height=720, start_timeout_s=30.0):
        exe = shutil.which("chromium")
        if exe is None:
            raise BrowserError("no chromium on PATH (tools/install-deps.sh installs Debian's)")
        self._profile = tempfile.mkdtemp(prefix="swarm-chromium-")
        self._proc = subprocess.Popen([exe, *FLAGS, f"--user-data-dir={self._profile}",
                                       f"--window-size={width},{height}", "about:blank"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self._profile, "DevToolsActivePort")
        deadline = time.monotonic() + start_timeout_s
        while not (os.path.exists(port_file) and open(port_file).read().count("\n") >= 1):
            if self._proc.poll() is not None or time.monotonic() > deadline:
                self.close()
                raise BrowserError("chromium did not open its DevTools port")
            time.sleep(0.1)
        port = int(open(port_file).read().split("\n")[0])
        self._ws = connect(f"ws://127.0.0.1:{port}" + open(port_file).read().split("\n")[1], max_size=2 ** 26)
        self._id = 0
        target = self._call("Target.createTarget", url="about:blank")["targetId"]
        self._session = self._call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]

    def _call(self, method, session=None, **params):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params}
        if session:
            msg["sessionId"] = session
        self._ws.send(json.dumps(msg))
        while True:  # events arrive in between; only the answer to this call counts
            reply = json.loads(self._ws.recv(timeout=30))
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error']}")
                return reply["result"]

    def call(self, method, **params):
        return self._call(method, self._session, **params)

    def navigate(self, url):
        self.call("Page.navigate", url=url)

    def evaluate(self, expression):
        """The JSON value of `expression` in the page (None when undefined)."""
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise BrowserError(f"{expression}: {r['exceptionDetails'].get('text')}")
        return r["result"].get("value")

    def wait_for(self, expression, timeout_s):
        """Polls until `expression` is truthy; its value, or None on timeout."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.1)
        return None

    def screenshot(self, path):
        data = base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])
        with open(path, "wb") as f:
            f.write(data)
        return path

    def close(self):
        if getattr(self, "_ws", None):
            self._ws.close()
        if self._proc.poll() is None:
            self._proc.terminate()
            try:
                self._proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._proc.kill()
                self._proc.wait()
        shutil.rmtree(self._profile, ignore_errors=True)
