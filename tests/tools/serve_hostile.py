"""nurnie serve against hostile and ordinary requests (tests/cli/test_serve.sh).

    python3 serve_hostile.py NURNIE SRC WORK

Prints "ok: ..." or "FAIL: ..." per check; exits 1 if any failed. Every
hostile request must get a 4xx, and the server must still answer after all of
them, stop on Ctrl-C with status 0 (under ASan: no leak, no error) and leave
nothing in its TMPDIR.
"""
import hashlib
import json
import os
import shutil
import socket
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_server import Server, quote  # noqa: E402

NURNIE, SRC, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
PLATE = os.path.join(SRC, "examples/frames/plate.json")
failures = 0


def check(cond, what):
    global failures
    if cond:
        print("ok: " + what)
    else:
        failures += 1
        print("FAIL: " + what)
    sys.stdout.flush()


def alive(srv):
    status, _ = srv.request("GET", "/api/state")
    return status == 200


srv = Server(NURNIE, "imperial", PLATE)
try:
    first = srv.wait(lambda st: st["shown"] >= 1, "the first ship")
    check(first["shown"] == 1 and first["shown_seed"] == 1, "the first ship is made with seed 1")
    status, page = srv.request("GET", "/")
    check(status == 200 and srv.token.encode() in page and b"three.min.js" in page,
          "the page loads with the token (%s)" % status)
    for path in ["/three/three.min.js", "/three/GLTFLoader.js", "/three/OrbitControls.js", "/studio.js"]:
        status, body = srv.request("GET", path)
        check(status == 200 and len(body) > 1000, "%s is served (%s, %d bytes)" % (path, status, len(body)))

    # -- the token
    for path in ["/", "/api/state", "/out/view.glb", "/studio.js", "/nowhere"]:
        status, _ = srv.request("GET", path, token=False)
        check(status == 403, "%s without a token: %s" % (path, status))
    bad = srv.token[:-1] + ("0" if srv.token[-1] != "0" else "1")
    for tok in [bad, srv.token + "0", srv.token[:16], "", quote(srv.token + "\0")]:
        status, _ = srv.request("GET", "/api/state", token=tok or "x")
        check(status == 403, "a wrong token (%r...): %s" % (tok[:8], status))
    status, _ = srv.request("GET", "/api/state", token=False, headers={"X-Nurnie-Token": srv.token})
    check(status == 200, "the token in a header is taken too: %s" % status)
    status, _ = srv.request("POST", "/api/run", {"seed": 2}, token=False)
    check(status == 403, "a run without the token: %s" % status)

    # -- no path reaches the file system
    for path in ["/../../../../etc/passwd", "/%2e%2e/%2e%2e/%2e%2e/etc/passwd", "/three/../../../../etc/passwd",
                 "/three/%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/out/..%2f..%2f..%2fetc%2fpasswd", "/out/",
                 "/three/", "/web/studio.js", "//etc/passwd", "/studio.js/", "/.%2e/etc/passwd",
                 "/%252e%252e/etc/passwd", "/out/ship.obj%00.glb", "/out/view.glb/..", "/index.html"]:
        status, body = srv.request("GET", path)
        check(status is not None and 400 <= status < 500 and b"root:" not in body, "GET %s: %s" % (path, status))
    status, _ = srv.request("GET", "/api/run")
    check(status == 405, "GET of a POST route: %s" % status)
    status, _ = srv.request("DELETE", "/api/state")
    check(status == 405, "DELETE: %s" % status)

    # -- values checked with the style's ranges
    hostile = [
        ({"params": {"wedge_chance": 2}}, "out of range"),
        ({"params": {"wedge_chance": -0.5}}, "out of range"),
        ({"params": {"split_pick": "bogus"}}, "must be one of"),
        ({"params": {"cell": 1e308}}, "out of range"),
        ('{"params": {"cell": 1e999}}', "finite"),
        ('{"params": {"cell": -1e999}}', "finite"),
        ('{"params": {"cell": NaN}}', "JSON"),
        ('{"params": {"cell": Infinity}}', "JSON"),
        ({"params": {"cell": "nan"}}, "must be a number"),
        ({"params": {"cell": [1, 2]}}, "must be a number"),
        ({"params": {"cell": None}}, "must be a number"),
        ({"params": {"cel": 6}}, "did you mean 'cell'"),
        ({"params": {"no_such_thing": 1}}, "unknown parameter"),
        ({"params": {"": 1}}, "unknown parameter"),
        ({"params": {"a" * 5000: 1}}, "unknown parameter"),
        ({"params": {"kitbash_tag": "x" * 1000}}, "longer than"),
        ({"params": {"kitbash_tag": "a\nb"}}, "one line"),
        ({"params": {"cuboid_height": [0.1]}}, "list of 2"),
        ({"params": {"cuboid_height": [0.1, "x"]}}, "must be a number"),
        ({"params": {"symmetric_split": True}}, "must be a number"),
        ({"params": [1, 2]}, "object"),
        ({"seed": -1}, "seed"),
        ({"seed": 1.5}, "seed"),
        ({"seed": 1e300}, "seed"),
        ({"seed": "7"}, "seed"),
        ({"seed": 1, "extra": 2}, "only"),
        ("not json", "JSON"),
        ("", "JSON"),
        ('{"params": {"cell": 6}', "JSON"),
        ("[" * 60000, "JSON"),
    ]
    before = srv.state()["request"]
    for body, want in hostile:
        status, data = srv.request("POST", "/api/run", body)
        try:
            msg = json.loads(data.decode())["error"]
        except Exception:
            msg = data[:80]
        shown = body if isinstance(body, str) else json.dumps(body)
        check(status == 400 and want in str(msg), "POST %s: %s %s" % (shown[:60], status, str(msg)[:100]))
    check(srv.state()["request"] == before, "no refused request started a run")

    # -- 1,000 rapid requests, from 8 clients at once
    counts = {}
    lock = threading.Lock()

    def burst(n, k):
        for i in range(n):
            try:
                status, _ = srv.request("GET", "/api/state" if i % 2 else "/", token=(i % 3 != 0), timeout=120)
            except OSError as e:
                status = type(e).__name__
            with lock:
                counts[status] = counts.get(status, 0) + 1

    threads = [threading.Thread(target=burst, args=(125, k)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    check(sum(counts.values()) == 1000 and set(counts) <= {200, 403}, "1000 rapid requests: %s" % counts)

    # -- runs in quick succession: each newer one cancels the one running
    ids = []
    for seed in range(20, 60):
        status, r = srv.run(seed=seed, params={"wedge_chance": 0.25})
        ids.append(r.get("gen"))
    last = ids[-1]
    st = srv.wait(lambda st: st["shown"] >= last or (st["error"] and st["error"]["gen"] >= last), "the last run")
    check(st["shown"] == last and st["shown_seed"] == 59, "of 40 runs asked at once the last is shown (%d, seed %d)"
          % (st["shown"], st["shown_seed"]))

    # -- a body of 100 MB: refused from its Content-Length, unread
    head = ("POST /api/run?t=%s HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            "Content-Length: %d\r\n\r\n" % (srv.token, 100 << 20)).encode()
    s = socket.create_connection((srv.host, srv.port), timeout=120)
    s.sendall(head)
    sent = 0
    chunk = b"9" * (1 << 20)
    try:
        while sent < (100 << 20):
            s.sendall(chunk)
            sent += len(chunk)
    except OSError:
        pass
    from studio_server import recv_all, parse
    try:
        status, _ = parse(recv_all(s))
    except OSError:
        status = None
    s.close()
    check(status == 413, "100 MB with a Content-Length: %s (%d MB sent before the server closed)" % (status, sent >> 20))
    # ... and chunked, without a length: read and dropped, then refused
    s = socket.create_connection((srv.host, srv.port), timeout=120)
    s.sendall(("POST /api/run?t=%s HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n" % srv.token).encode())
    piece = b"%x\r\n" % len(chunk) + chunk + b"\r\n"
    try:
        for _ in range(100):
            s.sendall(piece)
        s.sendall(b"0\r\n\r\n")
        status, _ = parse(recv_all(s))
    except OSError as e:
        status = type(e).__name__
    s.close()
    check(status == 413, "100 MB chunked: %s" % status)
    # a header section past the connection's memory
    status, _ = srv.raw(("GET /api/state?t=%s HTTP/1.1\r\nHost: x\r\nX-Big: %s\r\n\r\n"
                         % (srv.token, "a" * 200000)).encode())
    check(status is None or 400 <= status < 500, "a 200 KB header: %s" % status)
    status, _ = srv.raw(b"\x00\xff garbage \r\n\r\n")
    check(status is None or 400 <= status < 500, "bytes that are not HTTP: %s" % status)
    check(alive(srv), "the server answers after the large bodies")

    # -- slow clients: 30 of them, a byte at a time, do not keep others out
    slow = []
    for i in range(30):
        c = socket.create_connection((srv.host, srv.port), timeout=60)
        c.sendall(b"GET /api/state?t=")
        slow.append(c)
    for _ in range(3):
        for c in slow:
            try:
                c.sendall(b"0")
            except OSError:
                pass
        time.sleep(0.3)
    check(alive(srv), "the server answers while 30 slow clients hang on")
    for c in slow:
        c.close()
    # a client that sends half a body and stops
    c = socket.create_connection((srv.host, srv.port), timeout=60)
    c.sendall(("POST /api/run?t=%s HTTP/1.1\r\nHost: x\r\nContent-Length: 1000\r\n\r\n{\"seed\"" % srv.token).encode())
    check(alive(srv), "the server answers while a body is half sent")
    c.close()

    # -- the same bytes as nurnie run
    srv.run(seed=5, params={"wedge_chance": 0.2, "cuboid_height": [0.2, 0.7], "split_pick": "top"})
    st = srv.wait(lambda st: not st["running"] and not st["waiting"] and st["shown"] == st["request"], "seed 5")
    got = {fmt: srv.export(fmt) for fmt in ["obj", "ply", "glb"]}
    status, view = srv.request("GET", "/out/view.glb")
    sets = ["--set", "wedge_chance=0.2", "--set", "cuboid_height=0.2,0.7", "--set", "split_pick=top"]
    for fmt, data in list(got.items()) + [("view", view)]:
        os.makedirs(os.path.join(WORK, "ref"), exist_ok=True)
        out = os.path.join(WORK, "ref", "view.glb" if fmt == "view" else "plate-5." + fmt)
        cmd = [NURNIE, "run", "imperial", PLATE, "-o", out, "--seed", "5", "-q"] + sets
        if fmt == "view":
            cmd.append("--instances")
        subprocess.run(cmd, check=True)
        with open(out, "rb") as f:
            want = f.read()
        check(data == want, "the studio's %s is nurnie run's bytes (%d bytes, sha1 %s)"
              % (fmt, len(data), hashlib.sha1(data).hexdigest()[:12]))
    status, mtl = srv.request("GET", "/out/ship.mtl")
    check(status == 200 and b"newmtl" in mtl, "the OBJ's materials are served beside it (%s)" % status)
    check(b"mtllib plate-5.mtl" in got["obj"], "the OBJ names its MTL as the download names it")
    status, _ = srv.json("POST", "/api/export", {"format": "../../etc/passwd"})
    check(status == 400, "an export of an unknown format: %s" % status)

    # -- a style's error comes back with its file and line, the ship stays
    style = os.path.join(WORK, "mystyle.lua")
    shutil.copy(os.path.join(SRC, "scripts/styles/plates.lua"), style)
finally:
    rc = srv.stop()
    err = srv.stderr()
    check(rc == 0, "Ctrl-C stops the server with status 0 (got %s)" % rc)
    check("Sanitizer" not in err and "runtime error" not in err,
          "no sanitizer report" + ("" if "Sanitizer" not in err and "runtime error" not in err else ": " + err[-3000:]))
    check(srv.leftovers() == [], "the server's temporary folder is gone: %s" % srv.leftovers())
    srv.close()

# -- a saved style runs again; a broken one shows its error while the ship stays
with open(style) as f:
    text = f.read()
frame = os.path.join(WORK, "plate.json")
shutil.copy(PLATE, frame)
srv = Server(NURNIE, style, frame)
try:
    st = srv.wait(lambda st: st["shown"] >= 1, "the first ship")
    status, sty = srv.json("GET", "/api/style")
    check([p["name"] for p in sty["params"]] == ["cell", "depth", "height", "inset", "primitive_chance"],
          "the style's params are listed: %s" % [p["name"] for p in sty["params"]])
    time.sleep(0.05)
    with open(style, "w") as f:
        f.write(text.replace('primitive_chance = 0.3', 'primitive_chance = 0.6, sparkle = true'))
    st = srv.wait(lambda st: st["shown"] >= 2, "the run after the save")
    status, sty = srv.json("GET", "/api/style")
    check(any(p["name"] == "sparkle" and p["kind"] == "boolean" for p in sty["params"]),
          "a save re-runs, and the panel gets the new parameter")
    lines = text.split("\n")
    at = next(i for i, l in enumerate(lines) if "local function plates(ctx)" in l)
    lines.insert(at + 1, '  error("the plates are broken")')
    with open(style, "w") as f:
        f.write("\n".join(lines))
    st = srv.wait(lambda st: st["error"] and st["error"]["gen"] > 2, "the broken run")
    check(("mystyle.lua:%d:" % (at + 2)) in st["error"]["text"] and "the plates are broken" in st["error"]["text"],
          "the style's error names its file and line: %s" % st["error"]["text"][:200])
    check(st["shown"] == 2, "the last good ship stays shown (%d)" % st["shown"])
    status, _ = srv.request("GET", "/out/view.glb")
    check(status == 200, "and its glb is still served (%s)" % status)
    with open(style, "w") as f:
        f.write(text)
    st = srv.wait(lambda st: st["shown"] > 2, "the mended style's ship")
    with open(PLATE) as f:
        plate = f.read()
    with open(frame, "w") as f:
        f.write(plate + "\n")
    after = srv.wait(lambda now: now["shown"] > st["shown"], "the run after the frame's save")
    check(after["shown"] > st["shown"], "a saved frame runs again (ship %d, then %d)" % (st["shown"], after["shown"]))
finally:
    rc = srv.stop()
    check(rc == 0, "Ctrl-C stops the second server with status 0 (got %s)" % rc)
    check(srv.leftovers() == [], "its temporary folder is gone too")
    srv.close()


# -- Ctrl-C in the middle of a run: the run ends with the server, nothing is left
def runs_of(tmp):
    """The processes whose command line names the server's folder: its runs."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                if tmp.encode() in f.read():
                    found.append(int(pid))
        except OSError:
            pass
    return found


srv = Server(NURNIE, "imperial", os.path.join(SRC, "examples/frames/destroyer.json"), "--threads", "1")
try:
    st = srv.wait(lambda st: (st["running"] and st["progress"] > 0) or st["shown"], "the destroyer's progress")
    running = runs_of(srv.tmp)
    check(st["shown"] == 0 and running and 0 < st["progress"] < 1,
          "the destroyer is being made (%d processes), its progress followed (%.2f)" % (len(running), st["progress"]))
    first = st["running"]
    status, r = srv.run(seed=2)
    st = srv.wait(lambda st: st["running"] == r["gen"] or st["shown"], "the newer run to start")
    now, end = runs_of(srv.tmp), time.time() + 30
    while len(now) != 1 and time.time() < end:  # the new run between its fork and its exec
        time.sleep(0.02)
        now = runs_of(srv.tmp)
    check(st["running"] == r["gen"] and st["shown"] == 0 and len(now) == 1 and now != running,
          "a newer request cancels the running one (run %d ended unshown, run %d the only one)" % (first, r["gen"]))
finally:
    rc = srv.stop()
    check(rc == 0, "Ctrl-C during a run stops the server with status 0 (got %s)" % rc)
    time.sleep(0.1)
    check(runs_of(srv.tmp) == [], "and no run outlives it: %s" % runs_of(srv.tmp))
    check(srv.leftovers() == [], "nothing is left in its TMPDIR: %s" % srv.leftovers())
    srv.close()

sys.exit(1 if failures else 0)
