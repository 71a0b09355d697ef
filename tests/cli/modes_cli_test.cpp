// `stickslip modes`: the table with units, the JSON, and the exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "run_cli.hpp"

namespace fs = std::filesystem;

namespace {

using stickslip::testing::kScenarios;
using stickslip::testing::Outcome;
using stickslip::testing::run_cli;

class ModesCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::path(STICKSLIP_BINARY_DIR) / "test-cli" / ("modes-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }
    /// A string scenario of L metres of 5" pipe in `elements` elements, BHA inertia j_bha
    /// (at a 2-ms step: 50 elements of 3000 m need 1/373 s or less).
    std::string string_scenario(double L, int elements, double j_bha) {
        return write("string.json", R"({"name": "pipe", "drive": {"torque_Nm": 12000}, "plant": {"model": "string",
            "sections": [{"length_m": )" + std::to_string(L) + R"(, "od_m": 0.127, "id_m": 0.1086104}],
            "bha": {"J": )" + std::to_string(j_bha) + R"(}, "elements": )" + std::to_string(elements) +
                                      R"(}, "solver": {"dt_s": 0.002}})");
    }
    fs::path dir;
};

TEST_F(ModesCli, TableListsBothBoundariesWithUnits) {
    const Outcome r = run_cli("modes " + string_scenario(3000.0, 20, 0.0));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    for (const char* f : {"pipe: drill string, 3000 m in 20 elements", "top clamped", "top drive free (J_r 2122 kg m^2)",
                          "f (Hz)", "omega (rad/s)", "rpm", "critical rotary speed = f x 60 rpm", "RK4 stable up to dt"})
        EXPECT_NE(r.out.find(f), std::string::npos) << "'" << f << "' not in\n" << r.out;
    // Top clamped, no BHA: the fixed-free pipe, 0.2649 Hz (15.89 rpm) first.
    EXPECT_NE(r.out.find("   1     0.2648"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("   5  "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("   6  "), std::string::npos) << "five modes by default\n" << r.out;
}

TEST_F(ModesCli, JsonHasHzRadPerSecondAndRpm) {
    const Outcome r = run_cli("modes " + string_scenario(3000.0, 50, 0.0) + " --json --count 3");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["plant"], "string");
    EXPECT_EQ(j["elements"], 50);
    ASSERT_EQ(j["top_clamped"].size(), 3u);
    ASSERT_EQ(j["top_free"].size(), 3u);
    const double c = std::sqrt(79.3e9 / 7850.0);
    for (int n = 1; n <= 3; ++n) {
        const auto& m = j["top_clamped"][n - 1];
        EXPECT_EQ(m["mode"], n);
        EXPECT_NEAR(m["f_Hz"].get<double>() / ((2 * n - 1) * c / 12000.0), 1.0, 0.00105);
        EXPECT_NEAR(m["omega_rad_s"].get<double>(), 2 * std::numbers::pi * m["f_Hz"].get<double>(), 1e-9);
        EXPECT_NEAR(m["critical_rpm"].get<double>(), 60.0 * m["f_Hz"].get<double>(), 1e-9);
    }
    EXPECT_GT(j["step"]["rk4_max_dt_s"].get<double>(), 0.0);
    EXPECT_EQ(j["step"]["dt_s"].get<double>(), 0.002);
}

TEST_F(ModesCli, TwoMassPlantHasOneModeEach) {
    const Outcome r = run_cli("modes " + kScenarios + "open-loop.json --json");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["plant"], "two-mass");
    ASSERT_EQ(j["top_clamped"].size(), 1u);
    ASSERT_EQ(j["top_free"].size(), 1u);
    EXPECT_NEAR(j["top_clamped"][0]["omega_rad_s"].get<double>(), std::sqrt(473.0 / 374.0), 1e-9);
    EXPECT_NEAR(j["top_free"][0]["omega_rad_s"].get<double>(), std::sqrt(473.0 * (1 / 2122.0 + 1 / 374.0)), 1e-9);
    const Outcome text = run_cli("modes " + kScenarios + "open-loop.json");
    ASSERT_EQ(text.exit_code, 0);
    EXPECT_NE(text.out.find("two-mass plant (J_r 2122 kg m^2, k 473 N m/rad, J_b 374 kg m^2)"), std::string::npos)
        << text.out;
}

TEST_F(ModesCli, PaperEquivalentStringLowestModeIsTheTwoMassOnes) {
    const auto j = nlohmann::json::parse(run_cli("modes " + string_scenario(1991.5, 20, 312.1) + " --json").out);
    const double two_mass = std::sqrt(473.0 * (1 / 2122.0 + 1 / 374.0));
    EXPECT_NEAR(j["top_free"][0]["omega_rad_s"].get<double>() / two_mass, 1.0, 0.01);
}

TEST_F(ModesCli, BadInputIsExitCodeTwo) {
    const Outcome missing = run_cli("modes " + (dir / "none.json").string());
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.out.find("none.json"), std::string::npos) << missing.out;
    const Outcome bad = run_cli("modes " + write("bad.json", R"({"name": "b", "drive": {"torque_Nm": 12000},
        "plant": {"model": "string", "sections": [{"length_m": 100, "od_m": 0.1, "id_m": 0.2}], "bha": {"J": 1}}})"));
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.out.find("$.plant.sections[0].id_m"), std::string::npos) << bad.out;
    EXPECT_EQ(run_cli("modes " + kScenarios + "open-loop.json --count 0").exit_code, 2);
    EXPECT_EQ(run_cli("modes").exit_code, 2);
}

}  // namespace
