#!/bin/sh
# The single-node benchmark of `make bench`: one square node of 300, 600 and
# 1000 units a side (cut into tiles by the default --tile), imperial, one
# thread. For each size, the seconds of every phase (--stats, summed over
# jobs) and, from one size to the next, how much each phase grew beside how
# much the sub-panels did: a phase that grows faster than the sub-panels does
# more work per sub-panel on a larger node. The writer's own yardstick is the
# output's bytes (longer vertex indices, longer pipes across larger tiles),
# printed beside it.
#
# Then the OBJ end to end beside the bare write limit: the same bytes written
# to the same file system through the same file layer (nn_file: temporary,
# buffer, writeback hints, rename) with nothing to generate or format
# (bench/nn_write_bench.c, beside NURNIE), measured in the same run, right
# after; and the end to end again on every core, with its speed-up over one
# thread; and both again into tmpfs, where no disk caps the write. Asserts
# nothing.
#
# usage: bench/node.sh NURNIE [SIDES (default "300 600 1000")]
set -eu
NURNIE=${1:?usage: bench/node.sh NURNIE [SIDES]}
SIDES=${2:-300 600 1000}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-node.XXXXXX")
trap 'rm -rf "$WORK" /dev/shm/nurnie-node.obj /dev/shm/nurnie-node.mtl' EXIT
OUT=${BENCH_OUT:-$WORK}
WRITER=$(dirname "$NURNIE")/nn_write_bench
CORES=$(nproc)

# One run per side: "side sub-panels bytes wall name seconds name seconds ..."
for side in $SIDES; do
  printf '{"nurnie_frame": 1, "name": "node%s", "nodes": [{"name": "plate", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [%s, %s]}]}\n' \
    "$side" "$side" "$side" > "$WORK/frame.json"
  t0=$(date +%s.%N)
  "$NURNIE" run imperial "$WORK/frame.json" -o "$OUT/node.obj" --seed 1 --threads 1 --stats 2> "$WORK/stats"
  t1=$(date +%s.%N)
  bytes=$(stat -c %s "$OUT/node.obj")
  wall1=$(echo "$t0 $t1" | awk '{ print $2 - $1 }')
  # The bare write of the very bytes, then the run again on every core.
  bare=-
  [ -x "$WRITER" ] && bare=$("$WRITER" "$OUT/node.obj" "$OUT/bare.obj" | awk '{ print $2 }')
  rm -f "$OUT/node.obj" "$OUT/node.mtl"
  wallN=-
  if [ "$CORES" -gt 1 ]; then
    t0=$(date +%s.%N)
    "$NURNIE" run imperial "$WORK/frame.json" -o "$OUT/node.obj" --seed 1 --threads "$CORES" -q
    t1=$(date +%s.%N)
    wallN=$(echo "$t0 $t1" | awk '{ print $2 - $1 }')
    rm -f "$OUT/node.obj" "$OUT/node.mtl"
  fi
  echo "$side $bytes $wall1 $bare $wallN" >> "$WORK/limits"
  awk -v side="$side" -v bytes="$bytes" -v wall="$wall1" '
    /triangles \(/ { panels = $8 }
    /seconds by phase/ { sub(/.*jobs\): */, ""); gsub(/,/, ""); phases = $0 }
    END { print side, panels, bytes, wall, phases }' "$WORK/stats" >> "$WORK/runs"
done

