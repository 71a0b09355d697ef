// scenario_to_json is the inverse of the loader: every shipped scenario and test fixture
// writes back to a file that loads to the same scenario (field by field, exact doubles).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "io/results.hpp"
#include "io/scenario_json.hpp"
#include "io/scenario_writer.hpp"
#include "../shipped_scenarios.hpp"

namespace stickslip {
namespace {
namespace fs = std::filesystem;

void expect_same(const Scenario& a, const Scenario& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.title, b.title);
    EXPECT_EQ(a.duration_s, b.duration_s);
    EXPECT_EQ(a.plant.k, b.plant.k);
    EXPECT_EQ(a.plant.W_ob, b.plant.W_ob);
    EXPECT_EQ(a.plant.D_v, b.plant.D_v);
    EXPECT_EQ(a.drive.open_loop, b.drive.open_loop);
    EXPECT_EQ(a.drive.omega_ref, b.drive.omega_ref);
    EXPECT_EQ(a.drive.torque_Nm, b.drive.torque_Nm);
    EXPECT_EQ(a.drive.ramp_s, b.drive.ramp_s);
    EXPECT_EQ(a.steps_per_second, b.steps_per_second);
    EXPECT_EQ(a.output_rate_hz, b.output_rate_hz);
    EXPECT_EQ(a.metrics_window_s, b.metrics_window_s);
    EXPECT_EQ(a.torque_limit_Nm, b.torque_limit_Nm);
    EXPECT_EQ(a.gain_set, b.gain_set);
    ASSERT_EQ(a.controllers.size(), b.controllers.size());
    for (std::size_t i = 0; i < a.controllers.size(); ++i) {
        EXPECT_EQ(a.controllers[i].kind, b.controllers[i].kind);
        EXPECT_EQ(a.controllers[i].gains, b.controllers[i].gains);
        EXPECT_EQ(a.controllers[i].choices, b.controllers[i].choices);
    }
}

TEST(ScenarioWriter, EveryShippedScenarioWritesBackToTheSameScenario) {
    int files = 0;
    for (const char* folder : {"scenarios", "tests/report/fixtures/small", "tests/report/fixtures/golden", "tests/fuzz/corpus/scenario"})
        for (const auto& e : fs::directory_iterator(fs::path(STICKSLIP_SOURCE_DIR) / folder)) {
            if (e.path().filename() == "report.json" || !e.is_regular_file()) continue;  // not gains/
            SCOPED_TRACE(e.path().string());
            // The fuzz seeds are read as if in scenarios/ (as fuzz_scenario does), so that
            // "gains/joint.json" resolves; the others where they are.
            const bool seed = std::string(folder).find("fuzz") != std::string::npos;
            const std::string name = seed ? std::string(STICKSLIP_SOURCE_DIR "/scenarios/fuzz.json") : e.path().string();
            const std::string text = testing::shipped_scenario_text(e.path());
            const Scenario first = parse_scenario(text, name);
            const std::string written = dump_json(scenario_to_json(first));
            // Under the same name, so a gain-set reference resolves as before.
            const Scenario second = parse_scenario(written, name);
            expect_same(first, second);
            EXPECT_EQ(dump_json(scenario_to_json(second)), written);
            ++files;
        }
    EXPECT_GE(files, 14);
}

}  // namespace
}  // namespace stickslip
