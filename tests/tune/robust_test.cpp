// The robust objective of `stickslip tune --robust` (src/tune/robust.*): the value is the mean
// or the quantile of per-sample costs computed one by one, every gain set sees the same plants,
// the controllers stay designed on the nominal plant, the result does not depend on threads,
// and a bad robust-tune file is refused with its JSON path.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/input_error.hpp"
#include "io/scenario_json.hpp"
#include "tune/objective.hpp"
#include "tune/robust.hpp"
#include "tune/search.hpp"

namespace stickslip::tune {
namespace {

namespace fs = std::filesystem;

/// A 10-s closed-loop scenario file (short: a search here runs in seconds).
std::string write_scenario(const std::string& name, double omega_ref, double W_ob) {
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "test-tune-robust";
    fs::create_directories(dir);
    const fs::path file = dir / (name + ".json");
    const std::string gains = (fs::path(STICKSLIP_SOURCE_DIR) / "scenarios" / "gains" / "joint.json").string();
    std::ofstream(file) << "{\"name\": \"" << name << "\", \"duration_s\": 10, \"metrics\": {\"window_s\": 5}, "
                        << "\"drive\": {\"omega_ref\": " << omega_ref << "}, \"plant\": {\"W_ob\": " << W_ob
                        << "}, \"controllers\": \"" << gains << "\"}";
    return file.string();
}

struct TuneInput {
    std::vector<std::string> files;
    std::vector<Scenario> scenarios;
};

TuneInput robust_input() {
    TuneInput s;
    s.files = {write_scenario("nominal", 9.32, 97533.0), write_scenario("low-speed", 5.5, 97533.0)};
    for (const auto& f : s.files) s.scenarios.push_back(load_scenario(f));
    return s;
}

/// A robust-tune file's text: J_b uniform ±10 %, mu_sb a truncated normal.
std::string robust_text(int samples, const std::string& statistic = "") {
    return "{\"uncertainty\": {\"samples\": " + std::to_string(samples) +
           ", \"seed\": 7, \"parameters\": {\"plant.J_b\": {\"dist\": \"uniform\", \"low\": 337, \"high\": 411}, "
           "\"plant.mu_sb\": {\"dist\": \"normal\", \"mean\": 0.8, \"sd\": 0.08, \"low\": 0.6, \"high\": 1.0}}}" +
           (statistic.empty() ? "" : ", \"statistic\": " + statistic) + "}";
}

RobustObjective robust_of(const TuneInput& s, int samples, const std::string& statistic = "") {
    return parse_robust(robust_text(samples, statistic), "robust.json", s.scenarios, s.files);
}

std::vector<ControllerSpec> pid_specs() {
    std::vector<ControllerSpec> specs;
    for (double k : {300.0, 637.0, 3000.0}) specs.push_back(make_spec(ControllerKind::Pid, {k, 2 * k, 1.0}));
    specs.push_back(make_spec(ControllerKind::TfSmc, {5.0, 0.5, 20.0}));  // tf-smc: lambda, epsilon, eta
    return specs;
}

TEST(Robust, SamplesAreThePlantsOfTheDrawsDesignedOnTheNominalScenario) {
    const TuneInput s = robust_input();
    const RobustObjective r = robust_of(s, 10);
    ASSERT_EQ(r.samples.size(), 10u);
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
        ASSERT_EQ(r.samples[i].size(), 2u);
        for (std::size_t k = 0; k < 2; ++k) {
            const Scenario& sample = r.samples[i][k];
            // One uncertain rig at both operating points: the same draws, from (seed, cell 0, sample).
            EXPECT_EQ(sample.plant.J_b, map::draw(r.uncertainty, 0, i, 0));
            EXPECT_EQ(sample.plant.mu_sb, map::draw(r.uncertainty, 0, i, 1));
            EXPECT_EQ(sample.drive.omega_ref, s.scenarios[k].drive.omega_ref);  // the operating point stays
            ASSERT_TRUE(sample.design);  // controllers and observer on the nominal plant
            EXPECT_EQ(sample.design->plant.J_b, s.scenarios[k].plant.J_b);
            EXPECT_NE(sample.plant.J_b, s.scenarios[k].plant.J_b);
        }
    }
    EXPECT_NE(r.samples[0][0].plant.J_b, r.samples[1][0].plant.J_b);
    EXPECT_FALSE(r.statistic.quantile);  // the default: the mean
}

TEST(Robust, ValueIsTheMeanOfPerSampleCostsComputedOneByOne) {
    const TuneInput s = robust_input();
    const RobustObjective r = robust_of(s, 10);
    const std::vector<ControllerSpec> specs = pid_specs();
    const std::vector<Evaluation> evals = evaluate_all(specs, s.scenarios, 2, {}, &r);
    ASSERT_EQ(evals.size(), specs.size());
    for (std::size_t j = 0; j < specs.size(); ++j) {
        SCOPED_TRACE("spec " + std::to_string(j));
        ASSERT_TRUE(evals[j].robust);
        // Each sample on its own through simulate (no lanes): its scenarios' summed cost.
        std::vector<double> costs;
        for (const auto& plants : r.samples) costs.push_back(evaluate(specs[j], plants).total());
        EXPECT_EQ(evals[j].robust->sample_costs, costs);  // bit for bit: the lanes give simulate's bytes
        double sum = 0.0;
        for (double c : costs) sum += c;
        EXPECT_EQ(evals[j].objective(), sum / 10.0);
        EXPECT_EQ(evals[j].total(), evaluate(specs[j], s.scenarios).total());  // the nominal cost beside it
        EXPECT_NE(evals[j].objective(), evals[j].total());
    }
}

TEST(Robust, QuantileIsTheOrderStatisticOfPerSampleCosts) {
    const TuneInput s = robust_input();
    const RobustObjective r = robust_of(s, 10, "{\"quantile\": 0.9}");
    ASSERT_TRUE(r.statistic.quantile);
    const std::vector<ControllerSpec> specs = pid_specs();
    const std::vector<Evaluation> evals = evaluate_all(specs, s.scenarios, 3, {}, &r);
    for (std::size_t j = 0; j < specs.size(); ++j) {
        std::vector<double> costs;
        for (const auto& plants : r.samples) costs.push_back(evaluate(specs[j], plants).total());
        std::sort(costs.begin(), costs.end());
        EXPECT_EQ(evals[j].objective(), costs[8]) << "spec " << j;  // the 9th smallest of 10
    }
    // The definition on made-up costs: the ⌈q n⌉-th smallest, no interpolation.
    const std::vector<double> c = {5, 1, 4, 2, 3};
    EXPECT_EQ(statistic_value({}, c), 3.0);
    EXPECT_EQ(statistic_value({0.5}, c), 3.0);
    EXPECT_EQ(statistic_value({0.9}, c), 5.0);
    EXPECT_EQ(statistic_value({0.2}, c), 1.0);
    EXPECT_EQ(statistic_value({0.21}, c), 2.0);
    std::vector<double> thirty(30);
    for (std::size_t i = 0; i < thirty.size(); ++i) thirty[i] = static_cast<double>(i);
    EXPECT_EQ(statistic_value({0.1}, thirty), 2.0);  // the 3rd smallest: 0.1 x 30 is 3, not 3.0000000000000004
}

TEST(Robust, LanesAndScalarGiveTheSameBytes) {
    const TuneInput s = robust_input();
    const RobustObjective r = robust_of(s, 9);  // not a whole number of lanes
    const auto lanes = evaluate_all(pid_specs(), s.scenarios, 2, {}, &r, true);
    const auto scalar = evaluate_all(pid_specs(), s.scenarios, 2, {}, &r, false);
    for (std::size_t j = 0; j < lanes.size(); ++j) {
        EXPECT_EQ(lanes[j].robust->sample_costs, scalar[j].robust->sample_costs);
        EXPECT_EQ(lanes[j].robust->suppressed, scalar[j].robust->suppressed);
    }
}

SearchOptions robust_search(int budget, int threads, const RobustObjective* robust) {
    SearchOptions o;
    o.budget = budget;
    o.threads = threads;
    o.robust = robust;
    return o;
}

TEST(Robust, SearchGivesTheSameResultForAnyThreadCount) {
    const TuneInput s = robust_input();
    const RobustObjective r = robust_of(s, 6, "{\"quantile\": 0.75}");
    const SearchResult one = search_gains(ControllerKind::Pid, s.scenarios, robust_search(16, 1, &r));
    for (int threads : {2, 5}) {
        const SearchResult many = search_gains(ControllerKind::Pid, s.scenarios, robust_search(16, threads, &r));
        EXPECT_EQ(many.best_values, one.best_values) << threads;
        EXPECT_EQ(many.best.objective(), one.best.objective()) << threads;
        EXPECT_EQ(many.best.total(), one.best.total()) << threads;
        EXPECT_EQ(many.best.robust->sample_costs, one.best.robust->sample_costs) << threads;
    }
}

// What robustness costs: among the same gain sets, the one with the best 0.9 quantile over the
// samples is not the one best on the nominal plant; the searches keep other gains too.
TEST(Robust, RobustOptimumDiffersFromTheNominalOne) {
    const TuneInput s = robust_input();
    const RobustObjective r = robust_of(s, 8, "{\"quantile\": 0.9}");
    std::vector<ControllerSpec> grid;
    for (double kp : {100.0, 316.0, 1000.0, 3160.0})
        for (double ki : {1000.0, 3160.0, 10000.0})
            for (double kd : {4.0, 40.0, 400.0}) grid.push_back(make_spec(ControllerKind::Pid, {kp, ki, kd}));
    const std::vector<Evaluation> evals = evaluate_all(grid, s.scenarios, 2, {}, &r);
    std::size_t best_nominal = 0, best_robust = 0;
    for (std::size_t i = 1; i < evals.size(); ++i) {
        if (evals[i].total() < evals[best_nominal].total()) best_nominal = i;
        if (evals[i].objective() < evals[best_robust].objective()) best_robust = i;
    }
    EXPECT_NE(best_robust, best_nominal);
    EXPECT_GT(evals[best_robust].total(), evals[best_nominal].total());          // worse on the nominal plant
    EXPECT_LT(evals[best_robust].objective(), evals[best_nominal].objective());  // better over the samples

    const SearchResult nominal = search_gains(ControllerKind::Pid, s.scenarios, robust_search(48, 2, nullptr));
    const SearchResult robust = search_gains(ControllerKind::Pid, s.scenarios, robust_search(48, 2, &r));
    EXPECT_FALSE(nominal.best.robust);
    ASSERT_TRUE(robust.best.robust);
    EXPECT_NE(robust.best_values, nominal.best_values);
    EXPECT_GE(robust.best.total(), nominal.best.total());
}

/// The message of parse_robust's refusal of `text`, or "" when it was accepted.
std::string refusal(const TuneInput& s, const std::string& text) {
    try {
        parse_robust(text, "bad-robust.json", s.scenarios, s.files);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Robust, BadFilesAreRefusedWithTheirJsonPath) {
    const TuneInput s = robust_input();
    const std::string u = "\"uncertainty\": {\"samples\": 4, \"seed\": 1, \"parameters\": "
                          "{\"plant.J_b\": {\"dist\": \"uniform\", \"low\": 337, \"high\": 411}}}";
    const struct {
        std::string text, expected;
    } cases[] = {
        {"{" + u + ", \"statistc\": \"mean\"}", "did you mean 'statistic'"},
        {"{" + u + ", \"statistic\": {\"quantile\": 1}}", "$.statistic.quantile"},
        {"{" + u + ", \"statistic\": {\"quantile\": 0}}", "$.statistic.quantile"},
        {"{" + u + ", \"statistic\": {\"quantile\": 1.5}}", "$.statistic.quantile"},
        {"{" + u + ", \"statistic\": {\"quantile\": 0.9, \"q\": 1}}", "$.statistic"},
        {"{" + u + ", \"statistic\": \"median\"}", "{\"quantile\": 0.5}"},
        {"{" + u + ", \"statistic\": 0.9}", "$.statistic"},
        {"{\"statistic\": \"mean\"}", "$.uncertainty"},
        {"{\"uncertainty\": {\"samples\": 0, \"seed\": 1, \"parameters\": {\"plant.J_b\": {\"dist\": \"uniform\", "
         "\"low\": 337, \"high\": 411}}}}",
         "$.uncertainty.samples"},
        {"{\"uncertainty\": {\"samples\": 4, \"seed\": 1, \"parameters\": {\"plant.J_bb\": {\"dist\": \"uniform\", "
         "\"low\": 337, \"high\": 411}}}}",
         "did you mean 'plant.J_b'"},
        {"{\"uncertainty\": {\"samples\": 4, \"seed\": 1, \"parameters\": {\"drive.omega_ref\": {\"dist\": "
         "\"uniform\", \"low\": 5, \"high\": 6}}}}",
         "not a plant key"},
        {"{\"uncertainty\": {\"samples\": 4, \"seed\": 1, \"parameters\": {\"plant.J_b\": {\"dist\": \"uniform\", "
         "\"low\": -10, \"high\": 411}}}}",
         "$.uncertainty.parameters[\"plant.J_b\"]"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        const std::string what = refusal(s, c.text);
        EXPECT_NE(what.find("bad-robust.json"), std::string::npos) << what;
        EXPECT_NE(what.find(c.expected), std::string::npos) << what;
    }
    EXPECT_EQ(refusal(s, "{" + u + "}"), "");
    EXPECT_EQ(refusal(s, "{" + u + ", \"statistic\": {\"quantile\": 0.5}}"), "");
}

TEST(Robust, AKeyTheScenariosSetApartIsRefused) {
    TuneInput s = robust_input();
    s.files.push_back(write_scenario("high-wob", 9.32, 150000.0));
    s.scenarios.push_back(load_scenario(s.files.back()));
    const std::string text = "{\"uncertainty\": {\"samples\": 4, \"seed\": 1, \"parameters\": {\"plant.W_ob\": "
                             "{\"dist\": \"lognormal\", \"median\": 97533, \"sigma_log\": 0.1}}}}";
    const std::string what = refusal(s, text);
    EXPECT_NE(what.find("$.uncertainty.parameters[\"plant.W_ob\"]"), std::string::npos) << what;
    EXPECT_NE(what.find("differs among the scenarios"), std::string::npos) << what;
    EXPECT_NE(what.find("high-wob"), std::string::npos) << what;
    s.files.pop_back();
    s.scenarios.pop_back();
    EXPECT_EQ(refusal(s, text), "");  // the two that share it
}

}  // namespace
}  // namespace stickslip::tune
