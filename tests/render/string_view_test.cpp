// String runs (docs/model.md §8) on screen, as data: the pipe's stations (angles and colours per
// element), the scene state, torque levels, validation, scales, the layout with the
// depth-time plot and its reveal (no GL).
#include <gtest/gtest.h>

#include "io/scenario_json.hpp"
#include "render/frame.hpp"
#include "clean_text.hpp"
#include "synthetic_string.hpp"
#include "plants/string/string_plant.hpp"

namespace stickslip::render {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Four elements of unequal length (two sections), so stations must follow the depths.
struct FourElements {
    std::vector<double> depth = {0.0, 100.0, 300.0, 600.0, 1000.0};
    std::vector<double> twist = {0.1, 0.2, 0.3, 0.4};
    std::vector<double> torque = {1000.0, 2000.0, 3000.0, 4000.0};
    SceneStyle style;
    SceneState state() const {
        SceneState s;
        s.phi_b = 7.0;
        s.phi_r = 8.0;
        s.string = {4, twist.data(), torque.data(), depth.data()};
        return s;
    }
    FourElements() { style.torque_max_Nm = 5000.0; }
};

TEST(StringStations, EndsMeetTheMarksAndAnglesFollowTheNodes) {
    const FourElements f;
    StringStations st;
    string_stations(f.state(), f.style, st);
    const double bit = 7.0 - kTwoPi;
    EXPECT_NEAR(st.turn.front(), bit, 1e-6);              // bit end: the bit's angle
    EXPECT_NEAR(st.turn.back(), bit + 1.0, 1e-6);         // top: bit + all the twist = phi_r
    for (int k = 0; k < kStringStations; ++k) {
        const double depth = (1.0 - double(k) / (kStringStations - 1)) * 1000.0;
        // theta(depth) - theta_N, linear between nodes.
        double expected = 0.0;
        int element = 4;
        while (element > 1 && depth < f.depth[std::size_t(element) - 1]) {
            expected += f.twist[std::size_t(element) - 1];
            --element;
        }
        const double top = f.depth[std::size_t(element) - 1], bottom = f.depth[std::size_t(element)];
        expected += (bottom - depth) / (bottom - top) * f.twist[std::size_t(element) - 1];
        EXPECT_NEAR(st.turn[std::size_t(k)], bit + expected, 1e-5) << "station " << k;
        const Color c = torque_color(f.torque[std::size_t(element) - 1], f.style);
        EXPECT_FLOAT_EQ(st.color[std::size_t(k)][0], c.r / 255.0f) << "station " << k;
        EXPECT_FLOAT_EQ(st.color[std::size_t(k)][2], c.b / 255.0f) << "station " << k;
    }
    // Seams at the inner nodes only (100, 300 and 600 m: along 0.9, 0.7, 0.4), the nearest.
    EXPECT_FLOAT_EQ(st.seam[kStringStations - 1], -1.0f);  // top: the top drive's node
    EXPECT_FLOAT_EQ(st.seam[0], -1.0f);                    // bit end: the bit's node
    EXPECT_FLOAT_EQ(st.seam[std::size_t(0.41 * (kStringStations - 1))], 0.4f);
    EXPECT_FLOAT_EQ(st.seam[std::size_t(0.69 * (kStringStations - 1))], 0.7f);
    EXPECT_FLOAT_EQ(st.seam[std::size_t(0.88 * (kStringStations - 1))], 0.9f);
    // A station at 450 m (element 3) and one at 50 m (element 1) differ in colour.
    EXPECT_NE(st.color[std::size_t(0.55 * (kStringStations - 1))][1], st.color[kStringStations - 3][1]);
}

TEST(StringSceneState, TakesTheSampleOfEveryElementAndTheTopTorque) {
    const Scenario sc = test::synthetic_string_scenario(3.0, 20);
    const RunResult run = test::synthetic_string_run(sc, ControllerKind::Pid);
    const Trace& t = run.trace;
    const std::vector<double>& depth = t.string.node_depth_m;
    ASSERT_EQ(depth.size(), 21u);
    EXPECT_DOUBLE_EQ(depth.back(), 1991.5);
    const std::size_t k = 123;
    const SceneState s = string_scene_state(t, k);
    EXPECT_EQ(s.string.elements, 20);
    EXPECT_EQ(s.string.element_torque, t.string.element_torque.data() + k * 20);
    EXPECT_EQ(s.string.element_twist, t.string.element_twist.data() + k * 20);
    EXPECT_EQ(s.string.node_depth_m, depth.data());
    EXPECT_DOUBLE_EQ(s.string_torque_Nm, t.T_t[k]);
    EXPECT_DOUBLE_EQ(scene_state(t, k).string_torque_Nm, t.T_t[k]);  // without the elements too
    EXPECT_NE(t.T_t[k], string_torque(sc.plant, t.omega_r[k], t.omega_b[k], t.twist[k]));
    // A two-mass trace gets no snapshot and the two-mass string torque.
    const Scenario two = test::synthetic_scenario(3.0);
    const RunResult tm = test::synthetic_run(two, ControllerKind::Pid);
    const SceneState a = string_scene_state(tm.trace, k);
    EXPECT_EQ(a.string.elements, 0);
    EXPECT_DOUBLE_EQ(a.string_torque_Nm, tm.trace.T_t[k]);
    EXPECT_DOUBLE_EQ(a.string_torque_Nm, string_torque(two.plant, tm.trace.omega_r[k], tm.trace.omega_b[k], tm.trace.twist[k]));
}

TEST(TorqueLevels, FilledContoursOnlyWhenAsked) {
    SceneStyle s;
    s.torque_min_Nm = 0;
    s.torque_max_Nm = 15000;
    const Color continuous = torque_color(1500, s);
    EXPECT_EQ(continuous, torque_colormap(0.1f));
    s.torque_level_Nm = 1000;
    EXPECT_EQ(torque_color(1500, s), torque_colormap(1.5f / 15));   // middle of level 1
    EXPECT_EQ(torque_color(1999, s), torque_color(1001, s));
    EXPECT_NE(torque_color(2001, s), torque_color(1999, s));
    EXPECT_EQ(torque_color(-500, s), torque_colormap(0.5f / 15));  // below: the first level
    EXPECT_EQ(torque_color(9e9, s), torque_colormap(14.5f / 15));  // above: the last
}

struct StringFixture {
    Scenario sc = test::synthetic_string_scenario(30.0, 20);
    RunResult run = test::synthetic_string_run(sc, ControllerKind::Pid);
    std::vector<RunResult> quad_runs = [this] {
        std::vector<RunResult> r;
        for (ControllerKind k : {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid}) {
            r.push_back(test::synthetic_string_run(sc, k));
        }
        return r;
    }();
    View single() const { return {&sc, {&run}, Layout::Single}; }
    /// `n` tiles (4 x 2 from five): the four runs repeated.
    View quad(int n) const {
        View v{&sc, {}, Layout::Quad};
        for (int i = 0; i < n; ++i) v.runs.push_back(&quad_runs[static_cast<std::size_t>(i) % quad_runs.size()]);
        return v;
    }
};

TEST(StringView, RejectsStringSamplesThatDoNotFitTheScenario) {
    StringFixture f;
    EXPECT_NO_THROW(validate_view(f.single()));
    Scenario no_string = f.sc;
    no_string.model = two_mass_plant();
    EXPECT_THROW(validate_view({&no_string, {&f.run}, Layout::Single}), InvalidView);
    Scenario other = f.sc;
    StringParams fewer = *string_params(other);
    fewer.elements = 10;
    other.model = std::make_shared<StringPlant>(fewer);
    EXPECT_THROW(validate_view({&other, {&f.run}, Layout::Single}), InvalidView);
    RunResult ragged = f.run;
    ragged.trace.string.element_torque.pop_back();
    EXPECT_THROW(validate_view({&f.sc, {&ragged}, Layout::Single}), InvalidView);
    RunResult no_top = f.run;
    no_top.trace.T_t.clear();
    EXPECT_THROW(validate_view({&f.sc, {&no_top}, Layout::Single}), InvalidView);
    RunResult no_depths = f.run;
    no_depths.trace.string.node_depth_m.pop_back();
    EXPECT_THROW(validate_view({&f.sc, {&no_depths}, Layout::Single}), InvalidView);
}

TEST(StringView, ColourRangeCoversEveryElementAndLevelsDivideIt) {
    StringFixture f;
    const FrameScales s = frame_scales(f.single());
    for (double T : f.run.trace.string.element_torque) {
        EXPECT_GE(T, s.string_torque.min);
        EXPECT_LE(T, s.string_torque.max);
    }
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, f.single());
    const double levels = (plan.scene_style.torque_max_Nm - plan.scene_style.torque_min_Nm) / plan.scene_style.torque_level_Nm;
    EXPECT_NEAR(levels, std::round(levels), 1e-9);
    EXPECT_GE(levels, 5.0);
    // Two-mass runs keep the continuous map.
    const Scenario two = test::synthetic_scenario(30.0);
    const RunResult tm = test::synthetic_run(two, ControllerKind::Pid);
    EXPECT_EQ(plan_frame(c, {&two, {&tm}, Layout::Single}).scene_style.torque_level_Nm, 0.0);
}

