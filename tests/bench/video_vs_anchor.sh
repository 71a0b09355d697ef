#!/usr/bin/env bash
# Video speed, side by side in one run: the matplotlib anchor (../shared/bench/mpl_anim.py,
# 3-panel 720p live plots + ffmpeg/libx264 medium) against `stickslip video` at its defaults
# (1280x720, 30 fps, crf 20, x264 medium), single and quad, on the same number of frames.
# Prints frames/s (median of N runs) and the ratio to the anchor; peak RSS at 1920x1080.
# Usage: tests/bench/video_vs_anchor.sh [BUILD_DIR] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
runs=${2:-3}
anchor=$here/../shared/bench/mpl_anim.py
cli=$build/src/cli/stickslip
frames=300
# Debian's python3-matplotlib belongs to /usr/bin/python3 (not a pyenv python on PATH).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$here/.ci/deps" bench
[ -x "$cli" ] || { echo "build first: cmake --build $build --target stickslip" >&2; exit 1; }

# A 10-s version of the nominal scenario: 300 frames at 30 fps, real time.
sed 's/"duration_s": 60/"duration_s": 10/' "$here/scenarios/nominal.json" > "$work/ten.json"

median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
seconds() { /usr/bin/time -f %e "$@" 2>&1 >/dev/null | tail -1; }

anchor_t=(); single_t=(); quad_t=()
for _ in $(seq "$runs"); do
  anchor_t+=("$(seconds /usr/bin/python3 "$anchor" "$frames" "$work/anchor.mp4")")
  single_t+=("$(seconds "$cli" video "$work/ten.json" --controller tf-smc-pid --out "$work/single.mp4")")
  quad_t+=("$(seconds "$cli" video "$work/ten.json" --quad --out "$work/quad.mp4")")
done
a=$(printf '%s\n' "${anchor_t[@]}" | median)
s=$(printf '%s\n' "${single_t[@]}" | median)
q=$(printf '%s\n' "${quad_t[@]}" | median)
awk -v f="$frames" -v a="$a" -v s="$s" -v q="$q" 'BEGIN {
  printf "frames per run: %d (1280x720, 30 fps, crf 20, x264 medium)\n", f
  printf "matplotlib anchor : %6.1f frames/s (median %.2f s)\n", f / a, a
  printf "stickslip single  : %6.1f frames/s (median %.2f s)  %.1fx the anchor\n", f / s, s, a / s
  printf "stickslip quad    : %6.1f frames/s (median %.2f s)  %.1fx the anchor\n", f / q, q, a / q
}'
rss=$(/usr/bin/time -f %M "$cli" video "$work/ten.json" --quad --size 1920x1080 --out "$work/q1080.mp4" 2>&1 >/dev/null | tail -1)
echo "peak RSS, quad 1920x1080 video: $((rss / 1024)) MB"
