# Shared helpers of the CLI tests. The suite runs with NURNIE (the program),
# OBJCHECK (nn_objcheck), READBACK (nn_readback), NN_SRC (the source tree) and
# NN_TESTS (tests/).
#
# A failure cannot be lost: fail() writes it to a file as well as counting it,
# so one raised in a subshell or a command substitution (whose variables die
# with it) still fails the script; and the EXIT trap fails a script that ends
# without reaching finish, or with failures recorded, whatever its last status.
# The one other way to end is skip (exit 77, which ctest shows as skipped).
set -u
: "${NURNIE:?}" "${NN_SRC:?}" "${NN_TESTS:?}"
FRAMES="$NN_SRC/examples/frames"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-test.XXXXXX")
FAILED="$WORK/.nn-failures"
: > "$FAILED"
FAILS=0
_nn_finished=0

_nn_exit() {
  _rc=$?
  if [ -f "$FAILED" ]; then _n=$(wc -l < "$FAILED"); else _n=1; echo "FAIL: $FAILED is gone" >&2; fi
  rm -rf "$WORK"
  if [ "$_n" -ne 0 ]; then
    [ "$_nn_finished" = 1 ] || echo "$_n failure(s)" >&2
    [ "$_rc" -eq 0 ] || [ "$_rc" -eq 77 ] && _rc=1
  elif [ "$_rc" -ne 77 ] && [ "$_nn_finished" != 1 ]; then
    echo "FAIL: the script ended (status $_rc) without reaching finish" >&2
    [ "$_rc" -eq 0 ] && _rc=1
  fi
  exit "$_rc"
}
trap _nn_exit EXIT
# A signal ends the script through the EXIT trap too, so that $WORK goes.
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 143' TERM

# One line a failure in the record, however many lines its message has.
fail() {
  echo "FAIL: $*" >&2
  { printf '%s' "$*" | tr '\n' ' '; echo; } >> "$FAILED"
  FAILS=$((FAILS + 1))
}
pass() { echo "ok: $*"; }
# skip REASON: the whole script is skipped (only where a tool it needs is absent).
skip() { echo "skipped: $*"; exit 77; }

# expect_exit CODE DESCRIPTION -- command...; keeps stdout in $WORK/out and
# stderr in $WORK/err. Reports its own failure (lint: self-reporting).
expect_exit() {
  _code=$1; _what=$2; shift 3
  "$@" >"$WORK/out" 2>"$WORK/err"
  _got=$?
  if [ "$_got" -ne "$_code" ]; then
    fail "$_what: exit $_got, wanted $_code; stderr: $(head -c 400 "$WORK/err")"
    return 1
  fi
  return 0
}

# stderr_has TEXT DESCRIPTION. Reports its own failure (lint: self-reporting).
stderr_has() {
  if grep -qF -- "$1" "$WORK/err"; then return 0; fi
  fail "$2: stderr lacks '$1'; got: $(head -c 400 "$WORK/err")"
  return 1
}

# one_line DESCRIPTION: stderr is exactly one line. Reports its own failure
# (lint: self-reporting).
one_line() {
  _lines=$(wc -l < "$WORK/err")
  [ "$_lines" -eq 1 ] && return 0
  fail "$1: $_lines lines of stderr, wanted one: $(head -c 400 "$WORK/err")"
  return 1
}

# at_least N WHAT FILE...: a glob matched N files or more (an unmatched glob
# stays a word naming no file). Every `for` over a glob follows one, so that an
# emptied folder fails instead of passing with nothing checked. Reports its
# own failure (lint: self-reporting).
at_least() {
  _min=$1; _what=$2; shift 2
  _n=0
  for _f in "$@"; do [ -e "$_f" ] && _n=$((_n + 1)); done
  [ "$_n" -ge "$_min" ] && return 0
  fail "only $_n $_what, wanted $_min or more"
  return 1
}

# png_size FILE: WIDTHxHEIGHT from the IHDR chunk, which follows the 8-byte
# signature and the chunk's length and type; "not-a-png" if the signature is not PNG's.
png_size() {
  if [ "$(od -An -tx1 -N8 "$1" 2>/dev/null | tr -d ' \n')" != 89504e470d0a1a0a ]; then echo not-a-png; return; fi
  od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%dx%d\n", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8 }'
}

# failures: how many failures are recorded so far.
failures() { wc -l < "$FAILED"; }
# pass_since N MESSAGE: MESSAGE as a pass if no failure was recorded since
# `failures` said N; else nothing more (each failure was reported as it came)
# and status 1. For a summary over a loop of checks that report their own.
pass_since() {
  [ "$(failures)" -eq "$1" ] || return 1
  pass "$2"
}

# in_dir DIR COMMAND...: the command run in DIR, in a subshell of its own,
# for expect_exit (which runs its command in this shell).
# interruptible CMD...: runs CMD (exec'd, so a background job's $! is its pid)
# with SIGINT and SIGTERM at their default actions: a non-interactive shell
# starts background jobs with SIGINT ignored, and nurnie keeps an ignored
# signal ignored, as any program should.
interruptible() {
  exec python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
signal.signal(signal.SIGTERM, signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])' "$@"
}
in_dir() { (cd "$1" && shift && exec "$@"); }

# expect_image FILE WxH WHAT: FILE is a PNG of that size (its IHDR) with
# something drawn on it: decoded by nn_readback, 16 colours or more (a blank
# image is one). Leaves the readback line in $WORK/image. Reports its own
# failure (lint: self-reporting).
expect_image() {
  _size=$(png_size "$1")
  "${READBACK:?}" png "$1" > "$WORK/image" 2>&1 || { fail "$3: $1 does not decode: $(cat "$WORK/image")"; return 1; }
  _colours=$(awk '{ print $3 }' "$WORK/image")
  [ "$_size" = "$2" ] || { fail "$3: $1 is $_size, wanted $2"; return 1; }
  [ "${_colours:-0}" -ge 16 ] || { fail "$3: $1 is blank ($_colours colours)"; return 1; }
  return 0
}

# like_image A B [X Y]: 0 when picture B is picture A (with X Y: the window of
# A at (X, Y) of B's size) but for float rounding, as an instanced render is
# beside the same shapes expanded into triangles: a mean channel difference
# under 0.5 and at most 0.2% of the pixels off by more than 32 (a dropped or
# misplaced solid, a wrong normal, shows far more). Prints the two figures.
# Needs python3.
like_image() {
  _nn_d=$(python3 "$NN_TESTS/tools/png_look.py" diff "$@") || return 1
  echo "$_nn_d"
  echo "$_nn_d" | awk '{ exit !($1 < 0.5 && $2 <= 0.002) }'
}

finish() {
  if [ -f "$FAILED" ]; then _n=$(wc -l < "$FAILED"); else _n=1; fi
  _nn_finished=1
  if [ "$_n" -ne 0 ]; then echo "$_n failure(s)" >&2; exit 1; fi
  echo "all passed"
  exit 0
}
