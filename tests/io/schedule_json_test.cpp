// Schedules, rpm and the bit size in scenario files: what loads, what is refused (with its
// JSON path), and the writer's round trip.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "io/scenario_json.hpp"
#include "io/scenario_writer.hpp"
#include "scenario_refusal.hpp"

namespace stickslip {
namespace {

using testing::scenario_refusal;

std::string schedule_doc(const std::string& plant, const std::string& drive) {
    return R"({"name": "s", "duration_s": 60, "plant": {)" + plant + R"(}, "drive": {)" + drive +
           R"(}, "controllers": {"pid": {"K_p": 637, "K_i": 1880, "K_d": 0}}})";
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(ScheduleJson, WeightAndSpeedSchedulesLoad) {
    const Scenario s = parse_scenario(schedule_doc(R"("W_ob": [[0, 0], [10, 0], [20, 97533]])",
                                          R"("omega_ref": [[0, 0], [5, 9.32]])"), "s.json");
    EXPECT_EQ(s.plant.W_ob, 97533);  // the final value: what pages and metrics name
    EXPECT_EQ(s.W_ob_schedule.points().size(), 3u);
    EXPECT_EQ(s.W_ob_schedule.at(15), 97533 / 2.0);
    EXPECT_EQ(s.drive.omega_ref, 9.32);
    EXPECT_EQ(s.drive.omega_ref_schedule.slope(1), 9.32 / 5);
}

TEST(ScheduleJson, OffBottomIsWeightZero) {
    EXPECT_EQ(parse_scenario(schedule_doc(R"("W_ob": 0)", R"("omega_ref": 6.28)"), "s.json").plant.W_ob, 0);
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": -1)", R"("omega_ref": 6.28)")), "s.json: $.plant.W_ob: -1 is out of range");
}

TEST(ScheduleJson, BadSchedulesAreRefusedAtTheirPoint) {
    const std::string speed = R"("omega_ref": 9.32)";
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [])", speed)), "$.plant.W_ob: an empty schedule");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [[1, 0], [2, 5]])", speed)), "$.plant.W_ob[0][0]: the schedule starts at t = 1 s");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [[0, 0], [5, 1], [5, 2]])", speed)), "$.plant.W_ob[2][0]: t = 5 s does not follow 5 s");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [[0, 0], [5, 1], [3, 2]])", speed)), "$.plant.W_ob[2][0]: t = 3 s does not follow");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [[0, 0], [5, -10]])", speed)), "$.plant.W_ob[1][1]: -10 is out of range");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [[0, 0], [5]])", speed)), "$.plant.W_ob[1]: a point needs a time and a value");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [[0, "heavy"]])", speed)), "$.plant.W_ob[0][1]");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("W_ob": [[0, 1e999]])", speed)), "s.json:1:");  // not JSON: no infinity
    std::string many = R"("W_ob": [)";
    for (int i = 0; i <= 10000; ++i) many += (i ? "," : "") + std::string("[") + std::to_string(i) + ", 1]";
    EXPECT_HAS(scenario_refusal(schedule_doc(many + "]", speed)), "$.plant.W_ob: ");
    EXPECT_HAS(scenario_refusal(schedule_doc("", R"("omega_ref": [[0, 0], [5, 9.32], [8, 0]])")), "$.drive.omega_ref: the schedule ends at 0");
    EXPECT_HAS(scenario_refusal(schedule_doc("", R"("omega_ref": [[0, 0], [5, 9.32]], "ramp_s": 2)")), "$.drive.ramp_s: ramp_s given with a schedule");
}

TEST(ScheduleJson, RpmAndBitDiameterAreTheDrillersUnits) {
    const Scenario s = parse_scenario(schedule_doc(R"("bit_diameter_m": 0.31115)", R"("rpm": [[0, 0], [10, 89]])"), "s.json");
    EXPECT_EQ(s.plant.R_b, 0.31115 / 2);
    EXPECT_DOUBLE_EQ(s.drive.omega_ref, 89 * 2 * std::numbers::pi / 60);
    EXPECT_HAS(scenario_refusal(schedule_doc("", R"("rpm": 80, "omega_ref": 8.4)")), "both 'omega_ref' and 'rpm' given");
    EXPECT_HAS(scenario_refusal(schedule_doc(R"("R_b": 0.156, "bit_diameter_m": 0.3)", R"("rpm": 80)")), "$.plant.bit_diameter_m: both");
    EXPECT_HAS(scenario_refusal(schedule_doc("", R"("rpm": 2000)")), "$.drive.rpm: 2000 is out of range");
}

TEST(ScheduleJson, WriterRoundTrip) {
    const Scenario s = parse_scenario(schedule_doc(R"("W_ob": [[0, 0], [10, 0], [20, 97533]])", R"("rpm": [[0, 0], [5, 89]])"),
                                      "s.json");
    const std::string written = scenario_to_json(s).dump();
    const Scenario again = parse_scenario(written, "s.json");
    EXPECT_EQ(again.W_ob_schedule, s.W_ob_schedule);
    EXPECT_EQ(again.drive.omega_ref_schedule, s.drive.omega_ref_schedule);
    EXPECT_EQ(scenario_to_json(again).dump(), written);
    EXPECT_EQ(written.find("ramp_s"), std::string::npos);
}

}  // namespace
}  // namespace stickslip
