#include "render/font.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "render/embedded.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define STBRP_STATIC
#define STB_RECT_PACK_IMPLEMENTATION
#include <stb_rect_pack.h>
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>
#pragma GCC diagnostic pop

namespace stickslip::render {

namespace {

// ASCII, the Latin-1 and typographic signs used in labels and units, Greek for symbols.
std::vector<int> baked_code_points() {
    std::vector<int> cps;
    for (int c = 32; c < 127; ++c) cps.push_back(c);
    for (int c : {0xA0, 0xB0, 0xB1, 0xB2, 0xB3, 0xB5, 0xB7, 0xD7, 0xF7}) cps.push_back(c);
    for (int c = 0x391; c <= 0x3A9; ++c) {
        if (c != 0x3A2) cps.push_back(c);
    }
    for (int c = 0x3B1; c <= 0x3C9; ++c) cps.push_back(c);
    for (int c : {0x2013, 0x2014, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2026, 0x2032, 0x2190, 0x2191,
                  0x2192, 0x2193, 0x2206, 0x2212, 0x221E, 0x2248, 0x2260, 0x2264, 0x2265, 0x25B2, 0x25B6,
                  0x25BC, 0x25C0, 0x25CF})
        cps.push_back(c);
    std::sort(cps.begin(), cps.end());
    return cps;
}

const std::vector<int>& code_points() {
    static const std::vector<int> cps = baked_code_points();
    return cps;
}

constexpr float kSubscriptScale = 0.72f;
constexpr float kSubscriptDrop = 0.22f;  // of the em size

}  // namespace

char32_t next_code_point(std::string_view s, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
        ++i;
        return c;
    } else if ((c & 0xE0) == 0xC0) {
        extra = 1;
        cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
        extra = 2;
        cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
        extra = 3;
        cp = c & 0x07;
    } else {
        ++i;
        return 0xFFFD;
    }
    if (i + extra >= s.size()) {
        i = s.size();
        return 0xFFFD;
    }
    for (int k = 1; k <= extra; ++k) {
        const unsigned char cc = byte(i + k);
        if ((cc & 0xC0) != 0x80) {
            i += k;
            return 0xFFFD;
        }
        cp = (cp << 6) | (cc & 0x3F);
    }
    i += extra + 1;
    return cp;
}

struct FontAtlas::Face {
    stbtt_fontinfo info{};
    const unsigned char* data = nullptr;
};

struct FontAtlas::Strike {
    FontFace face{};
    float size = 0;
    float scale = 0;
    FontMetrics metrics;
    std::vector<stbtt_packedchar> chars;
    std::vector<int> glyph_index;  // per baked code point, for kerning
};

struct FontAtlas::PackState {
    stbtt_pack_context context{};
};

FontAtlas::FontAtlas() : texels_(static_cast<std::size_t>(kSize) * kSize, 0), pack_(std::make_unique<PackState>()) {
    for (const char* name : {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf"}) {
        auto face = std::make_unique<Face>();
        face->data = embedded::asset(name).data();
        if (!stbtt_InitFont(&face->info, face->data, stbtt_GetFontOffsetForIndex(face->data, 0))) {
            throw std::runtime_error(std::string("cannot parse embedded font ") + name);
        }
        faces_.push_back(std::move(face));
    }
    if (!stbtt_PackBegin(&pack_->context, texels_.data(), kSize, kSize, 0, 1, nullptr)) {
        throw std::runtime_error("stbtt_PackBegin failed");
    }
    // A small opaque block for solid fills: sampling its centre gives full coverage.
    stbrp_rect white{};
    white.w = 4;
    white.h = 4;
    stbrp_pack_rects(static_cast<stbrp_context*>(pack_->context.pack_info), &white, 1);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) texels_[static_cast<std::size_t>(white.y + y) * kSize + white.x + x] = 255;
    white_uv_ = (float(white.x) + 2.0f) / float(kSize);  // white.x == white.y == 0 for the first rect
    version_ = 1;
}

FontAtlas::~FontAtlas() { stbtt_PackEnd(&pack_->context); }

FontAtlas& FontAtlas::shared() {
    static FontAtlas atlas;
    return atlas;
}

FontAtlas::Strike& FontAtlas::strike(FontFace face, float size_px) {
    const float size = std::clamp(std::round(size_px * 2.0f) / 2.0f, 4.0f, 200.0f);
    for (auto& s : strikes_) {
        if (s->face == face && s->size == size) return *s;
    }
    const Face& f = *faces_[face == FontFace::Bold ? 1 : 0];
    auto s = std::make_unique<Strike>();
    s->face = face;
    s->size = size;
    s->scale = stbtt_ScaleForMappingEmToPixels(&f.info, size);
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&f.info, &ascent, &descent, &gap);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBox(&f.info, 'H', &x0, &y0, &x1, &y1);
    s->metrics = {float(ascent) * s->scale, float(-descent) * s->scale, float(ascent - descent + gap) * s->scale,
                  float(y1) * s->scale};
    const auto& cps = code_points();
    s->chars.resize(cps.size());
    s->glyph_index.resize(cps.size());
    for (std::size_t i = 0; i < cps.size(); ++i) s->glyph_index[i] = stbtt_FindGlyphIndex(&f.info, cps[i]);
    stbtt_pack_range range{};
    range.font_size = STBTT_POINT_SIZE(size);
    range.array_of_unicode_codepoints = const_cast<int*>(cps.data());
    range.num_chars = static_cast<int>(cps.size());
    range.chardata_for_range = s->chars.data();
    // Horizontal oversampling gives sub-pixel glyph placement for small text.
    const unsigned oversample = size < 40.0f ? 2u : 1u;
    stbtt_PackSetOversampling(&pack_->context, oversample, 1);
    if (!stbtt_PackFontRanges(&pack_->context, f.data, 0, &range, 1)) {
        throw std::runtime_error("glyph atlas full: too many font sizes in use");
    }
    ++version_;
    strikes_.push_back(std::move(s));
    return *strikes_.back();
}

