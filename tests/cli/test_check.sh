# nurnie check: every kind of broken pack and style kept in tests/data gives
# exit 2 and one line per problem — each "-- check:" line of the file names
# one that must be reported, "-- problems: N" how many lines there must be —
# and nothing is written; good packs and styles give exit 0 and an "ok" line.
. "$(dirname "$0")/lib.sh"
PACKS="$NN_TESTS/data/packs"
STYLES="$NN_TESTS/data/styles"

# check_broken TARGET FILE: the annotations of FILE against `nurnie check TARGET`.
check_broken() {
  target=$1; file=$2; name=$(basename "$(dirname "$file")")/$(basename "$file")
  expect_exit 2 "$name" -- in_dir "$WORK/cwd" "$NURNIE" check "$target" --pack "$PACKS" || return
  cp "$WORK/out" "$WORK/report"
  before=$(failures)
  [ -n "$(sed -n 's/^-- check: //p' "$file")" ] || fail "$name: no '-- check:' line"
  while IFS= read -r want; do
    grep -qF -- "$want" "$WORK/report" || fail "$name: no line with '$want'; got: $(head -c 600 "$WORK/report")"
  done <<EOT
$(sed -n 's/^-- check: //p' "$file")
EOT
  want_n=$(sed -n 's/^-- problems: //p' "$file")
  got_n=$(grep -v '^warning: ' "$WORK/report" | grep -vc ": [0-9]* problems\?$")
  [ "$got_n" -eq "$want_n" ] || fail "$name: $got_n problem lines, wanted $want_n: $(cat "$WORK/report")"
  tail -n 1 "$WORK/report" | grep -q ": $want_n problems\?$" || fail "$name: last line: $(tail -n 1 "$WORK/report")"
  grep -v '^warning: ' "$WORK/report" | sed '$d' | grep -v '^[^ ]*\.lua:' > "$WORK/unnamed"
  [ -s "$WORK/unnamed" ] && fail "$name: problem lines that name no file: $(cat "$WORK/unnamed")"
  [ -z "$(ls -A "$WORK/cwd")" ] || fail "$name: check wrote $(ls "$WORK/cwd")"
  pass_since "$before" "$name: all $want_n problems reported"
}

mkdir -p "$WORK/cwd"
broken=0
at_least 8 "test packs" "$PACKS"/*/
for pack in "$PACKS"/*/; do
  file="$pack/pack.lua"
  grep -q '^-- problems:' "$file" || continue
  broken=$((broken + 1))
  check_broken "${pack%/}" "$file"
done
[ "$broken" -ge 6 ] || fail "only $broken broken packs (with a '-- problems:' line)"
at_least 6 "broken styles" "$STYLES"/check_*.lua
for style in "$STYLES"/check_*.lua; do check_broken "$style" "$style"; done

# The same pack named three ways: its folder, its pack.lua, its name on the path.
before=$(failures)
for target in "$PACKS/missingrule" "$PACKS/missingrule/pack.lua" missingrule; do
  expect_exit 2 "check $target" -- "$NURNIE" check "$target" --pack "$PACKS" &&
    grep -q "2 problems" "$WORK/out" || fail "check $target: $(cat "$WORK/out")"
done
pass_since "$before" "a pack by folder, by pack.lua and by name"

# Clean ones: exit 0 and an ok line; the built-in styles and packs among them.
for target in "$NN_SRC/rules/core" core "$PACKS/testpack" "$PACKS/fullpack" imperial plates \
              "$NN_SRC/scripts/styles/imperial.lua" fullpack.finned; do
  if expect_exit 0 "check $target" -- "$NURNIE" check "$target" --pack "$PACKS"; then
    tail -n 1 "$WORK/out" | grep -q ": ok" && pass "$target: ok" || fail "$target: last line $(tail -n 1 "$WORK/out")"
  fi
done
at_least 4 "built-in styles" "$NN_SRC"/scripts/styles/*.lua
for style in "$NN_SRC"/scripts/styles/*.lua; do
  expect_exit 0 "check $(basename "$style")" -- "$NURNIE" check "$style" &&
    pass "built-in $(basename "$style" .lua) checks clean"
done
at_least 1 "built-in packs" "$NN_SRC"/rules/*/
for pack in "$NN_SRC"/rules/*/; do
  expect_exit 0 "check $pack" -- "$NURNIE" check "$pack" && pass "built-in pack $(basename "$pack") checks clean"
done

# Runs refuse what check reports, with the same words.
printf 'local p = require "nurnie.pipeline"\nreturn { packs = { "newengine" }, params = p.with {}, phases = p.default }\n' \
  > "$WORK/new.lua"
expect_exit 2 "a pack that needs a newer engine" -- "$NURNIE" run "$WORK/new.lua" "$FRAMES/plate.json" \
  -o "$WORK/x.obj" --pack "$PACKS" && stderr_has "pack 'newengine': needs nurnie 99.1 or newer" "newer engine" &&
  pass "a run names the engine a pack needs"
[ -e "$WORK/x.obj" ] && fail "a failed run wrote x.obj"

# Arguments.
expect_exit 2 "no target" -- "$NURNIE" check && stderr_has "check needs a PACK_OR_STYLE" "no target" && pass "no target"
expect_exit 2 "a folder without pack.lua" -- "$NURNIE" check "$WORK/cwd" && stderr_has "not a pack" "not a pack" &&
  pass "a folder that is not a pack"
expect_exit 2 "an unknown name" -- "$NURNIE" check nosuchthing && stderr_has "no such style" "unknown" &&
  pass "an unknown name"
finish
