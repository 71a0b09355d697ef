// The envelope map's runs (reports/maps/paper-envelope.json: 60-s runs of pid, smc, tf-smc and
// tf-smc-pid) through `simulate` one at a time and in SIMD lanes (sim/batch/lanes.hpp), side by
// side in one process. Goal (issue 31): <= 0.5 ms of CPU per run on one core in lanes.
//
//     bench_map_lanes --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The counter "run" is CPU time per run; map_runs_lanes/TARGET for each SIMD target the CPU
// runs (the best first). The runs are every 19th job of the map (250 of its
// 4756, every controller, cells across both axes), so one iteration is about a second scalar.
#include <benchmark/benchmark.h>

#include "map/map_spec.hpp"
#include "sim/batch/lanes.hpp"

namespace {
using namespace stickslip;

struct Runs {
    map::MapSpec spec;
    std::vector<ControllerSpec> controllers;
    std::vector<batch::LaneRun> runs;
    std::vector<std::vector<batch::LaneRun>> batches;  // by controller, in job order
};

const Runs& envelope_runs() {
    static const Runs runs = [] {
        Runs r{map::load_map(STICKSLIP_SOURCE_DIR "/reports/maps/paper-envelope.json"), {}, {}, {}};
        const std::size_t n_c = r.spec.controllers.size();
        r.controllers.reserve(r.spec.run_count());
        for (std::size_t job = 0; job < r.spec.run_count(); job += 19) {
            r.controllers.push_back(r.spec.controllers[job % n_c]);
            r.runs.push_back({&r.spec.cells[job / n_c], &r.controllers.back()});
        }
        r.batches.resize(n_c);
        for (std::size_t i = 0, job = 0; i < r.runs.size(); ++i, job += 19) r.batches[job % n_c].push_back(r.runs[i]);
        return r;
    }();
    return runs;
}

void per_run(benchmark::State& state, std::size_t runs) {
    state.counters["run"] = benchmark::Counter(static_cast<double>(runs),
                                               benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void map_runs_scalar(benchmark::State& state) {
    const Runs& r = envelope_runs();
    for (auto _ : state)
        for (const batch::LaneRun& run : r.runs)
            benchmark::DoNotOptimize(simulate(*run.scenario, *run.controller, {.output_rate_hz = {}, .keep_trace = false}));
    per_run(state, r.runs.size());
    state.SetLabel("simulate, one run at a time");
}

/// In lanes on one SIMD target (the best, AVX3 here, first; then each other the CPU runs).
void map_runs_lanes(benchmark::State& state, std::int64_t target) {
    const Runs& r = envelope_runs();
    batch::use_lane_target(target);
    for (auto _ : state)
        for (const auto& b : r.batches) benchmark::DoNotOptimize(batch::simulate_lanes(b));
    per_run(state, r.runs.size());
    state.SetLabel(std::string(batch::lane_target()) + ", " + std::to_string(batch::lane_count()) + " lanes");
    batch::use_lane_target(0);
}

const bool registered = [] {
    benchmark::RegisterBenchmark("map_runs_scalar", map_runs_scalar)->Unit(benchmark::kMillisecond);
    for (const std::int64_t target : batch::lane_targets())
        benchmark::RegisterBenchmark(("map_runs_lanes/" + std::string(batch::lane_target_name(target))).c_str(),
                                     map_runs_lanes, target)
            ->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace
