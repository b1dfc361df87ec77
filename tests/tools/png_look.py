"""What a preview PNG shows, for tests/cli/test_preview_look.sh.

  png_look.py span PNG          the share of the width and of the height that the
                                pixels other than the background (250, 250, 250) span
  png_look.py diff A B [X Y]    how far two pictures of one size are apart: the mean
                                difference of a channel (0..255) and the share of
                                the pixels off by more than 32 in some channel; with
                                X Y, B against the window of A at (X, Y) of B's size
                                (a thumbnail of a contact sheet)
  png_look.py hue PNG H S       every pixel inside the drawing (its 3x3 neighbourhood
                                drawn) within 15 degrees of hue H with saturation >= S;
                                exit 1 naming the first that is not

The renderer writes plain 8-bit RGB PNGs, which png_pair.py's reader (zlib and
the five filters) reads: there is no PIL on the test machines."""
import colorsys
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import png_pair  # noqa: E402

BG = (250, 250, 250)


def read_png(path):
    """Width, height and rows of (r, g, b) pixels, by png_pair's reader."""
    w, h, rows = png_pair.read_png(path)
    return w, h, [[tuple(r[3 * x:3 * x + 3]) for x in range(w)] for r in rows]


def diff(a, b, x0=0, y0=0):
    (wa, ha, ra), (w, h, rb) = read_png(a), read_png(b)
    if (x0, y0) == (0, 0) and (w, h) != (wa, ha):
        sys.exit(f"{b}: {w}x{h}, not {wa}x{ha} as {a}")
    if x0 + w > wa or y0 + h > ha:
        sys.exit(f"{b}: {w}x{h} at ({x0}, {y0}) is not inside {a}'s {wa}x{ha}")
    total, off = 0, 0
    for y in range(h):
        for pa, pb in zip(ra[y0 + y][x0:x0 + w], rb[y]):
            d = [abs(pa[k] - pb[k]) for k in range(3)]
            total += sum(d)
            off += max(d) > 32
    print(f"{total / (3 * w * h):.3f} {off / (w * h):.5f}")


def main():
    what, path = sys.argv[1], sys.argv[2]
    if what == "diff":
        diff(path, sys.argv[3], *(int(v) for v in sys.argv[4:6]))
        return
    w, h, rows = read_png(path)
    drawn = [(x, y) for y in range(h) for x in range(w) if rows[y][x] != BG]
    if what == "span":
        if not drawn:
            print("0 0")
            return
        xs, ys = [p[0] for p in drawn], [p[1] for p in drawn]
        print(f"{(max(xs) - min(xs) + 1) / w:.3f} {(max(ys) - min(ys) + 1) / h:.3f}")
        return
    want, min_sat, inside = float(sys.argv[3]), float(sys.argv[4]), 0
    for x, y in drawn:
        if not all(0 <= x + dx < w and 0 <= y + dy < h and rows[y + dy][x + dx] != BG
                   for dx in (-1, 0, 1) for dy in (-1, 0, 1)):
            continue
        inside += 1
        r, g, b = rows[y][x]
        hue, sat, _ = colorsys.rgb_to_hsv(r / 255, g / 255, b / 255)
        off = abs((hue * 360 - want + 180) % 360 - 180)
        if off > 15 or sat < min_sat:
            sys.exit(f"{path}: pixel ({x}, {y}) is {r} {g} {b}: hue {hue * 360:.1f} (want {want:.1f}), "
                     f"saturation {sat:.2f}")
    if inside < w * h // 20:
        sys.exit(f"{path}: only {inside} pixels inside the drawing")
    print(f"{inside} pixels inside")


main()