using testing::expect_clean_text;

// Layout, tiles (quad), width, height.
class StringLayout : public ::testing::TestWithParam<std::tuple<Layout, int, int, int>> {};

TEST_P(StringLayout, DepthPlotUnderTheOthersOnOneTimeAxisNoTextOverlaps) {
    StringFixture f;
    const auto [layout, tiles, w, h] = GetParam();
    const View view = layout == Layout::Single ? f.single() : f.quad(tiles);
    Canvas c{float(w), float(h)};
    const FramePlan plan = plan_frame(c, view);
    draw_static_layer(c, view, plan);
    draw_dynamic_layer(c, view, plan, 1400);
    expect_clean_text(c);
    if (layout == Layout::Quad) {
        EXPECT_TRUE(plan.depth_plots.empty());
        return;
    }
    ASSERT_EQ(plan.depth_plots.size(), 1u);
    const TileLayout& t = plan.layout.tiles[0];
    EXPECT_TRUE(c.bounds().contains(t.depth_card));
    EXPECT_TRUE(t.depth_card.contains(t.depth_plot));
    EXPECT_TRUE(t.depth_card.contains(t.depth_colorbar));
    EXPECT_GE(t.depth_card.y, t.torque_card.bottom());
    EXPECT_GE(t.torque_card.y, t.speed_card.bottom());
    EXPECT_LE(t.depth_card.bottom(), t.card.bottom());
    // The three plots share one time axis: the same data columns.
    const Rect d = plan.depth_plots[0].area();
    for (const Plot* p : {&plan.speed_plots[0], &plan.torque_plots[0]}) {
        EXPECT_FLOAT_EQ(p->area().x, d.x);
        EXPECT_FLOAT_EQ(p->area().w, d.w);
    }
    // Depth runs down: the top drive at the top of the plot, the bit below.
    EXPECT_FLOAT_EQ(plan.depth_plots[0].to_px_y(0.0), d.y);
    EXPECT_GT(plan.depth_plots[0].to_px_y(1991.5), d.y + 0.9f * d.h);
}

