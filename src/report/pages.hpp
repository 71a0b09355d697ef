#pragma once
// Report pages as data and drawing: which pages a report has (slug, caption) and a pure
// function that draws page i on a Canvas of any 16:9 size (designed at 1920 x 1080).
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/gl_context.hpp"
#include "report/report_spec.hpp"
#include "paper/envelope_claims.hpp"
#include "report/claim_words.hpp"
#include "report/runs.hpp"

namespace stickslip::report {

/// Everything the pages are drawn from.
struct ReportContext {
    const ReportSpec* spec = nullptr;
    const std::vector<ScenarioRuns>* runs = nullptr;
    std::vector<ClaimResult> claims;              ///< compute_claims(runs, envelopes)
    const std::vector<MapRuns>* maps = nullptr;   ///< the report's maps, in spec order
    std::vector<paper::EnvelopeInputs> envelopes = {};  ///< one per gain protocol mapped (from maps); empty: none
    /// The GL back end that draws the report: its renderer goes in the cover's footer and
    /// index.html (empty: left out, as in the golden pages).
    render::GlInfo gl = {};
};

/// The claims C1-C4, computed from the runs (the scenarios of paper::kClaimScenarios; the
/// others are ignored, missing ones make a claim "not evaluated"), then C3e and C4e for each
/// protocol of paper::kProtocols ("not evaluated" for a protocol without envelope inputs).
std::vector<ClaimResult> compute_claims(const std::vector<ScenarioRuns>& runs,
                                        const std::vector<paper::EnvelopeInputs>& envelopes = {});

struct PagePlan {
    PageKind kind = PageKind::Cover;
    int scenario = -1;        ///< Scenarios: index into the runs
    int map = -1;             ///< Maps: index into the maps
    bool robust = false;      ///< Claims: the page of the envelope claims read on the robust envelope
    std::string file;         ///< "pages/01-cover.png"
    std::string title;        ///< page heading
    std::string caption;      ///< one line for index.html
};

/// The pages in order (a "scenarios" entry becomes one page per scenario).
std::vector<PagePlan> plan_pages(const ReportContext& ctx);

/// Draws page `index` of `pages`.
void draw_page(render::Canvas& canvas, const ReportContext& ctx, const std::vector<PagePlan>& pages, std::size_t index);

/// Display text for a verdict on the claims page and in index.html.
const char* verdict_label(Verdict v);

}  // namespace stickslip::report
