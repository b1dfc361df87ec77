#!/bin/sh
# The golden checksums: every example frame x built-in style x output form
# (obj with its mtl, glb, ply, glb --instances) at seeds 1 and 2, one line each:
#   FRAME STYLE SEED FORM SHA256
# tests/data/golden.txt holds them; tests/cli/test_golden.sh compares.
#
#   sh tests/tools/golden.sh NURNIE [full|quick] > lines
#
# full: all 32 runs of each form (128 runs). quick: each (frame, style, seed)
# once, in a form that turns with them, so that every form is met on every
# frame and every style in 32 runs (what ctest checks in the plain build).
# seed1: quick's runs of seed 1 alone, 16 runs in which every form is met four
# times (what the sanitizer build checks: its runs are several times slower).
# After a change of output on purpose:
#   sh tests/tools/golden.sh build/nurnie full > tests/data/golden.txt
set -eu
NURNIE=$1
MODE=${2:-full}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-golden.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
FORMS="obj glb ply glbi"

sum() { sha256sum "$1" | cut -d' ' -f1; }
i=0
for frame in "$SRC"/examples/frames/*.json; do
  f=$(basename "$frame" .json)
  for style in "$SRC"/scripts/styles/*.lua; do
    s=$(basename "$style" .lua)
    for seed in 1 2; do
      [ "$MODE" = seed1 ] && [ "$seed" -ne 1 ] && continue
      n=0
      for form in $FORMS; do
        n=$((n + 1))
        if [ "$MODE" != full ] && [ $(( (i + seed) % 4 + 1 )) -ne "$n" ]; then continue; fi
        case $form in
          obj) out="$WORK/x.obj"; extra="" ;;
          glb) out="$WORK/x.glb"; extra="" ;;
          ply) out="$WORK/x.ply"; extra="" ;;
          glbi) out="$WORK/x.glb"; extra="--instances" ;;
        esac
        # shellcheck disable=SC2086
        "$NURNIE" run "$s" "$frame" --seed "$seed" -o "$out" -q $extra ||
          { echo "golden: $f $s seed $seed $form: the run failed" >&2; exit 1; }
        echo "$f $s $seed $form $(sum "$out")"
        [ "$form" = obj ] && echo "$f $s $seed mtl $(sum "$WORK/x.mtl")"
        rm -f "$WORK"/x.*
      done
    done
    i=$((i + 1))
  done
done
