# Packs as the unit of sharing, tried as a new user would (issue 8's "done
# when"): the walk-through of docs/styles.md, taken from the page as it is
# written, runs step by step; its style, reusing the core rules and adding a
# rule of its own, shows in the preview; packaged as a pack in a temporary
# folder it is listed by `nurnie packs` and `nurnie styles`, checks clean, and
# runs by name through NURNIE_PATH and through --pack. Then what packs provide
# (parts, styles), the clashes between packs, and "pack.rule" entries.
. "$(dirname "$0")/lib.sh"
GUIDE="$NN_SRC/docs/guide"
HULL="$GUIDE/hull.json"
unset NURNIE_PATH

sh "$GUIDE/extract.sh" "$NN_SRC/docs/styles.md" "$WORK/doc" || fail "extract.sh"
for n in 1 2 3 4; do
  [ -f "$WORK/doc/step-$n/ships/hangar.lua" ] || fail "the guide has no step $n"
done
[ -f "$WORK/doc/step-4/ships/mine/masts.lua" ] && [ -f "$WORK/doc/published/ships/mine/pack.lua" ] ||
  fail "the guide lacks the rule or the published manifest"

# Every step runs, as the page says, and each changes the ship. (Meshes to be
# compared are all named ship.obj: the OBJ names its .mtl.)
prev=0
for n in 1 2 3 4; do
  mkdir -p "$WORK/step$n"
  if (cd "$WORK/doc/step-$n" && "$NURNIE" run ships/hangar.lua "$HULL" -o "$WORK/step$n/ship.obj" -q \
      --stats-json "$WORK/step$n.json"); then
    faces=$(sed -n 's/.*"triangles": \([0-9]*\).*/\1/p' "$WORK/step$n.json" | head -n 1)
    # Steps 1 to 3 add detail; step 4's masts take the place of other rules'
    # shapes, so it only has to differ (its rule is checked below).
    if [ "$n" -lt 4 ]; then
      [ "${faces:-0}" -gt "$prev" ] && pass "step $n runs ($faces faces)" || fail "step $n: $faces faces, step before $prev"
    else
      cmp -s "$WORK/step3/ship.obj" "$WORK/step4/ship.obj" && fail "step 4 makes what step 3 made" || pass "step 4 runs ($faces faces)"
    fi
    prev=${faces:-0}
  else
    fail "step $n does not run"
  fi
done
grep -q '"mine.masts": [1-9]' "$WORK/step4.json" && grep -q '"core.stepped": [1-9]' "$WORK/step4.json" &&
  pass "step 4: the own rule and the core rules both apply" || fail "step 4 rules: $(grep '\.' "$WORK/step4.json" | head)"
"$OBJCHECK" "$WORK/step4/ship.obj" > "$WORK/check" 2>&1 && pass "step 4's mesh faces outward" ||
  fail "objcheck: $(head -3 "$WORK/check")"
(cd "$WORK/doc/step-4" && "$NURNIE" run ships/hangar.lua "$HULL" -o "$WORK/p.obj" --preview "$WORK/p.png" -q) ||
  fail "no preview of step 4"
expect_image "$WORK/p.png" 1200x800 "step 4's preview" && pass "step 4 in the preview ($(cat "$WORK/image"))"
(cd "$WORK/doc/step-4" && "$NURNIE" check ships/mine > "$WORK/out" && "$NURNIE" check ships/hangar.lua >> "$WORK/out") &&
  pass "the guide's pack and style check clean" || fail "nurnie check: $(cat "$WORK/out")"

# Published: the style moves into the pack, the manifest lists it.
SHIPS="$WORK/ships"
mkdir -p "$SHIPS/mine/styles"
cp "$WORK/doc/step-4/ships/mine/masts.lua" "$SHIPS/mine/"
cp "$WORK/doc/published/ships/mine/pack.lua" "$SHIPS/mine/"
cp "$WORK/doc/step-4/ships/hangar.lua" "$SHIPS/mine/styles/hangar.lua"

# through NURNIE_PATH ...
NURNIE_PATH="/nonexistent:$SHIPS" "$NURNIE" packs > "$WORK/packs" 2>&1 || fail "nurnie packs: $(cat "$WORK/packs")"
grep -q "^mine 1.0.0: Masts on cuboids, and the hangar style$" "$WORK/packs" &&
  grep -qF "folder:  $SHIPS/mine (NURNIE_PATH)" "$WORK/packs" && grep -q "styles:  mine.hangar" "$WORK/packs" &&
  grep -q "rules:   masts" "$WORK/packs" && grep -q "^core [0-9.]*: " "$WORK/packs" &&
  grep -qF "/rules/core (built-in)" "$WORK/packs" && pass "nurnie packs lists the pack found through NURNIE_PATH" ||
  fail "nurnie packs: $(cat "$WORK/packs")"
