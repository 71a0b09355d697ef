#!/usr/bin/env bash
# Times the whole default report: reports/paper.json (four scenarios, all pages, all videos
# at 1280x720). Prints every run's wall time and peak memory, then the median wall time and
# the largest peak; exits 1 when over the goal (90 s, 500 MB on a 2-core machine).
#
#     tests/bench/bench_report.sh [BUILD_DIR [RUNS]]      # default: build, 3 runs
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
runs=${2:-3}
bin=$build/src/cli/stickslip
goal_s=90
goal_mb=500
[ -x "$bin" ] || { echo "bench_report: no $bin (build the CLI first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench_report: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "stickslip report reports/paper.json, $runs runs, $(nproc) cores ($(uname -m))"
walls=()
peak_kb=0
for i in $(seq "$runs"); do
    # %e: wall seconds, %M: peak resident set, KiB. stderr is not a terminal: the report is quiet.
    /usr/bin/time -f "%e %M" -o "$work/time" "$bin" report --out "$work/paper" 2>"$work/err" ||
        { cat "$work/err" >&2; exit 1; }
    read -r wall kb <"$work/time"
    printf '  run %d: %6.1f s, %4d MB peak\n' "$i" "$wall" $((kb / 1024))
    walls+=("$wall")
    ((kb > peak_kb)) && peak_kb=$kb
done
frames=$(du -b "$work"/paper/videos/*.mp4 | awk '{s += $1} END {printf "%.1f", s / 1e6}')
median=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
printf 'median wall %.1f s (goal < %d s), peak memory %d MB (goal < %d MB), videos %s MB\n' \
    "$median" "$goal_s" $((peak_kb / 1024)) "$goal_mb" "$frames"
awk -v m="$median" -v g="$goal_s" 'BEGIN {exit !(m < g)}' && ((peak_kb / 1024 < goal_mb))
