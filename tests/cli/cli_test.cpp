// The command-line tool end to end: exit codes, output files, exact read-back, determinism.
#include <gtest/gtest.h>

#include "run_cli.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/scenario_json.hpp"
#include "sim/simulate.hpp"

namespace fs = std::filesystem;

namespace {

using stickslip::testing::kScenarios;
using stickslip::testing::Outcome;
using stickslip::testing::run_cli;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::path(STICKSLIP_BINARY_DIR) / "test-cli" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    std::string file(const std::string& name) { return (dir / name).string(); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return file(name);
    }
    fs::path dir;
};

TEST_F(Cli, HelpAndVersion) {
    EXPECT_EQ(run_cli("--help").exit_code, 0);
    const Outcome v = run_cli("--version");
    EXPECT_EQ(v.exit_code, 0);
    EXPECT_NE(v.out.find("stickslip"), std::string::npos);
    const Outcome h = run_cli("simulate --help");
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("--csv"), std::string::npos);
}

TEST_F(Cli, NoSubcommandOrUnknownFlagIsBadInput) {
    EXPECT_EQ(run_cli("").exit_code, 2);
    EXPECT_EQ(run_cli("simulate " + kScenarios + "nominal.json --frobnicate").exit_code, 2);
    EXPECT_EQ(run_cli("simulate").exit_code, 2);
    EXPECT_EQ(run_cli("simulate " + kScenarios + "nominal.json --rate abc").exit_code, 2);
}

TEST_F(Cli, PrintsOneRowPerController) {
    const Outcome o = run_cli("simulate " + kScenarios + "nominal.json");
    ASSERT_EQ(o.exit_code, 0) << o.out;
    for (const char* name : {"pid ", "smc ", "tf-smc ", "tf-smc-pid "}) EXPECT_NE(o.out.find(name), std::string::npos) << name;
    EXPECT_NE(o.out.find("rad/s"), std::string::npos);
}

TEST_F(Cli, JsonReadsBackExactlyAndMatchesTheLibrary) {
    const Outcome o = run_cli("simulate " + kScenarios + "low-speed.json --controller tf-smc --json " + file("r.json"));
    ASSERT_EQ(o.exit_code, 0) << o.out;
    const auto j = nlohmann::json::parse(slurp(dir / "r.json"));
    EXPECT_EQ(j["scenario"], "low-speed");
    EXPECT_EQ(j["omega_ref_rad_s"].get<double>(), 5.5);
    ASSERT_EQ(j["results"].size(), 1u);
    const auto& r = j["results"][0];
    EXPECT_EQ(r["controller"], "tf-smc");
    EXPECT_EQ(r["observer"]["gains"].size(), 4u);
    EXPECT_EQ(r["observer"]["poles"].size(), 4u);
    for (const char* key : {"ssi", "p2p_rad_s", "overshoot_pct", "settling_time_s", "stick_fraction", "stick_events",
                            "torque_max_Nm", "torque_rms_Nm", "itae", "observer_rmse_rad_s", "suppressed"})
        EXPECT_TRUE(r["metrics"].contains(key)) << key;

    const stickslip::Scenario s = stickslip::load_scenario(kScenarios + "low-speed.json");
    const stickslip::RunResult lib = stickslip::simulate(s, s.controllers[2]);
    const auto& t = r["trace"];
    EXPECT_EQ(t["rate_hz"].get<double>(), 100.0);
    ASSERT_EQ(t["omega_b"].size(), lib.trace.size());
    for (std::size_t i = 0; i < lib.trace.size(); ++i) {
        ASSERT_EQ(t["omega_b"][i].get<double>(), lib.trace.omega_b[i]) << i;  // bit-exact
        ASSERT_EQ(t["T_f_hat"][i].get<double>(), lib.trace.T_f_hat[i]) << i;
    }
    EXPECT_EQ(r["metrics"]["itae"].get<double>(), lib.metrics.itae);
}

TEST_F(Cli, CsvIsLongFormat) {
    ASSERT_EQ(run_cli("simulate " + kScenarios + "nominal.json --rate 10 --csv " + file("t.csv")).exit_code, 0);
    std::istringstream csv(slurp(dir / "t.csv"));
    std::string header, line;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("controller,t_s,omega_r,omega_b,twist,phi_r,phi_b,T_m,T_f,omega_b_hat,T_f_hat", 0), 0u) << header;
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 4 * 601);  // four controllers, 60 s at 10 Hz plus t = 0
}

TEST_F(Cli, SameInputSameBytes) {
    for (const char* name : {"a", "b"})
        ASSERT_EQ(run_cli("simulate " + kScenarios + "high-wob.json --json " + file(std::string(name) + ".json") +
                      " --csv " + file(std::string(name) + ".csv")).exit_code, 0);
    EXPECT_EQ(slurp(dir / "a.json"), slurp(dir / "b.json"));
    EXPECT_EQ(slurp(dir / "a.csv"), slurp(dir / "b.csv"));
}

