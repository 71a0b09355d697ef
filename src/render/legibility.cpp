#include "render/legibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stickslip::render {
namespace {

double linear(std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}
double luminance(Color c) { return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b); }

}  // namespace

double contrast_ratio(Color a, Color b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

std::vector<std::string> legibility_problems(const DrawList& list, float height, float min_px, float lines) {
    std::vector<std::string> out;
    char buf[96];
    for (const DrawList::TextRun& t : list.texts) {
        const float px = t.size * lines / height;
        // Text drawn at a fraction of a pixel under the floor is rounding, not a smaller face.
        if (px < min_px - 0.01f) {
            std::snprintf(buf, sizeof buf, "' %.1f px at %.0f lines", px, lines);
            out.push_back("'" + t.text + buf);
        }
        // Translucent text is drawn over its background: judge the colour it blends to.
        const float a = t.color.a / 255.0f;
        const Color seen{static_cast<std::uint8_t>(std::lround(t.background.r + (t.color.r - t.background.r) * a)),
                         static_cast<std::uint8_t>(std::lround(t.background.g + (t.color.g - t.background.g) * a)),
                         static_cast<std::uint8_t>(std::lround(t.background.b + (t.color.b - t.background.b) * a)), 255};
        const double ratio = contrast_ratio(seen, t.background);
        if (ratio < kMinContrast) {
            std::snprintf(buf, sizeof buf, "' contrast %.2f:1", ratio);
            out.push_back("'" + t.text + buf);
        }
    }
    return out;
}

}  // namespace stickslip::render
