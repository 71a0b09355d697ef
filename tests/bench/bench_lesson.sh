#!/usr/bin/env bash
# Times `stickslip lesson` on the shipped reports/lessons/what-is-stick-slip.json at 1280x720,
# 25 fps (the issue's goal: wall time <= the lesson's own duration on 2 cores, peak memory
# < 400 MB). Prints each run's wall time, CPU time and peak memory, then the medians and the
# ratio of wall time to the video's duration; exits 1 when a goal is missed.
#
#     tests/bench/bench_lesson.sh [BUILD_DIR [RUNS [LESSON]]]   # default: build, 3 runs
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
runs=${2:-3}
lesson=${3:-$root/reports/lessons/what-is-stick-slip.json}
bin=$build/src/cli/stickslip
[ -x "$bin" ] || { echo "bench_lesson: no $bin (build the CLI first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench_lesson: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

echo "stickslip lesson $(basename "$lesson") at 1280x720, 25 fps, $runs runs, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
walls=() cpus=() mbs=()
for i in $(seq "$runs"); do
    /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$bin" lesson "$lesson" --out "$work/lesson.mp4" --size 1280x720 --fps 25 \
        >/dev/null 2>"$work/err" || { cat "$work/err" >&2; exit 1; }
    read -r wall user sys kb <"$work/time"
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN {print u + s}')
    printf '  run %d: %6.2f s wall, %6.2f s CPU, %4d MB peak\n' "$i" "$wall" "$cpu" $((kb / 1024))
    walls+=("$wall") cpus+=("$cpu") mbs+=($((kb / 1024)))
done
# The video's duration, from the command's own summary line ("..., 120.8 s, 8 chapters, ...").
duration=$(sed -n 's/.*1280x720, \([0-9.]*\) s,.*/\1/p' "$work/err")
wall=$(printf '%s\n' "${walls[@]}" | median)
cpu=$(printf '%s\n' "${cpus[@]}" | median)
mb=$(printf '%s\n' "${mbs[@]}" | median)
awk -v w="$wall" -v c="$cpu" -v d="$duration" -v mb="$mb" 'BEGIN {
    printf "median: %.2f s wall, %.2f s CPU, %d MB peak, for %.1f s of video: %.2f x its duration (goal <= 1), memory goal < 400 MB\n", w, c, mb, d, w / d
    exit !(w <= d && mb < 400)
}'
