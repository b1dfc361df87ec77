# --preview renders the run from what it kept as it wrote it (the solids as
# placements of their shapes, the other faces as triangles): it never reads
# the output back, and it draws the same picture as nurnie render of the
# written file but for float rounding (like_image), whatever the format.
. "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null 2>&1 || skip "no python3"
command -v strace >/dev/null 2>&1 || skip "no strace"
strace -f -o /dev/null true 2>/dev/null || skip "strace cannot trace here"

# Under the sanitizers, whose job here is memory errors, not which file is
# opened or how alike two pictures are, only the instanced glb case and the
# expanded OBJ beside it run (the instanced preview and render, and the OBJ's
# writer and reader): each run and render of 1200x800 takes seconds there,
# and the plain build runs every case.
FIRST="obj glb" CASES='"obj --precision 1" "ply" "glb --instances"'
[ "${NN_SANITIZED:-OFF}" = ON ] && FIRST="" CASES='"glb --instances"'
# cube.json (coarse cells, for speed) has a mirror pair: a mirrored chunk's quads are split the other way in a glb.
for fmt in $FIRST; do
  # LeakSanitizer cannot run under ptrace: no leak check for the traced runs.
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" strace -f -e trace=open,openat -o "$WORK/trace-$fmt" \
    "$NURNIE" run imperial "$FRAMES/cube.json" -o "$WORK/s.$fmt" --seed 3 --set cell=24 -q --preview "$WORK/s-$fmt.png" ||
    fail "$fmt: run --preview"
  grep -F "/s.$fmt\"" "$WORK/trace-$fmt" | grep -q "O_RDONLY" &&
    fail "$fmt: --preview read s.$fmt back: $(grep -F "/s.$fmt\"" "$WORK/trace-$fmt" | grep O_RDONLY | head -1)" ||
    pass "$fmt: --preview does not read the output back"
  [ "$fmt" = obj ] && grep -F "/s.mtl\"" "$WORK/trace-$fmt" | grep -q "O_RDONLY" && fail "obj: --preview read s.mtl back"
  "$NURNIE" render "$WORK/s.$fmt" -o "$WORK/r-$fmt.png" -q || fail "$fmt: render"
  like_image "$WORK/r-$fmt.png" "$WORK/s-$fmt.png" > "$WORK/like" &&
    pass "$fmt: the preview is nurnie render of the file ($(cat "$WORK/like"))" ||
    fail "$fmt: the preview differs from nurnie render of the file ($(cat "$WORK/like"))"
done
# A coarser OBJ (--precision 1 moves the vertices), a ply and an instanced
# glb give render's picture too, and none of them is read back.
eval "set -- $CASES"
for case in "$@"; do
  set -- $case
  fmt=$1
  shift
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" strace -f -e trace=open,openat -o "$WORK/trace-c" \
    "$NURNIE" run imperial "$FRAMES/cube.json" -o "$WORK/c.$fmt" --seed 3 --set cell=24 -q "$@" --preview "$WORK/c.png" ||
    fail "$case: run --preview"
  grep -F "/c.$fmt\"" "$WORK/trace-c" | grep -q "O_RDONLY" && fail "$case: --preview read c.$fmt back" ||
    pass "$case: --preview does not read the output back"
  "$NURNIE" render "$WORK/c.$fmt" -o "$WORK/c-render.png" -q || fail "$case: render"
  like_image "$WORK/c-render.png" "$WORK/c.png" > "$WORK/like" &&
    pass "$case: the preview is nurnie render of the file ($(cat "$WORK/like"))" ||
    fail "$case: the preview differs from nurnie render of the file ($(cat "$WORK/like"))"
done
# nurnie render of that instanced glb (the last case) keeps its instances as
# placements: the picture of the same run written as an OBJ, every solid its faces.
"$NURNIE" run imperial "$FRAMES/cube.json" -o "$WORK/e.obj" --seed 3 --set cell=24 -q || fail "run to e.obj"
"$NURNIE" render "$WORK/e.obj" -o "$WORK/e.png" -q || fail "render of e.obj"
like_image "$WORK/e.png" "$WORK/c-render.png" > "$WORK/like" &&
  pass "render of an instanced glb is the picture of the expanded OBJ ($(cat "$WORK/like"))" ||
  fail "render of an instanced glb differs from the expanded OBJ's ($(cat "$WORK/like"))"
finish
