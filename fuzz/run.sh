#!/bin/sh
# fuzz/run.sh BUILD SECONDS [HARNESS...] -- run each libFuzzer harness of BUILD
# (a -DWR_FUZZ=ON build, docs/fuzzing.md) for SECONDS, one after the other,
# from the committed seeds into a scratch corpus (the committed one stays
# small).  Default: every harness.  Findings go to $WR_FUZZ_OUT (default
# /tmp/wr-fuzz): corpus-<h>/, <h>-crash-*, -leak-*, -timeout-*, <h>.log.
# WR_FUZZ_RUNS=N also stops each harness after N executions.
# Exits non-zero at the first harness that found something.
set -eu
build=$1
secs=$2
shift 2
src=$(cd "$(dirname "$0")" && pwd)
out=${WR_FUZZ_OUT:-/tmp/wr-fuzz}
[ $# -gt 0 ] || set -- profile_plain profile_simpack profile_miniprof yaml_model
mkdir -p "$out"
for h in "$@"; do
  mkdir -p "$out/corpus-$h"
  echo "fuzz: $h for $secs s"
  if ! nice "$build/fuzz/fuzz_$h" -max_total_time="$secs" -runs="${WR_FUZZ_RUNS:--1}" -timeout=10 -rss_limit_mb=2048 \
      -max_len=4096 -dict="$src/dict/$h.dict" -artifact_prefix="$out/$h-" -print_final_stats=1 \
      "$out/corpus-$h" "$src/corpus/$h" > "$out/$h.log" 2>&1; then
    tail -n 40 "$out/$h.log"
    echo "fuzz: $h FOUND something: $out/$h-* (keep it in fuzz/regressions/$h/ with the fix)" >&2
    exit 1
  fi
  grep -E '^Done|stat::number_of_executed_units' "$out/$h.log" | tr '\n' ' '
  echo
done
