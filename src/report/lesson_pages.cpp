#include "report/lesson_pages.hpp"

#include <algorithm>
#include <filesystem>

#include "base/input_error.hpp"
#include "base/input_file.hpp"
#include "base/names.hpp"
#include "map/map_spec.hpp"
#include "report/page_map.hpp"
#include "report/pages.hpp"
#include "report/runs.hpp"

namespace stickslip::report {

namespace fs = std::filesystem;

struct LessonPages::LoadedReport {
    ReportSpec spec;
    std::vector<ScenarioRuns> runs;
    std::vector<MapRuns> maps;
    bool maps_run = false;
};

struct LessonPages::LoadedMap {
    map::MapSpec spec;
    std::vector<map::RunOutcome> runs;
};

namespace {

/// "summary" from "pages/05-summary.png": the name a lesson gives a report page.
std::string slug_of(const PagePlan& page) {
    const std::string stem = fs::path(page.file).stem().string();
    const auto dash = stem.find('-');
    return dash == std::string::npos ? stem : stem.substr(dash + 1);
}

/// Reads `file` with `load`; a missing or bad file is refused where the lesson names it.
template <class Load>
auto read_named(const lesson::Lesson& lesson, const lesson::PageRef& ref, std::string_view key, const fs::path& file,
                std::string_view what, Load load) {
    if (const auto problem = input_file_problem(file))
        lesson::refuse_page(lesson, ref, key, "no " + std::string(what) + " " + file.lexically_normal().string() + " (" + *problem + ")");
    try {
        return load(file);
    } catch (const InputError& e) {
        lesson::refuse_page(lesson, ref, key, e.what());
    }
}

void draw_report_page(render::Canvas& canvas, const lesson::Lesson& lesson, const lesson::PageRef& ref,
                      LessonPages::LoadedReport& r, const run::Options& options);

}  // namespace

void LessonPages::operator()(render::Canvas& canvas, const lesson::Lesson& lesson, const lesson::PageRef& ref,
                             const run::Options& options) {
    if (!ref.map.empty()) {
        auto& loaded = (*maps_)[ref.map.lexically_normal().string()];
        if (!loaded) {
            auto m = std::make_shared<LoadedMap>();
            m->spec = read_named(lesson, ref, "map", ref.map, "map file", map::load_map);
            m->runs = map::run_map(m->spec, 0, m->spec.run_count(), options);
            loaded = std::move(m);
        }
        draw_map_page_of(canvas, loaded->spec, loaded->runs);
        return;
    }
    auto& loaded = (*reports_)[ref.report.lexically_normal().string()];
    if (!loaded) {
        loaded = std::make_shared<LoadedReport>();
        loaded->spec = read_named(lesson, ref, "report", ref.report, "report file", load_report);
        loaded->runs = simulate_report(loaded->spec, options.threads);
    }
    draw_report_page(canvas, lesson, ref, *loaded, options);
}

namespace {

void draw_report_page(render::Canvas& canvas, const lesson::Lesson& lesson, const lesson::PageRef& ref,
                      LessonPages::LoadedReport& r, const run::Options& options) {
    // Only the map pages and the claims (their envelope forms) need the maps, the slow part.
    if (!r.maps_run && (ref.page == "claims" || ref.page.starts_with("map-"))) {
        r.maps = run_report_maps(r.spec, options);
        r.maps_run = true;
    }
    ReportContext ctx{&r.spec, &r.runs, {}};
    ctx.maps = &r.maps;
    ctx.envelopes = envelope_inputs(r.maps);
    ctx.claims = compute_claims(r.runs, ctx.envelopes);
    // Maps not run are planned all the same (their pages are never drawn here), so that every
    // page has the number and the file name the report gives it.
    std::vector<MapRuns> unrun;
    if (!r.maps_run)
        for (const MapEntry& m : r.spec.maps) unrun.push_back({&m, {}});
    ReportContext planned = ctx;
    if (!r.maps_run) planned.maps = &unrun;
    const std::vector<PagePlan> pages = plan_pages(planned);
    std::vector<std::string> slugs;
    for (const PagePlan& p : pages) slugs.push_back(slug_of(p));
    for (std::size_t i = 0; i < pages.size(); ++i)
        if (slugs[i] == ref.page && (r.maps_run || pages[i].kind != PageKind::Maps)) return draw_page(canvas, ctx, pages, i);
    std::string list;
    for (const std::string& s : slugs) list += (list.empty() ? "" : ", ") + s;
    const auto near = nearest_name(ref.page, slugs);
    lesson::refuse_page(lesson, ref, "page",
                        ref.report.filename().string() + " has no page '" + ref.page + "'" +
                            (near ? "; did you mean '" + *near + "'?" : "") + " (it has: " + list + ")");
}

}  // namespace

}  // namespace stickslip::report