INSTANTIATE_TEST_SUITE_P(Layouts, StringLayout,
                         ::testing::Values(std::make_tuple(Layout::Single, 1, 1280, 720),
                                           std::make_tuple(Layout::Quad, 4, 1280, 720),
                                           std::make_tuple(Layout::Single, 1, 1920, 1080),
                                           std::make_tuple(Layout::Single, 1, 640, 360),
                                           std::make_tuple(Layout::Quad, 5, 1280, 720),
                                           std::make_tuple(Layout::Quad, 7, 1920, 1080),
                                           std::make_tuple(Layout::Quad, 8, 640, 360)));

TEST(StringView, TwoMassSingleLayoutHasNoDepthPlot) {
    const FrameLayout a = frame_layout(Layout::Single, 1280, 720, 1);
    EXPECT_EQ(a.tiles[0].depth_card.w, 0.0f);
    const FrameLayout b = frame_layout(Layout::Single, 1280, 720, 1, true);
    EXPECT_GT(b.tiles[0].depth_card.h, b.tiles[0].speed_card.h);
    EXPECT_EQ(a.tiles[0].card, b.tiles[0].card);  // the rig card stays where it was
}

TEST(StringView, DepthTimeMapShownUpToNow) {
    StringFixture f;
    const View view = f.single();
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, view);
    const DepthTimeMap& m = plan.depth_map;
    const Rect area = plan.depth_plots[0].area();
    // One column per pixel of the run, inside the axes; one to 20 cells a column (elements on
    // one colour level merged), and the torque does vary along the pipe.
    const std::size_t columns = m.column_keys.size();
    EXPECT_NEAR(double(columns), plan.depth_plots[0].to_px_x(30.0) - area.x, 1.5);
    EXPECT_TRUE(area.contains(m.extent));
    EXPECT_GT(m.extent.x, area.x);
    EXPECT_LT(m.extent.bottom(), area.bottom());
    EXPECT_GE(m.cells.size(), columns);
    EXPECT_LE(m.cells.size(), 20 * columns);
    EXPECT_GT(double(m.cells.size()), 1.5 * double(columns));
    for (const Rect& cell : m.cells) EXPECT_TRUE(m.extent.contains(cell));
    EXPECT_TRUE(std::is_sorted(m.column_keys.begin(), m.column_keys.end()));
    EXPECT_EQ(m.columns_at(-1.0f), 0u);
    EXPECT_EQ(m.columns_at(30.0f), columns);
    EXPECT_NEAR(double(m.columns_at(15.0f)), 0.5 * double(columns), 2.0);
    // A frame at 15 s covers the columns after it with one background cell.
    Canvas d(1280, 720);
    draw_dynamic_layer(d, view, plan, 1500);
    const DrawList& list = d.list();
    const float cover_x = m.extent.x + float(m.columns_at(15.0f));
    bool covered = false;
    for (std::size_t i = 0; i + 3 < list.vertices.size(); ++i) {
        const DrawVertex& v = list.vertices[i];
        if (v.x == cover_x && v.y == m.extent.y && list.vertices[i + 1].x == m.extent.right() &&
            list.vertices[i + 2].y == m.extent.bottom()) {
            covered = true;
        }
    }
    EXPECT_TRUE(covered);
}

