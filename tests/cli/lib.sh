# Shared helpers of the CLI tests. The suite runs with NURNIE (the program),
# OBJCHECK (nn_objcheck), NN_SRC (the source tree) and NN_TESTS (tests/).
set -u
: "${NURNIE:?}" "${NN_SRC:?}" "${NN_TESTS:?}"
FRAMES="$NN_SRC/examples/frames"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-test.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
FAILS=0

fail() { echo "FAIL: $*" >&2; FAILS=$((FAILS + 1)); }
pass() { echo "ok: $*"; }

# expect_exit CODE DESCRIPTION -- command...; keeps stderr in $WORK/err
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

# stderr_has TEXT DESCRIPTION
stderr_has() {
  if grep -qF -- "$1" "$WORK/err"; then return 0; fi
  fail "$2: stderr lacks '$1'; got: $(head -c 400 "$WORK/err")"
  return 1
}

finish() {
  if [ "$FAILS" -ne 0 ]; then echo "$FAILS failure(s)" >&2; exit 1; fi
  echo "all passed"
  exit 0
}