FontMetrics FontAtlas::metrics(FontFace face, float size_px) {
    std::lock_guard lock(mutex_);
    return strike(face, size_px).metrics;
}

float FontAtlas::text_width(std::string_view utf8, FontFace face, float size_px, bool subscripts) {
    std::lock_guard lock(mutex_);
    return layout_locked(utf8, face, size_px, 0, 0, subscripts, nullptr);
}

float FontAtlas::layout(std::string_view utf8, FontFace face, float size_px, float x, float y, bool subscripts,
                        std::vector<GlyphQuad>& out) {
    std::lock_guard lock(mutex_);
    return layout_locked(utf8, face, size_px, x, y, subscripts, &out);
}

float FontAtlas::layout_locked(std::string_view utf8, FontFace face, float size_px, float x, float y,
                               bool subscripts, std::vector<GlyphQuad>* out) {
    Strike& normal = strike(face, size_px);
    Strike* sub = subscripts ? &strike(face, size_px * kSubscriptScale) : nullptr;
    const Face& f = *faces_[face == FontFace::Bold ? 1 : 0];
    const auto& cps = code_points();
    const auto find = [&](char32_t cp) -> int {
        auto it = std::lower_bound(cps.begin(), cps.end(), static_cast<int>(cp));
        if (it == cps.end() || *it != static_cast<int>(cp)) {
            it = std::lower_bound(cps.begin(), cps.end(), static_cast<int>('?'));
        }
        return static_cast<int>(it - cps.begin());
    };
    const float start = x;
    float pen = x;
    int previous_glyph = -1;
    bool in_sub = false, sub_braced = false, sub_single = false;
    for (std::size_t i = 0; i < utf8.size();) {
        char32_t cp = next_code_point(utf8, i);
        if (subscripts) {
            if (!in_sub && cp == '_' && i < utf8.size()) {
                in_sub = true;
                sub_braced = utf8[i] == '{';
                if (sub_braced) ++i;
                sub_single = !sub_braced;
                previous_glyph = -1;
                continue;
            }
            if (in_sub && sub_braced && cp == '}') {
                in_sub = false;
                previous_glyph = -1;
                continue;
            }
        }
        Strike& s = in_sub ? *sub : normal;
        const float baseline = in_sub ? y + std::round(normal.size * kSubscriptDrop) : y;
        const int index = find(cp);
        const int glyph = s.glyph_index[static_cast<std::size_t>(index)];
        if (previous_glyph >= 0) pen += s.scale * float(stbtt_GetGlyphKernAdvance(&f.info, previous_glyph, glyph));
        previous_glyph = glyph;
        if (out) {
            float px = pen, py = baseline;
            stbtt_aligned_quad q;
            stbtt_GetPackedQuad(s.chars.data(), kSize, kSize, index, &px, &py, &q, 0);
            if (q.x1 > q.x0 && q.y1 > q.y0) out->push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
        }
        pen += s.chars[static_cast<std::size_t>(index)].xadvance;
        if (in_sub && sub_single) {
            in_sub = false;
            previous_glyph = -1;
        }
    }
    return pen - start;
}

std::optional<std::string> symbol_subscripts(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (ch != '_') {
            out += ch;
            continue;
        }
        // The token before '_' must be one character (one code point): W_ob, T_m, ω_ref.
        std::size_t start = i;
        while (start > 0 && text[start - 1] != ' ' && text[start - 1] != '(' && text[start - 1] != ',') --start;
        std::size_t cp = start, count = 0;
        while (cp < i) {
            next_code_point(text, cp);
            ++count;
        }
        std::size_t j = i + 1;
        if (j < text.size() && text[j] == '{') {
            const std::size_t close = text.find('}', j);
            if (count != 1 || close == std::string::npos) return std::nullopt;
            out += text.substr(i, close - i + 1);
            i = close;
            continue;
        }
        while (j < text.size() && std::isalnum(static_cast<unsigned char>(text[j])) != 0) ++j;
        if (count != 1 || j == i + 1) return std::nullopt;  // "weak_pid": a literal underscore
        out += "_{" + text.substr(i + 1, j - i - 1) + "}";
        i = j - 1;
    }
    return out;
}

}  // namespace stickslip::render
