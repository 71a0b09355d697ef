#version 330 core
// Vertex colour times atlas coverage: glyphs sample their bitmap, shapes a solid texel.
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 frag_color;
void main() {
    frag_color = vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r);
}
