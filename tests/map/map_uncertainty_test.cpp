// A map under an uncertain plant (docs/maps.md): the draws, the Wilson interval, the bytes for
// any thread count and shard cut, the share against a deterministic sweep, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.hpp"
#include "io/results.hpp"
#include "map/map_files.hpp"
#include "map_test_util.hpp"
#include "sim/metrics.hpp"

namespace stickslip::map {
namespace {

using test::fixtures;
using test::MapDir;
namespace fs = std::filesystem;

/// A map file over short.json (the nominal plant, 30 s runs) with an "uncertainty" block.
std::string map_text(const std::string& axes, const std::string& uncertainty,
                     const std::string& controllers = R"(["pid", "tf-smc"])") {
    return R"({"scenario": "short.json", "controllers": )" + controllers + R"(, "axes": [)" + axes + "]" +
           (uncertainty.empty() ? "" : R"(, "uncertainty": )" + uncertainty) + "}";
}

MapSpec parse(const std::string& text) { return parse_map(text, fixtures() / "test-uncertainty.json"); }

const std::string kSmallAxes = R"({"key": "drive.omega_ref", "from": 4, "to": 9, "count": 3})";
const std::string kSmallEnsemble =
    R"({"samples": 5, "seed": 7, "parameters": {"plant.J_b": {"dist": "uniform", "low": 337, "high": 411},
        "plant.mu_sb": {"dist": "normal", "mean": 0.8, "sd": 0.08, "low": 0.6, "high": 1.0},
        "plant.W_ob": {"dist": "lognormal", "median": 97533, "sigma_log": 0.1}}})";

run::Options ensemble_threads(int n) {
    run::Options o;
    o.threads = n;
    return o;
}

std::string files_of(const MapSpec& spec, const std::vector<RunOutcome>& runs) {
    return dump_json(map_json(spec, runs)) + map_csv(spec, runs);
}

// ---- the draws ----

TEST(MapDraws, AFixedSeedCellAndSampleGiveAFixedValue) {
    const MapSpec spec = parse(map_text(kSmallAxes, kSmallEnsemble));
    const Uncertainty& u = *spec.uncertainty;
    // Pinned: Philox4x32-10 of (seed 7; cell, sample, parameter, 0), 53-bit uniforms.
    EXPECT_EQ(format_exact(draw(u, 0, 0, 0)), "345.4491247596076");
    EXPECT_EQ(format_exact(draw(u, 2, 4, 0)), "360.7550029754119");
    EXPECT_EQ(format_exact(draw(u, 1, 3, 1)), "0.7130724425082892");
    EXPECT_EQ(format_exact(draw(u, 1, 3, 2)), "89314.52869615285");
    // A pure function of its arguments: the order of calls does not matter.
    EXPECT_EQ(draw(u, 1, 3, 1), draw(u, 1, 3, 1));
    EXPECT_NE(draw(u, 1, 3, 0), draw(u, 1, 4, 0));
    EXPECT_NE(draw(u, 1, 3, 0), draw(u, 2, 3, 0));
}

TEST(MapDraws, StayInsideTheirBoundsAndFillThem) {
    const MapSpec spec = parse(map_text(kSmallAxes, kSmallEnsemble));
    const Uncertainty& u = *spec.uncertainty;
    double lowest = 1e300, highest = -1e300, sum = 0.0, sum_sq = 0.0;
    constexpr int n = 20000;
    for (int s = 0; s < n; ++s) {
        const double j = draw(u, 1, static_cast<std::size_t>(s), 0);
        ASSERT_GE(j, 337.0);
        ASSERT_LE(j, 411.0);
        lowest = std::min(lowest, j);
        highest = std::max(highest, j);
        const double mu = draw(u, 1, static_cast<std::size_t>(s), 1);
        ASSERT_GE(mu, 0.6);
        ASSERT_LE(mu, 1.0);
        sum += mu;
        sum_sq += mu * mu;
    }
    EXPECT_LT(lowest, 337.1);
    EXPECT_GT(highest, 410.9);
    const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
    EXPECT_NEAR(mean, 0.8, 0.003);  // truncated at ±2.5 sd: the mean stays, the sd shrinks a little
    EXPECT_NEAR(sd, 0.08 * 0.9418, 0.002);
}

