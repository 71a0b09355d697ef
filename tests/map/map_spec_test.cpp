// Map files (docs/model.md §7): the shipped maps load, the grid's values, the cells' scenarios, the
// gain scaling, the spec hash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "base/input_error.hpp"
#include "map/map_spec.hpp"
#include "map_test_util.hpp"

namespace stickslip::map {
namespace {

using test::fixtures;
namespace fs = std::filesystem;

TEST(MapSpec, EveryShippedMapLoads) {
    const fs::path maps = fs::path(STICKSLIP_SOURCE_DIR) / "reports" / "maps";
    int loaded = 0;
    for (const auto& entry : fs::directory_iterator(maps)) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        const MapSpec m = load_map(entry.path());
        std::size_t cells = 1;
        for (const Axis& a : m.axes) {
            EXPECT_EQ(a.values.size(), static_cast<std::size_t>(a.count));
            EXPECT_EQ(a.values.front(), a.from);
            EXPECT_EQ(a.values.back(), a.to);
            cells *= a.values.size();
            if (a.key == kGainScale) {  // issue 8: 0.25 .. 4 x, log, 33 points, through the shipped gains
                EXPECT_TRUE(a.log);
                EXPECT_EQ(a.count, 33);
                EXPECT_EQ(a.from, 0.25);
                EXPECT_EQ(a.to, 4.0);
                EXPECT_NE(std::find(a.values.begin(), a.values.end(), 1.0), a.values.end()) << "no cell at the shipped gains";
            }
        }
        EXPECT_EQ(m.cell_count(), cells);
        EXPECT_FALSE(m.controllers.empty());
        ++loaded;
    }
    EXPECT_GE(loaded, 1);
}

TEST(MapSpec, PaperEnvelopeIsTheGridOfSpec7) {
    const MapSpec m = load_map(fs::path(STICKSLIP_SOURCE_DIR) / "reports" / "maps" / "paper-envelope.json");
    ASSERT_EQ(m.axes.size(), 2u);
    EXPECT_EQ(m.axes[0].key, "drive.omega_ref");
    EXPECT_EQ(m.axes[1].key, "plant.W_ob");
    ASSERT_EQ(m.axes[0].values.size(), 29u);
    ASSERT_EQ(m.axes[1].values.size(), 41u);
    for (int i = 0; i < 29; ++i) EXPECT_EQ(m.axes[0].values[i], 2.0 + 0.5 * i) << i;  // exact 0.5 rad/s steps
    for (int i = 0; i < 41; ++i) EXPECT_EQ(m.axes[1].values[i], 50000.0 + 5000.0 * i) << i;
    EXPECT_EQ(m.axes[0].base, 9.32);
    EXPECT_EQ(m.axes[1].base, 97533.0);
    EXPECT_EQ(m.axes[0].unit, "rad/s");
    EXPECT_EQ(m.axes[1].unit, "N");
    EXPECT_EQ(m.controllers.size(), 4u);
    EXPECT_EQ(m.run_count(), 29u * 41u * 4u);
    EXPECT_EQ(m.marks.size(), 3u);
}

TEST(MapSpec, LinearGridIsEvenWithExactEnds) {
    EXPECT_EQ(grid_value(2, 16, 29, false, 0), 2.0);
    EXPECT_EQ(grid_value(2, 16, 29, false, 28), 16.0);
    EXPECT_EQ(grid_value(2, 16, 29, false, 1), 2.5);
    EXPECT_EQ(grid_value(2, 16, 29, false, 15), 9.5);
    EXPECT_EQ(grid_value(-1, 1, 3, false, 1), 0.0);
    EXPECT_DOUBLE_EQ(grid_value(0.1, 0.7, 7, false, 3), 0.4);
    for (int i = 1; i < 10; ++i) EXPECT_LT(grid_value(0.1, 0.7, 10, false, i - 1), grid_value(0.1, 0.7, 10, false, i));
}

TEST(MapSpec, LogGridIsGeometricRoundedToSixDigits) {
    // 0.25 .. 4 in 33 points: factor 2 every 8 points, 1 exactly in the middle.
    EXPECT_EQ(grid_value(0.25, 4, 33, true, 0), 0.25);
    EXPECT_EQ(grid_value(0.25, 4, 33, true, 8), 0.5);
    EXPECT_EQ(grid_value(0.25, 4, 33, true, 16), 1.0);
    EXPECT_EQ(grid_value(0.25, 4, 33, true, 24), 2.0);
    EXPECT_EQ(grid_value(0.25, 4, 33, true, 32), 4.0);
    for (int i = 1; i < 33; ++i) {
        const double v = grid_value(0.25, 4, 33, true, i), prev = grid_value(0.25, 4, 33, true, i - 1);
        EXPECT_LT(prev, v);
        EXPECT_NEAR(v / prev, std::pow(2.0, 1.0 / 8), 1e-5) << i;  // even in log
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", v);
        EXPECT_EQ(std::strtod(text, nullptr), v) << i << ": not rounded to 6 significant digits";
    }
    EXPECT_EQ(grid_value(1, 1000, 4, true, 1), 10.0);
    EXPECT_EQ(grid_value(1, 1000, 4, true, 2), 100.0);
}

TEST(MapSpec, CellsRunFirstAxisSlowestWithTheValuesWrittenIn) {
    const MapSpec m = load_map(fixtures() / "small.json");
    ASSERT_EQ(m.cell_count(), 12u);  // omega_ref {4, 7, 10} x W_ob {60, 90, 120, 150} kN
    EXPECT_EQ(m.name, "small");
    EXPECT_EQ(m.cell_indices(1), (std::vector<int>{0, 1}));
    EXPECT_EQ(m.cell_indices(4), (std::vector<int>{1, 0}));
    EXPECT_EQ(m.cell_values(11), (std::vector<double>{10.0, 150000.0}));
    for (std::size_t cell = 0; cell < m.cell_count(); ++cell) {
        const std::vector<double> v = m.cell_values(cell);
        EXPECT_EQ(m.cells[cell].drive.omega_ref, v[0]) << cell;
        EXPECT_EQ(m.cells[cell].plant.W_ob, v[1]) << cell;
        EXPECT_EQ(m.cells[cell].plant.k, m.base.plant.k) << cell;  // the rest is the base scenario
        EXPECT_EQ(m.cells[cell].duration_s, 30.0);
        EXPECT_EQ(m.gain_scale(cell), 1.0);
    }
    EXPECT_EQ(m.base.drive.omega_ref, 9.32);
    EXPECT_EQ(m.axes[0].base, 9.32);
    EXPECT_EQ(m.axes[1].base, m.base.plant.W_ob);
    ASSERT_EQ(m.marks.size(), 1u);
    EXPECT_EQ(m.marks[0].at, (std::vector<double>{9.32, 97533.0}));
}

TEST(MapSpec, GainScaleAxisScalesAtRunTime) {
    const MapSpec m = load_map(fixtures() / "gain.json");
    ASSERT_EQ(m.cell_count(), 10u);  // gain_scale {0.25, 0.5, 1, 2, 4} x omega_ref {5, 9}
    EXPECT_EQ(m.axes[0].base, 1.0);
    EXPECT_EQ(m.axes[0].values, (std::vector<double>{0.25, 0.5, 1, 2, 4}));
    EXPECT_EQ(m.gain_scale(0), 0.25);
    EXPECT_EQ(m.gain_scale(9), 4.0);
    EXPECT_EQ(m.cells[3].drive.omega_ref, 9.0);
    ASSERT_EQ(m.controllers.size(), 2u);
    EXPECT_EQ(m.controllers[0].kind, ControllerKind::Pid);
    EXPECT_EQ(m.controllers[1].kind, ControllerKind::TfSmcPid);
}

TEST(MapSpec, ScaleGainsLeavesBoundaryLayerAndFilter) {
    const MapSpec m = load_map(fixtures() / "gain.json");
    const ControllerSpec& c = m.controllers[1];  // tf-smc-pid: every gain kind
    const ControllerSpec s = scale_gains(c, 3.0);
    EXPECT_EQ(s.gain("K_p"), c.gain("K_p") * 3.0);
    EXPECT_EQ(s.gain("K_i"), c.gain("K_i") * 3.0);
    EXPECT_EQ(s.gain("K_d"), c.gain("K_d") * 3.0);
    EXPECT_EQ(s.gain("lambda"), c.gain("lambda") * 3.0);
    EXPECT_EQ(s.gain("epsilon"), c.gain("epsilon") * 3.0);
    EXPECT_EQ(s.gain("eta"), c.gain("eta") * 3.0);
    EXPECT_EQ(s.gain("N"), c.gain("N"));
    EXPECT_EQ(s.gain("boundary"), c.gain("boundary"));
    EXPECT_EQ(s.kind, c.kind);
}

TEST(MapSpec, HashFollowsTheBytesOfMapAndScenario) {
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "test-map" / "hash";
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* f : {"short.json", "small.json"}) fs::copy_file(fixtures() / f, dir / f);
    const std::uint64_t h = load_map(dir / "small.json").hash;
    EXPECT_EQ(load_map(dir / "small.json").hash, h);
    test::write_text(dir / "small.json", test::slurp(dir / "small.json") + "\n");
    const std::uint64_t h_map = load_map(dir / "small.json").hash;
    EXPECT_NE(h_map, h);
    test::write_text(dir / "short.json", test::slurp(dir / "short.json") + " ");
    EXPECT_NE(load_map(dir / "small.json").hash, h_map);
}