awk '
  {
    side[NR] = $1; panels[NR] = $2; bytes[NR] = $3; wall[NR] = $4
    for (i = 5; i < NF; i += 2) {
      if (!($i in known)) { known[$i] = 1; names[++nnames] = $i }
      s[NR, $i] = $(i + 1)
    }
  }
  END {
    printf "imperial, one square node, one thread: seconds by phase (summed over jobs)\n"
    printf "%-11s", "side"; for (r = 1; r <= NR; r++) printf " %9s", side[r]
    for (r = 2; r <= NR; r++) printf "  %8s", side[r - 1] "->" side[r]
    printf "\n"
    for (r = 1; r <= NR; r++) mb[r] = bytes[r] / 1e6
    row("sub-panels", panels, "%9d")
    row("MB", mb, "%9.1f")
    for (k = 1; k <= nnames; k++) {
      n = names[k]
      printf "%-11s", n
      for (r = 1; r <= NR; r++) printf " %9.3f", s[r, n]
      for (r = 2; r <= NR; r++) printf "  %8s", ratio(s[r, n], s[r - 1, n])
      printf "\n"
    }
    printf "%-11s", "wall"; for (r = 1; r <= NR; r++) printf " %9.2f", wall[r]
    for (r = 2; r <= NR; r++) printf "  %8s", ratio(wall[r], wall[r - 1])
    printf "\n\ngrowth: each phase'"'"'s seconds over the smaller size'"'"'s; linear is the sub-panels'"'"' row\n"
    printf "(the write'"'"'s, the MB row). Phases under 0.01 s are noise.\n"
  }
  function ratio(a, b) { return b > 0 ? sprintf("%.2fx", a / b) : "-" }
  function row(label, v, fmt,   r) {
    printf "%-11s", label; for (r = 1; r <= NR; r++) printf " " fmt, v[r]
    for (r = 2; r <= NR; r++) printf "  %8s", ratio(v[r], v[r - 1])
    printf "\n"
  }' "$WORK/runs"

# End to end beside the bare write limit (MB/s), one thread and every core.
echo
awk -v cores="$CORES" '
  BEGIN {
    printf "OBJ end to end beside the bare write limit (the same bytes through nn_file, nothing formatted), MB/s\n"
    printf "%-6s %9s %9s %9s %8s", "side", "MB", "bare", "1 thread", "of bare"
    if (cores > 1) printf " %9s %8s %8s", cores " thr", "of bare", "speed-up"
    printf "\n"
  }
  {
    mb = $2 / 1e6
    bare = $4 == "-" ? 0 : mb / $4
    one = mb / $3
    printf "%-6s %9.1f %9s %9.0f %8s", $1, mb, (bare > 0 ? sprintf("%.0f", bare) : "-"), one, (bare > 0 ? sprintf("%.0f%%", 100 * one / bare) : "-")
    if (cores > 1 && $5 != "-") {
      many = mb / $5
      printf " %9.0f %8s %7.2fx", many, (bare > 0 ? sprintf("%.0f%%", 100 * many / bare) : "-"), $3 / $5
    }
    printf "\n"
  }' "$WORK/limits"

# The same end to end into memory (tmpfs), where no disk caps the write: what
# the formatting and the relay give on one thread and on every core. On a
# disk that one thread nearly fills, more threads cannot go faster.
SHM=/dev/shm
if [ "$CORES" -gt 1 ] && [ -d "$SHM" ] && [ -w "$SHM" ]; then
  echo
  echo "OBJ end to end into $SHM (tmpfs: no disk), MB/s"
  printf '%-6s %9s %9s %9s %8s\n' side MB "1 thread" "$CORES thr" speed-up
  for side in $SIDES; do
    printf '{"nurnie_frame": 1, "name": "node%s", "nodes": [{"name": "plate", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [%s, %s]}]}\n' \
      "$side" "$side" "$side" > "$WORK/frame.json"
    line=$side
    for threads in 1 "$CORES"; do
      t0=$(date +%s.%N)
      "$NURNIE" run imperial "$WORK/frame.json" -o "$SHM/nurnie-node.obj" --seed 1 --threads "$threads" -q
      t1=$(date +%s.%N)
      bytes=$(stat -c %s "$SHM/nurnie-node.obj")
      rm -f "$SHM/nurnie-node.obj" "$SHM/nurnie-node.mtl"
      line="$line $(echo "$t0 $t1" | awk '{ print $2 - $1 }')"
    done
    echo "$line $bytes" | awk '{ mb = $4 / 1e6; printf "%-6s %9.1f %9.0f %9.0f %7.2fx\n", $1, mb, mb / $2, mb / $3, $2 / $3 }'
  done
fi