TEST(MapDraws, WilsonIntervalKnownValues) {
    const Interval none = wilson_interval(0, 21);
    EXPECT_EQ(none.low, 0.0);
    EXPECT_NEAR(none.high, 0.15464, 1e-5);  // z²/(n + z²)
    const Interval half = wilson_interval(10, 20);
    EXPECT_NEAR(half.low, 0.29929, 1e-5);
    EXPECT_NEAR(half.high, 0.70071, 1e-5);
    const Interval all = wilson_interval(21, 21);
    EXPECT_NEAR(all.low, 1.0 - 0.15464, 1e-5);
    EXPECT_EQ(all.high, 1.0);
    EXPECT_NEAR(wilson_interval(1, 10).low, 0.017875, 1e-5);
    EXPECT_NEAR(wilson_interval(1, 10).high, 0.40415, 1e-5);
}

// ---- the bytes, for any thread count and shard cut ----

class MapEnsemble : public MapDir {};

TEST_F(MapEnsemble, SameBytesForOneAndTwoThreadsAndForShardsMerged) {
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const MapSpec spec = load_map(dir / "ensemble.json");
    ASSERT_EQ(spec.run_count(), 6u);
    const std::vector<RunOutcome> one = run_map(spec, 0, spec.run_count(), ensemble_threads(1));
    const std::vector<RunOutcome> two = run_map(spec, 0, spec.run_count(), ensemble_threads(2));
    const std::string bytes = files_of(spec, one);
    EXPECT_EQ(bytes, files_of(spec, two));
    for (const std::size_t n : {2u, 4u}) {
        for (std::size_t i = 0; i < n; ++i) {
            const ShardRange r = shard_range(spec.run_count(), i, n);
            write_shard(dir / ("shards" + std::to_string(n)), spec, r, run_map(spec, r.first, r.end, ensemble_threads(1)));
        }
        const MergedMap merged = merge_shards(dir / ("shards" + std::to_string(n)));
        EXPECT_EQ(bytes, files_of(merged.spec, merged.runs)) << n << " shards";
    }
    // And the ensemble is there: every run has its 5 samples, the nominal run beside them.
    const nlohmann::ordered_json j = map_json(spec, one);
    EXPECT_EQ(j.at("uncertainty").at("samples"), 5);
    for (const auto& cell : j.at("cells"))
        for (const auto& [name, r] : cell.at("results").items()) {
            EXPECT_EQ(r.at("samples"), 5) << name;
            EXPECT_TRUE(r.contains("ssi")) << name;
            EXPECT_LE(r.at("p_low").get<double>(), r.at("p_stick_slip").get<double>());
            EXPECT_GE(r.at("p_high").get<double>(), r.at("p_stick_slip").get<double>());
        }
    const std::string csv = map_csv(spec, one);
    EXPECT_NE(csv.find(",error,samples,stick_slip,p_stick_slip,p_low,p_high,samples_diverged,samples_failed,sample_error,"
                       "torsional_oscillation,p_torsional_oscillation,p_torsional_oscillation_low,"
                       "p_torsional_oscillation_high,robust\n"),
              std::string::npos);
    EXPECT_EQ(csv.find("bit_bounce"), std::string::npos);  // the bit cuts no rock here
}

// ---- the verdicts counted, the robust envelope ----

// Each count is the samples' own verdicts: every sample simulated again on its own.
TEST_F(MapEnsemble, CountsAreTheSamplesOwnVerdicts) {
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const MapSpec spec = load_map(dir / "ensemble.json");
    int torsional_seen = 0;
    for (std::size_t job = 0; job < spec.run_count(); ++job) {
        const std::size_t cell = job / spec.controllers.size();
        const EnsembleCounts e = *run_job(spec, job).ensemble;
        const ControllerSpec& controller = spec.controllers[job % spec.controllers.size()];
        int stick_slip = 0, torsional = 0;
        for (int s = 0; s < e.samples; ++s) {
            const Metrics m = simulate(sample_scenario(spec, cell, s), controller, {.output_rate_hz = {}, .keep_trace = false}).metrics;
            stick_slip += vibration_of(m) == Vibration::StickSlip;
            torsional += vibration_of(m) == Vibration::TorsionalOscillation;
        }
        EXPECT_EQ(e.stick_slip, stick_slip) << job;
        EXPECT_EQ(e.torsional, torsional) << job;
        torsional_seen += torsional;
        const nlohmann::ordered_json j = outcome_to_json(run_job(spec, job));
        EXPECT_EQ(j.at("torsional_oscillation"), torsional);
        EXPECT_DOUBLE_EQ(j.at("p_torsional_oscillation").get<double>(), torsional / 5.0);
        EXPECT_DOUBLE_EQ(j.at("p_torsional_oscillation_high").get<double>(), wilson_interval(torsional, 5).high);
        EXPECT_EQ(outcome_from_json(j).ensemble->torsional, torsional);  // a shard reads it back
    }
    std::printf("samples in torsional oscillation over the 6 runs: %d\n", torsional_seen);
}

