# The style author's guide covers the whole Lua API: every name the engine
# registers at run time (the nurnie module, the methods of each userdata type,
# the fields of nodes and parts, the public functions of the scripts/nurnie
# modules a style uses, the pipeline's parameters) appears in docs/styles.md,
# and every binding registered in C is declared in the LuaLS annotation file
# scripts/meta/nurnie.lua, which must also load.
. "$(dirname "$0")/lib.sh"
DOC="$NN_SRC/docs/styles.md"
META="$NN_SRC/scripts/meta/nurnie.lua"

# api_names.lua asks a node and a part for every word of the engine's C
# source (FIELD_CANDIDATES, put before it here): what they answer are their
# fields, found from the running engine, however their lookup is written.
{
  printf 'local FIELD_CANDIDATES = {\n'
  cat "$NN_SRC"/engine/*/*.c | grep -o '[A-Za-z_][A-Za-z_0-9]*' | LC_ALL=C sort -u | sed 's/.*/  "&",/'
  printf '}\n'
  cat "$NN_TESTS/lua/api_names.lua"
} > "$WORK/api_names.lua"
"$NURNIE" test "$WORK/api_names.lua" > "$WORK/names" 2> "$WORK/err" || fail "api_names.lua: $(cat "$WORK/err")"
sed -i '$d' "$WORK/names" # its "ok" line
[ "$(wc -l < "$WORK/names")" -gt 100 ] || fail "only $(wc -l < "$WORK/names") names listed"
# As many fields as the bindings had when this was written: fewer means the
# probe has lost some, not that the API has.
for t in Node:14 Part:8; do
  got=$(grep -c "^${t%%:*}\.field " "$WORK/names")
  [ "$got" -ge "${t##*:}" ] || fail "only $got fields of ${t%%:*} found, wanted ${t##*:} or more"
done

var_of() {
  case $1 in Mesh) echo mesh ;; Rng) echo rng ;; Layout) echo layout ;; Grid) echo grid ;;
    PlanarMap) echo map ;; Frame) echo frame ;; Node) echo node ;; Part) echo part ;; esac
}

# The block of one class in the meta file: from ---@class to the next blank line.
class_block() { awk -v c="---@class nurnie.$1" '$0 == c || index($0, c " ") == 1 {on = 1} on && /^$/ {exit} on' "$META"; }

missing_doc=0; missing_meta=0; n=0
while read -r kind name; do
  n=$((n + 1))
  case $kind in
    nurnie) doc="nurnie.$name"; meta="nurnie.$name" ;;
    module) doc="$name"; meta="" ;;
    param) doc="\`$name\`"; meta="" ;;
    *.field) t=${kind%.field}; doc="$(var_of "$t").$name"; meta="---@field $name " ;;
    *) doc="$(var_of "$kind"):$name("; meta="function $kind:$name(" ;;
  esac
  if ! grep -qF -- "$doc" "$DOC"; then
    fail "docs/styles.md does not document $kind $name (no '$doc')"; missing_doc=$((missing_doc + 1))
  fi
  [ -z "$meta" ] && continue
  case $kind in
    *.field) class_block "${kind%.field}" | grep -qF -- "$meta" ;;
    nurnie) grep -qF -- "function $meta(" "$META" || grep -qF -- "---@field $name " "$META" ;;
    *) grep -qF -- "$meta" "$META" ;;
  esac || { fail "scripts/meta/nurnie.lua does not declare $kind $name (no '$meta')"; missing_meta=$((missing_meta + 1)); }
done < "$WORK/names"
[ $missing_doc -eq 0 ] && pass "all $n names are in docs/styles.md" || fail "$missing_doc of $n names undocumented"
[ $missing_meta -eq 0 ] && pass "every binding is declared in scripts/meta/nurnie.lua" ||
  fail "$missing_meta bindings undeclared"

# The meta file is Lua that loads (in the sandbox, it only declares).
printf 'local m = require "meta.nurnie"\nassert(type(m) == "table" and type(m.rng) == "function")\n' > "$WORK/meta_loads.lua"
"$NURNIE" test "$WORK/meta_loads.lua" > /dev/null 2> "$WORK/err" && pass "the meta file loads" ||
  fail "the meta file does not load: $(cat "$WORK/err")"
head -n 1 "$META" | grep -q '^---@meta' && pass "the meta file starts with ---@meta" || fail "no ---@meta line"
finish
