"""The studio's page in a real browser: headless Chromium, driven through
chromium-driver with python3-selenium.

    studio_browser.py test NURNIE SRC WORK    the checks of tests/cli/test_studio.sh
    studio_browser.py shot NURNIE SRC OUT.png the gallery's picture of the studio
    studio_browser.py bench NURNIE SRC        slider moved to new ship on screen

Prints "ok: ..." or "FAIL: ..." per check (test), and exits 77 when there is
no Chromium, chromium-driver or selenium, 1 when a check failed. With
NN_STUDIO_SHOT=FILE in the environment, `test` also writes the gallery's
picture there. Pixels are read from the browser's own screenshots (PNG,
decoded here: no PIL on the test machines).
"""
import colorsys
import hashlib
import os
import shutil
import struct
import sys
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_server import Server  # noqa: E402

CHROMIUM = os.environ.get("NN_CHROMIUM", "/usr/bin/chromium")
DRIVER = os.environ.get("NN_CHROMEDRIVER", "/usr/bin/chromedriver")
BACKGROUND = (0x2B, 0x2F, 0x38)  # the view's background (studio.js)
# The test style's plate colour (sRGB, as a style gives it): an orange that
# nothing else in the page or the plates style is.
ORANGE = (0.85, 0.35, 0.1)

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
except ImportError:
    print("skipped: no python3-selenium")
    sys.exit(77)
if not (os.access(CHROMIUM, os.X_OK) and os.access(DRIVER, os.X_OK)):
    print("skipped: no chromium or chromium-driver (make deps-browser)")
    sys.exit(77)

failures = 0


def check(cond, what):
    global failures
    if not cond:
        failures += 1
    print(("ok: " if cond else "FAIL: ") + what)
    sys.stdout.flush()
    return cond


def browser(width=1400, height=900):
    o = webdriver.ChromeOptions()
    o.binary_location = CHROMIUM
    # WebGL without a GPU: SwiftShader, which Chromium only uses when asked
    for a in ["--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--use-angle=swiftshader",
              "--enable-unsafe-swiftshader", "--window-size=%d,%d" % (width, height), "--hide-scrollbars"]:
        o.add_argument(a)
    return webdriver.Chrome(service=Service(DRIVER), options=o)


def wait(d, script, what, limit=600):
    """Until the page's script is true; `limit` seconds is a backstop against
    a hang, not a measure."""
    end = time.time() + limit
    while time.time() < end:
        v = d.execute_script(script)
        if v:
            return v
        time.sleep(0.05)
    raise RuntimeError("timed out waiting for " + what)


def shown_after(d, gen, limit=600):
    """Until a ship newer than gen is on screen, drawn."""
    return wait(d, "var s = window.studio; return s && s.shown > %d && !s.loading && s.shown" % gen,
                "a ship after %d" % gen, limit)


# ---- PNG ----

