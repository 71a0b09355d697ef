#!/usr/bin/env bash
# The Python module's goals (issue 17), medians of several runs, in one run of this script:
# - stickslip.simulate of the built-in PID (nominal, 60 s, trace at 100 Hz) from Python, against
#   the same call in C++ (bench_sampled's builtin_pid_with_trace): within 10 %;
# - a Python controller, 60-s run: <= 60 ms at 100 Hz, <= 300 ms at 1 kHz (dt_s 0.001);
# - `python3 -c "import stickslip"` <= 50 ms more than `python3 -c "import numpy"` (hyperfine).
#
#     tests/bench/bench_python.sh [BUILD_DIR [RUNS]]   # default: build, 15
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
runs=${2:-15}
python=/usr/bin/python3  # Debian's numpy belongs to it
command -v hyperfine >/dev/null || { echo "bench_python: needs hyperfine (Debian package 'hyperfine')" >&2; exit 2; }
[ -x "$build/tests/bench/bench_sampled" ] || { echo "bench_python: build bench_sampled in $build first" >&2; exit 2; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
echo "load $(load)"

"$build/tests/bench/bench_sampled" --benchmark_filter=builtin_pid_with_trace --benchmark_repetitions="$runs" \
  --benchmark_report_aggregates_only=true 2>/dev/null | awk '/_median/ {printf "C++ simulate(pid), trace 100 Hz      : %6.2f ms (median)\n", $2}'

PYTHONPATH="$build/python" "$python" - "$root" "$runs" <<'PY'
import statistics, sys, time
import stickslip

root, runs = sys.argv[1], int(sys.argv[2])
nominal = stickslip.Scenario.load(root + "/scenarios/nominal.json")

def median_ms(f):
    f()  # warm up
    times = []
    for _ in range(runs):
        t = time.perf_counter(); f(); times.append(time.perf_counter() - t)
    return statistics.median(times) * 1e3

class Pi:
    def __init__(self, rate): self.sample_rate_hz = rate
    def reset(self, design): self.integral = 0.0
    def __call__(self, m):
        e = m.omega_ref - m.omega_r
        torque = 637.0 * e + 1880.0 * self.integral
        self.integral += e * m.dt_s
        return torque

d = nominal.to_dict(); d["solver"] = {"dt_s": 0.001}
fine = stickslip.Scenario.from_dict(d)
print("Python simulate(pid), trace 100 Hz   : %6.2f ms (median)" % median_ms(lambda: stickslip.simulate(nominal, ["pid"])))
print("Python controller, 100 Hz, 60 s      : %6.2f ms (median; goal <= 60)" %
      median_ms(lambda: stickslip.simulate(nominal, {"pi": Pi(100)})))
print("Python controller, 1 kHz, dt 1 ms    : %6.2f ms (median; goal <= 300)" %
      median_ms(lambda: stickslip.simulate(fine, {"pi": Pi(1000)})))
PY

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
PYTHONPATH="$build/python" hyperfine -N --warmup 3 --runs "$runs" --export-json "$work/h.json" \
  "$python -c 'import numpy'" "$python -c 'import stickslip'" >/dev/null 2>&1
"$python" - "$work/h.json" <<'PY'
import json, statistics, sys
r = json.load(open(sys.argv[1]))["results"]
numpy, stickslip = (statistics.median(x["times"]) * 1e3 for x in r)
print("import numpy                         : %6.1f ms (median)" % numpy)
print("import stickslip                     : %6.1f ms (median): %+.1f ms over numpy (goal <= 50)" % (stickslip, stickslip - numpy))
PY
echo "load $(load)"
