# The lint of the CLI tests (run by tests/cli/test_suite.sh): checks that
# cannot fail. Prints FILE:LINE: PROBLEM for each, nothing when clean.
#
#   awk -v self="NAMES" -f lint_cli.awk tests/cli/test_*.sh
#
# 1. `A && pass ...` with no `|| fail` after it: when A is false the check
#    only leaves out its "ok" line, and the script still passes. Allowed
#    without `|| fail` only when every link of the chain reports its own
#    failure: a function named in `self` (lib.sh's, marked "lint:
#    self-reporting") or one the file defines under such a comment.
# 2. `for V in GLOB...` with no `at_least N WHAT GLOB...` (the same words)
#    before it in the file: an emptied folder runs the loop zero times, or
#    once on the unmatched pattern, and passes.
# 3. A `pass` that is a statement of its own outside every if: it says "ok"
#    whatever the checks before it found (pass_since says it only when none
#    of them failed).
#
# Lines are joined where they end in &&, ||, | or a backslash, as the shell
# joins them; here-documents and whole-line comments are skipped.

function flush(   rest, pos, stmt, after, n, links, i, w, ok, t, words, unq) {
  if (logical == "") return
  rest = logical
  while ((pos = match(rest, /&&[ \t]*pass([ \t]|$)/)) > 0) {
    stmt = substr(rest, 1, pos - 1)
    after = substr(rest, pos + RLENGTH)
    rest = after
    # What follows this pass, up to the next one: is there a `|| fail`?
    if (match(after, /&&[ \t]*pass([ \t]|$)/)) after = substr(after, 1, RSTART - 1)
    if (after ~ /\|\|[ \t]*(\{[ \t]*)?fail[ \t]/) continue
    # The statement: after the last ; then do else of the line.
    gsub(/.*(;|[ \t]then[ \t]|[ \t]do[ \t]|[ \t]else[ \t]|^then[ \t]|^do[ \t]|^else[ \t])/, "", stmt)
    n = split(stmt, links, /&&/)
    ok = 1
    for (i = 1; i <= n; i++) {
      w = links[i]
      sub(/^[ \t!({]*/, "", w)
      sub(/^if[ \t]+/, "", w)
      sub(/[ \t].*/, "", w)
      if (!(w in selfrep)) { ok = 0; break }
    }
    if (!ok) printf "%s:%d: a check that passes or says nothing: `&& pass` with no `|| fail` (link '%s' does not report its own failure)\n", FILENAME, start, w
  }
  if (ifdepth == 0 && (logical ~ /^[ \t{(]*pass[ \t]/ || logical ~ /;[ \t]*pass[ \t]/))
    printf "%s:%d: a pass that nothing makes conditional: it says ok whatever failed before it (use pass_since)\n", FILENAME, start
  t = " " logical " "
  ifdepth += gsub(/[;&|({ \t]if[ \t]/, "&", t) - gsub(/[; \t]fi[ \t;)]/, "&", t)
  if (ifdepth < 0) ifdepth = 0
  if (match(logical, /^[ \t]*for[ \t]+[A-Za-z_][A-Za-z_0-9]*[ \t]+in[ \t]+[^;]*/)) {
    words = substr(logical, RSTART, RLENGTH)
    sub(/^[ \t]*for[ \t]+[A-Za-z_][A-Za-z_0-9]*[ \t]+in[ \t]+/, "", words)
    sub(/[ \t]+$/, "", words)
    unq = words
    gsub(/"[^"]*"/, "", unq)
    gsub(/'[^']*'/, "", unq)
    if (unq ~ /[*?]/ && !((FILENAME SUBSEP words) in guarded))
      printf "%s:%d: a loop over a glob with no minimum count: put `at_least N WHAT %s` before it\n", FILENAME, start, words
  }
  if (match(logical, /(^|[;&|{(][ \t]*)at_least[ \t]+[0-9]+[ \t]+("[^"]*"|'[^']*'|[^ \t]+)[ \t]+/)) {
    words = substr(logical, RSTART + RLENGTH)
    sub(/[ \t]*(\|\||&&|;).*$/, "", words)
    sub(/[ \t]+$/, "", words)
    guarded[FILENAME SUBSEP words] = 1
  }
  logical = ""
}

BEGIN {
  n = split(self, names, /[ \t\n]+/)
  for (i = 1; i <= n; i++) if (names[i] != "") selfrep[names[i]] = 1
}

FNR == 1 { flush(); heredoc = ""; marked = 0; ifdepth = 0 }

{
  line = $0
  if (heredoc != "") {
    t = line
    sub(/^\t*/, "", t)
    if (t == heredoc) heredoc = ""
    next
  }
  if (line ~ /^[ \t]*#/) {
    if (line ~ /lint: self-reporting/) marked = 1
    next
  }
  # A function defined under a "lint: self-reporting" comment reports its own failures.
  if (marked && match(line, /^[ \t]*[A-Za-z_][A-Za-z_0-9]*[ \t]*\(\)/)) {
    fn = substr(line, RSTART, RLENGTH)
    sub(/^[ \t]*/, "", fn)
    sub(/[ \t]*\(\)$/, "", fn)
    selfrep[fn] = 1
  }
  marked = 0
  if (match(line, /<<-?[ \t]*['"]?[A-Za-z_][A-Za-z_0-9]*['"]?/)) {
    heredoc = substr(line, RSTART, RLENGTH)
    sub(/^<<-?[ \t]*['"]?/, "", heredoc)
    sub(/['"]$/, "", heredoc)
  }
  if (logical == "") start = FNR
  t = line
  sub(/[ \t]+$/, "", t)
  if (t ~ /(&&|\|\||\||\\)$/) {
    sub(/\\$/, "", t)
    logical = logical t " "
    if (heredoc != "") flush()
    next
  }
  logical = logical t
  flush()
}

END { flush() }
