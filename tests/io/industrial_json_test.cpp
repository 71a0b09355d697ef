// Loading the industrial controllers (docs/model.md §9): textbook gains derived from the string,
// refused on the two-mass plant unless written out, and the step their filters need.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "io/scenario_json.hpp"
#include "sim/controller_registry.hpp"
#include "plants/string/drill_string.hpp"
#include "plants/string/string_plant.hpp"
#include "scenario_refusal.hpp"

namespace stickslip {
namespace {

using testing::scenario_refusal;

constexpr const char* kStringPlant =
    R"("plant": {"model": "string", "sections": [{"length_m": 1991.5, "od_m": 0.127, "id_m": 0.1086104}],
                 "bha": {"J": 312.1}, "elements": 20})";

std::string scenario(const std::string& controllers, bool string_plant, const std::string& extra = "") {
    return std::string(R"({"name": "t", "drive": {"omega_ref": 9.32}, )") + (string_plant ? kStringPlant : R"("plant": {})") +
           ", " + extra + R"("controllers": )" + controllers + "}";
}

constexpr const char* kFineStep = R"("solver": {"dt_s": 0.001}, )";

TEST(IndustrialJson, TextbookGainsComeFromTheString) {
    const Scenario s = parse_scenario(scenario(R"({"stiff-pi": {}, "soft-torque": {}, "z-torque": {}})", true, kFineStep), "s.json");
    const double zeta = impedance(string_params(s)->sections[0], string_params(s)->material);
    const double f_c = *design_context(s).f_c_Hz;
    ASSERT_EQ(s.controllers.size(), 3u);
    EXPECT_DOUBLE_EQ(s.controllers[0].gain("K_p"), 100.0 * zeta);
    EXPECT_DOUBLE_EQ(s.controllers[0].gain("K_i"), 5.0 * s.plant.J_r);
    EXPECT_DOUBLE_EQ(s.controllers[1].gain("K_p"), 4.0 * zeta);
    EXPECT_DOUBLE_EQ(s.controllers[1].gain("K_i"), std::pow(2.0 * std::numbers::pi * f_c, 2) * s.plant.J_r);
    EXPECT_DOUBLE_EQ(s.controllers[2].gain("Z"), 1.0 / zeta);
    EXPECT_EQ(s.controllers[2].choice("pipe_torque"), "measured");
}

TEST(IndustrialJson, WrittenGainsAndDesignInputsWin) {
    const Scenario s = parse_scenario(
        scenario(R"({"soft-torque": {"K_p": 5000, "f_c": 0.25}, "stiff-pi": {"zeta": 100}})", true), "s.json");
    EXPECT_DOUBLE_EQ(s.controllers[0].gain("K_p"), 5000.0);
    EXPECT_DOUBLE_EQ(s.controllers[0].gain("K_i"), std::pow(2.0 * std::numbers::pi * 0.25, 2) * s.plant.J_r);
    EXPECT_DOUBLE_EQ(s.controllers[1].gain("K_p"), 100.0 * 100.0);
}

TEST(IndustrialJson, TwoMassPlantNeedsZetaAndFcWrittenOut) {
    std::string m = scenario_refusal(scenario(R"({"soft-torque": {}})", false));
    EXPECT_NE(m.find("s.json: $.controllers.soft-torque.K_p: soft-torque's K_p is not written out, and its default "
                     "4 zeta needs zeta"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("only a string plant gives"), std::string::npos) << m;
    m = scenario_refusal(scenario(R"({"soft-torque": {"zeta": 300}})", false));
    EXPECT_NE(m.find("$.controllers.soft-torque.K_i: soft-torque's K_i is not written out, and its default "
                     "(2 pi f_c)^2 J_r needs f_c"),
              std::string::npos)
        << m;
    const Scenario s = parse_scenario(scenario(R"({"soft-torque": {"zeta": 300, "f_c": 0.2}})", false), "s.json");
    EXPECT_DOUBLE_EQ(s.controllers[0].gain("K_p"), 1200.0);
    // Every gain written out: no design input needed.
    EXPECT_NO_THROW(parse_scenario(scenario(R"({"z-torque": {"K_p": 1, "K_i": 1, "Z": 0.001}})", false, kFineStep), "s.json"));
}

TEST(IndustrialJson, FilterFasterThanTheStepIsRefusedWithOneThatWorks) {
    const std::string m = scenario_refusal(scenario(R"({"z-torque": {}})", true));
    EXPECT_NE(m.find("s.json: $.solver.dt_s: the default dt_s = 1/300 s is too long for z-torque's fastest filter "
                     "(time constant 1 ms)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("dt_s <= 1/449 s"), std::string::npos) << m;
    EXPECT_NE(m.find("e.g. dt_s = 1/500 s (write 0.002), which keeps output.rate_hz = 100 Hz"), std::string::npos) << m;
    EXPECT_NO_THROW(parse_scenario(scenario(R"({"z-torque": {}})", true, R"("solver": {"dt_s": 0.002}, )"), "s.json"));
    // A slower low-pass needs no shorter step.
    EXPECT_NO_THROW(parse_scenario(scenario(R"({"z-torque": {"T_lp": 0.01}})", true), "s.json"));
    const std::string enc = scenario_refusal(scenario(R"({"stiff-pi": {"T_enc": 0.0005}})", true));
    EXPECT_NE(enc.find("stiff-pi's fastest filter (time constant 0.5 ms)"), std::string::npos) << enc;
}

TEST(IndustrialJson, PipeTorqueSourceIsAChoice) {
    const Scenario s = parse_scenario(scenario(R"({"z-torque": {"pipe_torque": "estimated"}})", true, kFineStep), "s.json");
    EXPECT_EQ(s.controllers[0].choice("pipe_torque"), "estimated");
    const std::string m = scenario_refusal(scenario(R"({"z-torque": {"pipe_torque": "guessed"}})", true, kFineStep));
    EXPECT_NE(m.find("$.controllers.z-torque.pipe_torque: unknown pipe_torque 'guessed'"), std::string::npos) << m;
    EXPECT_NE(m.find("\"measured\""), std::string::npos) << m;
    // Only z-torque feeds back the pipe torque.
    EXPECT_NE(scenario_refusal(scenario(R"({"stiff-pi": {"pipe_torque": "measured"}})", true)).find("unknown key"), std::string::npos);
}

TEST(IndustrialJson, GainSetDerivesForTheScenarioThatNamesIt) {
    const auto dir = std::filesystem::path(STICKSLIP_BINARY_DIR) / ("industrial-json-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "textbook.json") << R"({"controllers": {"stiff-pi": {}}})";
    std::ofstream(dir / "s.json") << scenario(R"("textbook.json")", true);
    const Scenario s = load_scenario(dir / "s.json");
    EXPECT_DOUBLE_EQ(s.controllers[0].gain("K_p"), 100.0 * impedance(string_params(s)->sections[0], string_params(s)->material));
    try {
        load_gain_set(dir / "textbook.json");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("a gain-set file read on its own has none"), std::string::npos) << e.what();
    }
    EXPECT_DOUBLE_EQ(load_gain_set(dir / "textbook.json", &s)[0].gain("K_p"), s.controllers[0].gain("K_p"));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stickslip
