#!/usr/bin/env bash
# Video speed, side by side in one run: a matplotlib anchor (a script of yours given as
# STICKSLIP_ANCHOR, called as `python3 SCRIPT FRAMES OUT.mp4`: the team's draws 3-panel 720p
# live plots and encodes with ffmpeg/libx264 medium) against `stickslip video` at its defaults
# (1280x720, 30 fps, crf 20, x264 medium), single and quad, on the same number of frames, and
# the same with --preset veryfast for comparison. Prints frames/s (median of N runs) and the
# ratio to the anchor; peak RSS at 1920x1080 (quad and single, the defaults).
# Usage: tests/bench/video_vs_anchor.sh [BUILD_DIR] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
runs=${2:-3}
anchor=${STICKSLIP_ANCHOR:-}
[ -f "$anchor" ] || { echo "set STICKSLIP_ANCHOR to the matplotlib anchor script (python3 SCRIPT FRAMES OUT.mp4)" >&2; exit 2; }
cli=$build/src/cli/stickslip
frames=300
# Debian's python3-matplotlib belongs to /usr/bin/python3 (not a pyenv python on PATH).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$here/.ci/deps" bench
[ -x "$cli" ] || { echo "build first: cmake --build $build --target stickslip" >&2; exit 1; }

# A 10-s version of the nominal scenario: 300 frames at 30 fps, real time (its gain set by
# an absolute path, since the copy lives elsewhere).
sed -e 's/"duration_s": 60/"duration_s": 10/' -e "s|\"gains/joint.json\"|\"$here/scenarios/gains/joint.json\"|" \
    "$here/scenarios/nominal.json" > "$work/ten.json"

median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
seconds() { /usr/bin/time -f %e "$@" 2>&1 >/dev/null | tail -1; }

anchor_t=(); single_t=(); quad_t=(); single_vf_t=(); quad_vf_t=()
for _ in $(seq "$runs"); do
  anchor_t+=("$(seconds /usr/bin/python3 "$anchor" "$frames" "$work/anchor.mp4")")
  single_t+=("$(seconds "$cli" video "$work/ten.json" --controller tf-smc-pid --out "$work/single.mp4")")
  quad_t+=("$(seconds "$cli" video "$work/ten.json" --quad --out "$work/quad.mp4")")
  single_vf_t+=("$(seconds "$cli" video "$work/ten.json" --controller tf-smc-pid --preset veryfast --out "$work/single.mp4")")
  quad_vf_t+=("$(seconds "$cli" video "$work/ten.json" --quad --preset veryfast --out "$work/quad.mp4")")
done
m() { printf '%s\n' "$@" | median; }
awk -v f="$frames" -v a="$(m "${anchor_t[@]}")" -v s="$(m "${single_t[@]}")" -v q="$(m "${quad_t[@]}")" \
    -v sv="$(m "${single_vf_t[@]}")" -v qv="$(m "${quad_vf_t[@]}")" 'BEGIN {
  printf "frames per run: %d (1280x720, 30 fps, crf 20)\n", f
  printf "matplotlib anchor (x264 medium)  : %6.1f frames/s (median %.2f s)\n", f / a, a
  printf "stickslip single (x264 medium)   : %6.1f frames/s (median %.2f s)  %.1fx the anchor\n", f / s, s, a / s
  printf "stickslip quad   (x264 medium)   : %6.1f frames/s (median %.2f s)  %.1fx the anchor\n", f / q, q, a / q
  printf "stickslip single (x264 veryfast) : %6.1f frames/s (median %.2f s)  %.1fx the anchor\n", f / sv, sv, a / sv
  printf "stickslip quad   (x264 veryfast) : %6.1f frames/s (median %.2f s)  %.1fx the anchor\n", f / qv, qv, a / qv
}'
for view in "--quad" "--controller tf-smc-pid"; do
  rss=$(/usr/bin/time -f %M "$cli" video "$work/ten.json" $view --size 1920x1080 --out "$work/v1080.mp4" 2>&1 >/dev/null | tail -1)
  echo "peak RSS, $view 1920x1080 video: $((rss / 1024)) MB"
done
