# Byte identity: the example frames x built-in styles x output forms at seeds
# 1-2 give the checksums recorded in tests/data/golden.txt (made by
# tests/tools/golden.sh). Both builds compare against the one file, so the
# sanitizer build and the plain build agree with each other too. ctest runs
# the quick set (every form on every frame and style, 32 runs), the sanitizer
# build its seed-1 half; NN_GOLDEN=full runs all 128. A change of output on purpose refreshes the file in the same
# commit, whose message says why.
. "$(dirname "$0")/lib.sh"
GOLDEN="$NN_TESTS/data/golden.txt"
if [ "${NN_SANITIZED:-OFF}" = ON ]; then mode=${NN_GOLDEN:-seed1}; else mode=${NN_GOLDEN:-quick}; fi

[ "$(wc -l < "$GOLDEN")" -ge 160 ] || fail "golden.txt has only $(wc -l < "$GOLDEN") lines"
if sh "$NN_TESTS/tools/golden.sh" "$NURNIE" "$mode" > "$WORK/got" 2>"$WORK/err"; then
  n=$(wc -l < "$WORK/got")
  [ "$n" -ge 20 ] || fail "only $n checksums made"
  bad=0
  while read -r f s seed form sum; do
    want=$(awk -v f="$f" -v s="$s" -v seed="$seed" -v form="$form" \
      '$1 == f && $2 == s && $3 == seed && $4 == form { print $5 }' "$GOLDEN")
    if [ -z "$want" ]; then fail "golden.txt has no line for $f $s $seed $form"; bad=$((bad + 1))
    elif [ "$want" != "$sum" ]; then fail "$f $s seed $seed $form: the bytes changed"; bad=$((bad + 1)); fi
  done < "$WORK/got"
  [ "$bad" -eq 0 ] && pass "$n outputs ($mode) byte-identical to golden.txt" || fail "$bad of $n outputs differ"
else
  fail "golden.sh: $(cat "$WORK/err")"
fi
finish
