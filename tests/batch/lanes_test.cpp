// Runs batched across SIMD lanes (sim/batch/lanes.hpp) against `simulate`: bit-identical metrics
// (or the same divergence, time and message) on the cells of the shipped two-mass maps, and the
// same bytes from every SIMD target the CPU runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "map/map_lanes.hpp"
#include "map/map_run.hpp"
#include "map/map_spec.hpp"
#include "sim/batch/lanes.hpp"
#include "sim/metric_columns.hpp"

namespace {
using namespace stickslip;
using batch::LaneOutcome;
using batch::LaneRun;

struct MapRun {
    std::string where;  // "MAP cell C controller"
    const Scenario* scenario;
    ControllerSpec controller;
};

std::string number(std::optional<double> v) {
    if (!v) return "null";
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", *v);
    return text;
}

/// "" when the two outcomes are the same bytes, else what differs.
std::string difference(const LaneOutcome& lane, const RunResult* scalar, const std::string& scalar_error,
                       std::optional<double> scalar_diverged) {
    if (!scalar) {
        if (lane.metrics) return "lanes gave metrics, simulate diverged: " + scalar_error;
        if (lane.error != scalar_error || lane.diverged_at_s != scalar_diverged)
            return "divergence differs: '" + lane.error + "' against '" + scalar_error + "'";
        return {};
    }
    if (!lane.metrics) return "lanes diverged (" + lane.error + "), simulate did not";
    const Metrics &a = *lane.metrics, &b = scalar->metrics;
    if (a.coupled != b.coupled) return "coupled differs";
    for (const MetricColumn& c : kMetricColumns) {
        const std::optional<double> x = c.get(a), y = c.get(b);
        if (x.has_value() != y.has_value() ||
            (x && std::bit_cast<std::uint64_t>(*x) != std::bit_cast<std::uint64_t>(*y)))
            return std::string(c.name) + " " + number(x) + " in lanes against " + number(y);
    }
    return {};
}

/// Every `stride`-th run of the map's batchable runs (cells x controllers, gains scaled).
std::vector<MapRun> map_runs(const map::MapSpec& spec, std::size_t stride) {
    std::vector<MapRun> runs;
    const std::size_t n_c = spec.controllers.size();
    for (std::size_t job = 0; job < spec.run_count(); job += stride) {
        const std::size_t cell = job / n_c;
        ControllerSpec c = map::scale_gains(spec.controllers[job % n_c], spec.gain_scale(cell));
        if (!batch::batchable(spec.cells[cell], c)) continue;
        runs.push_back({spec.name + " cell " + std::to_string(cell) + " " + controller_name(c.kind), &spec.cells[cell],
                        std::move(c)});
    }
    return runs;
}

/// Runs them in lanes (grouped by batch, in order) and through simulate; the failures.
std::vector<std::string> compare(const std::vector<MapRun>& runs) {
    std::vector<std::string> failures;
    std::vector<bool> done(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (done[i]) continue;
        std::vector<std::size_t> group;
        std::vector<LaneRun> lanes;
        for (std::size_t j = i; j < runs.size(); ++j) {
            const LaneRun r{runs[j].scenario, &runs[j].controller};
            if (done[j] || (!lanes.empty() && !batch::same_batch(lanes[0], r))) continue;
            done[j] = true;
            group.push_back(j);
            lanes.push_back(r);
        }
        const std::vector<LaneOutcome> out = batch::simulate_lanes(lanes);
        for (std::size_t g = 0; g < group.size(); ++g) {
            const MapRun& r = runs[group[g]];
            std::optional<RunResult> scalar;
            std::string error;
            std::optional<double> diverged;
            try {
                scalar = simulate(*r.scenario, r.controller, {.output_rate_hz = {}, .keep_trace = false});
            } catch (const SimulationError& e) {
                error = e.what();
                diverged = e.time_s;
            }
            const std::string d = difference(out[g], scalar ? &*scalar : nullptr, error, diverged);
            if (!d.empty()) failures.push_back(r.where + ": " + d);
        }
    }
    return failures;
}

// The shipped maps on the two-mass plant with the Karnopp bit. CI runs every 23rd run of
// each (a stride prime to the 4 controllers and the axes' 29 and 41 points, so every
// controller and both axes' ranges are met); STICKSLIP_LANES_FULL=1 runs every run.
// (Measured: every run of these six maps, 14 664, on AVX3 and on AVX2.)
const char* const kMaps[] = {"paper-envelope",      "paper-envelope-design-point", "paper-envelope-drilling",
                             "nominal-gain-scale",  "low-speed-gain-scale",        "high-wob-gain-scale"};

class ShippedMap : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedMap, LanesGiveTheBytesOfSimulate) {
    const map::MapSpec spec = map::load_map(std::string(STICKSLIP_SOURCE_DIR "/reports/maps/") + GetParam() + ".json");
    const bool full = std::getenv("STICKSLIP_LANES_FULL") != nullptr;
    // STICKSLIP_LANES_TARGET=AVX2 (a name lane_target gives): that target instead of the best.
    if (const char* name = std::getenv("STICKSLIP_LANES_TARGET"))
        for (const std::int64_t target : batch::lane_targets())
            if (std::string(batch::lane_target_name(target)) == name) batch::use_lane_target(target);
    const std::vector<MapRun> runs = map_runs(spec, full ? 1 : spec.run_count() > 200 ? 23 : 3);
    ASSERT_FALSE(runs.empty()) << "no batchable run in the map";
    const std::vector<std::string> failures = compare(runs);
    std::string listed;
    for (std::size_t i = 0; i < failures.size() && i < 10; ++i) listed += "\n  " + failures[i];
    EXPECT_TRUE(failures.empty()) << failures.size() << " of " << runs.size() << " runs differ (" << batch::lane_target()
                                  << ", " << batch::lane_count() << " lanes):" << listed;
    std::printf("%s: %zu runs in lanes on %s, all the bytes of simulate\n", GetParam(), runs.size(), batch::lane_target());
    batch::use_lane_target(0);
}

