# The studio's page in a real browser (tests/tools/studio_browser.py): headless
# Chromium driven through chromium-driver with python3-selenium. The page loads
# with the token; the canvas shows the ship (the screenshot is not blank) in the
# style's colours; the panel has the style's params; moving a slider re-runs and
# the statistics change; the next seed gives a different ship; a value out of
# range is refused in the page; a broken style shows its error with file and
# line while the last ship stays. Skipped (77) only where Chromium,
# chromium-driver or selenium is absent (make deps-browser installs them).
# NN_STUDIO_SHOT=FILE also writes the gallery's picture of the studio there.
. "$(dirname "$0")/lib.sh"

[ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ] || skip "no chromium or chromium-driver (make deps-browser)"
[ -f /usr/share/javascript/three/build/three.min.js ] || skip "no libjs-three (make deps)"
# Debian's selenium is for Debian's python3, which another python3 on PATH may not be.
PY=""
for p in /usr/bin/python3 python3; do
  if "$p" -c "import selenium" 2>/dev/null; then PY=$p; break; fi
done
[ -n "$PY" ] || skip "no python3-selenium (make deps-browser)"

"$PY" "$NN_TESTS/tools/studio_browser.py" test "$NURNIE" "$NN_SRC" "$WORK" > "$WORK/browser" 2>&1
rc=$?
cat "$WORK/browser"
[ $rc -eq 77 ] && skip "$(tail -1 "$WORK/browser")"
n_ok=$(grep -c '^ok:' "$WORK/browser")
grep '^FAIL:' "$WORK/browser" | while read -r line; do fail "${line#FAIL: }"; done
[ $rc -eq 0 ] && [ "$n_ok" -ge 14 ] && pass "studio_browser.py: $n_ok checks" || fail "studio_browser.py: status $rc, $n_ok checks passed"
finish