// A bit that cuts rock: the samples' bit bounce counted too, by the axial verdict.
TEST_F(MapEnsemble, ACoupledMapCountsBitBounce) {
    test::write_text(dir / "coupled.json", R"({"scenario": ")" STICKSLIP_SOURCE_DIR R"(/scenarios/coupled-bounce.json",
        "controllers": ["fixed-speed"], "axes": [{"key": "drive.rpm", "from": 40, "to": 120, "count": 3}],
        "uncertainty": {"samples": 3, "seed": 1, "parameters": {"plant.J_b": {"dist": "uniform", "low": 300, "high": 420}}}})");
    const MapSpec spec = load_map(dir / "coupled.json");
    const std::vector<RunOutcome> runs = run_map(spec, 0, spec.run_count(), ensemble_threads(2));
    int bounced = 0;
    for (std::size_t cell = 0; cell < 3; ++cell) {
        int expected = 0;
        for (int s = 0; s < 3; ++s)
            expected += axial_vibration_of(simulate(sample_scenario(spec, cell, s), spec.controllers[0],
                                                    {.output_rate_hz = {}, .keep_trace = false}).metrics) ==
                        AxialVibration::BitBounce;
        EXPECT_EQ(runs[cell].ensemble->bit_bounce, expected) << cell;
        EXPECT_EQ(outcome_to_json(runs[cell]).at("bit_bounce"), expected) << cell;
        bounced += expected;
    }
    EXPECT_GT(bounced, 0) << "the test needs a cell that bounces";
    EXPECT_NE(map_csv(spec, runs).find(",bit_bounce,p_bit_bounce,p_bit_bounce_low,p_bit_bounce_high,robust\n"), std::string::npos);
}

TEST(MapRobust, AtMostFivePercentWithTheUpperEndBelowTen) {
    const auto counts = [](int stick_slip, int samples, int failed = 0) {
        EnsembleCounts c;
        c.samples = samples;
        c.stick_slip = stick_slip;
        c.failed = failed;
        return c;
    };
    EXPECT_TRUE(robust(counts(0, 35)));    // upper end 3.84 / 38.84 = 0.099
    EXPECT_FALSE(robust(counts(0, 34)));   // 0.1015: not enough samples to tell
    EXPECT_FALSE(robust(counts(0, 21)));   // the 21 of the issue's example: never robust
    EXPECT_TRUE(robust(counts(1, 100)));   // 1 %, upper end 0.0545
    EXPECT_FALSE(robust(counts(5, 100)));  // 5 %, upper end 0.109
    EXPECT_TRUE(robust(counts(5, 200)));   // 2.5 %, upper end 0.057
    EXPECT_FALSE(robust(counts(0, 40, 40)));         // no verdict
    EXPECT_FALSE(robust(counts(0, 40, 6)));          // 34 verdicts
    EXPECT_NEAR(wilson_interval(0, 35).high, 3.8415 / (35 + 3.8415), 1e-4);
}

