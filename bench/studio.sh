#!/bin/sh
# The studio (nurnie serve) in headless Chromium: from a slider moved to the
# new ship on screen, for the plate and the destroyer in imperial, three times
# each (the time includes the page's quarter-second wait after a change, the
# run, the glb's transfer and its placements made into InstancedMeshes).
# Skipped without Chromium, chromium-driver or python3-selenium.
#   sh bench/studio.sh NURNIE SRC
nurnie=${1:-./build/nurnie}
src=${2:-.}
PY=""
for p in /usr/bin/python3 python3; do
  if "$p" -c "import selenium" 2>/dev/null; then PY=$p; break; fi
done
if [ -z "$PY" ] || [ ! -x /usr/bin/chromium ] || [ ! -x /usr/bin/chromedriver ]; then
  echo "studio: skipped (no chromium, chromium-driver or python3-selenium: make deps-browser)"
  exit 0
fi
"$PY" "$src/tests/tools/studio_browser.py" bench "$nurnie" "$src"
rc=$?
[ $rc -eq 77 ] && exit 0
exit $rc
