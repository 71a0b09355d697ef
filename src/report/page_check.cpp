#include "report/page_check.hpp"

#include <string_view>

#include "render/legibility.hpp"
#include "report/theme.hpp"

namespace stickslip::report {
namespace {

using render::DrawList;
using render::Rect;

std::string quoted(const DrawList::TextRun& t) { return "'" + t.text + "'"; }
// Where a text is, for the messages that say what it is drawn over: "at (812, 478)".
std::string placed_at(const DrawList::TextRun& t) {
    return " at (" + std::to_string(static_cast<int>(t.bounds.x)) + ", " + std::to_string(static_cast<int>(t.bounds.y)) + ")";
}

bool is_time_axis(const DrawList::PlotArea& p) { return p.x_unit == "s" || p.x_label == "time"; }

// A title that gives the time axis its unit: "time (s)", or the unit alone.
bool names_seconds(std::string_view text) { return text == "s" || text.ends_with("(s)"); }

}  // namespace

std::vector<std::string> page_layout_problems(const DrawList& list, float width, float height) {
    std::vector<std::string> out;
    const Rect page{0, 0, width, height};
    const auto& texts = list.texts;
    const auto& plots = list.plots;
    for (std::size_t a = 0; a < texts.size(); ++a) {
        // Boxes run from ascent to descent: neighbouring lines may touch, by a pixel.
        const Rect box = texts[a].bounds.inset(1);
        if (!page.contains(texts[a].bounds)) out.push_back(quoted(texts[a]) + " runs off the page");
        for (std::size_t b = a + 1; b < texts.size(); ++b)
            if (box.intersects(texts[b].bounds.inset(1))) out.push_back(quoted(texts[a]) + placed_at(texts[a]) + " overlaps " + quoted(texts[b]) + placed_at(texts[b]));
        // On one background: the fill under its centre, which its contrast is judged against,
        // holds the whole text (a card's note must not run past the card's edge).
        const render::Vec2 centre = texts[a].bounds.center();
        const DrawList::Fill* under = nullptr;
        for (const DrawList::Fill& f : list.fills)
            if (f.rect.contains(centre) && f.color.a >= 200) under = &f;
        if (under && !under->rect.inset(-1).contains(texts[a].bounds))
            out.push_back(quoted(texts[a]) + placed_at(texts[a]) + " runs past the edge of what it is drawn on");
        for (std::size_t p = 0; p < plots.size(); ++p) {
            if (!box.intersects(plots[p].area)) continue;
            // A declared in-plot label stays inside its own plot, so it covers no other.
            if (texts[a].in_plot && plots[p].area.inset(-1).contains(texts[a].bounds)) continue;
            out.push_back(quoted(texts[a]) + placed_at(texts[a]) + (texts[a].in_plot ? " crosses the edge of" : " lies on") +
                          " the data area of plot " + std::to_string(p + 1));
        }
    }
    for (const std::string& problem : render::legibility_problems(list, height, kMinPageTextPx, kDesignHeight))
        out.push_back(problem);
    for (std::size_t p = 0; p < plots.size(); ++p) {
        const DrawList::PlotArea& plot = plots[p];
        // A stacked plot's upper time axes share the lowest one's labels.
        if (!is_time_axis(plot) || !plot.x_tick_labels) continue;
        const Rect below{plot.frame.x, plot.area.bottom(), plot.frame.w, plot.frame.bottom() - plot.area.bottom() + 1};
        bool titled = false;
        for (const DrawList::TextRun& t : texts) titled = titled || (below.intersects(t.bounds) && names_seconds(t.text));
        if (plot.x_unit != "s" || !titled)
            out.push_back("plot " + std::to_string(p + 1) + ": its time axis is not titled with its unit, s");
    }
    return out;
}

}  // namespace stickslip::report
