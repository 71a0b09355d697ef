// The rig scene as data: trace sampling, angles, colour map, and the mesh (no GL).
#include "render/scene.hpp"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "synthetic_trace.hpp"

namespace stickslip::render {
namespace {

TEST(SceneState, SamplesTheTraceAndTakesItsStringTorque) {
    const Scenario sc = test::synthetic_scenario(5.0);
    const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    const Trace& t = run.trace;
    const std::size_t i = 250;
    const SceneState s = scene_state(t, i);
    EXPECT_DOUBLE_EQ(s.time_s, t.t_s[i]);
    EXPECT_DOUBLE_EQ(s.phi_b, t.phi_b[i]);
    EXPECT_EQ(s.string_torque_Nm, t.T_t[i]);
    EXPECT_DOUBLE_EQ(s.string_torque_Nm, sc.plant.c * (t.omega_r[i] - t.omega_b[i]) + sc.plant.k * t.twist[i]);
    EXPECT_EQ(s.stuck, t.stuck[i] != 0);
    // Past the end: the last sample.
    EXPECT_DOUBLE_EQ(scene_state(t, 1u << 30).time_s, t.t_s.back());
    EXPECT_DOUBLE_EQ(scene_state(Trace{}, 0).time_s, 0.0);
}

TEST(SceneAngles, ReducedInDoublePrecisionAndTwistJoinsTheMarks) {
    SceneState s;
    s.phi_r = 1000.0 + 0.25;
    s.phi_b = -3.0;
    const SceneAngles a = scene_angles(s);
    EXPECT_GE(a.top_drive, 0.0f);
    EXPECT_LT(a.top_drive, 6.2832f);
    EXPECT_NEAR(a.top_drive, std::fmod(1000.25, 2 * M_PI), 1e-5);
    EXPECT_NEAR(a.bit, -3.0 + 2 * M_PI, 1e-6);
    // String angle at the top, bit + twist, equals the top drive's (mod 2 pi).
    const double top = double(a.bit) + double(a.twist);
    EXPECT_NEAR(std::remainder(top - a.top_drive, 2 * M_PI), 0.0, 1e-3);
}

TEST(TorqueColormap, RunsFromPaleToDeep) {
    const Color lo = torque_colormap(0), hi = torque_colormap(1);
    EXPECT_GT(int(lo.r) + lo.g + lo.b, int(hi.r) + hi.g + hi.b + 300);
    EXPECT_EQ(torque_colormap(-5), lo);
    EXPECT_EQ(torque_colormap(7), hi);
    SceneStyle style;
    style.torque_min_Nm = 0;
    style.torque_max_Nm = 10000;
    EXPECT_EQ(torque_color(5000, style), torque_colormap(0.5f));
}

class RigMesh : public ::testing::TestWithParam<SceneDetail> {};

TEST_P(RigMesh, ClosedPartsWoundOutwardInsideTheirBoxes) {
    const SceneMesh mesh = build_rig_mesh(GetParam());
    ASSERT_GT(mesh.indices.size(), 300u);
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    // Back-face culling is on: every triangle's winding must agree with its normals.
    std::size_t disagree = 0, degenerate = 0;
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const SceneVertex& a = mesh.vertices[mesh.indices[i]];
        const SceneVertex& b = mesh.vertices[mesh.indices[i + 1]];
        const SceneVertex& c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 pa(a.position[0], a.position[1], a.position[2]);
        const glm::vec3 pb(b.position[0], b.position[1], b.position[2]);
        const glm::vec3 pc(c.position[0], c.position[1], c.position[2]);
        const glm::vec3 n = glm::cross(pb - pa, pc - pa);
        if (glm::length(n) < 1e-9f) {
            ++degenerate;
            continue;
        }
        const glm::vec3 vn = glm::vec3(a.normal[0], a.normal[1], a.normal[2]) +
                             glm::vec3(b.normal[0], b.normal[1], b.normal[2]) +
                             glm::vec3(c.normal[0], c.normal[1], c.normal[2]);
        if (glm::dot(n, vn) <= 0) ++disagree;
    }
    EXPECT_EQ(disagree, 0u);
    EXPECT_LT(degenerate, mesh.indices.size() / 3 / 4);  // lathe poles only
    // Every vertex lies inside one of the part boxes (so clearing their screen rects suffices).
    for (const SceneVertex& v : mesh.vertices) {
        bool inside = false;
        for (const auto& box : rig_part_boxes) {
            bool in = true;
            for (int k = 0; k < 3; ++k) in = in && v.position[k] >= box[k] - 1e-4f && v.position[k] <= box[k + 3] + 1e-4f;
            inside = inside || in;
        }
        ASSERT_TRUE(inside) << v.position[0] << " " << v.position[1] << " " << v.position[2];
    }
}

INSTANTIATE_TEST_SUITE_P(Detail, RigMesh, ::testing::Values(SceneDetail::Full, SceneDetail::Reduced, SceneDetail::Small));

TEST(RigMesh, EachLevelHasFewerTriangles) {
    EXPECT_LT(build_rig_mesh(SceneDetail::Reduced).indices.size(), build_rig_mesh(SceneDetail::Full).indices.size() * 3 / 4);
    EXPECT_LT(build_rig_mesh(SceneDetail::Small).indices.size(), build_rig_mesh(SceneDetail::Reduced).indices.size() * 3 / 4);
}

TEST(RigCamera, FramesTheRigInsideTheViewport) {
    for (float aspect : {0.4f, 0.7f, 1.0f, 16.0f / 9.0f}) {
        const auto cam = rig_camera(aspect);
        const float w = 100 * aspect, h = 100;
        for (const Rect& r : rig_screen_rects(cam, w, h)) {
            EXPECT_GT(r.w, 0);
            EXPECT_GE(r.x, 0);
            EXPECT_LE(r.right(), w);
            EXPECT_LE(r.bottom(), h);
        }
    }
}

}  // namespace
}  // namespace stickslip::render