TEST_F(MapEnsemble, TheEnvelopeCountsTheRobustCells) {
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const MapSpec spec = load_map(dir / "ensemble.json");
    std::vector<RunOutcome> runs(spec.run_count());
    for (std::size_t job = 0; job < runs.size(); ++job) {  // made up: only cell 1 of pid robust
        EnsembleCounts c;
        c.samples = 40;
        c.stick_slip = job == 2 ? 0 : 20;
        runs[job].ensemble = c;
        runs[job].diverged_at_s = 0.0;
    }
    const Envelope pid = envelope(spec, runs, 0), tf_smc = envelope(spec, runs, 1);
    ASSERT_TRUE(pid.robust_cells);
    EXPECT_EQ(*pid.robust_cells, 1u);
    EXPECT_EQ(*tf_smc.robust_cells, 0u);
    const nlohmann::ordered_json j = map_json(spec, runs);
    EXPECT_EQ(j.at("envelope").at("pid").at("robust_cells"), 1);
    EXPECT_DOUBLE_EQ(j.at("envelope").at("pid").at("robust_fraction").get<double>(), 1.0 / 3);
    EXPECT_EQ(j.at("cells").at(1).at("results").at("pid").at("robust"), true);
    // The design cell (omega_ref 9.32: cell 2) is not robust: no robust reach; then cells 1 and 2 are.
    EXPECT_TRUE(j.at("envelope").at("pid").at("robust_reach_low_omega_ref").is_null());
    runs[4].ensemble->stick_slip = 0;
    const nlohmann::ordered_json k = map_json(spec, runs);
    EXPECT_EQ(k.at("envelope").at("pid").at("robust_reach_low_omega_ref"), 6.5);
    EXPECT_EQ(k.at("envelope").at("pid").at("robust_reach").at("drive.omega_ref").at("high"), 9.0);
    EXPECT_TRUE(k.at("envelope").at("tf-smc").at("robust_reach_low_omega_ref").is_null());
    EXPECT_EQ(j.at("cells").at(1).at("results").at("tf-smc").at("robust"), false);
}

TEST_F(MapEnsemble, TheCommandWritesTheSameBytesForAnyJobsAndShards) {
#ifndef STICKSLIP_HAVE_RENDER
    GTEST_SKIP() << "stickslip map needs the rendering build (STICKSLIP_RENDER)";
#endif
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const std::string map = path("ensemble.json");
    for (const auto& [out, args] : {std::pair{"one", " --jobs 1"}, {"two", " --jobs 2"}, {"cut", " --shard 0/2"}, {"cut", " --shard 1/2"}}) {
        const test::Outcome o = test::run("map " + map + " --out " + path(out) + args);
        ASSERT_EQ(o.exit_code, 0) << args << ": " << o.out;
    }
    const test::Outcome merge = test::run("map merge " + path("cut"));
    ASSERT_EQ(merge.exit_code, 0) << merge.out;
    for (const char* f : {"map.json", "map.csv"}) {
        const std::string bytes = test::slurp(dir / "one" / f);
        EXPECT_NE(bytes.find("p_stick_slip"), std::string::npos) << f;
        EXPECT_EQ(bytes, test::slurp(dir / "two" / f)) << f << ": --jobs 2";
        EXPECT_EQ(bytes, test::slurp(dir / "cut" / f)) << f << ": shards 0/2 + 1/2 merged";
    }
}

// The progress line counts runs, the samples among them: 3 cells x 2 controllers x (1 + 5).
// Not in a file unasked: only where stderr is a terminal, or with --progress.
TEST_F(MapEnsemble, ProgressCountsTheSamplesAsRunsOnlyWhenAsked) {
#ifndef STICKSLIP_HAVE_RENDER
    GTEST_SKIP() << "stickslip map needs the rendering build (STICKSLIP_RENDER)";
#endif
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const test::Outcome asked = test::run("map " + path("ensemble.json") + " --out " + path("a") + " --shard 0/1 --progress");
    ASSERT_EQ(asked.exit_code, 0) << asked.out;
    EXPECT_NE(asked.out.find("map ensemble: 36 runs in "), std::string::npos) << asked.out;
    EXPECT_NE(asked.out.find(" runs/s)\n"), std::string::npos) << asked.out;
    EXPECT_EQ(asked.out.find('\r'), std::string::npos) << "no terminal codes in a file";
    const test::Outcome quiet = test::run("map " + path("ensemble.json") + " --out " + path("b") + " --shard 0/1");
    ASSERT_EQ(quiet.exit_code, 0) << quiet.out;
    EXPECT_EQ(quiet.out.find("runs/s"), std::string::npos) << quiet.out;
}

