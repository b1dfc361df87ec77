# nurnie render of an OBJ: the reader's catalogue of malformed files (each
# refused with exit 2 in one line naming the file, the line and the fault,
# and no PNG), and OBJs that read: nurnie's own output read whole, the same
# picture as --preview, and other tools' forms (negative and v/vt/vn
# indices, polygons, CRLF, no final newline, comments).
. "$(dirname "$0")/lib.sh"

R="--size 64x48 --samples 1 -q"

# The catalogue: FILE-TEXT (printf format) | what stderr must hold.
n=0
while IFS='|' read -r text want; do
  [ -n "$text" ] || continue
  n=$((n + 1))
  printf "$text" > "$WORK/bad$n.obj"
  rm -f "$WORK/bad.png"
  expect_exit 2 "catalogue $n" -- "$NURNIE" render "$WORK/bad$n.obj" -o "$WORK/bad.png" $R &&
    stderr_has "bad$n.obj$want" "catalogue $n" && one_line "catalogue $n" && {
      [ -e "$WORK/bad.png" ] && fail "catalogue $n: a PNG was written" || pass "catalogue $n: $(cat "$WORK/err")"
    }
done <<'EOF_CAT'
v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n|:4: malformed f line: a corner's vertex is not there (index 4 with 3 vertices so far)
v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n|:4: malformed f line: a corner's vertex is not there
v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n|:3: malformed f line: a corner's vertex is not there
v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n|:4: malformed f line: fewer than 3 corners
v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n|:4: malformed f line: a corner is not a vertex index
v 0 0\n|:1: malformed v line: fewer than 3 coordinates
# c\r\nv 0 0 x\r\n|:2: malformed v line: a coordinate is not a number
v 0 0 nan\n|:1: malformed v line: a coordinate is not a finite number
v 0 0 1e99\n|:1: malformed v line: a coordinate is not a finite number
v 0 0 0\nv 1 0 0\nv 0 1 0\n|: no faces to render
v 0 0 0\nv 1 0\000 0\nv 0 1 0\nf 1 2 3\n|:2: a NUL byte: not a text OBJ file
EOF_CAT
: > "$WORK/empty.obj"
expect_exit 2 "empty" -- "$NURNIE" render "$WORK/empty.obj" -o "$WORK/bad.png" $R &&
  stderr_has "empty.obj: no faces to render" "empty" && one_line "empty" && pass "an empty OBJ"
mkdir -p "$WORK/dir.obj"
expect_exit 2 "a folder" -- "$NURNIE" render "$WORK/dir.obj" -o "$WORK/bad.png" $R &&
  stderr_has "dir.obj" "a folder" && one_line "a folder" && pass "a folder: $(cat "$WORK/err")"

# Other tools' forms.
printf '# t\r\nmtllib t.mtl\r\nv -2 0 -1\nv 0 0 -1\nv 0 0 1\nv -2 0 1\nvn 0 1 0\nvt 0 0\no a\ng b\nusemtl red\nf -4/1/1 -3/1/1 -2/1/1 -1/1/1\r\nv -1 1 0\nusemtl\nf 1//1 2//1 5//1 # c\nf 2/1 3/1 -1/1\nf 3 4 5\t\nf\t4 1 5' > "$WORK/forms.obj"
printf 'newmtl red\nKd 1 0 0\n' > "$WORK/t.mtl"
"$NURNIE" render "$WORK/forms.obj" -o "$WORK/forms.png" --size 320x200 --samples 16 -q || fail "other tools' forms: exit $?"
expect_image "$WORK/forms.png" 320x200 "forms" && pass "other tools' forms read: $(cat "$WORK/image")"

# nurnie's own OBJ, past one range of the reader (8 MiB): --preview (the
# solids kept as placements of their shapes, the rest as written) and render
# (every triangle read back) give the same picture, but for float rounding.
printf '{"nurnie_frame": 1, "name": "n", "nodes": [{"name": "plate", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [60, 60]}]}\n' > "$WORK/n.json"
"$NURNIE" run imperial "$WORK/n.json" -o "$WORK/n.obj" --seed 1 -q --preview "$WORK/n-preview.png" || fail "run"
bytes=$(stat -c %s "$WORK/n.obj")
[ "$bytes" -gt 9000000 ] || fail "n.obj is $bytes bytes: not past one range"
"$NURNIE" render "$WORK/n.obj" -o "$WORK/n-render.png" -q || fail "render of n.obj"
like_image "$WORK/n-preview.png" "$WORK/n-render.png" && pass "a $bytes-byte OBJ reads back as --preview kept it" ||
  fail "render of a $bytes-byte OBJ differs from its --preview"
finish