TEST_F(Cli, RefusedRunsWriteNothing) {
    const std::string out = " --json " + file("out.json") + " --csv " + file("out.csv");
    struct Case { std::string args; const char* expect; };
    const Case cases[] = {
        {"simulate " + kScenarios + "nominal.json --controller pidd", "unknown controller"},
        {"simulate " + kScenarios + "nominal.json --controller open-loop", "has no 'open-loop'"},
        {"simulate " + kScenarios + "nominal.json --rate 7", "--rate"},
        {"simulate " + kScenarios + "nominal.json --rate -100", "--rate"},
        {"simulate " + file("missing.json"), "missing.json"},
        {"simulate " + write("typo.json", R"({"name": "x", "drive": {"omega_rf": 5}, "controllers": {"pid": {"K_p": 1, "K_i": 1, "K_d": 0}}})"),
         "omega_ref"},
    };
    for (const Case& c : cases) {
        const Outcome o = run_cli(c.args + out);
        EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.out;
        EXPECT_NE(o.out.find(c.expect), std::string::npos) << o.out;
        EXPECT_EQ(o.out.find("terminate called"), std::string::npos);
        EXPECT_FALSE(fs::exists(dir / "out.json"));
        EXPECT_FALSE(fs::exists(dir / "out.csv"));
    }
    const Outcome unwritable = run_cli("simulate " + kScenarios + "nominal.json --json /nonexistent-dir/x.json");
    EXPECT_EQ(unwritable.exit_code, 2) << unwritable.out;
    EXPECT_NE(unwritable.out.find("/nonexistent-dir"), std::string::npos);
    EXPECT_EQ(run_cli("simulate " + kScenarios + "nominal.json --csv " + dir.string()).exit_code, 2);
}

TEST_F(Cli, DivergenceIsARuntimeFailureNamingTimeAndController) {
    const std::string path = write("wild.json", R"({"name": "wild", "drive": {"omega_ref": 9.32},
        "controllers": {"pid": {"K_p": 1e9, "K_i": 0, "K_d": 0}}})");
    const Outcome o = run_cli("simulate " + path + " --json " + file("out.json"));
    EXPECT_EQ(o.exit_code, 1) << o.out;
    EXPECT_NE(o.out.find("pid"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("t = "), std::string::npos) << o.out;
    EXPECT_FALSE(fs::exists(dir / "out.json"));
}

}  // namespace

namespace {

// `tune --out` writes a gain-set file that scenarios can name and the loader reads back.
TEST_F(Cli, TuneWritesAGainSetFileScenariosCanName) {
    const fs::path gains = dir / "gains" / "tuned.json";
    fs::create_directories(gains.parent_path());
    const Outcome tuned = run_cli("tune " + kScenarios + "nominal.json --controller smc --controller tf-smc --budget 10 "
                              "--threads 1 --out " + gains.string());
    ASSERT_EQ(tuned.exit_code, 0) << tuned.out;
    const auto j = nlohmann::json::parse(slurp(gains));
    EXPECT_EQ(j["tuned_on"], nlohmann::json::array({"nominal"}));
    EXPECT_EQ(j["budget"], 10);
    EXPECT_EQ(j["controllers"]["tf-smc"]["form"], "paper");
    const auto specs = stickslip::load_gain_set(gains);
    ASSERT_EQ(specs.size(), 2u);
    EXPECT_EQ(specs[0].kind, stickslip::ControllerKind::Smc);
    EXPECT_EQ(specs[1].kind, stickslip::ControllerKind::TfSmc);
    EXPECT_EQ(specs[1].gain("lambda"), j["controllers"]["tf-smc"]["lambda"].get<double>());
    // A scenario naming it runs those gains.
    std::string text = slurp(kScenarios + "nominal.json");
    text.replace(text.find("\"gains/joint.json\""), 18, "\"gains/tuned.json\"");
    std::ofstream(dir / "s.json") << text;
    const Outcome sim = run_cli("simulate " + (dir / "s.json").string());
    EXPECT_EQ(sim.exit_code, 0) << sim.out;
    EXPECT_NE(sim.out.find("tf-smc"), std::string::npos) << sim.out;
    EXPECT_EQ(sim.out.find("pid "), std::string::npos) << sim.out;  // only the two tuned controllers
}

}  // namespace

