# `nurnie bake kitbash/src` reproduces the committed kitbash library byte for
# byte: each part's OBJ and MTL and the manifest. The committed parts are what
# every run loads, so a part script, kitlib or the OBJ writer that changes them
# must come with them re-baked (`make kitbash`); this names the part that was
# not. Baked into a temporary folder: the tree is never written.
. "$(dirname "$0")/lib.sh"
KB="$NN_SRC/kitbash"

if ! "$NURNIE" bake "$KB/src" "$WORK/kb" >"$WORK/out" 2>"$WORK/err"; then
  fail "bake: $(head -c 400 "$WORK/err")"
  finish
fi

before=$(failures)
n=0
# The library as committed: far fewer would mean a glob that found nothing.
at_least 60 "part scripts in kitbash/src" "$KB"/src/*.lua
for src in "$KB"/src/*.lua; do
  part=$(basename "$src" .lua)
  n=$((n + 1))
  for ext in obj mtl; do
    f="parts/$part.$ext"
    if [ ! -e "$KB/$f" ]; then fail "$part: kitbash/$f is not committed (make kitbash)"
    elif [ ! -e "$WORK/kb/$f" ]; then fail "$part: bake wrote no $f"
    elif ! cmp -s "$WORK/kb/$f" "$KB/$f"; then
      fail "$part: kitbash/$f differs from its bake, $(cmp "$WORK/kb/$f" "$KB/$f" 2>&1 | sed 's/.* differ: //') (make kitbash)"
    fi
  done
done
pass_since "$before" "all $n part scripts' obj and mtl are their bakes"

# Nothing committed that no script makes, nothing baked that is not committed.
(cd "$KB/parts" && ls) >"$WORK/committed"
(cd "$WORK/kb/parts" && ls) >"$WORK/baked"
cmp -s "$WORK/committed" "$WORK/baked" && pass "the same $(wc -l <"$WORK/baked") files in parts/" ||
  fail "parts/ differs from the bake: $(diff "$WORK/committed" "$WORK/baked" | grep '^[<>]' | head -5 | tr '\n' ' ')"
cmp -s "$WORK/kb/manifest.json" "$KB/manifest.json" && pass "manifest.json is its bake" ||
  fail "kitbash/manifest.json differs from its bake, $(cmp "$WORK/kb/manifest.json" "$KB/manifest.json" 2>&1 | sed 's/.* differ: //') (make kitbash)"
finish
