// What a map page draws beside the heatmaps: the critical rotary speeds of a string plant on
// a speed axis (issue 18), at the natural frequencies `modes` lists with the top drive clamped.
#include <gtest/gtest.h>

#include <cmath>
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

// ---- under an uncertain plant: the contours of P(stick-slip) ----

TEST(MapPageContours, ARampAlongTheFirstAxisCrossesWhereTheLineSaysSo) {
    constexpr int nx = 5, ny = 3;
    std::vector<double> share;  // P = ix / 4, the same in every row
    for (int ix = 0; ix < nx; ++ix)
        for (int iy = 0; iy < ny; ++iy) share.push_back(ix / 4.0);
    for (const auto& [level, x] : {std::pair{0.05, 0.2}, {0.5, 2.0}, {0.95, 3.8}}) {
        const std::vector<ContourSegment> s = contour_segments(share, nx, ny, level);
        ASSERT_EQ(s.size(), ny - 1u) << level;  // one piece per square the line crosses
        for (const ContourSegment& c : s) {
            EXPECT_NEAR(c.x0, x, 1e-12) << level;
            EXPECT_NEAR(c.x1, x, 1e-12) << level;
            EXPECT_EQ(std::abs(c.y1 - c.y0), 1.0) << level;  // across the square
        }
    }
    EXPECT_TRUE(contour_segments(share, nx, ny, 1.5).empty());
    // One axis: a point at each crossing.
    const std::vector<ContourSegment> strip = contour_segments({0.0, 0.1, 0.9, 0.2}, 4, 1, 0.5);
    ASSERT_EQ(strip.size(), 2u);
    EXPECT_NEAR(strip[0].x0, 1.5, 1e-12);
    EXPECT_NEAR(strip[1].x0, 2 + 0.4 / 0.7, 1e-12);
}

TEST(MapPageContours, APeakIsClosedAndCellsWithoutAVerdictHaveNoLine) {
    // 3 x 3, P = 1 in the centre: the 50 % line is a diamond through the edge midpoints.
    std::vector<double> share(9, 0.0);
    share[4] = 1.0;
    const std::vector<ContourSegment> s = contour_segments(share, 3, 3, 0.5);
    ASSERT_EQ(s.size(), 4u);
    for (const ContourSegment& c : s) {
        EXPECT_NEAR(std::abs(c.x0 - 1) + std::abs(c.y0 - 1), 0.5, 1e-12);
        EXPECT_NEAR(std::abs(c.x1 - 1) + std::abs(c.y1 - 1), 0.5, 1e-12);
    }
    share[0] = std::nan("");  // the lower left square has no line now
    EXPECT_EQ(contour_segments(share, 3, 3, 0.5).size(), 3u);
    // A saddle (high corners 0 and 2, the mean high): corners 1 and 3 are cut off.
    const std::vector<ContourSegment> saddle = contour_segments({1.0, 0.0, 0.4, 1.0}, 2, 2, 0.5);
    ASSERT_EQ(saddle.size(), 2u);  // share order: (0,0) (0,1) (1,0) (1,1): corners 0, 3, 1, 2
    for (const ContourSegment& c : saddle) EXPECT_NE(c.x0 + c.x1 > 1, c.y0 + c.y1 > 1) << "cuts off a low corner";
}

}  // namespace
}  // namespace stickslip::report