namespace {

/// A robust-tune file: J_b uniform ±10 % about the paper's 374 kg m².
std::string robust_file(const std::string& statistic) {
    return "{\"uncertainty\": {\"samples\": 6, \"seed\": 3, \"parameters\": {\"plant.J_b\": {\"dist\": \"uniform\", "
           "\"low\": 337, \"high\": 411}}}, \"statistic\": " + statistic + "}";
}

// `tune --robust`: the objective is named, the robust and the nominal cost both given, the same
// bytes for any --jobs, and the gain-set file (with its "objective") loads as any other.
TEST_F(Cli, TuneRobustNamesItsObjectiveAndGivesTheSameBytesForAnyJobs) {
    const std::string robust = write("robust.json", robust_file("{\"quantile\": 0.9}"));
    const std::string base = "tune " + kScenarios + "nominal.json --controller pid --budget 12 --robust " + robust;
    const Outcome one = run_cli(base + " --jobs 1 --out " + file("one.json"));
    ASSERT_EQ(one.exit_code, 0) << one.out;
    const Outcome two = run_cli(base + " --jobs 2 --out " + file("two.json"));
    ASSERT_EQ(two.exit_code, 0) << two.out;
    EXPECT_EQ(slurp(dir / "one.json"), slurp(dir / "two.json"));
    // stdout past its first line (the wall time and the thread count) is the same too.
    EXPECT_EQ(one.out.substr(one.out.find('\n')), two.out.substr(two.out.find('\n')));
    EXPECT_NE(one.out.find("robust objective: the 0.9 quantile of the cost over the samples"), std::string::npos) << one.out;
    EXPECT_NE(one.out.find("pid: robust objective "), std::string::npos) << one.out;
    EXPECT_NE(one.out.find("(0.9 quantile over 6 samples), nominal "), std::string::npos) << one.out;
    EXPECT_NE(one.out.find("sampled plants that suppress stick-slip: nominal "), std::string::npos) << one.out;
    const auto j = nlohmann::json::parse(slurp(dir / "one.json"));
    EXPECT_EQ(j["objective"]["kind"], "robust");
    EXPECT_EQ(j["objective"]["statistic"]["quantile"], 0.9);
    EXPECT_EQ(j["objective"]["uncertainty"]["samples"], 6);
    EXPECT_TRUE(j["objective"]["cost"]["pid"]["robust"].is_number());
    EXPECT_TRUE(j["objective"]["cost"]["pid"]["nominal"].is_number());
    EXPECT_NE(j["objective"]["cost"]["pid"]["robust"], j["objective"]["cost"]["pid"]["nominal"]);
    EXPECT_EQ(stickslip::load_gain_set(dir / "one.json").size(), 1u);
    // The nominal tune's file has no "objective": its bytes are as before.
    const Outcome nominal = run_cli("tune " + kScenarios + "nominal.json --controller pid --budget 12 --jobs 1 --out " +
                                    file("nominal.json"));
    ASSERT_EQ(nominal.exit_code, 0) << nominal.out;
    EXPECT_FALSE(nlohmann::json::parse(slurp(dir / "nominal.json")).contains("objective"));
    EXPECT_NE(nominal.out.find("; nominal objective ("), std::string::npos) << nominal.out;
}

TEST_F(Cli, TuneRobustRefusesABadFileWithItsPath) {
    const std::string scenarios = kScenarios + "nominal.json " + kScenarios + "high-wob.json";
    const struct {
        std::string text, expected;
    } cases[] = {
        {robust_file("{\"quantile\": 1}"), "$.statistic.quantile"},
        {robust_file("\"median\""), "$.statistic"},
        {"{\"uncertainty\": {\"samples\": 0, \"seed\": 1, \"parameters\": {}}}", "$.uncertainty.samples"},
        {"{\"uncertainty\": {\"samples\": 4, \"seed\": 1, \"parameters\": {\"plant.W_ob\": {\"dist\": \"uniform\", "
         "\"low\": 90000, \"high\": 100000}}}}",
         "$.uncertainty.parameters[\"plant.W_ob\"]: 'plant.W_ob' differs among the scenarios"},
        {robust_file("\"mean\"").replace(0, 1, "{\"budget\": 3, "), "$.budget: unknown key 'budget'"},
    };
    for (const auto& c : cases) {
        const std::string robust = write("bad.json", c.text);
        const Outcome o = run_cli("tune " + scenarios + " --controller pid --budget 10 --robust " + robust +
                                  " --out " + file("g.json"));
        EXPECT_EQ(o.exit_code, 2) << c.text << "\n" << o.out;
        EXPECT_NE(o.out.find("bad.json: "), std::string::npos) << o.out;
        EXPECT_NE(o.out.find(c.expected), std::string::npos) << o.out;
        EXPECT_FALSE(fs::exists(dir / "g.json"));
    }
    EXPECT_EQ(run_cli("tune " + scenarios + " --robust " + file("missing.json")).exit_code, 2);
}

}  // namespace
