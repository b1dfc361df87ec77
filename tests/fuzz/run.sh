#!/bin/sh
# `make fuzz`: runs each libFuzzer harness for SECONDS from its corpus in
# tests/fuzz/corpus/<harness>/ (read-only; `make test` replays these corpora
# through tests/fuzz/replay.c; what the fuzzer finds goes to
# BUILD/corpus/<harness>/, crashes to BUILD/artifacts/). Exits 1 when any
# harness found a crash, a hang or a leak; prints the reproducer's path.
#
# usage: tests/fuzz/run.sh BUILD_DIR [SECONDS (default 60)] [HARNESS...]
set -u
BUILD=${1:?usage: tests/fuzz/run.sh BUILD_DIR [SECONDS] [HARNESS...]}
SECONDS_EACH=${2:-60}
shift 2 2>/dev/null || shift $#
HERE=$(cd "$(dirname "$0")" && pwd)
HARNESSES=${*:-frame part style hull}
mkdir -p "$BUILD/artifacts"
failed=""
for h in $HARNESSES; do
  bin="$BUILD/fuzz_$h"
  [ -x "$bin" ] || { echo "fuzz: $bin is not built" >&2; exit 2; }
  mkdir -p "$BUILD/corpus/$h"
  echo "== fuzz_$h for ${SECONDS_EACH}s"
  # -timeout: one input may take this long before it counts as a hang; the
  # style harness's own step limit ends a runaway script well within it.
  # a style input is a few --set lines; frames and parts are files
  max_len=8192; [ "$h" = style ] && max_len=600
  # the part harness starts from the kitbash tests' refused parts too
  seeds=""; [ "$h" = part ] && seeds="$HERE/../data/kitbash/bad"
  [ "$h" = hull ] && seeds="$HERE/../data/hulls $HERE/../data/meshes/bad"
  if "$bin" -max_total_time="$SECONDS_EACH" -timeout=25 -rss_limit_mb=3072 -max_len=$max_len -len_control=10 \
      -dict="$HERE/$h.dict" -artifact_prefix="$BUILD/artifacts/$h-" -print_final_stats=1 \
      "$BUILD/corpus/$h" "$HERE/corpus/$h" $seeds >"$BUILD/fuzz_$h.log" 2>&1; then
    grep -E "^#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss" "$BUILD/fuzz_$h.log" | tr '\n' ' '
    echo
  else
    failed="$failed $h"
    grep -E "ERROR|SUMMARY|fuzz: |Test unit written" "$BUILD/fuzz_$h.log" | head -n 8
  fi
done
if [ -n "$failed" ]; then
  echo "fuzz: crashes in:$failed (logs in $BUILD/fuzz_*.log, inputs in $BUILD/artifacts/)" >&2
  exit 1
fi
echo "fuzz: no crash, hang or leak found"
