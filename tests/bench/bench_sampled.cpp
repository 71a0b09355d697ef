// Sampled controllers (issue 17), one 60-s run of the nominal scenario, metrics only:
// - the discrete PI as a plugin (dlopen'd C, every call under the crash guard) and as a C++
//   sampled law (tests/sim/discrete_pi.hpp), both sampled at the step rate (300 Hz), against
//   the built-in continuous PI (PID with K_d = 0), the built-in law of the same arithmetic.
//   Goal: the plugin within 15 % of the built-in law.
// - the built-in PID with its trace at 100 Hz: the C++ side of stickslip.simulate's goal
//   (Python within 10 % of it; tests/bench/bench_python.sh times the Python side).
#include <benchmark/benchmark.h>

#include <string>

#include "io/scenario_json.hpp"
#include "sim/discrete_pi.hpp"
#include "sim/simulate.hpp"

namespace {
using namespace stickslip;

const Scenario& nominal() {
    static const Scenario s = load_scenario(STICKSLIP_SOURCE_DIR "/scenarios/nominal.json");
    return s;
}

ControllerSpec plugin_pi(double rate) {
    const std::string text = R"({"name": "b", "drive": {"omega_ref": 9.32}, "controllers": {"plugin-pi": {"plugin": ")"
                             STICKSLIP_BINARY_DIR R"(/test-plugins/discrete_pi.so", "sample_rate_hz": )" +
                             std::to_string(rate) + R"(, "gains": {"K_p": 637, "K_i": 1880}}}})";
    return parse_scenario(text, "bench.json").controllers.front();
}

void run(benchmark::State& state, const ControllerSpec& spec, bool trace) {
    const Scenario& s = nominal();
    for (auto _ : state) benchmark::DoNotOptimize(simulate(s, spec, {.output_rate_hz = {}, .keep_trace = trace}));
}

void builtin_pi(benchmark::State& state) {
    ControllerSpec pid = default_spec(ControllerKind::Pid);
    pid.set_gain("K_p", 637.0);
    pid.set_gain("K_i", 1880.0);
    pid.set_gain("K_d", 0.0);
    run(state, pid, false);
}
void plugin_at_step_rate(benchmark::State& state) { run(state, plugin_pi(300.0), false); }
void cpp_sampled_at_step_rate(benchmark::State& state) { run(state, testing::discrete_pi(637.0, 1880.0, 300.0), false); }
void plugin_at_100_hz(benchmark::State& state) { run(state, plugin_pi(100.0), false); }
void builtin_pid_with_trace(benchmark::State& state) { run(state, nominal().controllers.front(), true); }

}  // namespace

BENCHMARK(builtin_pi)->Unit(benchmark::kMillisecond);
BENCHMARK(plugin_at_step_rate)->Unit(benchmark::kMillisecond);
BENCHMARK(cpp_sampled_at_step_rate)->Unit(benchmark::kMillisecond);
BENCHMARK(plugin_at_100_hz)->Unit(benchmark::kMillisecond);
BENCHMARK(builtin_pid_with_trace)->Unit(benchmark::kMillisecond);
