# `make install` puts nurnie, its scripts, rules and kitbash under a prefix, and
# the installed program finds them there, from any folder: the built-in styles
# (imperial, and steampunk with its own rules and parts) and a user's pack
# (--pack) run as the build tree's program runs them.
. "$(dirname "$0")/lib.sh"
unset NURNIE_PATH

build=$(dirname "$NURNIE")
cmake --install "$build" --prefix "$WORK/prefix" >/dev/null || { fail "cmake --install"; finish; }
inst="$WORK/prefix/bin/nurnie"
[ -x "$inst" ] || fail "no bin/nurnie"
for d in scripts/nurnie scripts/styles rules kitbash web; do
  [ -d "$WORK/prefix/share/nurnie/$d" ] || fail "no share/nurnie/$d"
done
"$inst" --version > "$WORK/version"
grep -qF "$WORK/prefix/share/nurnie" "$WORK/version" && pass "installed nurnie uses its own share/nurnie" ||
  fail "installed nurnie reads scripts from: $(cat "$WORK/version")"
mkdir -p "$WORK/elsewhere"
cp "$FRAMES/trench.json" "$WORK/elsewhere/"
( cd "$WORK/elsewhere" && "$inst" run plates trench.json -q ) || fail "installed run"
[ -s "$WORK/elsewhere/trench.obj" ] && pass "installed nurnie runs a built-in style from another folder" || fail "no output"

# From another folder again, found on PATH as a user runs it: two built-in
# styles, and a pack of the tests copied to a folder of the user's (its rule,
# its style and its part, which the style asserts is in the library). Each
# gives the bytes the build tree's program gives for the same run.
cat >"$WORK/elsewhere/pair.json" <<'EOF'
{ "nurnie_frame": 1, "name": "pair", "symmetry": "x", "nodes": [
  { "name": "left",  "origin": [-20, 0, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12] },
  { "name": "right", "origin": [8, 0, 0],   "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12] } ] }
EOF
[ "$(PATH="$WORK/prefix/bin:$PATH" command -v nurnie)" = "$inst" ] || fail "PATH finds another nurnie first"
mkdir -p "$WORK/mypacks"
cp -R "$NN_TESTS/data/packs/fullpack" "$WORK/mypacks/"
for style in imperial steampunk fullpack.finned; do
  pack=""; [ "$style" = fullpack.finned ] && pack="--pack $WORK/mypacks"
  mkdir -p "$WORK/elsewhere/$style" "$WORK/tree/$style"
  # $pack: two words or none
  if ! (cd "$WORK/elsewhere" && PATH="$WORK/prefix/bin:$PATH" nurnie run "$style" pair.json -o "$style/ship.obj" \
      --seed 3 -q $pack --stats-json "$style/stats.json") 2>"$WORK/err"; then
    fail "installed $style from another folder: $(head -c 300 "$WORK/err")"
    continue
  fi
  "$NURNIE" run "$style" "$WORK/elsewhere/pair.json" -o "$WORK/tree/$style/ship.obj" --seed 3 -q $pack ||
    fail "$style from the build tree"
  tris=$(sed -n 's/.*"triangles": \([0-9]*\).*/\1/p' "$WORK/elsewhere/$style/stats.json" | head -n 1)
  [ "${tris:-0}" -gt 0 ] && cmp -s "$WORK/elsewhere/$style/ship.obj" "$WORK/tree/$style/ship.obj" &&
    cmp -s "$WORK/elsewhere/$style/ship.mtl" "$WORK/tree/$style/ship.mtl" &&
    pass "installed $style from another folder: $tris triangles, the build tree's bytes" ||
    fail "installed $style: ${tris:-no} triangles, or not the build tree's bytes"
done
grep -q '"steampunk\.[a-z]*": [1-9]' "$WORK/elsewhere/steampunk/stats.json" && pass "installed steampunk applies its own rules" ||
  fail "installed steampunk applied no steampunk rule"
grep -q '"fullpack.fins": [1-9]' "$WORK/elsewhere/fullpack.finned/stats.json" && pass "a user's pack's rule applies, by --pack" ||
  fail "the pack's rule did not apply: $(cat "$WORK/elsewhere/fullpack.finned/stats.json")"
# The installed studio serves its own page from share/nurnie/web and three.js
# from Debian's libjs-three, where it lies (never a copy of our own).
if [ -f /usr/share/javascript/three/build/three.min.js ] && command -v python3 >/dev/null; then
  ( cd "$WORK/elsewhere" && python3 - "$inst" "$NN_TESTS/tools" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
from studio_server import Server
srv = Server(sys.argv[1], "plates", "trench.json")
try:
    got = [srv.request("GET", p)[0] for p in ["/", "/studio.js", "/three/three.min.js", "/three/GLTFLoader.js"]]
    srv.wait(lambda st: st["shown"] >= 1, "the first ship")
finally:
    rc = srv.stop()
    srv.close()
sys.exit(0 if got == [200] * 4 and rc == 0 else "installed studio: %s, status %s" % (got, rc))
PY
  ) > "$WORK/serve.log" 2>&1 && pass "the installed studio serves its page, three.js and a ship" ||
    fail "installed nurnie serve: $(cat "$WORK/serve.log")"
fi
finish
