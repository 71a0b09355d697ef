// What a map page draws beside the heatmaps: the critical rotary speeds of a string plant on
// a speed axis (issue 18), at the natural frequencies `modes` lists with the top drive clamped.
#include <gtest/gtest.h>

#include <numbers>

#include "io/modes_json.hpp"
#include "map/map_spec.hpp"
#include "report/page_map.hpp"

namespace stickslip::report {
namespace {

const std::filesystem::path kSourceDir = STICKSLIP_SOURCE_DIR;

TEST(MapPage, CriticalSpeedsOfAStringOnTheSpeedAxisOnly) {
    const map::MapSpec m = map::load_map(kSourceDir / "reports/maps/string-drilling-envelope.json");
    const ModesTable modes = modes_of(m.base, 10);
    std::vector<double> expected;  // the clamped modes inside the axis' 2..16 rad/s
    for (const double w : modes.clamped_rad_s)
        if (w >= 2 && w <= 16) expected.push_back(w);
    ASSERT_EQ(expected.size(), 3u);  // about 5.3, 10.1 and 15.0 rad/s for 2 km of 5" pipe
    const std::vector<double> got = critical_speeds(m, m.axes[0]);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-9 * expected[i]);
    EXPECT_TRUE(critical_speeds(m, m.axes[1]).empty());  // W_ob is no speed

    // The same axis in rpm gives the same speeds in rpm.
    map::MapSpec in_rpm = m;
    in_rpm.axes[0].key = "drive.rpm";
    in_rpm.axes[0].from = 2 * 60 / (2 * std::numbers::pi);
    in_rpm.axes[0].to = 16 * 60 / (2 * std::numbers::pi);
    const std::vector<double> rpm = critical_speeds(in_rpm, in_rpm.axes[0]);
    ASSERT_EQ(rpm.size(), expected.size());
    for (std::size_t i = 0; i < rpm.size(); ++i) EXPECT_NEAR(rpm[i], stickslip::rpm(expected[i]), 1e-6);
}

TEST(MapPage, NoCriticalSpeedsOnATwoMassMap) {
    const map::MapSpec m = map::load_map(kSourceDir / "reports/maps/paper-envelope.json");
    ASSERT_FALSE(m.base.model->distributed());
    for (const map::Axis& a : m.axes) EXPECT_TRUE(critical_speeds(m, a).empty()) << a.key;
}

}  // namespace
}  // namespace stickslip::report
