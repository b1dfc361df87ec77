#!/bin/sh
# The scale benchmark of `make bench`: generated frames of about 10^3 .. 10^6
# sub-panels, run end to end with the imperial style on one thread and on all
# of them. Prints a table; asserts nothing.
#
# Per run: sub-panels, triangles, wall seconds, sub-panels/s, triangles/s,
# MB/s of OBJ, peak RSS (GNU time), and the seconds by phase from --stats
# (summed over jobs): layout (grid .. record), place (cuboids, wedges, fill),
# rules, pipes (pipes, connectors), mesh (plates, tiles, emit) and write.
# "limit" is the bare write limit, measured in the same run: the OBJ's bytes
# over the seconds spent writing the very same meshes (no generation in it).
#
# Last, the largest frame as a glb with --instances: seconds, MB, peak RSS.
#
# usage: bench/scale.sh NURNIE [MAX_EXPONENT (3..6, default 6) [MIN_EXPONENT (default 3)]]
set -eu
NURNIE=${1:?usage: bench/scale.sh NURNIE [MAX_EXPONENT]}
MAX=${2:-6}
MIN=${3:-3}
CORES=$(nproc)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-bench.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
# Where the OBJ goes: BENCH_OUT=/dev/shm keeps a disk's writeback out of the
# figures (while the OBJ fits in memory; 10^6 makes about 35 GB).
OUT=${BENCH_OUT:-$WORK}
TIME=/usr/bin/time
[ -x "$TIME" ] || { echo "bench/scale.sh: needs GNU time (apt-get install time)" >&2; exit 1; }

# One run; prints its row, and keeps "size threads seconds sub-panels" in $WORK/walls.
run() {
  label=$1 json=$2 threads=$3
  obj="$OUT/ship.obj"
  $TIME -f "%e %M" -o "$WORK/time" "$NURNIE" run imperial "$json" -o "$obj" --seed 1 --threads "$threads" \
    --stats 2>"$WORK/stats"
  bytes=$(stat -c %s "$obj")
  rm -f "$obj" "$OUT/ship.mtl"
  awk -v label="$label" -v threads="$threads" -v bytes="$bytes" '
    FILENAME ~ /time$/ { wall = $1; rss = $2 / 1024; next }
    /triangles \(/ { tri = $4; panels = $8 }
    /seconds by phase/ {
      sub(/.*jobs\):/, "")
      n = split($0, parts, ",")
      for (i = 1; i <= n; i++) {
        split(parts[i], kv, " ")
        name = kv[1]; s = kv[2] + 0
        if (name ~ /^(grid|pattern|subpanels|seams|record)$/) layout += s
        else if (name ~ /^(cuboids|wedges|fill)$/) place += s
        else if (name == "rules") rules += s
        else if (name ~ /^(pipes|connectors)$/) pipes += s
        else if (name == "write") write = s
        else mesh += s
      }
    }
    END {
      mb = bytes / 1e6
      limit = write > 0 ? mb / write : 0
      share = limit > 0 ? 100 * (mb / wall) / limit : 0
      lp = (layout + place) > 0 ? panels / (layout + place) : 0
      printf "%s %d %.3f %d\n", label, threads, wall, panels >> walls
      printf "%-6s %2d %9d %11d %8.2f %10.0f %11.0f %7.0f %7.0f %6.0f | %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f | %7.0f %5.0f%% %9.0f\n",
        label, threads, panels, tri, wall, panels / wall, tri / wall, mb, mb / wall, rss,
        layout, place, rules, pipes, mesh, write, limit, share, lp
    }' walls="$WORK/walls" "$WORK/time" "$WORK/stats"
}

# Layout and placement alone (bench/place.lua: imperial's values, no mesh made
# or written), one thread: sub-panels per second of the phases' own seconds,
# and of the whole run with its Lua states and frame. Kept for the end.
place() {
  label=$1 json=$2
  $TIME -f "%e" -o "$WORK/time" "$NURNIE" run "$(dirname "$0")/place.lua" "$json" -o "$OUT/place.obj" --seed 1 \
    --threads 1 --stats 2>"$WORK/stats"
  rm -f "$OUT/place.obj" "$OUT/place.mtl"
  awk -v label="$label" '
    FILENAME ~ /time$/ { wall = $1; next }
    /triangles \(/ { panels = $8 }
    /seconds by phase/ {
      sub(/.*jobs\):/, "")
      n = split($0, parts, ",")
      for (i = 1; i <= n; i++) { split(parts[i], kv, " "); if (kv[1] != "write") phases += kv[2] }
    }
    END { printf "%-6s %9d sub-panels: phases %.3f s, %.0f/s; whole run %.2f s, %.0f/s\n", label, panels, phases, panels / phases, wall, panels / wall }
  ' "$WORK/time" "$WORK/stats" >> "$WORK/place"
}

echo "imperial, end to end (OBJ written to a file and removed); phase seconds are summed over jobs"
printf "%-6s %2s %9s %11s %8s %10s %11s %7s %7s %6s | %6s %6s %6s %6s %6s %6s | %7s %6s %9s\n" \
  size thr sub-panels triangles seconds panels/s tris/s MB MB/s RSS_MB \
  layout place rules pipes mesh write limit of_lim lay+pl/s
exp=$MIN
while [ "$exp" -le "$MAX" ]; do
  sh "$(dirname "$0")/frame.sh" "$exp" > "$WORK/frame.json"
  run "1e$exp" "$WORK/frame.json" 1
  [ "$CORES" -gt 1 ] && run "1e$exp" "$WORK/frame.json" "$CORES"
  place "1e$exp" "$WORK/frame.json"
  exp=$((exp + 1))
done

echo
echo "layout and placement alone (bench/place.lua, one thread, no mesh)"
cat "$WORK/place"

# Beside the table: the threads' speed-up at each size, and how the time grows
# with ten times the sub-panels.
awk -v cores="$CORES" '
  { wall[$1 " " $2] = $3; panels[$1] = $4; if (!($1 in seen)) { seen[$1] = 1; order[n++] = $1 } }
  END {
    for (i = 0; i < n; i++) {
      s = order[i]
      if (cores > 1 && (s " " cores) in wall && wall[s " " cores] > 0)
        printf "%s: %d threads %.2fx one\n", s, cores, wall[s " 1"] / wall[s " " cores]
    }
    for (i = 1; i < n; i++) {
      a = order[i - 1]; b = order[i]
      if (wall[a " 1"] > 0 && panels[a] > 0)
        printf "%s -> %s: %.1fx the sub-panels in %.1fx the time (one thread)\n", a, b, panels[b] / panels[a], wall[b " 1"] / wall[a " 1"]
    }
  }' "$WORK/walls"

# The largest frame again as a glb with --instances (all threads): what a ship
# too big for a plain mesh costs as shapes and placements.
sh "$(dirname "$0")/frame.sh" "$MAX" > "$WORK/frame.json"
$TIME -f "%e %M" -o "$WORK/time" "$NURNIE" run imperial "$WORK/frame.json" -o "$OUT/ship.glb" --instances \
  --seed 1 --threads "$CORES" -q
bytes=$(stat -c %s "$OUT/ship.glb")
rm -f "$OUT/ship.glb"
awk -v bytes="$bytes" -v max="$MAX" -v cores="$CORES" '{ printf "\n1e%s as glb --instances, %d threads: %.2f s, %.0f MB, peak RSS %.0f MB\n", max, cores, $1, bytes / 1e6, $2 / 1024 }' "$WORK/time"