// --slurm-script --dry-run: each shard's jobs, cells and runs (6 jobs of 1 + 5 runs), nothing made.
TEST_F(MapEnsemble, TheShardPlanCountsTheSamples) {
#ifndef STICKSLIP_HAVE_RENDER
    GTEST_SKIP() << "stickslip map needs the rendering build (STICKSLIP_RENDER)";
#endif
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const test::Outcome plan =
        test::run("map " + path("ensemble.json") + " --out " + path("plan") + " --slurm-script --shards 4 --dry-run");
    ASSERT_EQ(plan.exit_code, 0) << plan.out;
    EXPECT_NE(plan.out.find("map ensemble: 6 jobs (3 cells x 2 controllers), 6 runs each (the nominal run and its samples): "
                            "36 runs in 4 shards\n"),
              std::string::npos) << plan.out;
    for (const char* line : {"\n0       0-0             0-0             6\n", "\n1       1-2             0-1             12\n",
                             "\n2       3-3             1-1             6\n", "\n3       4-5             2-2             12"})
        EXPECT_NE(plan.out.find(line), std::string::npos) << line << " in\n" << plan.out;
    EXPECT_FALSE(fs::exists(dir / "plan"));
    const test::Outcome script = test::run("map " + path("ensemble.json") + " --out " + path("plan") + " --slurm-script --shards 4");
    EXPECT_NE(script.out.find("# Slurm array job for the stick-slip map ensemble: 6 runs and their 30 samples (36 runs) in 4 shards."),
              std::string::npos) << script.out;
    const test::Outcome alone = test::run("map " + path("ensemble.json") + " --out " + path("x") + " --dry-run");
    EXPECT_EQ(alone.exit_code, 2) << alone.out;
    EXPECT_NE(alone.out.find("--dry-run goes with --slurm-script"), std::string::npos) << alone.out;
}

TEST_F(MapEnsemble, AMergeRefusesAMissingShard) {
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const MapSpec spec = load_map(dir / "ensemble.json");
    const ShardRange r = shard_range(spec.run_count(), 0, 2);
    write_shard(dir / "out", spec, r, run_map(spec, r.first, r.end, ensemble_threads(1)));
    try {
        merge_shards(dir / "out");
        FAIL() << "merged a shard set without shard 1";
    } catch (const RuntimeFailure& e) {
        EXPECT_NE(std::string(e.what()).find("missing shard indices 1 of 2"), std::string::npos) << e.what();
    }
}

// Every (cell, sample) exactly once: a shard twice, or a run holding other samples, is named.
TEST_F(MapEnsemble, AMergeNamesADuplicatedShardAndARunWithOtherSamples) {
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const MapSpec spec = load_map(dir / "ensemble.json");
    for (std::size_t i = 0; i < 2; ++i) {
        const ShardRange r = shard_range(spec.run_count(), i, 2);
        write_shard(dir / "out", spec, r, run_map(spec, r.first, r.end, ensemble_threads(1)));
    }
    const fs::path one = shard_file(dir / "out", shard_range(spec.run_count(), 1, 2));
    const std::string good = test::slurp(one);
    const auto refusal = [&] {
        try {
            merge_shards(dir / "out");
        } catch (const RuntimeFailure& e) {
            return std::string(e.what());
        }
        return std::string("merged");
    };
    ASSERT_EQ(refusal(), "merged");
    fs::copy_file(one, dir / "out" / "shards" / "shard-0001-of-0002.copy.json");
    EXPECT_NE(refusal().find("shard-0001-of-0002.json: shard 1 given twice (also in " + (dir / "out" / "shards").string() +
                             "/shard-0001-of-0002.copy.json); remove one"),
              std::string::npos) << refusal();
    fs::remove(dir / "out" / "shards" / "shard-0001-of-0002.copy.json");

    nlohmann::ordered_json j = nlohmann::ordered_json::parse(good);
    j["runs"][0]["samples"] = 4;  // run 3: cell 1, tf-smc
    test::write_text(one, j.dump());
    std::string e = refusal();
    EXPECT_NE(e.find(one.string() + ": run 3 (tf-smc at drive.omega_ref = 6.5) holds 4 samples, the map 5 per run"),
              std::string::npos) << e;
    j = nlohmann::ordered_json::parse(good);
    j["runs"][1]["stick_slip"] = 5;  // run 4: with the others, more verdicts than samples
    j["runs"][1]["torsional_oscillation"] = 1;
    test::write_text(one, j.dump());
    e = refusal();
    EXPECT_NE(e.find(": run 4 (pid at drive.omega_ref = 9) counts its 5 samples more than once"), std::string::npos) << e;
    j = nlohmann::ordered_json::parse(good);
    for (const char* k : {"samples", "stick_slip", "p_stick_slip"}) j["runs"][2].erase(k);
    test::write_text(one, j.dump());
    EXPECT_NE(refusal().find(": run 5 (tf-smc at drive.omega_ref = 9) has no samples, the map 5"), std::string::npos) << refusal();
}