def pixels(png):
    """(width, height, RGB rows) of a PNG of 8-bit RGB or RGBA."""
    at, idat = 8, b""
    while at < len(png):
        n, kind = struct.unpack(">I4s", png[at:at + 8])
        body = png[at + 8:at + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, lace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and lace == 0, "an 8-bit RGB(A) PNG"
        elif kind == b"IDAT":
            idat += body
        at += 12 + n
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(idat), bpp * w
    prev, rows = bytearray(stride), []
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((a + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b, c = prev[i], prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line) if bpp == 3 else bytes(v for i, v in enumerate(line) if i % 4 != 3))
        prev = line
    return w, h, rows


def look(png, hue=None):
    """The share of the pixels that are not the background, and the share
    within 15 degrees of hue (0..1) with saturation >= 0.35."""
    w, h, rows = pixels(png)
    drawn = near = 0
    for r in rows:
        for x in range(0, 3 * w, 3):
            px = (r[x], r[x + 1], r[x + 2])
            if max(abs(px[k] - BACKGROUND[k]) for k in range(3)) > 12:
                drawn += 1
                if hue is not None:
                    hh, s, v = colorsys.rgb_to_hsv(*(c / 255 for c in px))
                    if s >= 0.35 and v > 0.1 and min(abs(hh - hue), 1 - abs(hh - hue)) <= 15 / 360:
                        near += 1
    return drawn / (w * h), near / (w * h)


def canvas_png(d):
    return d.find_element(By.CSS_SELECTOR, "#view canvas").screenshot_as_png


def glb_sha(srv):
    status, data = srv.request("GET", "/out/view.glb")
    return hashlib.sha1(data).hexdigest() if status == 200 else None


def stat(d, name):
    return d.execute_script("var e = document.querySelector('#stat-%s td:last-child'); return e && e.textContent"
                            % name)


def slider(d, name, k=0):
    return d.find_elements(By.CSS_SELECTOR, '.param[data-name="%s"] input[type=range]' % name)[k]


def move_slider(d, name, share, k=0):
    """A click on the slider, `share` of the way along it: as a user moves it."""
    el = slider(d, name, k)
    w = el.size["width"]
    ActionChains(d).move_to_element_with_offset(el, int((share - 0.5) * (w - 16)), 0).click().perform()


# ---- the test ----

def test_style(src, work):
    """plates, with its plates in ORANGE: a colour to look for on screen."""
    path = os.path.join(work, "mystyle.lua")
    with open(os.path.join(src, "scripts/styles/plates.lua")) as f:
        text = f.read()
    text = text.replace("  phases = {", "  materials = { plate = { %g, %g, %g } },\n  phases = {" % ORANGE, 1)
    with open(path, "w") as f:
        f.write(text)
    return path, text


def run_test(nurnie, src, work):
    style, text = test_style(src, work)
    frame = os.path.join(src, "examples/frames/plate.json")
    srv = Server(nurnie, style, frame)
    d = browser()
    try:
        d.get(srv.url)
        gen = shown_after(d, 0)
        check(d.title == "nurnie studio" and gen >= 1, "the page loads with the token and shows ship %d" % gen)
        names = d.execute_script("return Array.from(document.querySelectorAll('.param')).map(e => e.dataset.name)")
        check(names == ["cell", "depth", "height", "inset", "primitive_chance"], "the panel has the style's params: %s"
              % names)
        check(len(d.find_elements(By.CSS_SELECTOR, '.param[data-name="height"] input[type=range]')) == 2,
              "a range parameter has two sliders")
        hue = colorsys.rgb_to_hsv(*ORANGE)[0]
        drawn, orange = look(canvas_png(d), hue)
        check(drawn > 0.05, "the canvas shows the ship: %.1f%% of it drawn" % (100 * drawn))
        check(orange > 0.01, "in the style's colour: %.1f%% of the canvas its orange" % (100 * orange))
        layout = d.execute_script("var i = document.getElementById('layout-img'); return i.complete && i.naturalWidth")
        check(layout and layout > 0, "the layout is shown as a second view (%s px wide)" % layout)

        # a slider moved: a re-run, and the statistics change
        tri0, sha0 = stat(d, "triangles"), glb_sha(srv)
        move_slider(d, "primitive_chance", 0.95)
        gen2 = shown_after(d, gen)
        wait(d, "return document.querySelector('#stat-triangles td:last-child').textContent != %r" % tri0,
             "the statistics", 60)
        tri1 = stat(d, "triangles")
        value = d.execute_script("return window.studio.lastState.values.primitive_chance")
        check(gen2 > gen and tri1 != tri0, "moving a slider re-runs (ship %d, primitive_chance %s): triangles %s -> %s"
              % (gen2, value, tri0, tri1))

        # the next seed: another ship
        seed = int(d.find_element(By.ID, "seed").get_attribute("value"))
        d.find_element(By.ID, "seed-next").click()
        gen3 = shown_after(d, gen2)
        st = srv.state()
        sha3 = glb_sha(srv)
        check(st["shown_seed"] == seed + 1 and sha3 not in (sha0, None), "the next seed (%d) gives a different ship"
              % st["shown_seed"])
        d.find_element(By.ID, "seed-prev").click()
        gen4 = shown_after(d, gen3)
        check(srv.state()["shown_seed"] == seed, "and the previous seed goes back (ship %d)" % gen4)

        # a value the run refuses is answered in the page, nothing runs
        field = d.find_element(By.CSS_SELECTOR, '.param[data-name="cell"] input[type=number]')
        field.clear()
        field.send_keys("1e300\n")
        msg = wait(d, "return window.studio.inputError", "the refusal", 60)
        check("out of range" in msg, "a value out of range is refused in the page: %s" % msg)
        req0 = d.execute_script("return window.studio.request")
        field.clear()
        field.send_keys("8\n")
        wait(d, "return !window.studio.inputError && window.studio.request > %d" % req0, "the refusal to go", 60)

        # a broken style: its error, with file and line; the last ship stays
        before = wait(d, "var s = window.studio; return s.shown >= s.request && !s.loading && s.shown",
                      "the ship of cell 8")
        lines = text.split("\n")
        at = next(i for i, line in enumerate(lines) if "local function plates(ctx)" in line)
        lines.insert(at + 1, '  error("the plates are broken")')
        with open(style, "w") as f:
            f.write("\n".join(lines))
        wait(d, "return window.studio.errorShown", "the error in the page")
        shown = d.find_element(By.ID, "error-text").text
        check(("mystyle.lua:%d:" % (at + 2)) in shown and "the plates are broken" in shown,
              "a broken style shows its error with file and line: %s" % shown.split("\n")[0][:160])
        drawn, orange = look(canvas_png(d), hue)
        now = d.execute_script("return window.studio.shown")
        check(now == before and drawn > 0.05 and orange > 0.01,
              "while the last ship stays (ship %d, then %d; %.1f%% drawn, %.1f%% orange)"
              % (before, now, 100 * drawn, 100 * orange))
        with open(style, "w") as f:
            f.write(text)
        fixed = shown_after(d, before)
        wait(d, "return !window.studio.errorShown", "the error to go", 60)
        check(True, "the fixed style's ship (%d) takes the error away" % fixed)
        # (the refused value's 400 is the one expected)
        logs = [e for e in d.get_log("browser") if e["level"] == "SEVERE" and "/api/run" not in e["message"]]
        check(not logs, "no error in the browser's console: %s" % logs[:3])
    finally:
        d.quit()
        rc = srv.stop()
        check(rc == 0, "Ctrl-C stops the server (status %s)" % rc)
        srv.close()
    shot = os.environ.get("NN_STUDIO_SHOT")
    if shot:
        make_shot(nurnie, src, shot)


def make_shot(nurnie, src, out):
    """The gallery's picture: the destroyer in imperial, seed 7."""
    srv = Server(nurnie, "imperial", os.path.join(src, "examples/frames/destroyer.json"), "--seed", "7")
    d = browser(1600, 1000)
    try:
        d.get(srv.url)
        shown_after(d, 0)
        time.sleep(1)  # the layout's image
        d.save_screenshot(out)
        print("wrote " + out)
    finally:
        d.quit()
        srv.stop()
        srv.close()


# ---- the bench ----

def run_bench(nurnie, src):
    """From a click on a slider to the new ship drawn, three times each."""
    cases = [("plate", "examples/frames/plate.json", "cuboid_fraction"),
             ("destroyer", "examples/frames/destroyer.json", "cuboid_fraction")]
    print("studio: from a slider moved to the new ship on screen (imperial, headless Chromium, SwiftShader)")
    for name, frame, param in cases:
        srv = Server(nurnie, "imperial", os.path.join(src, frame), "-q")
        d = browser()
        try:
            d.get(srv.url)
            t0 = time.time()
            gen = shown_after(d, 0)
            first = time.time() - t0
            times, parts = [], []
            for share in (0.2, 0.6, 0.35):
                t0 = time.time()
                move_slider(d, param, share)
                gen = shown_after(d, gen)
                # on screen: the page's next animation frame has come
                wait(d, "return window.studio.onScreen >= %d" % gen, "the frame", 600)
                times.append(time.time() - t0)
                tm = d.execute_script("return window.studio.timing")
                parts.append((tm["onScreen"], tm["seen"], srv.state()["shown_seconds"], tm["load"], tm["place"],
                              tm["draw"]))
            tris = stat(d, "triangles")
            mid = sorted(range(3), key=lambda i: times[i])[1]
            print("  %-10s %12s triangles  first ship %5.2f s  slider to ship: median %5.2f s (%s)"
                  % (name, tris, first, times[mid], ", ".join("%.2f" % t for t in times)))
            print("  %-10s of the median, in the page: %.2f s from the change to the ship drawn: %.2f s to the"
                  " run's end seen (its run %.2f s), glb fetched and parsed %.2f s, placements %.2f s, drawn %.2f s"
                  % ("", *parts[mid]))
        finally:
            d.quit()
            srv.stop()
            srv.close()


def main():
    mode = sys.argv[1]
    if mode == "test":
        run_test(sys.argv[2], sys.argv[3], sys.argv[4])
    elif mode == "shot":
        make_shot(sys.argv[2], sys.argv[3], sys.argv[4])
    elif mode == "bench":
        run_bench(sys.argv[2], sys.argv[3])
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
