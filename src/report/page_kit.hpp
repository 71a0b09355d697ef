#pragma once
// Building blocks of report pages: the page frame (header band, footer), cards, wrapped text
// and tables. Everything is laid out at the 1920 x 1080 design size times `u`.
#include <string>
#include <string_view>

#include "sim/scenario.hpp"
#include <vector>

#include "render/canvas.hpp"
#include "render/plot.hpp"
#include "report/theme.hpp"

namespace stickslip::report {

struct ScenarioRuns;

using render::Canvas;
using render::NiceAxis;
using render::HAlign;
using render::Rect;
using render::TextStyle;
using render::Vec2;
using render::VAlign;

/// Design units to pixels for a canvas (1 at 1920 px wide).
inline float unit_of(const Canvas& c) { return c.width() / kDesignWidth; }

struct PageHeader {
    std::string title;
    std::string subtitle;
    std::string report_title;  ///< right-aligned in the header
    int number = 1, count = 1;
    std::string footer;        ///< left of the footer line
    bool title_subscripts = false;     ///< draw "_x" / "_{xy}" in the title as subscripts
    bool subtitle_subscripts = true;
};

/// Page background, header band and footer; returns the content rectangle.
Rect draw_page_frame(Canvas& c, const PageHeader& header);

/// A white card with a hairline border; with a title, returns the area below the title.
Rect draw_card(Canvas& c, const Rect& r, std::string_view title = {}, std::string_view note = {});

/// How a scenario's run starts, for captions: "from rest on bottom", or "spinning up off bottom,
/// tagging bottom at 20 s" when its weight-on-bit schedule starts at 0.
std::string run_start_words(const Scenario& s);

/// Text px for design size `size` on this canvas: scaled by u, to half pixels, and never under
/// the page's floor (kMinPageTextPx scaled), so no page draws smaller type.
float text_px(const Canvas& c, float size);

/// A text style at design size `size` (text_px).
TextStyle text_style(const Canvas& c, float size, Color color = theme::text,
                     render::FontFace face = render::FontFace::Regular);

using render::wrap_text;

/// Draws wrapped text from its first baseline at `at`; returns the baseline after the last line.
float draw_wrapped(Canvas& c, Vec2 at, std::string_view text, const TextStyle& style, float width,
                   float line_height);

/// A rounded pill with centred bold white text, right end at `right` (or left end with
/// HAlign::Left), vertically centred on `cy`; returns its rectangle.
Rect draw_badge(Canvas& c, float x, float cy, std::string_view text, Color fill, float size,
                HAlign anchor = HAlign::Right);

struct TableColumn {
    std::string header;        ///< may use _ subscripts
    std::string unit;          ///< second header line; "" for none
    HAlign align = HAlign::Right;
    float min_width = 0;       ///< design px
};

struct TableCell {
    std::string text;
    bool best = false;         ///< bold on blue: the best value of its column (theme.hpp's highlight)
    bool shown = false;        ///< outlined: the run the page's plots show
    bool has_chip = false;     ///< a colour chip before the text (controller rows)
    Color chip{};
    bool has_color = false;
    Color color{};
    bool bold = false;
    bool literal = false;      ///< no "_x" subscripts (names such as "weak_pid")
};

struct TableStyle {
    float font = type::table;  ///< design px
    float row_height = 44;     ///< design px
    float header_height = 58;  ///< design px (two lines)
    float padding = 14;        ///< design px, left and right of each cell
};

/// Draws a table across `width` starting at `top_left`; returns its height, px. Columns get
/// their natural width and share what is left over.
float draw_table(Canvas& c, Vec2 top_left, float width, const std::vector<TableColumn>& columns,
                 const std::vector<std::vector<TableCell>>& rows, const TableStyle& style = {});

/// "12 300" style grouping is avoided (ambiguous); numbers use a fixed count of decimals and a
/// true minus sign.
std::string fixed(double value, int decimals);
/// The pages' one number format: `digits` significant figures (three, unless a number needs
/// more) and a true minus sign. From 0.001 up to 10 000 plain, never rounding the whole part
/// (9.32, 0.545, 2245); beyond in e-notation, so a gain shows its size rather than eight
/// digits (K_4 = −6.71e7, 8.66e−5).
std::string sig(double value, int digits = 3);
/// The value sig shows, as a number (for comparing what the reader compares).
double sig_round(double value, int digits = 3);
/// sig without trailing zeros, for tick labels of grid values (0.25, 0.5, 1, 2 rather than 1.00).
std::string sig_trimmed(double value, int digits = 3);
/// The decimals that give `value` `digits` significant figures in plain form, at most 6.
int sig_decimals(double value, int digits = 3);

/// The report's one colour scale of the string torque T_t, N m: round limits over every run of
/// every scenario (a string's every element), so a colour means the same torque on the cover
/// and in every video.
NiceAxis string_torque_scale(const std::vector<ScenarioRuns>& runs);

/// Names without the dash-ended prefix they all share ("string-nominal", "string-high-wob"
/// -> "nominal", "high-wob"), for labels that must be short; unchanged when there is none.
std::vector<std::string> without_common_prefix(std::vector<std::string> names);

}  // namespace stickslip::report
