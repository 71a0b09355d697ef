// A robust tune's evaluations (tune --robust, src/tune/robust.*): 8 PID gain sets on the 60-s
// nominal and low-speed scenarios, each on the nominal plant and 16 sampled plants (J_b uniform
// ±10 %, mu_sb a truncated normal), one thread: the samples in SIMD lanes and one by one through
// simulate, side by side in one process (the same bytes, tests/tune/robust_test.cpp).
//
//     bench_tune --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The counter "run" is CPU time per 60-s run (8 x 2 x 17 = 272 runs an iteration).
#include <benchmark/benchmark.h>

#include "io/scenario_json.hpp"
#include "sim/batch/lanes.hpp"
#include "tune/objective.hpp"
#include "tune/robust.hpp"
#include "tune/search.hpp"

namespace {
using namespace stickslip;

struct Input {
    std::vector<std::string> files;
    std::vector<Scenario> scenarios;
    tune::RobustObjective robust;
    std::vector<ControllerSpec> specs;
};

const Input& input() {
    static const Input in = [] {
        Input i;
        i.files = {STICKSLIP_SOURCE_DIR "/scenarios/nominal.json", STICKSLIP_SOURCE_DIR "/scenarios/low-speed.json"};
        for (const auto& f : i.files) i.scenarios.push_back(load_scenario(f));
        i.robust = tune::parse_robust(
            R"({"uncertainty": {"samples": 16, "seed": 1, "parameters": {
                 "plant.J_b": {"dist": "uniform", "low": 337, "high": 411},
                 "plant.mu_sb": {"dist": "normal", "mean": 0.8, "sd": 0.08, "low": 0.6, "high": 1.0}}}})",
            "bench-robust.json", i.scenarios, i.files);
        for (double k : {100.0, 200.0, 400.0, 637.0, 1000.0, 2000.0, 4000.0, 8000.0})
            i.specs.push_back(tune::make_spec(ControllerKind::Pid, {k, 2 * k, 1.0}));
        return i;
    }();
    return in;
}

void robust_evaluations(benchmark::State& state, bool lanes) {
    const Input& in = input();
    for (auto _ : state)
        benchmark::DoNotOptimize(tune::evaluate_all(in.specs, in.scenarios, 1, {}, &in.robust, lanes));
    const double runs = static_cast<double>(in.specs.size() * in.scenarios.size() * (1 + in.robust.samples.size()));
    state.counters["run"] = benchmark::Counter(runs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.SetLabel(lanes ? std::string("samples in SIMD lanes, ") + batch::lane_target() : std::string("samples one by one"));
}

BENCHMARK_CAPTURE(robust_evaluations, scalar, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(robust_evaluations, lanes, true)->Unit(benchmark::kMillisecond);

}  // namespace
