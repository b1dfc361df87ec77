# Approximate symmetry (paper §2.1.3) at its limit: with every symmetry
# parameter at 1 (symmetric_split, symmetric_nurnie) each mirror pair's
# geometry is exactly mirror-identical — the faces of a node, reflected in the
# frame's plane, are its partner's (tests/tools/mirrorcheck.py) — on every
# example frame with a symmetry plane and some generators' frames, for every
# built-in style, over many seeds. With symmetric_nurnie at 0 the check must
# fail: it would not see a side that differs otherwise.
. "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null 2>&1 || skip "no python3 for the checker"
CHECK="$NN_TESTS/tools/mirrorcheck.py"


# Large cells and no rivets keep the meshes (and the checker's time) small;
# 8 seeds on every frame, each with the next style in turn (every style twice
# a frame), the sanitizers a couple.
SEEDS="1 2 3 4 5 6 7 8"
[ "${NN_SANITIZED:-OFF}" = ON ] && SEEDS="1 2"
BASE="cell=48 rivet_spacing=0 symmetric_split=1"

# sets_for STYLE NURNIE: the --set arguments for the style. A style of the
# pipeline's (it takes symmetric_nurnie) gets them all; one of its own (plates)
# only its cell.
sets_for() {
  if grep -q "pipeline" "$1"; then
    for kv in $BASE "symmetric_nurnie=$2"; do printf ' --set %s' "$kv"; done
  else
    printf ' --set cell=48'
  fi
}

# mirrored STYLE FRAME SEED NURNIE: runs the style and checks its pairs;
# status 0 when they are mirror-identical. The checker's report in $WORK/check.
mirrored() {
  # shellcheck disable=SC2046
  "$NURNIE" run "$1" "$2" -o "$WORK/m.obj" -q --seed "$3" --dump-layout "$WORK/m.json" $(sets_for "$1" "$4") \
    > "$WORK/run" 2>&1 || { echo "the run failed: $(head -c 300 "$WORK/run")" > "$WORK/check"; return 2; }
  python3 "$CHECK" "$WORK/m.obj" "$WORK/m.json" "$2" > "$WORK/check" 2>&1
}

at_least 4 "built-in styles" "$NN_SRC"/scripts/styles/*.lua
at_least 3 "example frames" "$FRAMES"/*.json
frames=""
for f in "$FRAMES"/*.json; do
  grep -q '"symmetry": *"[xyz]"' "$f" && frames="$frames $f"
done
[ -n "$frames" ] || fail "no example frame has a symmetry plane"
# Two generators' frames (each run once, by every style).
for gen in corvette fighter; do
  "$NURNIE" frame "$gen" --seed 5 -o "$WORK/$gen.json" > "$WORK/out" 2>&1 &&
    frames="$frames $WORK/$gen.json" || fail "nurnie frame $gen --seed 5: $(head -c 300 "$WORK/out")"
done

# Seed s runs the s-th style (cycling): over the 12 seeds every style runs on
# every frame, three seeds each (NN_MIRROR_ALL=1: every style every seed, four
# times the work).
styles=""
for style in "$NN_SRC"/scripts/styles/*.lua; do styles="$styles $style"; done
nstyles=$(echo $styles | wc -w)
for frame in $frames; do
  fname=$(basename "$frame" .json)
  before=$(failures)
  seeds=$SEEDS
  case "$fname" in corvette|fighter) seeds=1 ;; esac
  for seed in $seeds; do
    k=0
    for style in $styles; do
      k=$((k + 1))
      [ "${NN_MIRROR_ALL:-0}" = 1 ] || [ $(((seed - 1) % nstyles + 1)) -eq "$k" ] || [ "$seeds" = 1 ] || continue
      mirrored "$style" "$frame" "$seed" 1 ||
        fail "$(basename "$style" .lua) on $fname seed $seed: $(head -4 "$WORK/check")"
    done
  done
  pass_since "$before" "$fname: every pair mirror-identical (seeds $seeds)"
done

# The checker sees a side that differs: with the nurnies drawn independently
# on each side, the pairs are not mirror images.
for frame in "$FRAMES/cube.json" "$FRAMES/trench.json"; do
  if mirrored "$NN_SRC/scripts/styles/imperial.lua" "$frame" 1 0; then
    fail "$(basename "$frame"): symmetric_nurnie=0 passed the mirror check: $(head -1 "$WORK/check")"
  elif grep -q "^pairs [1-9][0-9]* faces [1-9][0-9]* unmatched [1-9]" "$WORK/check"; then
    pass "$(basename "$frame"): symmetric_nurnie=0 fails the mirror check ($(head -1 "$WORK/check"))"
  else
    fail "$(basename "$frame"): symmetric_nurnie=0: not the failure wanted: $(head -2 "$WORK/check")"
  fi
done

finish
