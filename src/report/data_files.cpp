#include <cctype>
#include "report/data_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "io/results.hpp"
#include "render/frame.hpp"
#include "report/bit_law.hpp"
#include "report/page_map.hpp"
#include "report/pages_detail.hpp"
#include "report/theme.hpp"
#include "report/video_view.hpp"
#include "sim/metrics.hpp"

namespace stickslip::report {

using nlohmann::ordered_json;

namespace {

ordered_json number_or_null(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? ordered_json(*v) : ordered_json(nullptr);
}

std::string html_escape(const std::string& s) {
    std::string out;
    for (const char ch : s) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += ch;
        }
    }
    return out;
}

/// "W_ob" -> "W<sub>ob</sub>" for symbols, by the pages' rule (symbol_subscripts); text with
/// any other underscore ("weak_pid") stays as it is.
std::string html_subscripts(const std::string& escaped) {
    const std::optional<std::string> symbols = detail::symbol_subscripts(escaped);
    if (!symbols) return escaped;
    // symbol_subscripts writes every subscript as "_{...}".
    std::string out;
    std::size_t from = 0;
    for (std::size_t mark; (mark = symbols->find("_{", from)) != std::string::npos;) {
        const std::size_t close = symbols->find('}', mark);
        if (close == mark + 2) return escaped;  // "_{}": nothing to lower
        out += symbols->substr(from, mark - from) + "<sub>" + symbols->substr(mark + 2, close - mark - 2) + "</sub>";
        from = close + 1;
    }
    return out + symbols->substr(from);
}

/// "ω_{ref}" -> "ω<sub>ref</sub>" for text written with braced subscripts (map titles and labels).
std::string html_braced_subscripts(const std::string& escaped) {
    std::string out;
    std::size_t from = 0;
    for (std::size_t mark; (mark = escaped.find("_{", from)) != std::string::npos;) {
        const std::size_t close = escaped.find('}', mark);
        if (close == std::string::npos) break;
        out += escaped.substr(from, mark - from) + "<sub>" + escaped.substr(mark + 2, close - mark - 2) + "</sub>";
        from = close + 1;
    }
    return out + escaped.substr(from);
}

/// Page markup to plain text: "ω_{ref}" -> "ω_ref".
std::string plain_text(const std::string& marked) {
    std::string out;
    for (std::size_t i = 0; i < marked.size(); ++i) {
        if (marked[i] == '_' && i + 1 < marked.size() && marked[i + 1] == '{') {
            const std::size_t close = marked.find('}', i);
            if (close != std::string::npos) {
                out += '_' + marked.substr(i + 2, close - i - 2);
                i = close;
                continue;
            }
        }
        out += marked[i];
    }
    return out;
}

std::string hex(render::Color c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
    return buf;
}

}  // namespace

std::string csv_file(const Scenario& s) { return "data/" + s.name + ".csv"; }
std::string video_file(const Scenario& s) { return "videos/" + s.name + ".mp4"; }
std::string poster_file(const Scenario& s) { return "videos/" + s.name + ".png"; }
std::string lesson_file(const lesson::Lesson& l) { return "lessons/" + std::filesystem::path(l.file).stem().string() + ".mp4"; }

/// A robust claim's ranking odds: the summary, then per cell (the envelope map's cell order,
/// its first axis slowest) the samples with a verdict for every controller, those where the
/// ranking holds, and whether the nominal plant ranks them so.
ordered_json ranking_to_json(const paper::RankingOdds& r) {
    ordered_json j;
    const auto names = [](const std::vector<ControllerKind>& kinds) {
        ordered_json a = ordered_json::array();
        for (ControllerKind k : kinds) a.push_back(controller_name(k));
        return a;
    };
    j["out_of_stick_slip"] = names(r.subjects);
    j["in_stick_slip"] = names(r.others);
    j["likely"] = paper::kRankingLikely;
    j["nominal_cells"] = r.nominal_cells;
    j["nominal_cells_likely"] = r.nominal_cells_likely;
    j["samples"] = r.samples;
    j["lowest_p_nominal"] = number_or_null(r.lowest_nominal);
    j["highest_p_nominal"] = number_or_null(r.highest_nominal);
    j["cells_likely"] = r.cells_likely;
    ordered_json samples = ordered_json::array(), holds = ordered_json::array(), nominal = ordered_json::array();
    for (const paper::CellRanking& c : r.cells) {
        samples.push_back(c.samples);
        holds.push_back(c.holds);
        nominal.push_back(c.nominal);
    }
    j["cells"] = {{"samples", samples}, {"holds", holds}, {"nominal", nominal}};
    return j;
}

