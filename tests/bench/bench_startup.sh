#!/usr/bin/env bash
# Startup cost of the commands that draw nothing (issue 11): `stickslip --version` and a
# metrics-only `simulate` of the nominal scenario (no --json/--csv), whole process, with
# hyperfine (best and median of RUNS); then the peak memory (/usr/bin/time %M) of the
# default envelope map (issue 8: < 150 MB). Goals: --version <= 15 ms, simulate <= 45 ms,
# best of 5 or more. Give several binaries to compare them in the same run (e.g. main's
# build and this one's); the load average is printed before each figure.
#
#     tests/bench/bench_startup.sh [BINARY...] [-- RUNS [MAP_RUNS]]   # default: build/src/cli/stickslip, 20, 1
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bins=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do bins+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
runs=${1:-20}
map_runs=${2:-1}
[ ${#bins[@]} -gt 0 ] || bins=("$root/build/src/cli/stickslip")
command -v hyperfine >/dev/null || { echo "bench_startup: needs hyperfine (Debian package 'hyperfine')" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench_startup: needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
for b in "${bins[@]}"; do [ -x "$b" ] || { echo "bench_startup: no $b" >&2; exit 2; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
nominal=$root/scenarios/nominal.json
map=$root/reports/maps/paper-envelope.json
load() { cut -d' ' -f1-3 /proc/loadavg; }

# time BINARY LABEL ARGS...: hyperfine without a shell (-N); prints best and median in ms.
time_cmd() {
    local bin=$1 label=$2
    shift 2
    local before
    before=$(load)
    hyperfine -N --warmup 3 --runs "$runs" --export-json "$work/h.json" "$bin $*" >/dev/null 2>&1 ||
        { echo "bench_startup: '$bin $*' failed" >&2; exit 1; }
    python3 - "$work/h.json" "$label" "$before" "$(load)" <<'EOF'
import json, statistics, sys
r = json.load(open(sys.argv[1]))["results"][0]
t = sorted(r["times"])
print(f"  {sys.argv[2]:<22} best {t[0] * 1e3:6.1f} ms  median {statistics.median(t) * 1e3:6.1f} ms"
      f"  ({len(t)} runs; load {sys.argv[3]} -> {sys.argv[4]})")
EOF
}

echo "stickslip startup, $(nproc) cores ($(uname -m)), $runs runs each"
for bin in "${bins[@]}"; do
    echo "$bin:"
    time_cmd "$bin" "--version" --version
    time_cmd "$bin" "simulate nominal.json" simulate "$nominal"
    echo "    libraries loaded by --version: $(LD_DEBUG=libs "$bin" --version 2>&1 >/dev/null | grep -c 'calling init')"
done
[ "$map_runs" -gt 0 ] || exit 0
echo "peak memory of 'stickslip map paper-envelope.json' ($map_runs runs each):"
for bin in "${bins[@]}"; do
    for i in $(seq "$map_runs"); do
        before=$(load)
        /usr/bin/time -f "%e %M" -o "$work/time" "$bin" map "$map" --out "$work/map" >/dev/null 2>"$work/err" ||
            { cat "$work/err" >&2; exit 1; }
        read -r wall kb <"$work/time"
        printf '  %s: %d MB peak (%.1f s wall; load %s)\n' "$bin" $((kb / 1024)) "$wall" "$before"
        rm -rf "$work/map"
    done
done
