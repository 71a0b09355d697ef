// Loading a scenario, as a map does once per cell: the two-mass plant, and string plants
// whose load includes the step check (two tridiagonal eigenproblems of N+1 nodes).
#include <benchmark/benchmark.h>

#include <string>

#include "io/scenario_json.hpp"
#include "plants/string/drill_string.hpp"
#include "sim/modes.hpp"

namespace {
using namespace stickslip;

std::string string_scenario(int elements, const char* dt) {
    return R"({"name": "s", "drive": {"torque_Nm": 12000}, "solver": {"dt_s": )" + std::string(dt) +
           R"(}, "plant": {"model": "string", "sections": [{"length_m": 3000, "od_m": 0.127, "id_m": 0.1086104}],
           "bha": {"J": 312.1}, "elements": )" + std::to_string(elements) + "}}";
}

void load(benchmark::State& state, const std::string& text) {
    for (auto _ : state) benchmark::DoNotOptimize(parse_scenario(text, "bench.json"));
}

void step_limit(benchmark::State& state) {
    StringParams s;
    s.sections = {PipeSection{3000.0, 0.127, 0.1086104}};
    s.elements = static_cast<int>(state.range(0));
    const TorsionalChain chain = build_chain(s, PlantParams{});
    for (auto _ : state) benchmark::DoNotOptimize(rk4_step_limit(chain));
}

const std::string kTwoMass = R"({"name": "t", "drive": {"torque_Nm": 12000}})";

}  // namespace

BENCHMARK_CAPTURE(load, two_mass, kTwoMass)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(load, string_20, string_scenario(20, "0.002"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(load, string_400, string_scenario(400, "0.00004"))->Unit(benchmark::kMicrosecond);
BENCHMARK(step_limit)->Arg(20)->Arg(100)->Arg(400)->Unit(benchmark::kMicrosecond);
