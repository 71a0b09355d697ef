#version 330 core
// 2-D canvas. Glyphs and fills: vertex colour times atlas coverage (fills sample a solid
// texel; their edges fade through a one-pixel alpha fringe in the geometry). Lines (v < 0):
// u runs -1..1 across the strip and -v is the strip's half-width in pixels, so the
// box-filtered coverage of the line is -v * (1 - |u|), clamped.
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 frag_color;
void main() {
    float coverage;
    if (v_uv.y < 0.0) {
        coverage = clamp(-v_uv.y * (1.0 - abs(v_uv.x)), 0.0, 1.0);
    } else {
        coverage = texture(u_atlas, v_uv).r;
    }
    frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
