"""A `nurnie serve` under test: started, asked over raw sockets, stopped.

Shared by the hostile-request test (serve_hostile.py), the browser test and
the bench (studio_browser.py). Standard library only. The server is started
with SIGINT at its default action (a background job of a non-interactive
shell would otherwise inherit it ignored), so that stop() is a real Ctrl-C.
"""
import json
import os
import re
import signal
import socket
import subprocess
import tempfile
import time
import urllib.parse


class Server:
    def __init__(self, nurnie, style, frame, *extra, cwd=None):
        self.tmp = tempfile.mkdtemp(prefix="nurnie-studio-test.")
        env = dict(os.environ, TMPDIR=self.tmp)
        self.errpath = os.path.join(self.tmp, "..", os.path.basename(self.tmp) + ".stderr")
        self.errfile = open(self.errpath, "w+")
        self.proc = subprocess.Popen(
            [nurnie, "serve", style, frame, "--port", "0", *extra],
            stdout=subprocess.PIPE, stderr=self.errfile, text=True, env=env, cwd=cwd,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        line = self.proc.stdout.readline()
        m = re.search(r"http://([0-9.]+):([0-9]+)/\?t=([0-9a-f]+)", line)
        if not m:
            self.proc.kill()
            raise RuntimeError("no address printed: %r; stderr: %s" % (line, self.stderr()))
        self.url = m.group(0)
        self.host, self.port, self.token = m.group(1), int(m.group(2)), m.group(3)

    def stderr(self):
        self.errfile.flush()
        with open(self.errpath) as f:
            return f.read()

    def raw(self, data, timeout=60, read=True):
        """Sends bytes as they are; returns (status or None, body bytes)."""
        s = socket.create_connection((self.host, self.port), timeout=timeout)
        try:
            s.sendall(data)
            if not read:
                return None, b""
            return parse(recv_all(s))
        finally:
            s.close()

    def request(self, method, path, body=None, token=True, headers=None, timeout=60):
        sep = "&" if "?" in path else "?"
        if token is True:
            path += sep + "t=" + self.token
        elif token:
            path += sep + "t=" + token
        if isinstance(body, (dict, list)):
            body = json.dumps(body)
        if isinstance(body, str):
            body = body.encode()
        lines = ["%s %s HTTP/1.1" % (method, path), "Host: %s:%d" % (self.host, self.port), "Connection: close"]
        for k, v in (headers or {}).items():
            lines.append("%s: %s" % (k, v))
        if body is not None:
            lines.append("Content-Length: %d" % len(body))
        data = ("\r\n".join(lines) + "\r\n\r\n").encode() + (body or b"")
        return self.raw(data, timeout=timeout)

    def json(self, method, path, body=None):
        status, data = self.request(method, path, body)
        return status, json.loads(data.decode() or "null")

    def state(self):
        return self.json("GET", "/api/state")[1]

    def wait(self, pred, what, limit=600):
        """Polls the state until pred(state); a backstop of `limit` seconds
        against a hang, not a measure."""
        end = time.time() + limit
        while time.time() < end:
            st = self.state()
            if pred(st):
                return st
            time.sleep(0.05)
        raise RuntimeError("timed out waiting for " + what + ": " + json.dumps(self.state()))

    def run(self, seed=None, params=None):
        body = {}
        if seed is not None:
            body["seed"] = seed
        if params is not None:
            body["params"] = params
        return self.json("POST", "/api/run", body)

    def export(self, fmt):
        """The shown ship in fmt, as the page downloads it."""
        self.wait(lambda st: not st["running"] and not st["waiting"], "the view")
        while True:
            status, _ = self.json("POST", "/api/export", {"format": fmt})
            if status == 200:
                break
            if status != 202:
                raise RuntimeError("export %s: %d" % (fmt, status))
            st = self.state()
            if st["error"] and st["error"]["kind"] == fmt:
                raise RuntimeError("export failed: " + st["error"]["text"])
            time.sleep(0.05)
        status, data = self.request("GET", "/out/ship." + fmt)
        if status != 200:
            raise RuntimeError("GET ship.%s: %d" % (fmt, status))
        return data

    def stop(self, sig=signal.SIGINT, limit=120):
        """Ctrl-C; the exit status (a backstop limit against a hang)."""
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        try:
            rc = self.proc.wait(limit)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            rc = self.proc.wait()
        self.proc.stdout.close()
        return rc

    def leftovers(self):
        """What the server left in its TMPDIR (it should leave nothing)."""
        return os.listdir(self.tmp)

    def close(self):
        self.errfile.close()
        try:
            os.unlink(self.errpath)
        except OSError:
            pass
        for root, dirs, files in os.walk(self.tmp, topdown=False):
            for f in files:
                os.unlink(os.path.join(root, f))
            for d in dirs:
                os.rmdir(os.path.join(root, d))
        os.rmdir(self.tmp)


def recv_all(s):
    chunks = []
    while True:
        try:
            b = s.recv(65536)
        except ConnectionResetError:
            break
        if not b:
            break
        chunks.append(b)
    return b"".join(chunks)


def parse(data):
    if not data.startswith(b"HTTP/"):
        return None, data
    head, _, body = data.partition(b"\r\n\r\n")
    status = int(head.split(b" ", 2)[1])
    if b"transfer-encoding: chunked" in head.lower():
        body = dechunk(body)
    return status, body


def dechunk(body):
    out = []
    while body:
        size, _, rest = body.partition(b"\r\n")
        n = int(size.split(b";")[0], 16)
        if n == 0:
            break
        out.append(rest[:n])
        body = rest[n + 2:]
    return b"".join(out)


def quote(s):
    return urllib.parse.quote(s, safe="")