TEST_F(MapEnsemble, WithoutUncertaintyTheFilesHaveNoEnsembleColumns) {
    const MapSpec spec = load_map(dir / "small.json");
    EXPECT_FALSE(spec.uncertainty);
    const RunOutcome r = run_job(spec, 0);
    EXPECT_FALSE(r.ensemble);
    EXPECT_FALSE(outcome_to_json(r).contains("samples"));
    EXPECT_EQ(map_csv(spec, std::vector<RunOutcome>(spec.run_count(), r)).find("p_stick_slip"), std::string::npos);
}

// ---- the samples perturb the plant only ----

TEST_F(MapEnsemble, ASampleIsTheCellWithItsDrawsAndTheNominalDesign) {
    test::write_text(dir / "ensemble.json", map_text(kSmallAxes, kSmallEnsemble));
    const MapSpec spec = load_map(dir / "ensemble.json");
    const Scenario s = sample_scenario(spec, 2, 3);
    EXPECT_EQ(s.plant.J_b, draw(*spec.uncertainty, 2, 3, 0));
    EXPECT_EQ(s.plant.mu_sb, draw(*spec.uncertainty, 2, 3, 1));
    EXPECT_EQ(s.plant.W_ob, draw(*spec.uncertainty, 2, 3, 2));
    EXPECT_EQ(s.drive.omega_ref, 9.0);  // the cell's axis value
    ASSERT_TRUE(s.design);
    EXPECT_EQ(s.design->plant.J_b, spec.cells[2].plant.J_b);
    EXPECT_NE(s.design->plant.J_b, s.plant.J_b);
    // The run's observer is the nominal one: the same gains as the cell's own run.
    const RunResult sample = simulate(s, spec.controllers[1], {.output_rate_hz = {}, .keep_trace = false});
    const RunResult nominal = simulate(spec.cells[2], spec.controllers[1], {.output_rate_hz = {}, .keep_trace = false});
    EXPECT_EQ(sample.observer.gains, nominal.observer.gains);
    Scenario redesigned = s;
    redesigned.design.reset();  // designed on the sample itself: another observer, another run
    const RunResult own = simulate(redesigned, spec.controllers[1], {.output_rate_hz = {}, .keep_trace = false});
    EXPECT_NE(own.observer.gains, nominal.observer.gains);
    EXPECT_NE(own.metrics.observer_rmse_rad_s, sample.metrics.observer_rmse_rad_s);
}

// ---- a failed sample counts as neither, and the others go on ----

