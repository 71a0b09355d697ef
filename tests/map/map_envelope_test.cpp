// Envelope figures of docs/model.md §7 on hand-made outcomes: reach along the design row and column,
// the nearest grid row or column to the design point, an unsuppressed design cell, the
// suppressed fraction, and what map.json reports of them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "map/map_files.hpp"
#include "map/map_run.hpp"

namespace stickslip::map {
namespace {

Axis axis(const std::string& key, std::vector<double> values, double base) {
    Axis a;
    a.key = key;
    a.from = values.front();
    a.to = values.back();
    a.count = static_cast<int>(values.size());
    a.values = std::move(values);
    a.base = base;
    return a;
}

/// A map over omega_ref {4, 6, 8, 10, 12} x W_ob {60, 90, 120, 150} kN (design 9.32 rad/s,
/// 97533 N: cell (3, 1)), with `controllers` controllers; no scenario is run.
MapSpec grid_spec(std::size_t controllers, double design_wob = 97533) {
    MapSpec m;
    m.name = "hand-made";
    m.axes = {axis("drive.omega_ref", {4, 6, 8, 10, 12}, 9.32), axis("plant.W_ob", {60e3, 90e3, 120e3, 150e3}, design_wob)};
    m.cells.resize(m.axes[0].values.size() * m.axes[1].values.size());
    for (std::size_t c = 0; c < controllers; ++c) {
        m.controllers.push_back(default_spec(c == 0 ? ControllerKind::Pid : c == 1 ? ControllerKind::Smc : ControllerKind::TfSmc));
    }
    return m;
}

RunOutcome suppressed_run(bool yes) {
    RunOutcome r;
    Metrics m;
    m.ssi = yes ? 0.01 : 0.5;
    m.suppressed = yes;
    r.metrics = m;
    return r;
}

RunOutcome diverged_run() {
    RunOutcome r;
    r.diverged_at_s = 1.5;
    r.error = "diverged";
    return r;
}

/// Outcomes from one picture per controller: rows are W_ob from the top (150 kN) down to
/// 60 kN, columns omega_ref 4 .. 12; 'S' suppressed, '.' stick-slip, 'D' diverged.
std::vector<RunOutcome> runs_from(const MapSpec& m, const std::vector<std::vector<std::string>>& pictures) {
    const std::size_t nx = m.axes[0].values.size(), ny = m.axes[1].values.size(), nc = m.controllers.size();
    std::vector<RunOutcome> runs(m.cell_count() * nc);
    for (std::size_t c = 0; c < nc; ++c)
        for (std::size_t ix = 0; ix < nx; ++ix)
            for (std::size_t iy = 0; iy < ny; ++iy) {
                const char ch = pictures[c][ny - 1 - iy][ix];
                runs[(ix * ny + iy) * nc + c] = ch == 'D' ? diverged_run() : suppressed_run(ch == 'S');
            }
    return runs;
}

TEST(MapEnvelope, ReachAlongTheDesignRowAndColumn) {
    const MapSpec m = grid_spec(2);
    // Design cell: omega_ref 10 (column 3), W_ob 90 kN (row 90).
    const auto runs = runs_from(m, {{
                                        "S.SSS",  // 150 kN: suppressed, but beyond the gap at 120 kN
                                        "SS...",  // 120 kN
                                        ".SSSS",  //  90 kN: the design row, suppressed down to 6 rad/s
                                        "SSSSS",  //  60 kN
                                    },
                                    {
                                        "SSSSS",
                                        "SSSSS",
                                        "SSS.S",  // the other controller: the design cell fails
                                        "SSSSS",
                                    }});
    const Envelope e = envelope(m, runs, 0);
    EXPECT_EQ(e.design, (std::vector<int>{3, 1}));
    ASSERT_EQ(e.reach.size(), 2u);
    EXPECT_EQ(e.reach[0].low, 6.0);
    EXPECT_EQ(e.reach[0].high, 12.0);
    EXPECT_EQ(e.reach[1].low, 60e3);
    EXPECT_EQ(e.reach[1].high, 90e3);  // 120 kN at 10 rad/s is stick-slip; 150 kN does not count
    EXPECT_DOUBLE_EQ(e.suppressed_fraction, 15.0 / 20.0);

    const Envelope other = envelope(m, runs, 1);
    EXPECT_FALSE(other.reach[0].low);
    EXPECT_FALSE(other.reach[0].high);
    EXPECT_FALSE(other.reach[1].low);
    EXPECT_FALSE(other.reach[1].high);
    EXPECT_DOUBLE_EQ(other.suppressed_fraction, 19.0 / 20.0);
}

TEST(MapEnvelope, ReachStopsAtTheFirstGapAndADivergedCellIsAGap) {
    const MapSpec m = grid_spec(1);
    const auto runs = runs_from(m, {{
                                       "SSSSS",
                                       "SSSDS",  // diverged right above the design cell
                                       "SD.SS",  // a gap next to it: reach low is the design value
                                       "SSSSS",
                                   }});
    const Envelope e = envelope(m, runs, 0);
    EXPECT_EQ(e.reach[0].low, 10.0);
    EXPECT_EQ(e.reach[0].high, 12.0);
    EXPECT_EQ(e.reach[1].low, 60e3);
    EXPECT_EQ(e.reach[1].high, 90e3);
    EXPECT_DOUBLE_EQ(e.suppressed_fraction, 17.0 / 20.0);
}

TEST(MapEnvelope, DesignOffTheGridUsesTheNearestRow) {
    const std::vector<std::string> picture = {
        "SSSSS",
        ".SSSS",  // 120 kN: suppressed down to 6 rad/s
        "..SSS",  //  90 kN: down to 8 rad/s
        "SSSSS",
    };
    // 97533 N is nearest 90 kN; 110 kN nearest 120 kN; 105 kN is a tie, which goes to the lower row.
    struct Case {
        double design_wob;
        int row;
        double reach_low;
    };
    for (const Case c : {Case{97533.0, 1, 8.0}, Case{110e3, 2, 6.0}, Case{105e3, 1, 8.0}}) {
        SCOPED_TRACE(c.design_wob);
        const MapSpec m = grid_spec(1, c.design_wob);
        const Envelope e = envelope(m, runs_from(m, {picture}), 0);
        EXPECT_EQ(e.design[1], c.row);
        EXPECT_EQ(e.reach[0].low, c.reach_low);
    }
}

TEST(MapEnvelope, NothingSuppressedGivesNoReachAndZeroFraction) {
    const MapSpec m = grid_spec(1);
    const auto runs = runs_from(m, {{".....", ".....", ".....", "....."}});
    const Envelope e = envelope(m, runs, 0);
    EXPECT_FALSE(e.reach[0].low);
    EXPECT_FALSE(e.reach[1].high);
    EXPECT_EQ(e.suppressed_fraction, 0.0);
}

TEST(MapEnvelope, GainScaleIntervalAroundOne) {
    MapSpec m;
    m.axes = {axis("gain_scale", {0.25, 0.5, 1, 2, 4}, 1.0)};
    m.cells.resize(5);
    m.controllers.resize(1);
    std::vector<RunOutcome> runs;
    for (const bool s : {false, true, true, true, false}) runs.push_back(suppressed_run(s));
    const Envelope e = envelope(m, runs, 0);
    EXPECT_EQ(e.design, (std::vector<int>{2}));
    EXPECT_EQ(e.reach[0].low, 0.5);
    EXPECT_EQ(e.reach[0].high, 2.0);
    EXPECT_DOUBLE_EQ(e.suppressed_fraction, 0.6);
}

TEST(MapEnvelope, MapJsonCarriesTheContractKeys) {
    const MapSpec m = grid_spec(2);
    const auto runs = runs_from(m, {{"SSSSS", "SSSSS", ".SSSS", "SSSSS"}, {"SSSSS", "SSSSS", "SSS.S", "SSSSS"}});
    const auto j = map_json(m, runs);
    const auto& pid = j.at("envelope").at("pid");
    EXPECT_EQ(pid.at("reach_low_omega_ref").get<double>(), 6.0);
    EXPECT_EQ(pid.at("reach_high_W_ob").get<double>(), 150e3);
    EXPECT_DOUBLE_EQ(pid.at("suppressed_fraction").get<double>(), 19.0 / 20.0);
    const auto& smc = j.at("envelope").at("smc");
    EXPECT_TRUE(smc.at("reach_low_omega_ref").is_null());
    EXPECT_TRUE(smc.at("reach_high_W_ob").is_null());
    ASSERT_EQ(j.at("cells").size(), 20u);
    // Cell 1 is omega_ref 4, W_ob 90 kN: stick-slip for pid, suppressed for smc.
    EXPECT_EQ(j.at("cells")[1].at("drive.omega_ref").get<double>(), 4.0);
    EXPECT_EQ(j.at("cells")[1].at("plant.W_ob").get<double>(), 90e3);
    EXPECT_FALSE(j.at("cells")[1].at("results").at("pid").at("suppressed").get<bool>());
    EXPECT_TRUE(j.at("cells")[1].at("results").at("smc").at("suppressed").get<bool>());
}

TEST(MapEnvelope, OneAxisMapWithoutOmegaOrWobHasOnlyTheFraction) {
    MapSpec m;
    m.axes = {axis("gain_scale", {0.5, 1, 2}, 1.0)};
    m.cells.resize(3);
    m.controllers.resize(1);
    const std::vector<RunOutcome> runs = {suppressed_run(false), suppressed_run(true), suppressed_run(true)};
    const auto env = map_json(m, runs).at("envelope").at("open-loop");
    EXPECT_FALSE(env.contains("reach_low_omega_ref"));
    EXPECT_FALSE(env.contains("reach_high_W_ob"));
    EXPECT_DOUBLE_EQ(env.at("suppressed_fraction").get<double>(), 2.0 / 3.0);
    EXPECT_EQ(env.at("reach").at("gain_scale").at("low").get<double>(), 1.0);
    EXPECT_EQ(env.at("reach").at("gain_scale").at("high").get<double>(), 2.0);
}

}  // namespace
}  // namespace stickslip::map
