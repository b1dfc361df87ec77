# The catalogue of bad input (tests/data/catalogue.txt): every case exits 2
# with its message on the first line of stderr, leaves an earlier output
# untouched and writes nothing else.
. "$(dirname "$0")/lib.sh"

DATA="$NN_TESTS/data"
OUT="$WORK/ships"
mkdir -p "$OUT"
printf 'an earlier ship\n' > "$OUT/ship.obj"
printf 'its materials\n' > "$OUT/ship.mtl"
cp "$OUT/ship.obj" "$WORK/ship.obj.orig"
cp "$OUT/ship.mtl" "$WORK/ship.mtl.orig"
ls -A "$OUT" > "$WORK/listing.orig"

# The generated inputs: too big to keep in the tree (sparse: no disk is used).
truncate -s 104857600 "$WORK/big.json"
mkdir -p "$WORK/huge-part" "$WORK/garbage-part"
truncate -s 70000000 "$WORK/huge-part/huge.obj"
printf '\211PNG\r\n\032\n\000\000\000\rIHDR\000\000\000\020\377\376 v f \000' > "$WORK/garbage-part/garbage.obj"
# A glb whose nodes nest 10^4 deep (some 190 KB).
python3 "$DATA/meshes/bad/make_bad.py" --deep "$WORK/deep.glb" || fail "make_bad.py --deep"

# A path of the table: @NAME an example frame, @work/F a generated file,
# @data/P or anything without an @ under tests/data, @dir:P a folder holding
# only tests/data/P.
resolve() {
  case $1 in
    @work/*) echo "$WORK/${1#@work/}" ;;
    @data/*) echo "$DATA/${1#@data/}" ;;
    @dir:*)
      d="$WORK/dir-$(basename "${1#@dir:}")"
      mkdir -p "$d" && cp "$DATA/${1#@dir:}" "$d/" && echo "$d" ;;
    @*) echo "$FRAMES/${1#@}.json" ;;
    *) echo "$DATA/$1" ;;
  esac
}

trim() { printf '%s' "$1" | sed 's/^ *//; s/ *$//'; }

n=0
before=$(failures)
while IFS= read -r line; do
  case $line in '#'* | '') continue ;; esac
  name=$(trim "$(printf '%s' "$line" | cut -d'|' -f1)")
  style=$(trim "$(printf '%s' "$line" | cut -d'|' -f2)")
  frame=$(trim "$(printf '%s' "$line" | cut -d'|' -f3)")
  opts=$(trim "$(printf '%s' "$line" | cut -d'|' -f4)")
  want=$(trim "$(printf '%s' "$line" | cut -d'|' -f5-)")
  n=$((n + 1))
  case $style in */* | *.lua | @*) style=$(resolve "$style") ;; esac
  frame=$(resolve "$frame")
  set --
  if [ "$opts" != "-" ]; then
    for o in $opts; do
      case $o in @*) o=$(resolve "$o") ;; *) o=$(printf '%s' "$o" | perl -pe 's/\\x([0-9a-fA-F]{2})/chr(hex($1))/ge') ;; esac
      set -- "$@" "$o"
    done
  fi
  # timeout: a case that hangs fails here instead of holding up the suite
  if expect_exit 2 "$name" -- timeout 120 "$NURNIE" run "$style" "$frame" -o "$OUT/ship.obj" --threads 2 "$@"; then
    first=$(head -n 1 "$WORK/err")
    case $first in
      "nurnie: "*) ;;
      *) fail "$name: the first line is not the message: $first" ;;
    esac
    if printf '%s' "$first" | grep -qF -- "$want"; then :; else
      fail "$name: the first line lacks '$want'; got: $first"
    fi
    if printf '%s' "$first" | LC_ALL=C grep -q '[[:cntrl:]]'; then fail "$name: control characters in the message"; fi
  fi
  cmp -s "$OUT/ship.obj" "$WORK/ship.obj.orig" || fail "$name: the earlier ship.obj was changed"
  cmp -s "$OUT/ship.mtl" "$WORK/ship.mtl.orig" || fail "$name: the earlier ship.mtl was changed"
  ls -A "$OUT" | cmp -s - "$WORK/listing.orig" || fail "$name: files were written: $(ls -A "$OUT" | tr '\n' ' ')"
done < "$DATA/catalogue.txt"
[ "$n" -ge 40 ] || fail "only $n cases in the catalogue"
pass_since "$before" "$n cases"
finish
