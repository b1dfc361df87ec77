# Every way a write can fail gives exit 1 and exactly one line of valid UTF-8
# naming the file and the error; the earlier output stays as it was and no
# temporary is left: a full file system (a 30 MB tmpfs where the test may
# mount one, as root; else `ulimit -f`), a file-size limit (EFBIG), a
# read-only file system, and the output's folder removed during the run.
. "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1

FRAME="$FRAMES/destroyer.json"
CELL=4; [ "${NN_SANITIZED:-}" = ON ] && CELL=6 # hundreds of MB of OBJ either way

# earlier DIR: a small ship.obj/.mtl/.glb/.ply in DIR, and copies to compare.
earlier() {
  for ext in obj glb ply; do
    "$NURNIE" run plates "$FRAMES/plate.json" -o "$1/ship.$ext" -q 2>"$WORK/err" ||
      fail "the earlier $ext: $(head -1 "$WORK/err")"
  done
  rm -rf "$WORK/orig" && mkdir "$WORK/orig" && cp "$1"/ship.* "$WORK/orig/"
  ls -A "$1" | sort > "$WORK/ls.before"
}

# failed WHAT DIR ERROR: the last run exited 1 with one UTF-8 line naming a file
# in DIR and ERROR, and DIR is as it was.
failed() {
  _what=$1 _dir=$2 _error=$3 _since=$(failures)
  [ "$rc" -eq 1 ] || fail "$_what: exit $rc, not 1: $(head -2 "$WORK/err")"
  [ "$(wc -l < "$WORK/err")" -eq 1 ] || fail "$_what: stderr is not one line: $(head -c 400 "$WORK/err" | od -c | head -5)"
  python3 -c 'import sys; open(sys.argv[1], "rb").read().decode("utf-8")' "$WORK/err" 2>/dev/null ||
    fail "$_what: stderr is not UTF-8"
  grep -q "^nurnie: $_dir/[^ ]*: \(.*: \)\?$_error\$" "$WORK/err" || fail "$_what: not 'nurnie: $_dir/FILE: $_error': $(head -c 300 "$WORK/err")"
  ls -A "$_dir" | sort > "$WORK/ls.after"
  cmp -s "$WORK/ls.before" "$WORK/ls.after" || fail "$_what: files came or went: $(diff "$WORK/ls.before" "$WORK/ls.after" | tr '\n' ' ')"
  for ext in obj mtl glb ply; do
    cmp -s "$_dir/ship.$ext" "$WORK/orig/ship.$ext" || fail "$_what: the earlier ship.$ext was touched"
  done
  pass_since "$_since" "$_what: exit 1, one line, the earlier ship intact, nothing left"
}

big() { "$NURNIE" run imperial "$FRAME" --set cell=$CELL -q "$@" 2>"$WORK/err"; rc=$?; }

# A full file system.
mkdir small
if mount -t tmpfs -o size=30m tmpfs small 2>/dev/null; then
  # Unmounted however the script ends, then lib.sh's own end (with the status).
  trap '_s=$?; umount "$WORK/small" 2>/dev/null; (exit $_s); _nn_exit' EXIT
  earlier small
  for ext in obj glb ply; do
    big -o small/ship.$ext
    failed "a full tmpfs, $ext" small "No space left on device"
  done
  big -o small/ship.obj --threads 1
  failed "a full tmpfs, one thread" small "No space left on device"
  # Read-only: the same tmpfs, remounted.
  if mount -o remount,ro small 2>/dev/null; then
    "$NURNIE" run plates "$FRAMES/plate.json" -o small/ship.obj -q 2>"$WORK/err"; rc=$?
    failed "a read-only file system" small "Read-only file system"
    mount -o remount,rw small
  fi
  umount small
else
  echo "note: cannot mount a tmpfs here; the file-size limit stands in for a full disk"
fi

# A file-size limit (EFBIG, after SIGXFSZ is ignored).
mkdir limited
earlier limited
for ext in obj glb ply; do
  ( ulimit -f 20000 && big -o limited/ship.$ext; exit $rc ); rc=$?
  failed "ulimit -f, $ext" limited "File too large"
done

# The output's folder removed while the run goes on: nothing to install into.
mkdir doomed
earlier doomed
rm -rf doomed.keep && cp -r doomed doomed.keep
"$NURNIE" run imperial "$FRAME" --set cell=$CELL -o doomed/ship.obj -q 2>"$WORK/err" &
pid=$!
sleep 1
rm -rf doomed
wait $pid; rc=$?
[ "$rc" -eq 1 ] && [ "$(wc -l < "$WORK/err")" -eq 1 ] && grep -q "^nurnie: doomed/ship\.\(obj\|mtl\): No such file or directory$" "$WORK/err" &&
  [ ! -e doomed ] && pass "the folder removed during the run: exit 1, one line" ||
  fail "the folder removed during the run: exit $rc: $(head -c 300 "$WORK/err")"
cd / && finish