TEST(MapSpec, HashFollowsTheGainSetFile) {
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "test-map" / "hash-gains";
    fs::remove_all(dir);
    fs::create_directories(dir / "gains");
    fs::copy_file(fs::path(STICKSLIP_SOURCE_DIR) / "scenarios" / "nominal.json", dir / "nominal.json");
    fs::copy_file(fs::path(STICKSLIP_SOURCE_DIR) / "scenarios" / "gains" / "joint.json", dir / "gains" / "joint.json");
    test::write_text(dir / "m.json", R"({"scenario": "nominal.json", "axes": [{"key": "gain_scale", "from": 0.5, "to": 2, "count": 3}]})");
    const MapSpec before = load_map(dir / "m.json");
    ASSERT_FALSE(before.base.gain_set.empty()) << "nominal.json no longer names a gain-set file";
    const std::string gains = test::slurp(dir / "gains" / "joint.json");
    test::write_text(dir / "gains" / "joint.json", gains.substr(0, gains.find("\"K_p\": 637")) + "\"K_p\": 638" +
                                                       gains.substr(gains.find("\"K_p\": 637") + 10));
    const MapSpec after = load_map(dir / "m.json");
    EXPECT_NE(after.controllers[0].gain("K_p"), before.controllers[0].gain("K_p"));
    EXPECT_NE(after.hash, before.hash) << "other gains, same spec hash: merge would join shards of both";
}

TEST(MapSpec, BadMapNamesTheJsonPath) {
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "test-map" / "bad-spec";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(fixtures() / "short.json", dir / "short.json");
    test::write_text(dir / "m.json", R"({"scenario": "short.json", "axes": [{"key": "plant.Wob", "from": 1, "to": 2, "count": 2}]})");
    try {
        load_map(dir / "m.json");
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("m.json"), std::string::npos) << what;
        EXPECT_NE(what.find("$.axes[0].key"), std::string::npos) << what;
        EXPECT_NE(what.find("did you mean 'plant.W_ob'"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace stickslip::map
