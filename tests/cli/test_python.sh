# The project's Python — the Blender add-on (scripts/blender/nurnie_import.py)
# and what checks it inside Blender (tests/blender/check_import.py) — byte-
# compiles with python3, so a syntax error is caught on every machine, not only
# where test_blender.sh runs (it skips without Blender). -W error: a warning
# the compiler gives (an invalid escape, `is` with a literal) fails too. The
# bytecode goes to $WORK, never to a __pycache__ in the tree.
. "$(dirname "$0")/lib.sh"

command -v python3 >/dev/null 2>&1 || { fail "no python3 (make deps installs it)"; finish; }
export PYTHONDONTWRITEBYTECODE=1

# compile SRC: exit 0 when it compiles; the error in $WORK/err
compile() {
  python3 -I -W error -c 'import py_compile, sys; py_compile.compile(sys.argv[1], cfile=sys.argv[2], doraise=True)' \
    "$1" "$WORK/pyc/$(basename "$1")c" 2>"$WORK/err"
}
mkdir -p "$WORK/pyc"

find "$NN_SRC/scripts" "$NN_SRC/tests" -name node_modules -prune -o -name '*.py' -print | sort >"$WORK/files"
for want in scripts/blender/nurnie_import.py tests/blender/check_import.py; do
  grep -qx "$NN_SRC/$want" "$WORK/files" || fail "$want is not found"
done
n=0
while read -r f; do
  n=$((n + 1))
  if compile "$f" && [ -s "$WORK/pyc/$(basename "$f")c" ]; then pass "compiles: ${f#"$NN_SRC"/}"
  else fail "${f#"$NN_SRC"/}: $(grep -E '^ *File |Error' "$WORK/err" | tail -2 | tr -s ' \n' ' ')"; fi
done <"$WORK/files"
[ "$n" -ge 2 ] || fail "only $n Python files found"

# The check itself can fail: a file with a syntax error, and one with a warning.
printf 'def f(:\n    pass\n' >"$WORK/broken.py"
compile "$WORK/broken.py" && fail "a syntax error compiled" || pass "a syntax error fails: $(grep -o 'SyntaxError.*' "$WORK/err" | head -1)"
printf 'x = "\\d"\n' >"$WORK/warns.py"
compile "$WORK/warns.py" && fail "an invalid escape compiled under -W error" || pass "a compiler warning fails"
finish
