#!/bin/sh
# extract.sh DOC OUT: writes every ```lua block of DOC whose first line reads
# "-- PATH (TAG)" to OUT/TAG/PATH (a TAG of several words joined by '-'), so
# the walk-through in docs/styles.md can be run as it is written
# (docs/guide/make.sh, tests/cli/test_packs.sh).
set -eu
doc=$1 out=$2
awk -v out="$out" '
  /^```lua$/ { inside = 1; first = 1; file = ""; next }
  /^```$/ { if (file != "") close(file); inside = 0; file = ""; next }
  inside && first {
    first = 0
    if ($0 ~ /^-- [A-Za-z0-9_.\/-]+ \([a-z0-9 ]+\)$/) {
      path = $2
      tag = substr($0, index($0, "(") + 1)
      tag = substr(tag, 1, length(tag) - 1)
      gsub(/ /, "-", tag)
      file = out "/" tag "/" path
      dir = file
      sub(/\/[^\/]*$/, "", dir)
      system("mkdir -p \"" dir "\"")
    }
  }
  inside && file != "" { print > file }
' "$doc"
