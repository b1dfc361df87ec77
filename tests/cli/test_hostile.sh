# Hostile and broken styles: each gets exit 2, a message (the "-- expect:" line
# at its top), no output, and an earlier output survives untouched.
. "$(dirname "$0")/lib.sh"

printf 'an earlier ship\n' > "$WORK/ship.obj"
printf 'its materials\n' > "$WORK/ship.mtl"
cp "$WORK/ship.obj" "$WORK/ship.obj.orig"
cp "$WORK/ship.mtl" "$WORK/ship.mtl.orig"
rm -f /tmp/nurnie-pwned

for style in "$NN_TESTS"/data/styles/hostile/*.lua; do
  name=$(basename "$style" .lua)
  want=$(sed -n 's/^-- expect: //p' "$style" | head -n 1)
  args=$(sed -n 's/^-- args: //p' "$style" | head -n 1)
  start=$(date +%s)
  # shellcheck disable=SC2086
  if expect_exit 2 "$name" -- "$NURNIE" run "$style" "$FRAMES/plate.json" -o "$WORK/ship.obj" $args; then
    took=$(( $(date +%s) - start ))
    stderr_has "$want" "$name" || continue
    head -n 1 "$WORK/err" | grep -q '^nurnie: ' || fail "$name: first line is not the message"
    head -n 1 "$WORK/err" | LC_ALL=C grep -q '[[:cntrl:]]' && fail "$name: control characters in the message"
    [ "$took" -le 20 ] || fail "$name: took ${took}s"
    pass "$name (${took}s)"
  fi
  cmp -s "$WORK/ship.obj" "$WORK/ship.obj.orig" || fail "$name: the earlier ship.obj was changed"
  cmp -s "$WORK/ship.mtl" "$WORK/ship.mtl.orig" || fail "$name: the earlier ship.mtl was changed"
done
[ -e /tmp/nurnie-pwned ] && fail "os.execute ran"
leftovers=$(find "$WORK" -name '.ship*' | wc -l)
[ "$leftovers" -eq 0 ] && pass "no temporary files left" || fail "$leftovers temporary files left"
# A module beside the style that is a link to a file outside every script
# folder is not found, though the link is where require looks.
mkdir -p "$WORK/linked" "$WORK/outside"
printf 'error("escaped")\n' > "$WORK/outside/secret.lua"
ln -s "$WORK/outside/secret.lua" "$WORK/linked/secret.lua"
printf 'require "secret"\n' > "$WORK/linked/style.lua"
if expect_exit 2 "require through a link" -- "$NURNIE" run "$WORK/linked/style.lua" "$FRAMES/plate.json" -o "$WORK/linked.obj"; then
  stderr_has "module 'secret' not found" "require through a link" && pass "require through a link is refused"
fi
# A run that succeeds replaces the earlier output.
"$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/ship.obj" -q || fail "good run"
cmp -s "$WORK/ship.obj" "$WORK/ship.obj.orig" && fail "a good run did not replace ship.obj" || pass "a good run replaces it"
finish
