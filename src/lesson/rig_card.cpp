#include "lesson/rig_card.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "render/scene.hpp"
#include "render/theme.hpp"

namespace stickslip::lesson {

using namespace render;

void draw_rig_picture(Canvas& c, const Rect& area, const View& view, const FramePlan& plan, double t) {
    const float u = c.height() / 720.0f;
    const Trace& trace = view.runs.front()->trace;
    const auto k = static_cast<std::size_t>(std::clamp(std::lround(t * trace.rate_hz), 0L, long(trace.size()) - 1));
    SceneState state = string_scene_state(trace, k);
    state.axial = tile_axial(plan, 0, k);  // off bottom, the bit above the rock as in the clips
    // The rig is tall and narrow: it gets the left of the mat, its names the right.
    const Rect scene{area.x, area.y, std::round(area.w * 0.42f), area.h - std::round(44 * u)};
    c.scene(scene, state, plan.scene_style);
    const auto camera = rig_camera(scene.w / scene.h, plan.scene_style.zoom);

    TextStyle name;
    name.size = std::round(20 * u);
    name.face = FontFace::Bold;
    name.color = theme::text;
    name.valign = VAlign::Middle;
    TextStyle note = name;
    note.face = FontFace::Regular;
    note.color = theme::text_secondary;
    struct Part {
        const char* name;
        const char* note;
        const float* point;
    };
    const Part parts[] = {{"Top drive", "turns the pipe", rig_points::top_drive},
                          {"Drill pipe", "twists like a spring", rig_points::string_mid},
                          {"Bit", state.stuck ? "stuck on the rock" : "turning", rig_points::bit},
                          {"Rock", "holds the bit by friction", rig_points::rock}};
    const float lx = scene.right() + std::round(24 * u);
    // Each label beside its part, 50 px apart, inside the mat: down from the top, then back
    // up from the bottom where the last ones would run out of it.
    constexpr std::size_t n = std::size(parts);
    Vec2 at[n];
    float y[n];
    const float gap = std::round(50 * u), top = area.y + std::round(24 * u), bottom = area.bottom() - std::round(80 * u);
    for (std::size_t i = 0; i < n; ++i) {
        at[i] = project_to_viewport(camera, scene, parts[i].point[0], parts[i].point[1], parts[i].point[2]);
        y[i] = std::max(std::round(at[i].y), i ? y[i - 1] + gap : top);
    }
    for (std::size_t i = n; i-- > 0;) y[i] = std::min(y[i], i + 1 < n ? y[i + 1] - gap : bottom);
    for (std::size_t i = 0; i < n; ++i) {
        c.line({at[i].x + 6 * u, at[i].y}, {lx - 8 * u, y[i]}, {std::max(1.0f, 1.5f * u), theme::leader});
        c.fill_circle(at[i], 3.5f * u, theme::leader);
        c.text({lx, y[i] - 11 * u}, parts[i].name, name);
        c.text({lx, y[i] + 12 * u}, parts[i].note, note);
    }
    // The instant in numbers, under the picture.
    char line[128];
    std::snprintf(line, sizeof line, "t = %.1f s   bit %.2f rad/s   top drive %.2f rad/s", trace.t_s[k], state.omega_b,
                  state.omega_r);
    TextStyle numbers = note;
    numbers.valign = VAlign::Baseline;
    c.text({area.x + std::round(16 * u), area.bottom() - std::round(14 * u)}, line, numbers);
}

}  // namespace stickslip::lesson
