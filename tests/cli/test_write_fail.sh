# A write that fails (the disk full) is exit 1, not 2: the input was good.
# One line names the file that could not be written, and what was there
# before stays. /dev/full takes every output in turn, through a link with the
# output's extension (nurnie writes a device in place, as it would a pipe).
. "$(dirname "$0")/lib.sh"

[ -c /dev/full ] || fail "no /dev/full"
for ext in obj glb ply json svg; do ln -s /dev/full "$WORK/full.$ext"; done
printf 'an earlier ship\n' > "$WORK/ship.obj"
printf 'its materials\n' > "$WORK/ship.mtl"
cp "$WORK/ship.obj" "$WORK/ship.obj.orig"
cp "$WORK/ship.mtl" "$WORK/ship.mtl.orig"

# full WHAT FILE ARGS...: the run of $FRAME (the plate by default) fails with
# 1, its first line names FILE and the full disk.
# lint: self-reporting
full() {
  _what=$1; _file=$2; shift 2
  expect_exit 1 "$_what" -- "$NURNIE" run imperial "${FRAME:-$FRAMES/plate.json}" -q "$@" || return 1
  case $(head -n 1 "$WORK/err") in
    "nurnie: $_file: No space left on device") return 0 ;;
  esac
  fail "$_what: the first line is not 'nurnie: $_file: No space left on device': $(head -c 300 "$WORK/err")"
  return 1
}
# untouched WHAT: the earlier ship.obj and ship.mtl are as they were, and no
# temporary file is left beside them. Reports its own failure
# (lint: self-reporting).
untouched() {
  cmp -s "$WORK/ship.obj" "$WORK/ship.obj.orig" && cmp -s "$WORK/ship.mtl" "$WORK/ship.mtl.orig" &&
    [ -z "$(find "$WORK" -maxdepth 1 -name '.ship*' -o -maxdepth 1 -name '.full*')" ] && return 0
  fail "$1: the earlier ship was touched, or temporaries left: $(ls -A "$WORK" | tr '\n' ' ')"
  return 1
}

# The mesh itself, in each format: a one-node frame (one job, written by the
# writer), and the trench on 2 threads (jobs format their own text and meet
# the full disk themselves). Either way one line: the failure's, and no second
# message (an unset one printed stack bytes after it).
for frame in plate trench; do
  FRAME="$FRAMES/$frame.json"
  for ext in obj glb ply; do
    full "$frame $ext on a full disk" "$WORK/full.$ext" -o "$WORK/full.$ext" --threads 2 &&
      one_line "$frame $ext on a full disk" && pass "$frame $ext: exit 1, one line naming the file"
  done
done

FRAME="$FRAMES/plate.json"

# The outputs beside the mesh: the run fails, and the earlier mesh of the
# same name is not replaced.
full "--stats-json on a full disk" "$WORK/full.json" -o "$WORK/ship.obj" --stats-json "$WORK/full.json" &&
  one_line "--stats-json" && untouched "--stats-json" && pass "--stats-json: exit 1, one line, the earlier ship intact"
full "--dump-layout on a full disk" "$WORK/full.json" -o "$WORK/ship.obj" --dump-layout "$WORK/full.json" &&
  one_line "--dump-layout" && untouched "--dump-layout" && pass "--dump-layout: exit 1, one line, the earlier ship intact"
full "--layout on a full disk" "$WORK/full.svg" -o "$WORK/ship.obj" --layout "$WORK/full.svg" &&
  one_line "--layout" && untouched "--layout" && pass "--layout: exit 1, one line, the earlier ship intact"
finish
