#!/usr/bin/env bash
# Runs each fuzz target for a bounded time on a copy of its seed corpus (corpus/TARGET, the
# minimised corpus of its long runs in grown/TARGET, and regressions/TARGET) and prints one
# line per target: executions, corpus growth, findings. A finding (a broken invariant, a crash,
# a sanitizer report) fails the script and leaves the input as build-fuzz/findings/*.
# Targets run side by side, one per core (STICKSLIP_FUZZ_JOBS to change that).
# Usage: tests/fuzz/run.sh BUILD_DIR [SECONDS_PER_TARGET]   (targets built with STICKSLIP_FUZZ=ON)
set -euo pipefail
build=${1:?usage: run.sh BUILD_DIR [SECONDS]}
seconds=${2:-30}
src=$(cd "$(dirname "$0")" && pwd)
targets=(json scenario report map lesson dict)
mkdir -p "$build/findings"
jobs=${STICKSLIP_FUZZ_JOBS:-$(nproc)}  # targets fuzzed at once, one core each

# One target for `seconds`; its result line goes to $build/fuzz_$t.result.
fuzz() {
  local t=$1 corpus="$build/corpus/$1" log="$build/fuzz_$1.log" result
  rm -rf "$corpus"
  mkdir -p "$corpus"
  cp "$src/corpus/$t/"* "$corpus/"
  for d in grown regressions; do
    [ -d "$src/$d/$t" ] && cp "$src/$d/$t/"* "$corpus/" 2>/dev/null || true
  done
  rm -f "$corpus/README.md"
  local inputs
  inputs=$(ls "$corpus" | wc -l)
  # -rss_limit_mb: the loaders refuse files over 1 MiB, so more memory is a finding too.
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$build/findings/$t-" "$corpus" > "$log" 2>&1; then
    result="no finding"
  else
    result="FINDING (see $log and $build/findings/)"
  fi
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz_$t: $runs executions in ${seconds} s, corpus $inputs -> $(ls "$corpus" | wc -l) inputs, $result" \
    > "$build/fuzz_$t.result"
  # What was found, in the result itself: a CI log may be all a reader has.
  [ "$result" = "no finding" ] || grep -m1 -E "fuzz finding|ERROR: |SUMMARY: " "$log" | cut -c1-300 | sed 's/^/    /' \
    >> "$build/fuzz_$t.result" || true
}

for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  for t in "${targets[@]:i:jobs}"; do fuzz "$t" & done
  wait
done
status=0
for t in "${targets[@]}"; do
  cat "$build/fuzz_$t.result"
  grep -q "no finding" "$build/fuzz_$t.result" || status=1
done
exit $status