NURNIE_PATH="$SHIPS" "$NURNIE" styles > "$WORK/styles" 2>&1 || fail "nurnie styles"
grep -q "^hangar  *Plates, nurnies, the core rules and masts  \[pack mine, $SHIPS/mine, NURNIE_PATH\]$" "$WORK/styles" &&
  grep -q "^imperial .*\[built-in\]$" "$WORK/styles" && pass "nurnie styles lists it with its description" ||
  fail "nurnie styles: $(cat "$WORK/styles")"
NURNIE_PATH="$SHIPS" "$NURNIE" check mine > "$WORK/out" 2>&1 && grep -q "^mine: ok" "$WORK/out" &&
  pass "nurnie check mine" || fail "check mine: $(cat "$WORK/out")"
for name in hangar mine.hangar; do
  mkdir -p "$WORK/$name"
  NURNIE_PATH="$SHIPS" "$NURNIE" run $name "$HULL" -o "$WORK/$name/ship.obj" -q || fail "run $name"
  cmp -s "$WORK/$name/ship.obj" "$WORK/step4/ship.obj" && pass "run $name through NURNIE_PATH: the guide's ship" ||
    fail "run $name gave another ship"
done

# ... and through --pack, without NURNIE_PATH.
"$NURNIE" packs --pack "$SHIPS" > "$WORK/packs" 2>&1 && grep -qF "folder:  $SHIPS/mine (--pack)" "$WORK/packs" &&
  pass "nurnie packs --pack" || fail "packs --pack: $(cat "$WORK/packs")"
mkdir -p "$WORK/viapack"
"$NURNIE" run mine.hangar "$HULL" -o "$WORK/viapack/ship.obj" -q --pack "$SHIPS" &&
  cmp -s "$WORK/viapack/ship.obj" "$WORK/step4/ship.obj" && pass "run mine.hangar through --pack" || fail "run via --pack"
expect_exit 2 "unknown style name" -- "$NURNIE" run hangr "$HULL" -o "$WORK/x.obj" --pack "$SHIPS" &&
  stderr_has "did you mean 'mine.hangar'?" "style suggestion" && pass "a mistyped style name gets the closest one"
expect_exit 2 "missing pack style" -- "$NURNIE" run mine.nope "$HULL" -o "$WORK/x.obj" --pack "$SHIPS" &&
  stderr_has "pack 'mine' ($SHIPS/mine) has no style 'nope'" "missing pack style" && pass "PACK.STYLE of a style it lacks"

# A pack's parts join the library when a style lists the pack, and only then.
PACKS="$NN_TESTS/data/packs"
"$NURNIE" run fullpack.finned "$HULL" -o "$WORK/f.obj" -q --pack "$PACKS" --stats-json "$WORK/f.json" &&
  grep -q '"fullpack.fins": [1-9]' "$WORK/f.json" && pass "a pack's style with its rules and its parts" ||
  fail "fullpack.finned: $(cat "$WORK/err" 2>/dev/null)"
printf 'local nurnie = require "nurnie"\nreturn { phases = { function(ctx)\n  assert(nurnie.part("fullpack_tower") == nil, "parts of a pack the style does not list")\n  ctx.mesh:plate({ 0, 0, 1, 1 })\nend } }\n' > "$WORK/noparts.lua"
"$NURNIE" run "$WORK/noparts.lua" "$HULL" -o "$WORK/n.obj" -q --pack "$PACKS" && pass "no parts of unlisted packs" ||
  fail "a style that lists no pack saw its parts"

# Two folders with a pack of one name: the first wins, and both listings say so.
OTHER="$WORK/other"
mkdir -p "$OTHER/mine"
sed 's/"1.0.0"/"2.0.0"/' "$SHIPS/mine/pack.lua" | sed 's/mine.masts/mine.spires/' > "$OTHER/mine/pack.lua"
sed 's/name = "masts"/name = "spires"/' "$SHIPS/mine/masts.lua" > "$OTHER/mine/spires.lua"
NURNIE_PATH="$SHIPS" "$NURNIE" packs --pack "$OTHER" > "$WORK/packs" 2>&1
grep -qF "clash: pack 'mine' is in $OTHER/mine (--pack) and in $SHIPS/mine (NURNIE_PATH): the first wins" "$WORK/packs" &&
  grep -qF "hidden:  by $OTHER/mine (--pack)" "$WORK/packs" && grep -q "^mine 2.0.0" "$WORK/packs" &&
  grep -q "^mine 1.0.0" "$WORK/packs" && pass "a pack name in two folders: the clash and the winner" ||
  fail "pack clash: $(cat "$WORK/packs")"