ordered_json claims_to_json(const std::vector<ClaimResult>& claims) {
    const auto text_or_null = [](const std::string& v) { return v.empty() ? ordered_json(nullptr) : ordered_json(v); };
    const auto names = [](const std::vector<ControllerKind>& kinds) {
        ordered_json a = ordered_json::array();
        for (ControllerKind k : kinds) a.push_back(controller_name(k));
        return a;
    };
    ordered_json out = ordered_json::array();
    for (const ClaimResult& c : claims) {
        ordered_json j;
        j["id"] = c.id;
        j["scenario"] = text_or_null(c.scenario);
        j["protocol"] = text_or_null(c.protocol);
        j["statement"] = plain_text(claim_statement(c));
        j["verdict"] = paper::verdict_name(c.verdict);
        j["reason"] = claim_reason(c);
        j["checks"] = ordered_json::array();
        for (const ClaimCheck& k : c.checks) {
            ordered_json cj;
            cj["check"] = paper::rule_key(k.rule);
            cj["subjects"] = names(k.subjects);
            cj["others"] = names(k.others);
            cj["threshold"] = k.threshold;
            cj["threshold_unit"] = k.threshold_unit;
            cj["passed"] = k.passed;
            cj["title"] = plain_text(check_title(k));
            cj["rule"] = plain_text(check_rule(k, c.robust));
            cj["measured"] = ordered_json::array();
            for (const Measured& m : k.measured) {
                ordered_json mj;
                mj["quantity"] = paper::quantity_key(m.quantity);
                mj["controller"] = m.controller ? ordered_json(controller_name(*m.controller)) : ordered_json(nullptr);
                mj["value"] = number_or_null(m.value);
                mj["unit"] = m.unit;
                if (!m.value) mj["absent"] = plain_text(measured_value(m, c.robust));
                cj["measured"].push_back(std::move(mj));
            }
            j["checks"].push_back(std::move(cj));
        }
        if (c.robust) {  // only on robust claims: a report without an uncertain plant keeps its bytes
            j["robust"] = true;
            if (c.ranking) j["ranking"] = ranking_to_json(*c.ranking);
        }
        out.push_back(std::move(j));
    }
    return out;
}

ordered_json bit_law_to_json(const BitLawFindings& f, const std::vector<ScenarioRuns>& runs) {
    ordered_json j;
    j["twins"] = ordered_json::array();
    for (std::size_t i = 0; i < f.twins.size(); ++i) {
        ordered_json t;
        t["friction"] = runs[static_cast<std::size_t>(f.twins[i].friction)].scenario().name;
        t["rock"] = runs[static_cast<std::size_t>(f.twins[i].rock)].scenario().name;
        t["controllers"] = ordered_json::array();
        for (const TwinRow& row : f.rows[i])
            t["controllers"].push_back({{"controller", controller_name(row.controller)},
                                        {"friction", {{"ssi", number_or_null(row.friction_ssi)}, {"verdict", vibration_name(row.friction)}}},
                                        {"rock", {{"ssi", number_or_null(row.rock_ssi)}, {"verdict", vibration_name(row.rock)}}}});
        j["twins"].push_back(std::move(t));
    }
    j["findings"] = ordered_json::array();
    for (const Finding& x : f.findings) {
        ordered_json fj;
        fj["key"] = x.key;
        fj["scenario"] = x.scenario;
        fj["headline"] = plain_text(x.headline);
        fj["detail"] = plain_text(x.detail);
        fj["values"] = ordered_json::array();
        for (const FindingValue& v : x.values)
            fj["values"].push_back({{"quantity", v.quantity},
                                    {"scenario", v.scenario},
                                    {"controller", v.controller ? ordered_json(controller_name(*v.controller)) : ordered_json(nullptr)},
                                    {"value", number_or_null(v.value)},
                                    {"unit", v.unit}});
        j["findings"].push_back(std::move(fj));
    }
    return j;
}

