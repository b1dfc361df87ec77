#!/bin/sh
# make.sh [NURNIE]: re-makes the pictures of the walk-through in
# docs/styles.md from the code blocks on that page (run from anywhere; NURNIE
# defaults to build/nurnie). Each step is run on docs/guide/hull.json with the
# default seed and rendered at 900x600 — what `--preview` shows, smaller.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nurnie=${1:-$here/../../build/nurnie}
work=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-guide.XXXXXX")
trap 'rm -rf "$work"' EXIT
sh "$here/extract.sh" "$here/../styles.md" "$work"
for n in 1 2 3 4; do
  "$nurnie" run "$work/step-$n/ships/hangar.lua" "$here/hull.json" -o "$work/step$n.obj" -q
  "$nurnie" render "$work/step$n.obj" -o "$here/step$n.png" --size 900x600
  echo "wrote $here/step$n.png"
done
