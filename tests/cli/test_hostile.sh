# Hostile and broken styles: each gets exit 2, a message (the "-- expect:" line
# at its top), no output, and an earlier output survives untouched. Those that
# would run away are stopped by the engine's own limits, each shown by the
# message naming the limit, its value and its flag; no assertion is about time
# (a --max-seconds of a minute, unless a style sets its own, turns a hang
# into a wrong message rather than a ctest timeout).
. "$(dirname "$0")/lib.sh"

# The defaults of the limits, as --help lists them: "  --max-steps N ... (default 500000000)".
"$NURNIE" --help > "$WORK/help" || fail "--help"
default_of() { sed -n "s/^  $1 .*(default \([0-9]*\)).*/\1/p" "$WORK/help"; }

printf 'an earlier ship\n' > "$WORK/ship.obj"
printf 'its materials\n' > "$WORK/ship.mtl"
cp "$WORK/ship.obj" "$WORK/ship.obj.orig"
cp "$WORK/ship.mtl" "$WORK/ship.mtl.orig"
rm -f /tmp/nurnie-pwned

limited=0
at_least 50 "hostile styles" "$NN_TESTS"/data/styles/hostile/*.lua
for style in "$NN_TESTS"/data/styles/hostile/*.lua; do
  name=$(basename "$style" .lua)
  want=$(sed -n 's/^-- expect: //p' "$style" | head -n 1)
  args=$(sed -n 's/^-- args: //p' "$style" | head -n 1)
  [ -n "$want" ] || { fail "$name: no '-- expect:' line"; continue; }
  case " $args " in *" --max-seconds "*) ;; *) args="$args --max-seconds 60" ;; esac
  # The limit the style runs into: the one its expect line names.
  case $want in
    *"step limit"* | *--max-steps*) flag=--max-steps ;;
    *"memory limit"* | *--max-memory*) flag=--max-memory ;;
    *"face limit"* | *--max-faces*) flag=--max-faces ;;
    *--max-cells*) flag=--max-cells ;;
    *) flag="" ;;
  esac
  before=$(failures)
  # shellcheck disable=SC2086
  if expect_exit 2 "$name" -- "$NURNIE" run "$style" "$FRAMES/plate.json" -o "$WORK/ship.obj" $args; then
    stderr_has "$want" "$name"
    first=$(head -n 1 "$WORK/err")
    case $first in "nurnie: "*) ;; *) fail "$name: first line is not the message: $first" ;; esac
    printf '%s' "$first" | LC_ALL=C grep -q '[[:cntrl:]]' && fail "$name: control characters in the message"
    if [ -n "$flag" ]; then
      # Its value: from the style's args, else the default.
      value=$(printf ' %s ' "$args" | sed -n "s/.* $flag \([0-9]*\) .*/\1/p")
      [ -n "$value" ] || value=$(default_of "$flag")
      case $first in
        *"limit of $value "*"with $flag)") limited=$((limited + 1)) ;;
        *) fail "$name: the first line does not name the limit of $value and $flag: $first" ;;
      esac
    fi
    pass_since "$before" "$name${flag:+ (stopped by $flag)}"
  fi
  cmp -s "$WORK/ship.obj" "$WORK/ship.obj.orig" || fail "$name: the earlier ship.obj was changed"
  cmp -s "$WORK/ship.mtl" "$WORK/ship.mtl.orig" || fail "$name: the earlier ship.mtl was changed"
done
[ "$limited" -ge 15 ] || fail "only $limited styles stopped by a limit"
[ -e /tmp/nurnie-pwned ] && fail "os.execute ran"
leftovers=$(find "$WORK" -name '.ship*' | wc -l)
[ "$leftovers" -eq 0 ] && pass "no temporary files left" || fail "$leftovers temporary files left"
# A module beside the style that is a link to a file outside every script
# folder is not found, though the link is where require looks.
mkdir -p "$WORK/linked" "$WORK/outside"
printf 'error("escaped")\n' > "$WORK/outside/secret.lua"
ln -s "$WORK/outside/secret.lua" "$WORK/linked/secret.lua"
printf 'require "secret"\n' > "$WORK/linked/style.lua"
expect_exit 2 "require through a link" -- "$NURNIE" run "$WORK/linked/style.lua" "$FRAMES/plate.json" -o "$WORK/linked.obj" &&
  stderr_has "module 'secret' not found" "require through a link" && pass "require through a link is refused"
[ -e "$WORK/linked.obj" ] && fail "the refused run wrote linked.obj"
# A run that succeeds replaces the earlier output.
"$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/ship.obj" -q || fail "good run"
cmp -s "$WORK/ship.obj" "$WORK/ship.obj.orig" && fail "a good run did not replace ship.obj" || pass "a good run replaces it"
finish
