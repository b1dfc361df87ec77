# The CLI tests themselves: no check among them that cannot fail. The lint
# (tests/tools/lint_cli.awk) finds `&& pass` chains with no `|| fail` whose
# links do not report their own failures, loops over globs with no minimum
# count, and passes that nothing makes conditional; it is shown to catch each
# on a sample first, so that a lint that has stopped matching anything does
# not pass the suite.
. "$(dirname "$0")/lib.sh"
LINT="$NN_TESTS/tools/lint_cli.awk"

# The helpers of lib.sh that report their own failures, as lib.sh marks them.
self=$(awk '/lint: self-reporting/ { m = 1; next } /^#/ { next }
  m && match($0, /^[A-Za-z_][A-Za-z_0-9]*\(\)/) { print substr($0, 1, RLENGTH - 2) } { m = 0 }' "$NN_TESTS/cli/lib.sh")
for h in expect_exit stderr_has one_line at_least; do
  printf '%s\n' $self | grep -qx "$h" || fail "lib.sh does not mark $h as self-reporting"
done

cat > "$WORK/test_sample.sh" <<'EOF'
grep -q x "$WORK/out" && pass "quiet when it fails"
expect_exit 2 "a" -- "$NURNIE" && grep -q y "$WORK/err" &&
  pass "joined, quiet when grep fails"
expect_exit 2 "b" -- "$NURNIE" && stderr_has "z" "b" && pass "every link reports: fine"
[ -s "$WORK/out" ] && pass "fine" || fail "no output"
# lint: self-reporting
mine() { fail "mine"; return 1; }
mine && pass "a helper of the file's own: fine"
for f in "$WORK"/*.json; do :; done
at_least 2 "frames" "$FRAMES"/*.json
for f in "$FRAMES"/*.json; do :; done
cat <<'LUA'
grep -q x && pass "inside a here-document: fine"
LUA
grep -q x "$WORK/out" || fail "no x"
pass "whatever happened"
if grep -q x "$WORK/out"; then
  pass "conditional: fine"
fi
EOF
awk -v self="$self" -f "$LINT" "$WORK/test_sample.sh" > "$WORK/sample.lint"
want="$WORK/test_sample.sh:1:
$WORK/test_sample.sh:2:
$WORK/test_sample.sh:9:
$WORK/test_sample.sh:16:"
got=$(cut -d: -f1,2 "$WORK/sample.lint" | sed 's/$/:/')
[ "$got" = "$want" ] && pass "the lint catches each kind on a sample, and only those" ||
  fail "the lint on the sample: $(cat "$WORK/sample.lint")"

at_least 20 "CLI tests" "$NN_TESTS"/cli/test_*.sh
awk -v self="$self" -f "$LINT" "$NN_TESTS"/cli/test_*.sh > "$WORK/lint" || fail "the lint did not run"
while IFS= read -r problem; do fail "$problem"; done < "$WORK/lint"
[ -s "$WORK/lint" ] || pass "every check of tests/cli can fail: $(ls "$NN_TESTS"/cli/test_*.sh | wc -l) scripts"
finish
