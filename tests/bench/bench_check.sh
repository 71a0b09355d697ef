#!/usr/bin/env bash
# Times `stickslip check` of the four shipped paper scenarios (tests/check/paper.json: the
# metrics of every controller, 3 frames each at 640x360, the scenario page at 960x540)
# against the committed baselines. Prints every run's wall time and peak memory, then the
# median and the load; exits 1 when the median is over the goal (10 s on a 2-core machine).
#
#     tests/bench/bench_check.sh [BUILD_DIR [RUNS]]      # default: build, 5 runs
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
runs=${2:-5}
bin=$build/src/cli/stickslip
goal_s=10
[ -x "$bin" ] || { echo "bench_check: no $bin (build the CLI first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench_check: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "stickslip check tests/check/paper.json, $runs runs, $(nproc) cores ($(uname -m)), load $(cut -d' ' -f1-3 /proc/loadavg)"
walls=()
for i in $(seq "$runs"); do
    # %e: wall seconds, %M: peak resident set, KiB. A failing item would make this no benchmark.
    /usr/bin/time -f "%e %M" -o "$work/time" "$bin" check "$root/tests/check/paper.json" \
        --baseline "$root/tests/check/baseline" --out "$work/diff" >"$work/out" 2>&1 ||
        { cat "$work/out" >&2; exit 1; }
    read -r wall kb <"$work/time"
    printf '  run %d: %5.2f s, %4d MB peak\n' "$i" "$wall" $((kb / 1024))
    walls+=("$wall")
done
median=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
printf 'median wall %.2f s (goal < %d s), %s; load after: %s\n' "$median" "$goal_s" "$(tail -1 "$work/out")" \
    "$(cut -d' ' -f1-3 /proc/loadavg)"
awk -v m="$median" -v g="$goal_s" 'BEGIN {exit !(m < g)}'