TEST(StringView, DynamicLayerAllocatesNothingOnceWarm) {
    StringFixture f;
    const View view = f.single();
    Canvas c(1280, 720);
    c.set_record_text(false);
    const FramePlan plan = plan_frame(c, view);
    for (std::size_t k : {100u, 2000u}) {
        c.clear();
        draw_dynamic_layer(c, view, plan, k);
    }
    const std::size_t vcap = c.list().vertices.capacity();
    for (std::size_t k = 0; k < 3000; k += 97) {
        c.clear();
        draw_dynamic_layer(c, view, plan, k);
    }
    EXPECT_EQ(c.list().vertices.capacity(), vcap);
}

// The simulator's string runs fit the renderer: element count, depths and columns agree.
TEST(StringView, ShippedStringScenarioSimulatedFitsTheView) {
    Scenario sc = load_scenario(std::string(STICKSLIP_SOURCE_DIR) + "/scenarios/string-nominal.json");
    sc.duration_s = 2.0;
    ASSERT_FALSE(sc.controllers.empty());
    const RunResult run = simulate(sc, sc.controllers.front());
    ASSERT_TRUE(is_string_run(run.trace));
    const View view{&sc, {&run}, Layout::Single};
    EXPECT_NO_THROW(validate_view(view));
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, view);
    EXPECT_EQ(plan.node_depth_m.size(), std::size_t(run.trace.string.elements) + 1);
    EXPECT_FALSE(plan.depth_map.cells.empty());
    // Node angles from the twists reach the bit: phi_r - sum of the twists = phi_b.
    const std::size_t k = run.trace.size() - 1, n = std::size_t(run.trace.string.elements);
    double theta = run.trace.phi_r[k];
    for (std::size_t e = 0; e < n; ++e) theta -= run.trace.string.element_twist[k * n + e];
    EXPECT_NEAR(theta, run.trace.phi_b[k], 1e-6 * (1.0 + std::abs(run.trace.phi_b[k])));
}

}  // namespace
}  // namespace stickslip::render