INSTANTIATE_TEST_SUITE_P(Maps, ShippedMap, ::testing::ValuesIn(kMaps), [](const auto& info) {
    std::string name = info.param;
    for (char& c : name)
        if (c == '-') c = '_';
    return name;
});

// Every SIMD target the CPU runs (AVX-512, AVX2, SSE4, no SIMD here) gives the bytes of simulate:
// the dispatch is forced to each in turn.
TEST(LaneTargets, EveryTargetGivesTheSameBytes) {
    const map::MapSpec spec = map::load_map(STICKSLIP_SOURCE_DIR "/reports/maps/paper-envelope.json");
    const std::vector<MapRun> runs = map_runs(spec, 97);
    const std::vector<std::int64_t> targets = batch::lane_targets();
    EXPECT_GE(targets.size(), 2u) << "one SIMD target only: nothing to compare";
    for (const std::int64_t target : targets) {
        batch::use_lane_target(target);
        EXPECT_STREQ(batch::lane_target(), batch::lane_target_name(target));
        std::printf("%s, %zu lanes: %zu runs\n", batch::lane_target(), batch::lane_count(), runs.size());
        const std::vector<std::string> failures = compare(runs);
        EXPECT_TRUE(failures.empty()) << batch::lane_target() << ": " << failures.size() << " runs differ, first "
                                      << (failures.empty() ? "" : failures[0]);
    }
    batch::use_lane_target(0);
}

// A batch shorter than the lanes and a run that diverges beside runs that do not.
TEST(Lanes, PaddingAndADivergingLane) {
    const map::MapSpec spec = map::load_map(STICKSLIP_SOURCE_DIR "/reports/maps/high-wob-gain-scale.json");
    std::vector<MapRun> runs = map_runs(spec, 4);  // pid's runs (the first of 4 controllers)
    runs.resize(3);
    std::vector<MapRun> diverging = runs;
    ControllerSpec wild = diverging[1].controller;
    for (double& g : wild.gains) g *= 1e4;
    diverging[1].controller = wild;
    EXPECT_TRUE(compare(runs).empty());
    const std::vector<std::string> failures = compare(diverging);
    EXPECT_TRUE(failures.empty()) << failures[0];
    std::vector<LaneRun> lanes;
    for (const MapRun& r : diverging) lanes.push_back({r.scenario, &r.controller});
    const std::vector<LaneOutcome> out = batch::simulate_lanes(lanes);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_TRUE(out[0].metrics && out[2].metrics);
    EXPECT_TRUE(out[1].diverged_at_s) << "the run with gains x 1e4 did not diverge";
}