TEST_F(MapEnsemble, FailedSamplesCountAsNeitherAndAreReported) {
    // tests/plugins/flaky.c: my-law's step returns 7 from t = 1 s where omega_ref is 6 rad/s.
    test::write_text(dir / "flaky.json", R"({"name": "flaky", "duration_s": 10, "metrics": {"window_s": 5},
        "drive": {"omega_ref": 9.32}, "controllers": {"pid": {"K_p": 637, "K_i": 1880, "K_d": 1},
        "my-law": {"plugin": ")" STICKSLIP_BINARY_DIR R"(/test-plugins/flaky.so", "sample_rate_hz": 100,
                   "gains": {"K_p": 637, "K_i": 1880, "error_at": 6, "nan_at": -1, "crash_at": -1}}}})");
    test::write_text(dir / "m.json", R"({"scenario": "flaky.json", "axes": [{"key": "drive.omega_ref", "from": 4, "to": 8, "count": 3}],
        "uncertainty": {"samples": 3, "seed": 2, "parameters": {"plant.J_b": {"dist": "uniform", "low": 337, "high": 411}}}})");
    const MapSpec spec = load_map(dir / "m.json");
    const std::vector<RunOutcome> runs = run_map(spec, 0, spec.run_count(), ensemble_threads(2));
    ASSERT_EQ(runs.size(), 6u);
    for (std::size_t job = 0; job < runs.size(); ++job) {
        const bool failing = job == 3;  // cell 1 (omega_ref 6), my-law
        SCOPED_TRACE(job);
        ASSERT_TRUE(runs[job].ensemble);
        const EnsembleCounts& e = *runs[job].ensemble;
        EXPECT_EQ(e.samples, 3);
        EXPECT_EQ(e.failed, failing ? 3 : 0);
        EXPECT_EQ(e.verdicts(), failing ? 0 : 3);
        EXPECT_EQ(runs[job].failed(), failing);
        if (failing) EXPECT_EQ(e.first_failure.rfind("sample 0: my-law: the plugin's step returned 7 at t = 1.0000 s", 0), 0u) << e.first_failure;
    }
    const nlohmann::ordered_json r = outcome_to_json(runs[3]);
    EXPECT_TRUE(r.at("p_stick_slip").is_null());
    EXPECT_TRUE(r.at("p_low").is_null());
    EXPECT_EQ(r.at("samples_failed"), 3);
    const std::string report = failed_runs_report("map m", spec, runs);
    EXPECT_NE(report.find("map m: 1 of 6 runs failed"), std::string::npos) << report;
    EXPECT_NE(report.find("1 had failed samples"), std::string::npos) << report;
    EXPECT_NE(report.find("drive.omega_ref = 6: my-law: 3 of 3 samples failed (counted as neither); sample 0: "),
              std::string::npos) << report;
}

// ---- the share against a deterministic sweep of the same parameter ----

TEST_F(MapEnsemble, ShareAgreesWithADeterministicSweep) {
    // Uniform W_ob over [70, 130] kN at omega_ref 5 rad/s (PID): across the stick-slip boundary.
    const double low = 70000, high = 130000;
    const int n = 100;
    test::write_text(dir / "ensemble.json",
                     map_text(R"({"key": "drive.omega_ref", "from": 5, "to": 6, "count": 2})",
                              R"({"samples": 100, "seed": 3, "parameters": {"plant.W_ob": {"dist": "uniform", "low": 70000, "high": 130000}}})",
                              R"(["pid"])"));
    const MapSpec ensemble = load_map(dir / "ensemble.json");
    const EnsembleCounts counts = *run_job(ensemble, 0).ensemble;
    ASSERT_EQ(counts.verdicts(), n);
    // The sweep: 100 midpoints of the same range, each its own map cell.
    const double h = (high - low) / n;
    test::write_text(dir / "sweep.json",
                     map_text(R"({"key": "drive.omega_ref", "from": 5, "to": 6, "count": 2}, {"key": "plant.W_ob", "from": )" +
                                  format_exact(low + h / 2) + R"(, "to": )" + format_exact(high - h / 2) + R"(, "count": 100})",
                              "", R"(["pid"])"));
    const MapSpec sweep = load_map(dir / "sweep.json");
    const std::vector<RunOutcome> runs = run_map(sweep, 0, 100, ensemble_threads(2));  // the cells at omega_ref 5
    int stick_slip = 0;
    for (const RunOutcome& r : runs) stick_slip += r.metrics && vibration_of(*r.metrics) == Vibration::StickSlip;
    const double share = stick_slip / 100.0, p = counts.stick_slip / 100.0;
    const Interval ci = wilson_interval(counts.stick_slip, n);
    std::printf("sweep share %.2f, ensemble p %.2f [%.3f, %.3f]\n", share, p, ci.low, ci.high);
    EXPECT_GT(share, 0.1) << "the range must cross the boundary for the test to mean something";
    EXPECT_LT(share, 0.9);
    EXPECT_GE(share, ci.low);
    EXPECT_LE(share, ci.high);
}

// ---- bad input: exit 2 with the file and JSON path ----