ordered_json metrics_json(const ReportContext& ctx, const std::vector<PagePlan>& pages, bool videos) {
    ordered_json j;
    j["report"] = {{"title", ctx.spec->title}, {"file", ctx.spec->file.filename().string()}};
    j["scenarios"] = ordered_json::array();
    for (std::size_t i = 0; i < ctx.runs->size(); ++i) {
        const ScenarioRuns& r = (*ctx.runs)[i];
        ordered_json s = results_to_json(r.scenario(), r.specs, r.runs, false);
        ordered_json files;
        files["scenario"] = r.entry->file_text;
        files["csv"] = csv_file(r.scenario());
        files["video"] = videos ? ordered_json(video_file(r.scenario())) : ordered_json(nullptr);
        files["page"] = nullptr;
        for (const PagePlan& p : pages)
            if (p.kind == PageKind::Scenarios && p.scenario == static_cast<int>(i)) files["page"] = p.file;
        s["title"] = r.scenario().title;
        s["files"] = std::move(files);
        j["scenarios"].push_back(std::move(s));
    }
    j["claims"] = claims_to_json(ctx.claims);
    if (std::any_of(ctx.spec->pages.begin(), ctx.spec->pages.end(), [](PageKind k) { return k == PageKind::BitLaw; }))
        j["bit_law"] = bit_law_to_json(bit_law_findings(*ctx.runs), *ctx.runs);
    return j;
}

namespace {
/// `text` as a data: URL (percent-encoded UTF-8).
std::string data_url(std::string_view type, std::string_view text) {
    static const char* hex = "0123456789ABCDEF";
    std::string url = "data:" + std::string(type) + ";charset=utf-8,";
    for (unsigned char ch : text) {
        if (std::isalnum(ch) || ch == '-' || ch == '.' || ch == '_' || ch == '~') {
            url += static_cast<char>(ch);
        } else {
            url += '%';
            url += hex[ch >> 4];
            url += hex[ch & 15];
        }
    }
    return url;
}
}  // namespace

