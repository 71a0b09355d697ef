#pragma once
// Glyph atlas for the embedded DejaVu Sans faces, baked with stb_truetype at the pixel sizes
// asked for and packed into one 8-bit texture that the GL back end uploads when it changes.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stickslip::render {

enum class FontFace { Regular, Bold };

struct FontMetrics {
    float ascent = 0;       ///< baseline to the top of tall glyphs, px (positive)
    float descent = 0;      ///< baseline to the bottom of descenders, px (positive)
    float line_height = 0;  ///< baseline-to-baseline distance, px
    float cap_height = 0;   ///< height of 'H', px
};

/// One glyph placed by FontAtlas::layout: a quad in pixels and its atlas texture coordinates.
struct GlyphQuad {
    float x0, y0, x1, y1;  ///< pixels, y down
    float u0, v0, u1, v1;  ///< texture coordinates in [0, 1]
};

/// Thread-safe. Sizes are em sizes in pixels (as CSS font-size), baked to the nearest 0.5 px.
class FontAtlas {
public:
    static constexpr int kSize = 2048;  ///< the atlas is kSize x kSize texels

    FontAtlas();
    ~FontAtlas();
    FontAtlas(const FontAtlas&) = delete;
    FontAtlas& operator=(const FontAtlas&) = delete;

    /// The process-wide atlas that canvases use unless given another.
    static FontAtlas& shared();

    FontMetrics metrics(FontFace face, float size_px);

    /// Advance width of a UTF-8 string, px. With `subscripts`, "_x" and "_{xy}" are lowered
    /// and shrunk as in T_m (see Canvas::text).
    float text_width(std::string_view utf8, FontFace face, float size_px, bool subscripts = false);

    /// Appends a quad per visible glyph for the string with its baseline starting at (x, y);
    /// returns the advance width, px.
    float layout(std::string_view utf8, FontFace face, float size_px, float x, float y, bool subscripts,
                 std::vector<GlyphQuad>& out);

    /// Texture coordinates of a fully covered texel, for solid fills drawn with the text shader.
    float white_u() const { return white_uv_; }
    float white_v() const { return white_uv_; }

    /// Atlas texels (kSize * kSize, one byte each) under the lock; `version` changes whenever
    /// glyphs were added, so a renderer re-uploads only then.
    struct Snapshot {
        const std::uint8_t* texels;
        std::uint64_t version;
    };
    template <typename F>
    void with_texels(F&& f) {
        std::lock_guard lock(mutex_);
        f(Snapshot{texels_.data(), version_});
    }
    std::uint64_t version() {
        std::lock_guard lock(mutex_);
        return version_;
    }

private:
    struct Strike;
    struct Face;
    Strike& strike(FontFace face, float size_px);  // caller holds mutex_
    float layout_locked(std::string_view utf8, FontFace face, float size_px, float x, float y, bool subscripts,
                        std::vector<GlyphQuad>* out);

    std::mutex mutex_;
    std::vector<std::uint8_t> texels_;
    std::uint64_t version_ = 0;
    float white_uv_ = 0;
    struct PackState;
    std::unique_ptr<PackState> pack_;
    std::vector<std::unique_ptr<Face>> faces_;
    std::vector<std::unique_ptr<Strike>> strikes_;
};

/// Decodes one UTF-8 code point at `i` (advancing it); invalid bytes give U+FFFD.
char32_t next_code_point(std::string_view s, std::size_t& i);

/// User text with "W_ob"-style symbols (one character, then '_'): the word after '_' as the
/// subscript ("W_{ob}"). nullopt when some underscore is literal ("weak_pid"): draw the text
/// without subscripts then.
std::optional<std::string> symbol_subscripts(const std::string& text);

}  // namespace stickslip::render
