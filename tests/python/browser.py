"""A page opened in Debian's chromium, headless and offline, driven through the DevTools protocol over
a pipe (--remote-debugging-pipe: JSON messages separated by NUL bytes on file descriptors 3 and 4), so
that no websocket client or network port is needed. Every network request is refused (a dead proxy
and a resolver that finds no host), and every failed load, JavaScript exception and console error is
recorded."""
from __future__ import annotations

import fcntl
import json
import os
import select
import shutil
import subprocess
import time


def chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


class Page:
    def __init__(self, url: str, profile_dir, timeout: float = 60.0):
        self.timeout, self._next, self._buffer = timeout, 0, b""
        self.failed_loads, self.errors = [], []
        to_browser, self._write = os.pipe()
        self._read, from_browser = os.pipe()

        def descriptors():  # (the protocol's fixed descriptors: 3 in, 4 out; moved out of the way first)
            high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_browser, from_browser)]
            for fd, target in zip(high, (3, 4)):
                os.dup2(fd, target)
                os.set_inheritable(target, True)

        self._proc = subprocess.Popen(
            [chromium(), "--headless=new", "--remote-debugging-pipe", "--no-sandbox", "--disable-gpu",
             "--no-first-run", "--disable-extensions", "--disable-background-networking",
             "--proxy-server=127.0.0.1:9", "--host-resolver-rules=MAP * ~NOTFOUND",
             f"--user-data-dir={profile_dir}", "about:blank"],
            preexec_fn=descriptors, close_fds=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser)
        os.close(from_browser)
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        self._session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        for domain in ("Page", "Network", "Runtime", "Log"):
            self.call(f"{domain}.enable")
        self.call("Page.navigate", url=url)
        self.wait_for_event("Page.loadEventFired")

    def close(self):
        self._proc.kill()
        self._proc.wait()
        os.close(self._write)
        os.close(self._read)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def call(self, method: str, **params):
        """Send one command (to the page once attached) and return its result."""
        self._next += 1
        message = {"id": self._next, "method": method, "params": params}
        if getattr(self, "_session", None):
            message["sessionId"] = self._session
        os.write(self._write, json.dumps(message).encode() + b"\0")
        reply = self._receive(lambda m: m.get("id") == self._next)
        if "error" in reply:
            raise RuntimeError(f"{method}: {reply['error']}")
        return reply.get("result", {})

    def wait_for_event(self, method: str):
        return self._receive(lambda m: m.get("method") == method)

    def evaluate(self, expression: str):
        """The value of a JavaScript expression (awaited if it is a promise), or an error naming it."""
        r = self.call("Runtime.evaluate", expression=expression, awaitPromise=True, returnByValue=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression[:80]}...: {r['exceptionDetails']}")
        return r["result"].get("value")

    def _receive(self, wanted):
        deadline = time.time() + self.timeout
        while True:
            while b"\0" in self._buffer:
                raw, self._buffer = self._buffer.split(b"\0", 1)
                message = json.loads(raw)
                self._record(message)
                if wanted(message):
                    return message
            if time.time() > deadline or not select.select([self._read], [], [], deadline - time.time())[0]:
                raise TimeoutError("chromium did not answer in time")
            chunk = os.read(self._read, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium exited")
            self._buffer += chunk

    def _record(self, message):
        method, params = message.get("method"), message.get("params", {})
        if method == "Network.loadingFailed":
            self.failed_loads.append(params.get("errorText", "") + " " + params.get("requestId", ""))
        elif method == "Network.responseReceived" and params.get("response", {}).get("status", 200) >= 400:
            self.failed_loads.append(f"{params['response']['status']} {params['response']['url'][:100]}")
        elif method == "Runtime.exceptionThrown":
            self.errors.append(str(params.get("exceptionDetails", {}).get("text")))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            self.errors.append(params["entry"].get("text", ""))
        elif method == "Runtime.consoleAPICalled" and params.get("type") == "error":
            self.errors.append(" ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