// The map's hook (run_map: blocks of cells, each law's runs in lanes) gives run_job's outcome
// for every job, on 1 and 2 threads, for a range that does not start on a block.
TEST(Lanes, RunMapGivesTheOutcomesOfRunJob) {
    const map::MapSpec spec = map::load_map(STICKSLIP_SOURCE_DIR "/reports/maps/low-speed-gain-scale.json");
    const std::size_t first = 5, end = 101;
    for (const int threads : {1, 2}) {
        run::Options o;
        o.threads = threads;
        std::size_t progress = 0;
        o.progress = [&](std::size_t done, std::size_t total) {
            EXPECT_EQ(total, end - first);
            progress = std::max(progress, done);
        };
        const std::vector<map::RunOutcome> runs = map::run_map(spec, first, end, o);
        ASSERT_EQ(runs.size(), end - first);
        EXPECT_EQ(progress, end - first);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const map::RunOutcome one = map::run_job(spec, first + i);
            std::optional<RunResult> scalar;
            if (one.metrics) {
                scalar.emplace();
                scalar->metrics = *one.metrics;
            }
            const std::string d = difference({runs[i].metrics, runs[i].diverged_at_s, runs[i].error},
                                             scalar ? &*scalar : nullptr, one.error, one.diverged_at_s);
            EXPECT_TRUE(d.empty()) << "job " << first + i << " on " << threads << " threads: " << d;
        }
    }
}

// The samples of an ensemble in lanes (SampleRuns, as run_samples asks for them) against
// simulate of each sample's scenario: 21 samples (2 blocks of 8 and 5 on AVX-512), 3 cells, 2 laws.
TEST(Lanes, EnsembleSamplesGiveTheBytesOfSimulate) {
    const std::string text = R"({"scenario": "short.json", "controllers": ["pid", "tf-smc"],
        "axes": [{"key": "drive.omega_ref", "from": 4, "to": 9, "count": 3}],
        "uncertainty": {"samples": 21, "seed": 7, "parameters": {
            "plant.J_b": {"dist": "uniform", "low": 337, "high": 411},
            "plant.mu_sb": {"dist": "normal", "mean": 0.8, "sd": 0.08, "low": 0.6, "high": 1.0},
            "plant.W_ob": {"dist": "lognormal", "median": 97533, "sigma_log": 0.1}}}})";
    const map::MapSpec spec = map::parse_map(text, STICKSLIP_SOURCE_DIR "/tests/map/fixtures/test-uncertainty.json");
    std::size_t in_lanes = 0, stick_slip = 0;
    for (std::size_t cell = 0; cell < spec.cell_count(); ++cell)
        for (const ControllerSpec& c : spec.controllers) {
            const auto by_simulate = [](const Scenario&, const ControllerSpec&) -> map::RunOutcome {
                ADD_FAILURE() << "a sample of a built-in law ran outside the lanes";
                return {};
            };
            map::SampleRuns runs(spec, cell, c, by_simulate);
            for (int s = 0; s < spec.uncertainty->samples; ++s) {
                const map::RunOutcome lane = runs.outcome(static_cast<std::size_t>(s));
                const Scenario scenario = map::sample_scenario(spec, cell, static_cast<std::size_t>(s));
                ASSERT_TRUE(batch::batchable(scenario, c));
                const RunResult scalar = simulate(scenario, c, {.output_rate_hz = {}, .keep_trace = false});
                const std::string d =
                    difference({lane.metrics, lane.diverged_at_s, lane.error}, &scalar, "", std::nullopt);
                EXPECT_TRUE(d.empty()) << "cell " << cell << " " << controller_name(c.kind) << " sample " << s << ": " << d;
                ++in_lanes;
                stick_slip += lane.metrics && lane.metrics->stick_fraction > 0.0;
            }
        }
    EXPECT_EQ(in_lanes, 3u * 2u * 21u);
    std::printf("%zu samples in lanes, %zu of them sticking\n", in_lanes, stick_slip);
}

}  // namespace