(cd "$WORK/doc/step-4" && rm -rf ships/mine && NURNIE_PATH="$SHIPS" "$NURNIE" run ships/hangar.lua "$HULL" \
  -o "$WORK/w.obj" -q --pack "$OTHER" --stats-json "$WORK/w.json") &&
  grep -q '"mine.spires": [1-9]' "$WORK/w.json" && ! grep -q '"mine.masts"' "$WORK/w.json" &&
  pass "the run uses the pack that wins" || fail "winner: $(cat "$WORK/w.json" | grep mine)"

# Two packs a style uses with a rule of one name: reported, and both apply.
mkdir -p "$WORK/rivals/rival/styles"
cat > "$WORK/rivals/rival/pack.lua" <<'LUA'
local shape = require "nurnie.shape"
return {
  name = "rival", version = "0.1.0", description = "a rule named like one of core's", engine = "0.1",
  rules = { { name = "stepped", kind = "cuboid", weight = 3,
              apply = function(s) return { shape.child(s, "cuboid", shape.inset(s.rect, 0.1), s.base, s.height, { final = true }) } end } },
  styles = { "both", "imperial" },
}
LUA
printf 'local p = require "nurnie.pipeline"\nreturn { description = "core and rival", packs = { "core", "rival" }, params = p.with {}, phases = p.default }\n' \
  > "$WORK/rivals/rival/styles/both.lua"
printf 'local p = require "nurnie.pipeline"\nreturn { description = "not the built-in one", params = p.with { cell = 4 }, phases = { p.phases.grid, p.phases.subpanels, p.phases.plates, p.phases.emit } }\n' \
  > "$WORK/rivals/rival/styles/imperial.lua"
"$NURNIE" packs --pack "$WORK/rivals" > "$WORK/packs" 2>&1
grep -qF "clash: style 'rival.both' uses packs 'core' and 'rival', which both have a rule 'stepped'" "$WORK/packs" &&
  pass "nurnie packs: a rule name given by two packs of one style" || fail "rule clash: $(cat "$WORK/packs")"
"$NURNIE" check rival.both --pack "$WORK/rivals" > "$WORK/out" 2>&1 &&
  grep -q "^warning: .*packs 'core' and 'rival' both have a rule 'stepped'" "$WORK/out" &&
  pass "nurnie check: the same clash, as a warning" || fail "check rival.both: $(cat "$WORK/out")"
"$NURNIE" run rival.both "$FRAMES/plate.json" -o "$WORK/b.obj" -q --pack "$WORK/rivals" --stats-json "$WORK/b.json" &&
  grep -q '"rival.stepped": [1-9]' "$WORK/b.json" && grep -q '"core.stepped": [1-9]' "$WORK/b.json" &&
  pass "both rules of the name apply, each named with its pack" || fail "rival.both run"

# Built-in names win over a pack's style of the same name; PACK.STYLE reaches it.
mkdir -p "$WORK/i1" "$WORK/i2"
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/i1/ship.obj" -q --pack "$WORK/rivals" &&
  "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/i2/ship.obj" -q && cmp -s "$WORK/i1/ship.obj" "$WORK/i2/ship.obj" &&
  pass "a built-in style name is the built-in style" || fail "imperial was taken over"
"$NURNIE" run rival.imperial "$FRAMES/plate.json" -o "$WORK/i3.obj" -q --pack "$WORK/rivals" &&
  [ "$(wc -l < "$WORK/i3.obj")" -lt "$(wc -l < "$WORK/i2/ship.obj")" ] && pass "rival.imperial runs the pack's" || fail "rival.imperial"
"$NURNIE" styles --pack "$WORK/rivals" | grep -q "^rival.imperial  *not the built-in one" &&
  pass "nurnie styles names it rival.imperial" || fail "styles: $("$NURNIE" styles --pack "$WORK/rivals")"

# "pack.rule" entries take one rule of a pack.
printf 'local p = require "nurnie.pipeline"\nreturn { packs = { "core.stepped", "mine" }, params = p.with {}, phases = p.default }\n' \
  > "$WORK/one.lua"
"$NURNIE" run "$WORK/one.lua" "$FRAMES/plate.json" -o "$WORK/o.obj" -q --pack "$SHIPS" --stats-json "$WORK/o.json" &&
  grep -q '"core.stepped": [1-9]' "$WORK/o.json" && grep -q '"mine.masts": [1-9]' "$WORK/o.json" &&
  ! grep -q '"core.grille"' "$WORK/o.json" && pass "\"core.stepped\" takes that rule alone" ||
  fail "pack.rule: $(grep '\.' "$WORK/o.json" | head)"
finish