std::string index_html(const ReportContext& ctx, const std::vector<PagePlan>& pages, bool videos, int vw, int vh,
                       const std::vector<std::string>& lesson_captions, bool explorer) {
    const ReportSpec& spec = *ctx.spec;
    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<meta name=\"generator\" content=\"stickslip report\">\n";
    h += "<title>" + html_escape(spec.title) + "</title>\n";
    h += R"(<style>
:root { --ink: #1f2933; --muted: #616e7c; --page: #eef1f5; --card: #fff; --rule: #d8dee6; --head: #1f2d3d; }
* { box-sizing: border-box; }
body { margin: 0; background: var(--page); color: var(--ink);
       font: 16px/1.5 "DejaVu Sans", system-ui, -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif; }
header { background: var(--head); color: #fff; padding: 28px 40px 24px; border-bottom: 4px solid #5fa8d3; }
header h1 { margin: 0 0 6px; font-size: 30px; line-height: 1.2; }
header p { margin: 0; color: #b8c4d1; }
main { max-width: 1400px; margin: 0 auto; padding: 24px 40px 48px; }
h2 { font-size: 22px; margin: 32px 0 12px; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(560px, 1fr)); gap: 24px; }
figure { margin: 0; background: var(--card); border: 1px solid var(--rule); border-radius: 10px; padding: 12px; }
figure img, figure video { display: block; width: 100%; height: auto; border-radius: 6px; background: #dde3ea; }
figcaption { margin-top: 8px; color: var(--muted); font-size: 15px; }
figcaption b { color: var(--ink); }
ul.claims { list-style: none; padding: 0; margin: 0; display: grid; gap: 8px; }
ul.claims li { background: var(--card); border: 1px solid var(--rule); border-radius: 8px; padding: 10px 14px; }
.badge { display: inline-block; min-width: 150px; text-align: center; font-weight: bold; font-size: 13px; color: #fff;
         border-radius: 999px; padding: 2px 10px; margin-right: 10px; }
.holds { background: #2e8b57; } .fails { background: #c0392b; } .na { background: #7b8794; }
.chip { display: inline-block; width: 12px; height: 12px; border-radius: 3px; margin: 0 4px 0 10px; vertical-align: -1px; }
table.files { border-collapse: collapse; background: var(--card); border: 1px solid var(--rule); }
table.files td { padding: 6px 14px; border-top: 1px solid var(--rule); }
a { color: #1f5fa8; }
footer { color: var(--muted); font-size: 14px; padding: 0 40px 32px; max-width: 1400px; margin: 0 auto; }
#selftest-result { white-space: pre-wrap; }
</style>
</head>
<body>
)";
    h += "<header>\n<h1>" + html_escape(spec.title) + "</h1>\n";
    if (!spec.subtitle.empty()) h += "<p>" + html_escape(spec.subtitle) + "</p>\n";
    h += "</header>\n<main>\n";
    // Legend of the controller colours used on every page and video.
    h += "<p>Controllers:";
    for (ControllerKind k : spec.controllers)
        h += "<span class=\"chip\" style=\"background:" + hex(controller_color(k)) + "\"></span>" +
             html_escape(render::controller_display_name(k));
    h += ". Every value in SI units; speeds are angular (rad/s).</p>\n";
    if (explorer)
        h += "<p class=\"explore\"><a href=\"explorer/index.html\"><b>Explore these scenarios live</b></a>: the simulator "
             "in your browser, its knobs, plots and rig, and the maps' cells to click (served by any web server, e.g. "
             "<code>python3 -m http.server</code> in this folder).</p>\n";

    if (!ctx.claims.empty() && std::any_of(spec.pages.begin(), spec.pages.end(), [](PageKind k) { return k == PageKind::Claims; })) {
        h += "<h2 id=\"claims\">The paper's claims</h2>\n<p class=\"claims-summary\">" +
             html_escape(claims_summary(ctx.claims)) + ".</p>\n<ul class=\"claims\">\n";
        for (const ClaimResult& c : ctx.claims) {
            const char* cls = c.verdict == Verdict::Holds ? "holds" : (c.verdict == Verdict::DoesNotHold ? "fails" : "na");
            h += "<li data-claim=\"" + html_escape(c.id) + "\"";
            if (!c.protocol.empty()) h += " data-protocol=\"" + html_escape(c.protocol) + "\"";
            if (c.robust) h += " data-robust=\"true\"";
            h += " data-verdict=\"" + std::string(paper::verdict_name(c.verdict)) + "\"><span class=\"badge " + cls +
                 "\">" + verdict_label(c.verdict) + "</span><b>" + html_escape(c.id) + "</b> (" +
                 html_escape(c.protocol.empty() ? c.scenario : claim_context(c)) +
                 "): " + html_subscripts(html_escape(plain_text(claim_statement(c))));
            if (c.verdict == Verdict::NotEvaluated && !c.gaps.empty())
                h += " <i>Not evaluated: " + html_escape(claim_reason(c)) + ".</i>";
            if (c.ranking) h += " " + html_subscripts(html_escape(plain_text(ranking_title(*c.ranking)))) + ".";
            h += "</li>\n";
        }
        h += "</ul>\n";
    }

    if (std::any_of(spec.pages.begin(), spec.pages.end(), [](PageKind k) { return k == PageKind::BitLaw; })) {
        h += "<h2 id=\"bit-law\">What changes when the bit cuts rock</h2>\n<ul class=\"claims\">\n";
        for (const Finding& x : bit_law_findings(*ctx.runs).findings)
            h += "<li data-finding=\"" + html_escape(x.key) + "\" data-scenario=\"" + html_escape(x.scenario) + "\"><b>" +
                 html_subscripts(html_escape(plain_text(x.headline))) + "</b> " + html_subscripts(html_escape(plain_text(x.detail))) +
                 "</li>\n";
        h += "</ul>\n";
    }

    if (ctx.maps && !ctx.maps->empty()) {
        h += "<h2 id=\"maps\">Stick-slip maps</h2>\n<p>Every controller at fixed gains over a grid of operating "
             "points or gain scales, one run from rest per cell; the envelope figures are measured from the design "
             "point along each axis.</p>\n<div class=\"grid\">\n";
        for (const MapRuns& m : *ctx.maps) {
            const map::MapSpec& ms = m.entry->spec;
            std::string page;
            for (const PagePlan& p : pages)
                if (p.kind == PageKind::Maps && (*ctx.maps)[static_cast<std::size_t>(p.map)].entry == m.entry) page = p.file;
            h += "<figure data-map=\"" + html_escape(ms.name) + "\">\n";
            if (!page.empty())
                h += "<a href=\"" + page + "\"><img src=\"" + page + "\" width=\"1920\" height=\"1080\" alt=\"" +
                     html_escape(ms.title) + "\"></a>\n";
            h += "<figcaption><b>" + html_braced_subscripts(html_escape(ms.title)) + "</b>" +
                 (m.entry->protocol.empty() ? "" : " (" + html_escape(m.entry->protocol) + " gains)") + "<ul>";
            for (std::size_t c = 0; c < ms.controllers.size(); ++c)
                h += "<li>" + html_escape(render::controller_display_name(ms.controllers[c].kind)) + ": " +
                     html_braced_subscripts(html_escape(envelope_summary(ms, map::envelope(ms, m.runs, c)))) + "</li>";
            h += "</ul><a href=\"data/maps/" + html_escape(ms.name) + ".csv\">CSV</a> &middot; <a href=\"data/maps/" +
                 html_escape(ms.name) + ".json\">JSON</a></figcaption>\n</figure>\n";
        }
        h += "</div>\n";
    }

    if (videos) {
        h += "<h2 id=\"videos\">Videos</h2>\n<div class=\"grid\">\n";
        char speed[64];
        std::snprintf(speed, sizeof speed, "%g", spec.video.speed);
        for (const ScenarioRuns& r : *ctx.runs) {
            const Scenario& s = r.scenario();
            const std::string file = video_file(s);
            const VideoView vv(spec.video, r);
            const std::size_t shown = vv.view().runs.size();
            std::string view = s.drive.open_loop ? "single view" : "the controllers side by side (quad view)";
            // The quad view has room for kMaxQuadRuns tiles: say which controllers it leaves out.
            if (shown < r.runs.size()) {
                view = "the first " + std::to_string(shown) + " of the " + std::to_string(r.runs.size()) +
                       " controllers side by side (quad view; not shown:";
                for (std::size_t k = shown; k < r.runs.size(); ++k)
                    view += " " + std::string(render::controller_display_name(r.runs[k].controller));
                view += ")";
            }
            if (s.bit_rock) view += "; the bit cuts rock (Detournay), axial motion exaggerated as the frame says";
            h += "<figure>\n<video src=\"" + file + "\" poster=\"" + poster_file(s) +
                 "\" controls muted playsinline preload=\"metadata\" width=\"" +
                 std::to_string(vw) + "\" height=\"" + std::to_string(vh) + "\"></video>\n";
            h += "<figcaption><b>" + html_subscripts(html_escape(s.title)) + "</b>: " + view + ", " + speed +
                 "&times; real time. <a href=\"" + file + "\">" + file + "</a></figcaption>\n</figure>\n";
        }
        h += "</div>\n";
    }

    if (videos && !spec.lessons.empty()) {
        // Each lesson with its captions as a track the viewer can switch on (CC) and its chapters.
        h += "<h2 id=\"lessons\">Lessons</h2>\n<div class=\"grid\">\n";
        for (std::size_t i = 0; i < spec.lessons.size(); ++i) {
            const lesson::Lesson& l = spec.lessons[i];
            const std::string file = lesson_file(l);
            const std::string track = i < lesson_captions.size() ? data_url("text/vtt", lesson_captions[i]) : "";
            const std::string stem = file.substr(0, file.size() - 4);
            h += "<figure>\n<video src=\"" + file + "\" poster=\"" + stem + ".png\" controls playsinline preload=\"metadata\" width=\"" +
                 std::to_string(vw) + "\" height=\"" + std::to_string(vh) + "\">\n<track kind=\"captions\" srclang=\"en\" label=\"English\" src=\"" +
                 track + "\" default>\n</video>\n";
            h += "<figcaption><b>" + html_escape(l.title) + "</b>: " + std::to_string(l.shots.size()) +
                 " shots, with chapters and captions. <a href=\"" + file + "\">" + file + "</a> &middot; <a href=\"" + stem +
                 ".vtt\">captions (WebVTT)</a></figcaption>\n</figure>\n";
        }
        h += "</div>\n";
    }

    h += "<h2 id=\"pages\">Report pages</h2>\n<div class=\"grid\">\n";
    for (std::size_t i = 0; i < pages.size(); ++i) {
        const PagePlan& p = pages[i];
        h += "<figure>\n<a href=\"" + p.file + "\"><img src=\"" + p.file + "\" width=\"1920\" height=\"1080\" alt=\"" +
             html_escape(p.title) + "\"></a>\n";
        h += "<figcaption><b>Page " + std::to_string(i + 1) + "</b>: " + html_subscripts(html_escape(p.caption)) +
             "</figcaption>\n</figure>\n";
    }
    h += "</div>\n";

    h += "<h2 id=\"data\">Data</h2>\n<table class=\"files\">\n";
    h += "<tr><td><a href=\"data/metrics.json\">data/metrics.json</a></td><td>every run's metrics (docs/model.md section 6), "
         "gains and observer design, and the claims' checks</td></tr>\n";
    for (const ScenarioRuns& r : *ctx.runs) {
        const std::string f = csv_file(r.scenario());
        h += "<tr><td><a href=\"" + f + "\">" + f + "</a></td><td>traces of " + html_escape(r.scenario().name) +
             ", one row per controller and sample</td></tr>\n";
    }
    if (ctx.maps)
        for (const MapRuns& m : *ctx.maps) {
            const std::string f = "data/maps/" + m.entry->spec.name;
            h += "<tr><td><a href=\"" + f + ".csv\">" + f + ".csv</a>, <a href=\"" + f + ".json\">.json</a></td><td>map " +
                 html_escape(m.entry->spec.name) + ": every cell's metrics per controller, the envelope figures</td></tr>\n";
        }
    h += "</table>\n</main>\n";
    h += "<footer>Made by <code>stickslip report " + html_escape(spec.file.filename().string()) + "</code>";
    if (!ctx.gl.renderer.empty())
        h += "; pages and videos drawn by " + html_escape(ctx.gl.renderer) + ", OpenGL " + html_escape(ctx.gl.version) +
             " (" + html_escape(ctx.gl.backend) + ")";
    h += ". Works offline: every link is relative.</footer>\n";
    h += "<pre id=\"selftest-result\" hidden></pre>\n";
    // Self-check for tests: ?selftest in the URL. Waits for every image and video, then writes
    // "SELFTEST PASS ..." or "SELFTEST FAIL ..." into #selftest-result.
    h += R"(<script>
(function () {
  if (!/[?&]selftest\b/.test(location.search)) return;
  var errors = [];
  window.addEventListener('error', function (e) {
    errors.push('error: ' + (e.message || (e.target && (e.target.src || e.target.currentSrc)) || 'resource'));
  }, true);
  var origError = console.error;
  console.error = function () { errors.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); origError.apply(console, arguments); };
  function finish(timedOut) {
    var imgs = Array.prototype.slice.call(document.images);
    var vids = Array.prototype.slice.call(document.querySelectorAll('video'));
    var okImgs = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; });
    var tracks = Array.prototype.slice.call(document.querySelectorAll('track'));
    var okTracks = tracks.filter(function (t) { return t.readyState === 2 && t.track.cues && t.track.cues.length > 0; });
    var okVids = vids.filter(function (v) { return v.readyState >= 3 && !v.error; });
    var bad = imgs.filter(function (i) { return okImgs.indexOf(i) < 0; }).map(function (i) { return 'image ' + i.getAttribute('src'); })
      .concat(vids.filter(function (v) { return okVids.indexOf(v) < 0; }).map(function (v) {
        return 'video ' + v.getAttribute('src') + ' readyState=' + v.readyState + (v.error ? ' error=' + v.error.code : ''); }))
      .concat(tracks.filter(function (t) { return okTracks.indexOf(t) < 0; }).map(function (t) {
        return 'track ' + t.getAttribute('src') + ' readyState=' + t.readyState; }));
    var pass = !timedOut && bad.length === 0 && errors.length === 0;
    var out = document.getElementById('selftest-result');
    out.hidden = false;
    out.textContent = 'SELFTEST ' + (pass ? 'PASS' : 'FAIL') + ' images=' + okImgs.length + '/' + imgs.length +
      ' videos=' + okVids.length + '/' + vids.length + ' tracks=' + okTracks.length + '/' + tracks.length +
      (timedOut ? ' timeout' : '') +
      (bad.length ? '\n' + bad.join('\n') : '') + (errors.length ? '\n' + errors.join('\n') : '');
  }
  function ready() {
    var imgs = Array.prototype.slice.call(document.images);
    var vids = Array.prototype.slice.call(document.querySelectorAll('video'));
    var tracks = Array.prototype.slice.call(document.querySelectorAll('track'));
    return imgs.every(function (i) { return i.complete; }) &&
           vids.every(function (v) { return v.readyState >= 3 || v.error; }) &&
           tracks.every(function (t) { return t.readyState >= 2; });
  }
  window.addEventListener('load', function () {
    Array.prototype.forEach.call(document.querySelectorAll('video'), function (v) { v.preload = 'auto'; v.load(); });
    var start = Date.now();
    (function poll() {
      if (ready()) return finish(false);
      if (Date.now() - start > 20000) return finish(true);
      setTimeout(poll, 100);
    })();
  });
})();
</script>
</body>
</html>
)";
    return h;
}

}  // namespace stickslip::report
