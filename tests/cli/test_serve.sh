# nurnie serve, the studio's server, over raw sockets (tests/tools/serve_hostile.py):
# the token (403 without it, or with a wrong one), no path of a request into the
# file system (../ and encoded traversal: 404), values checked with the style's
# ranges (huge, NaN, unknown: 400 with the message), 1,000 rapid requests, a body
# of 100 MB (413, unread), slow clients, a newer run cancelling the one running,
# the studio's OBJ, ply and glb the same bytes as nurnie run's, a saved style or frame
# running again, a broken one's error with its file and line while the last ship
# stays, and Ctrl-C stopping it with status 0, nothing left in its TMPDIR (under
# the sanitizers: no leak, no error). The browser's half is test_studio.sh.
. "$(dirname "$0")/lib.sh"

command -v python3 >/dev/null || skip "no python3"
[ -f /usr/share/javascript/three/build/three.min.js ] || skip "no libjs-three (make deps)"

expect_exit 0 "serve --help" -- "$NURNIE" serve --help
grep -q -- "--port" "$WORK/out" && pass "serve --help lists its options" || fail "serve --help: $(cat "$WORK/out")"
# every option of serve --help is in docs/studio.md
for flag in $(grep -o -- '--[a-z][a-z-]*' "$WORK/out" | sort -u); do
  grep -qF -- "$flag" "$NN_SRC/docs/studio.md" || fail "docs/studio.md does not mention $flag"
done
grep -qF "nurnie serve" "$NN_SRC/README.md" && pass "the README names nurnie serve" || fail "README: no nurnie serve"
expect_exit 2 "serve without a frame" -- "$NURNIE" serve imperial
expect_exit 2 "serve with a missing frame" -- "$NURNIE" serve imperial "$WORK/none.json" --port 0
grep -q "no such frame" "$WORK/err" && pass "a missing frame is named" || fail "missing frame: $(cat "$WORK/err")"
expect_exit 2 "serve with a bad port" -- "$NURNIE" serve imperial "$FRAMES/plate.json" --port 70000
expect_exit 2 "serve with an unknown option" -- "$NURNIE" serve imperial "$FRAMES/plate.json" --bogus
expect_exit 1 "serve on an address that is not one" -- "$NURNIE" serve imperial "$FRAMES/plate.json" --port 0 --listen nowhere
grep -q "not an IPv4 or IPv6 address" "$WORK/err" && pass "a bad --listen is named" || fail "--listen: $(cat "$WORK/err")"

# How the server follows a run: NURNIE_PROGRESS_FD=N sends its progress to
# descriptor N as "LABEL FRACTION" lines, terminal or not, and none to stderr.
NURNIE_PROGRESS_FD=3 "$NURNIE" run imperial "$FRAMES/destroyer.json" -o "$WORK/d.glb" --instances \
  3> "$WORK/progress" 2> "$WORK/err" || fail "a run with NURNIE_PROGRESS_FD: $(cat "$WORK/err")"
awk '$1 == "nurnie" && $2 >= 0 && $2 <= 1 { n++ } END { exit !(n >= 1 && n == NR) }' "$WORK/progress" &&
  ! grep -q '%' "$WORK/err" && pass "NURNIE_PROGRESS_FD gets $(wc -l < "$WORK/progress") progress lines, stderr none" ||
  fail "NURNIE_PROGRESS_FD: $(head -3 "$WORK/progress"); stderr: $(cat "$WORK/err")"
NURNIE_PROGRESS_FD=3 "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/p.obj" -q 3> "$WORK/progress" ||
  fail "a quiet run with NURNIE_PROGRESS_FD"
[ ! -s "$WORK/progress" ] && pass "-q sends no progress lines either" || fail "-q: $(head -3 "$WORK/progress")"

python3 "$NN_TESTS/tools/serve_hostile.py" "$NURNIE" "$NN_SRC" "$WORK" > "$WORK/hostile" 2>&1
rc=$?
cat "$WORK/hostile"
n_ok=$(grep -c '^ok:' "$WORK/hostile")
grep '^FAIL:' "$WORK/hostile" | while read -r line; do fail "${line#FAIL: }"; done
[ $rc -eq 0 ] && [ "$n_ok" -ge 90 ] && pass "serve_hostile.py: $n_ok checks" || fail "serve_hostile.py: status $rc, $n_ok checks passed"
finish
