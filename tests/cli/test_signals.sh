# Ctrl-C (SIGINT) and SIGTERM during a large run, at three points: while the
# jobs run, while the output is written, while the preview renders. The run
# ends with 130 or 143 and one line, and the folder holds what it held before:
# the earlier ship.obj, ship.mtl and ship.png, byte for byte, and no
# temporary (named or not). Both ways of writing are tried: O_TMPFILE, and the
# named temporaries of file systems without it. The signals come from a
# process that resets SIGINT to its default (lib.sh interruptible).
. "$(dirname "$0")/lib.sh"
mkdir -p "$WORK/out" && cd "$WORK/out" || exit 1
ERR="$WORK/err.txt"

FRAME="$FRAMES/destroyer.json"
# Big enough that each point lasts a while, small enough for the sanitizer build.
CELL=4; [ "${NN_SANITIZED:-}" = ON ] && CELL=8
"$NURNIE" run plates "$FRAMES/plate.json" -o ship.obj --preview ship.png -q 2>"$ERR" ||
  fail "the earlier run failed: $(head -1 "$ERR")"
BEFORE="$WORK/before"
mkdir "$BEFORE" && cp ship.obj ship.mtl ship.png "$BEFORE"/
listing() { ls -A | sort; }
listing > "$WORK/ls.before"
TMPFILE_OK=$(python3 -c 'import os, sys
try: os.close(os.open(sys.argv[1], os.O_TMPFILE | os.O_WRONLY)); print(1)
except OSError: pass' "$WORK/out")

# The state of pid: "start" until it is nurnie (python3 before its exec),
# then "write" while it holds a file open in the output folder (its output,
# named or not), else "run"; "gone" once it has ended.
NURNIE_EXE=$(readlink -f "$NURNIE")
state() {
  [ -d "/proc/$1" ] || { echo gone; return; }
  [ "$(readlink "/proc/$1/exe" 2>/dev/null)" = "$NURNIE_EXE" ] || { echo start; return; }
  if ls -l "/proc/$1/fd" 2>/dev/null | grep -q " -> $WORK/out/"; then echo write; else echo run; fi
}

# interrupt SIGNAL POINT [ENV [OPTION]]: starts the big run, waits for POINT (jobs:
# half a second in; write: an output open; preview: ship.obj replaced while
# the run goes on), sends SIGNAL, and checks what is left.
interrupt() {
  sig=$1 point=$2 env=${3:-} opt=${4:-} since=$(failures)
  ( [ -n "$env" ] && export $env; exec python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
signal.signal(signal.SIGTERM, signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])' "$NURNIE" run imperial "$FRAME" --set cell=$CELL -o ship.obj --preview ship.png -q $opt ) 2>"$ERR" &
  pid=$!
  reached=""
  for _ in $(seq 1 6000); do
    s=$(state $pid)
    [ "$s" = gone ] && break
    case $point in
      jobs) [ "$s" = start ] || { sleep 0.5; reached=1; break; };;
      write) [ "$s" = write ] && { reached=1; break; };;
      preview) cmp -s ship.obj "$BEFORE"/ship.obj || { reached=1; break; };;
    esac
    sleep 0.02
  done
  # Where the folder takes an O_TMPFILE, the output being written has no name.
  anon=""
  [ "$point" = write ] && ls -l "/proc/$pid/fd" 2>/dev/null | grep -q " -> $WORK/out/#[0-9]* (deleted)" && anon=1
  [ -n "$reached" ] && kill -"$sig" $pid 2>/dev/null
  wait $pid; rc=$?
  want=130; [ "$sig" = TERM ] && want=143
  what="SIG$sig during the $point${env:+ ($env)}${opt:+ ($opt)}"
  if [ -z "$reached" ]; then fail "$what: the run ended (exit $rc) before the point was reached"; return; fi
  [ $rc -eq $want ] || fail "$what: exit $rc, not $want: $(head -2 "$ERR")"
  [ "$(wc -l < "$ERR")" -eq 1 ] || fail "$what: stderr is not one line: $(head -3 "$ERR")"
  listing > "$WORK/ls.after"
  cmp -s "$WORK/ls.before" "$WORK/ls.after" || fail "$what: the folder changed: $(diff "$WORK/ls.before" "$WORK/ls.after" | tr '\n' ' ')"
  if [ "$point" = preview ]; then
    # The ship was installed whole before the preview began: the OBJ names its
    # MTL, ends with a newline, and the earlier preview is kept.
    head -2 ship.obj | grep -q '^mtllib ship.mtl$' && [ "$(tail -c 1 ship.obj | od -An -c | tr -d ' ')" = '\n' ] ||
      fail "$what: the new ship.obj is not whole"
    cmp -s ship.png "$BEFORE"/ship.png || fail "$what: the earlier preview was clobbered"
    cp "$BEFORE"/ship.obj "$BEFORE"/ship.mtl .
  else
    for f in ship.obj ship.mtl ship.png; do
      cmp -s $f "$BEFORE"/$f || fail "$what: $f changed"
    done
  fi
  if [ "$point" = write ] && [ -n "$TMPFILE_OK" ]; then
    if [ -z "$env" ]; then [ -n "$anon" ] || fail "$what: the output was written under a name, not as an O_TMPFILE"
    else [ -z "$anon" ] || fail "$what: the output was an O_TMPFILE despite $env"; fi
  fi
  pass_since "$since" "$what: exit $want, the folder as it was"
}

interrupt INT jobs
interrupt INT write
interrupt TERM write
interrupt INT write NURNIE_NAMED_TEMPS=1
interrupt TERM jobs NURNIE_NAMED_TEMPS=1
interrupt INT preview
# --watch: a Ctrl-C in the middle of a run ends it as it ends any run.
interrupt INT write "" --watch
cd / && finish
