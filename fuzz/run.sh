#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time on a copy of its seed corpus.
# Usage: fuzz/run.sh BIN_DIR SECONDS [RUNS]
#   BIN_DIR  where the targets are (a tree configured with SWW_BUILD_FUZZERS=ON)
#   SECONDS  -max_total_time per target
#   RUNS     optional -runs per target (a long campaign: e.g. 10000000), 0 for no limit
# Each target's corpus is tests/fuzz_corpus/<target>/; a copy is fuzzed, so the committed seeds
# stay as they are. Any finding (crash, sanitizer report, leak, timeout, out-of-memory) fails the
# script; the input that triggered it is kept in BIN_DIR/../findings/. The final statistics
# (executions, coverage, peak memory) are printed per target.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$1"
seconds="$2"
runs="${3:-0}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
findings="$bin/../findings"
mkdir -p "$findings"
failed=()
for corpus in "$here"/tests/fuzz_corpus/*/; do
  target="$(basename "$corpus")"
  if [ ! -x "$bin/$target" ]; then
    echo "fuzz: $target not built in $bin"
    failed+=("$target")
    continue
  fi
  cp -r "$corpus" "$work/$target"
  limit=()
  if [ "$runs" != 0 ]; then limit=(-runs="$runs"); fi
  echo "-- $target (${seconds} s ${limit[*]})"
  if ! UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$bin/$target" \
      -max_total_time="$seconds" "${limit[@]}" -rss_limit_mb=2048 -timeout=10 \
      -print_final_stats=1 -artifact_prefix="$findings/$target-" "$work/$target" \
      >"$work/$target.log" 2>&1; then
    tail -n 60 "$work/$target.log"
    failed+=("$target")
  else
    grep -a -E "^stat::(number_of_executed_units|peak_rss_mb)|cov: " "$work/$target.log" | tail -n 3 || true
  fi
done
if ((${#failed[@]})); then
  echo "fuzzing found problems in: ${failed[*]} (inputs in $findings/)"
  exit 1
fi