std::string error_of(const std::string& uncertainty, const std::string& axes = kSmallAxes) {
    try {
        parse(map_text(axes, uncertainty));
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(MapUncertaintyInput, BadInputNamesTheJsonPath) {
    const auto with = [](const std::string& params, const std::string& head = R"("samples": 21, "seed": 1)") {
        return "{" + head + R"(, "parameters": {)" + params + "}}";
    };
    const std::string uniform = R"("plant.J_b": {"dist": "uniform", "low": 337, "high": 411})";
    struct Case {
        std::string uncertainty, path, says;
    };
    const Case cases[] = {
        {with(R"("plant.J_bb": {"dist": "uniform", "low": 337, "high": 411})"), "$.uncertainty.parameters[\"plant.J_bb\"]",
         "did you mean 'plant.J_b'?"},
        {with(R"("drive.ramp_s": {"dist": "uniform", "low": 1, "high": 2})"), "$.uncertainty.parameters[\"drive.ramp_s\"]",
         "not a plant key"},
        {with(uniform, R"("samples": 0, "seed": 1)"), "$.uncertainty.samples", ""},
        {with(uniform, R"("samples": 10001, "seed": 1)"), "$.uncertainty.samples", "10000"},
        {with(uniform, R"("samples": 21)"), "$.uncertainty", "seed"},
        {R"({"samples": 21, "seed": 1})", "$.uncertainty", "parameters"},
        {with(""), "$.uncertainty.parameters", "no parameters"},
        {with(R"("plant.J_b": {"dist": "uniform", "low": 337})"), "$.uncertainty.parameters[\"plant.J_b\"]", "high"},
        {with(R"("plant.J_b": {"dist": "uniform", "low": 411, "high": 337})"), "$.uncertainty.parameters[\"plant.J_b\"].high",
         "reversed"},
        {with(R"("plant.J_b": {"dist": "unifrom", "low": 337, "high": 411})"), "$.uncertainty.parameters[\"plant.J_b\"].dist",
         "did you mean 'uniform'?"},
        {with(R"("plant.mu_sb": {"dist": "normal", "mean": 0.8, "sd": 0.08})"), "$.uncertainty.parameters[\"plant.mu_sb\"]",
         "low"},
        {with(R"("plant.mu_sb": {"dist": "normal", "mean": 0.8, "sd": 0.08, "low": 0.6, "high": 1.0, "median": 1})"),
         "$.uncertainty.parameters[\"plant.mu_sb\"]", "median"},
        {with(R"("plant.J_b": {"dist": "uniform", "low": -10, "high": 411})"), "$.uncertainty.parameters[\"plant.J_b\"]",
         "draws reach -10"},
        {with(R"("plant.J_b": {"dist": "normal", "mean": 374, "sd": 10, "low": 600, "high": 700})"),
         "$.uncertainty.parameters[\"plant.J_b\"].high", "keep a share"},
        {with(R"("plant.mu_sb": {"dist": "lognormal", "median": 0.8, "sigma_log": 1})"),
         "$.uncertainty.parameters[\"plant.mu_sb\"]", "draws reach"},  // exp(8.57) past any friction coefficient
        {with(uniform, R"("samples": 21, "seed": 1, "sample": 3)"), "$.uncertainty.sample", "did you mean"},
    };
    for (const Case& c : cases) {
        const std::string e = error_of(c.uncertainty);
        EXPECT_NE(e.find("test-uncertainty.json: " + c.path), std::string::npos) << c.uncertainty << "\n -> " << e;
        EXPECT_NE(e.find(c.says), std::string::npos) << c.uncertainty << "\n -> " << e;
    }
    // A key that is also an axis.
    const std::string e = error_of(with(R"("plant.W_ob": {"dist": "uniform", "low": 80000, "high": 90000})"),
                                   R"({"key": "plant.W_ob", "from": 60000, "to": 150000, "count": 3})");
    EXPECT_NE(e.find("$.uncertainty.parameters[\"plant.W_ob\"]: 'plant.W_ob' is also an axis"), std::string::npos) << e;
    // The contract's own example is accepted.
    EXPECT_EQ(error_of(R"({"samples": 21, "seed": 1, "parameters": {"plant.J_b": {"dist": "uniform", "low": 337, "high": 411},
        "plant.mu_sb": {"dist": "normal", "mean": 0.8, "sd": 0.08, "low": 0.6, "high": 1.0},
        "plant.W_ob": {"dist": "lognormal", "median": 97533, "sigma_log": 0.1}}})"),
              "(accepted)");
}

}  // namespace
}  // namespace stickslip::map
