# `make install` puts nurnie, its scripts, rules and kitbash under a prefix, and
# the installed program finds them there, from any folder.
. "$(dirname "$0")/lib.sh"

build=$(dirname "$NURNIE")
cmake --install "$build" --prefix "$WORK/prefix" >/dev/null || { fail "cmake --install"; finish; }
inst="$WORK/prefix/bin/nurnie"
[ -x "$inst" ] || fail "no bin/nurnie"
for d in scripts/nurnie scripts/styles rules kitbash; do
  [ -d "$WORK/prefix/share/nurnie/$d" ] || fail "no share/nurnie/$d"
done
"$inst" --version > "$WORK/version"
grep -qF "$WORK/prefix/share/nurnie" "$WORK/version" && pass "installed nurnie uses its own share/nurnie" ||
  fail "installed nurnie reads scripts from: $(cat "$WORK/version")"
mkdir -p "$WORK/elsewhere"
cp "$FRAMES/trench.json" "$WORK/elsewhere/"
( cd "$WORK/elsewhere" && "$inst" run plates trench.json -q ) || fail "installed run"
[ -s "$WORK/elsewhere/trench.obj" ] && pass "installed nurnie runs a built-in style from another folder" || fail "no output"
finish
