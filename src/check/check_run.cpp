#include "check/check_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <system_error>

#include "check/baseline.hpp"
#include "check/image_item.hpp"
#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "io/json_reader.hpp"
#include "io/results.hpp"
#include "render/frame.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/video_timing.hpp"
#include "report/pages.hpp"
#include "report/runs.hpp"
#include "run/runner.hpp"

namespace stickslip::check {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::ordered_json;

/// `stickslip frame`'s default video timing (30 frames/s, real time): the still at T is
/// the video frame nearest to T, shown at its trace sample.
int frame_sample(double time_s, double trace_rate_hz, std::size_t samples) {
    const render::VideoTiming timing{30, 1.0};
    return timing.sample(timing.frame_at(time_s), trace_rate_hz, static_cast<int>(samples));
}

struct RunSlot {
    ControllerSpec spec;
    RunResult run;
    std::string error;  ///< the simulation failed: why
};

/// A scenario being checked: its runs and what its page is drawn from.
struct ScenarioState {
    const ScenarioCheck* check = nullptr;
    std::vector<RunSlot> runs;        ///< in the scenario's controller order
    std::size_t first_item = 0;       ///< index of its first item (metrics of runs[0])
    std::unique_ptr<report::ReportSpec> page_spec;
    std::vector<report::ScenarioRuns> page_runs;  ///< one entry: this scenario at its output rate

    std::string run_errors() const {
        std::string e;
        for (const RunSlot& r : runs)
            if (!r.error.empty()) e += (e.empty() ? "" : "; ") + std::string(controller_name(r.spec.kind)) + ": " + r.error;
        return e;
    }
    std::size_t frame_item(std::size_t f) const { return first_item + runs.size() + f; }
    std::size_t page_item(std::size_t p) const { return first_item + runs.size() + check->frames.size() + p; }
};

/// Frames of one view at one size (one renderer, its static layer drawn once) or one page.
struct RenderJob {
    std::size_t scenario = 0;
    std::vector<std::size_t> frames;          ///< indices into the scenario's frames
    std::optional<std::size_t> page;          ///< index into its pages
    int width = 0, height = 0;
    render::View view;
    std::unique_ptr<render::Canvas> canvas;   ///< the page, drawn beforehand
    std::string error;                        ///< a run this job needs failed
};

void simulate_all(std::vector<ScenarioState>& states, const CheckOptions& options) {
    struct Job {
        std::size_t scenario, run;
    };
    std::vector<Job> jobs;
    for (std::size_t s = 0; s < states.size(); ++s)
        for (std::size_t r = 0; r < states[s].runs.size(); ++r) jobs.push_back({s, r});
    run::Options ro;
    ro.threads = options.threads;
    ro.cancel = options.cancel;
    if (options.progress)
        ro.progress = [&](std::size_t done, std::size_t total) {
            options.progress("simulating: " + std::to_string(done) + "/" + std::to_string(total) + " runs");
        };
    run::for_each_job(
        jobs.size(),
        [&](std::size_t j) {
            ScenarioState& st = states[jobs[j].scenario];
            RunSlot& slot = st.runs[jobs[j].run];
            const ScenarioCheck& sc = *st.check;
            SimulateOptions so;
            // Frames need one trace sample per step (the video's sample grid); pages take
            // every n-th of those; metrics alone need no trace.
            so.keep_trace = !sc.frames.empty() || !sc.pages.empty();
            if (!sc.frames.empty()) so.output_rate_hz = sc.scenario.steps_per_second;
            try {
                slot.run = simulate(sc.scenario, slot.spec, so);
            } catch (const std::exception& e) {
                slot.error = e.what();  // this run's items fail; the others go on
            }
        },
        ro);
}

/// The page's report: this scenario alone, its runs at the scenario's output rate.
void prepare_page_data(ScenarioState& st, const CheckSpec& spec) {
    const ScenarioCheck& sc = *st.check;
    auto ps = std::make_unique<report::ReportSpec>();
    ps->file = spec.file;
    ps->title = "stickslip check";
    ps->scenarios.push_back({sc.file, sc.file_text, sc.scenario});
    ps->controllers.clear();
    for (const RunSlot& r : st.runs)
        if (r.spec.kind != ControllerKind::OpenLoop) ps->controllers.push_back(r.spec.kind);
    ps->pages = {report::PageKind::Scenarios};
    report::ScenarioRuns runs;
    runs.entry = &ps->scenarios.front();
    const double rate = sc.scenario.output_rate_hz;
    const long every = sc.frames.empty() ? 1 : std::lround(sc.scenario.steps_per_second / rate);
    for (const RunSlot& r : st.runs) {
        runs.specs.push_back(r.spec);
        RunResult copy;
        copy.controller = r.run.controller;
        copy.observer = r.run.observer;
        copy.metrics = r.run.metrics;
        copy.trace = decimate_trace(r.run.trace, every, rate);
        runs.runs.push_back(std::move(copy));
    }
    st.page_runs.clear();
    st.page_runs.push_back(std::move(runs));
    st.page_spec = std::move(ps);
}

std::vector<RenderJob> plan_render_jobs(std::vector<ScenarioState>& states, const CheckSpec& spec) {
    std::vector<RenderJob> jobs;
    for (std::size_t s = 0; s < states.size(); ++s) {
        ScenarioState& st = states[s];
        const ScenarioCheck& sc = *st.check;
        const std::string all_errors = st.run_errors();
        // Frames grouped by view and size, in order of first appearance.
        for (std::size_t f = 0; f < sc.frames.size(); ++f) {
            const FrameItem& fr = sc.frames[f];
            RenderJob* job = nullptr;
            for (RenderJob& j : jobs) {
                if (j.scenario != s || j.page || j.width != fr.width || j.height != fr.height) continue;
                const FrameItem& first = sc.frames[j.frames.front()];
                if (first.layout == fr.layout && first.controller == fr.controller) job = &j;
            }
            if (!job) {
                jobs.emplace_back();
                job = &jobs.back();
                job->scenario = s;
                job->width = fr.width;
                job->height = fr.height;
                job->view.scenario = &sc.scenario;
                job->view.layout = fr.layout;
                for (const RunSlot& r : st.runs) {
                    if (fr.controller && r.spec.kind != *fr.controller) continue;
                    if (!r.error.empty()) job->error = "the run of " + std::string(controller_name(r.spec.kind)) + " failed: " + r.error;
                    job->view.runs.push_back(&r.run);
                }
            }
            job->frames.push_back(f);
        }
        if (sc.pages.empty()) continue;
        if (all_errors.empty()) prepare_page_data(st, spec);
        for (std::size_t p = 0; p < sc.pages.size(); ++p) {
            RenderJob job;
            job.scenario = s;
            job.page = p;
            job.width = sc.pages[p].width;
            job.height = sc.pages[p].height;
            if (!all_errors.empty()) job.error = "a run failed: " + all_errors;
            jobs.push_back(std::move(job));
        }
    }
    // Drawn here, in a fixed order, before any job runs: text sizes enter the shared glyph
    // atlas in the same order on every run (as in the report), so the PNGs are the same bytes
    // whatever the thread count.
    for (RenderJob& job : jobs) {
        if (!job.error.empty()) continue;
        ScenarioState& st = states[job.scenario];
        const float w = static_cast<float>(job.width), h = static_cast<float>(job.height);
        if (job.page) {
            const report::ReportContext ctx{st.page_spec.get(), &st.page_runs, {}};
            job.canvas = std::make_unique<render::Canvas>(w, h);
            job.canvas->set_record_text(false);
            auto plans = report::plan_pages(ctx);
            plans.front().file = st.check->scenario.name + "/" + st.check->pages[*job.page].name;  // the footer's file
            report::draw_page(*job.canvas, ctx, plans, 0);
        } else {
            render::Canvas canvas(w, h);
            canvas.set_record_text(false);
            const FrameItem& first = st.check->frames[job.frames.front()];
            const Trace& t = job.view.runs.front()->trace;
            const render::FramePlan plan = render::plan_frame(canvas, job.view);
            render::draw_static_layer(canvas, job.view, plan);
            render::draw_dynamic_layer(canvas, job.view, plan,
                                       static_cast<std::size_t>(frame_sample(first.time_s, t.rate_hz, t.size())));
        }
    }
    return jobs;
}

void render_all(std::vector<RenderJob>& jobs, std::vector<ScenarioState>& states, std::vector<ItemWork>& items,
                ImageJudge& judge, const CheckOptions& options) {
    run::Options ro;
    ro.threads = options.threads;
    ro.cancel = options.cancel;
    if (options.progress)
        ro.progress = [&](std::size_t done, std::size_t total) {
            options.progress("rendering: " + std::to_string(done) + "/" + std::to_string(total) + " image groups");
        };
    run::for_each_job(
        jobs.size(),
        [&](std::size_t j) {
            RenderJob& job = jobs[j];
            ScenarioState& st = states[job.scenario];
            const ScenarioCheck& sc = *st.check;
            std::vector<std::pair<std::size_t, std::string>> todo;  // item index, file name
            if (job.page) todo.push_back({st.page_item(*job.page), sc.pages[*job.page].name});
            for (std::size_t f : job.frames) todo.push_back({st.frame_item(f), sc.frames[f].name});
            const auto fail_all = [&](const std::string& why) {
                for (const auto& [index, name] : todo) items[index] = judge.error(sc.scenario.name, name, job.page ? ItemKind::Page : ItemKind::Frame, why);
            };
            if (!job.error.empty()) return fail_all(job.error);
            try {
                render::FrameRenderer renderer(job.width, job.height);
                if (job.page) {
                    items[todo.front().first] = judge.judge(sc.scenario.name, todo.front().second, ItemKind::Page,
                                                           renderer.render(*job.canvas));
                    job.canvas.reset();
                    return;
                }
                render::Image image;
                for (std::size_t k = 0; k < job.frames.size(); ++k) {
                    const FrameItem& fr = sc.frames[job.frames[k]];
                    const Trace& t = job.view.runs.front()->trace;
                    renderer.render(job.view, frame_sample(fr.time_s, t.rate_hz, t.size()), image);
                    items[todo[k].first] = judge.judge(sc.scenario.name, todo[k].second, ItemKind::Frame, image);
                }
            } catch (const std::exception& e) {
                fail_all(std::string("rendering failed: ") + e.what());
            }
        },
        ro);
}

/// The scenario's baseline metrics.json: {"pid": {metrics}, ...}; null if missing, the
/// reason in `problem` if unreadable.
ordered_json read_baseline_metrics(const fs::path& file, std::string& problem) {
    std::error_code ec;
    if (!fs::exists(file, ec)) return nullptr;
    try {
        ordered_json j = ordered_json::parse(read_bytes(file));
        if (!j.is_object()) throw std::runtime_error("not a JSON object");
        return j;
    } catch (const std::exception& e) {
        problem = "cannot read the baseline " + file.string() + ": " + e.what();
        return nullptr;
    }
}

/// Metric items of one scenario; with update, its new metrics.json.
void judge_metrics(ScenarioState& st, std::vector<ItemWork>& items, const CheckOptions& options, OutDir* out,
                   const std::string& create_hint, std::vector<BaselineFile>& update_files) {
    const ScenarioCheck& sc = *st.check;
    const std::string& name = sc.scenario.name;
    const fs::path file = options.baseline / name / "metrics.json";
    std::string problem;
    const ordered_json baseline = read_baseline_metrics(file, problem);
    ordered_json all_actual = ordered_json::object(), next = ordered_json::object();
    bool any_failed = false;
    for (std::size_t r = 0; r < st.runs.size(); ++r) {
        const RunSlot& slot = st.runs[r];
        const std::string controller = controller_name(slot.spec.kind);
        ItemWork& w = items[st.first_item + r];
        w.result.scenario = name;
        w.result.name = "metrics " + controller;
        w.result.kind = ItemKind::Metrics;
        if (!slot.error.empty()) {
            w.result.figures = "simulation failed: " + slot.error;
            w.error = true;
            any_failed = true;
            continue;
        }
        const ordered_json actual = metrics_to_json(slot.run.metrics);
        all_actual[controller] = actual;
        const bool has = baseline.is_object() && baseline.contains(controller);
        MetricComparison cmp;
        if (has) cmp = compare_metrics(actual, baseline[controller], sc.metrics);
        if (options.update) {
            w.result.passed = true;
            const bool keep = has && cmp.passed();
            next[controller] = keep ? baseline[controller] : actual;
            w.result.update_note = keep ? "kept" : "written";
            w.result.figures = !has ? "new baseline" : keep ? "unchanged within tolerance" : "changed: " + cmp.summary();
            continue;
        }
        if (!problem.empty()) {
            w.result.figures = problem;
        } else if (!has) {
            w.result.missing = true;
            w.result.figures = "no baseline for " + controller + " in " + file.string() + "; create it with: " + create_hint;
        } else if (cmp.passed()) {
            w.result.passed = true;
            w.result.figures = std::to_string(cmp.compared) + " metrics within tolerance" +
                               (cmp.ignored ? " (" + std::to_string(cmp.ignored) + " ignored)" : "");
        } else {
            w.result.figures = std::to_string(cmp.changes.size()) + " of " + std::to_string(cmp.compared) +
                               " metrics changed: " + cmp.summary();
        }
        any_failed = any_failed || !w.result.passed;
    }
    if (options.update) {
        update_files.push_back({name + "/metrics.json", dump_json(next) + "\n"});
    } else if (any_failed && out && !all_actual.empty()) {
        const fs::path actual_file = out->folder(name) / "metrics-actual.json";
        write_file_atomically(actual_file, dump_json(all_actual) + "\n");
        for (std::size_t r = 0; r < st.runs.size(); ++r) {
            ItemResult& res = items[st.first_item + r].result;
            if (!res.passed) res.files.push_back(actual_file.string());
        }
    }
}

std::string shell_word(const std::string& s) {
    if (s.find_first_of(" \t'\"$\\") == std::string::npos && !s.empty()) return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

Trace decimate_trace(const Trace& t, long every, double rate_hz) {
    Trace out;
    out.rate_hz = rate_hz;
    const auto take = [&](const auto& from, auto& to) {
        for (std::size_t i = 0; i < from.size(); i += static_cast<std::size_t>(every)) to.push_back(from[i]);
    };
    for (const TraceColumn& c : kTraceColumns) take(t.*c.values, out.*c.values);
    take(t.stuck, out.stuck);
    // Per-node samples: every `every`-th block of N+1 (nodes) or N (elements) values.
    const StringTrace& st = t.string;
    out.string.elements = st.elements;
    const auto take_rows = [&](const std::vector<double>& from, std::vector<double>& to, std::size_t width) {
        for (std::size_t k = 0; k * width < from.size(); k += static_cast<std::size_t>(every))
            to.insert(to.end(), from.begin() + static_cast<long>(k * width), from.begin() + static_cast<long>((k + 1) * width));
    };
    if (st.elements > 0) {
        const std::size_t n = static_cast<std::size_t>(st.elements);
        take_rows(st.node_speed, out.string.node_speed, n + 1);
        take_rows(st.element_twist, out.string.element_twist, n);
        take_rows(st.element_torque, out.string.element_torque, n);
    }
    return out;
}

std::string update_command(const CheckSpec& spec, const fs::path& baseline) {
    return "stickslip check " + shell_word(spec.file.string()) + " --baseline " + shell_word(baseline.string()) + " --update";
}

bool draws_images(const CheckSpec& spec) {
    for (const ScenarioCheck& sc : spec.scenarios)
        if (!sc.frames.empty() || !sc.pages.empty()) return true;
    return false;
}

CheckSummary run_check(const CheckSpec& spec, const CheckOptions& options) {
    const auto t0 = Clock::now();
    check_baseline_dir(options.baseline, options.update);
    if (!options.update) check_out_dir(options.out, options.baseline);
    const std::string create_hint = update_command(spec, options.baseline);

    std::vector<ScenarioState> states(spec.scenarios.size());
    std::size_t item_count = 0;
    for (std::size_t s = 0; s < spec.scenarios.size(); ++s) {
        ScenarioState& st = states[s];
        st.check = &spec.scenarios[s];
        for (const ControllerSpec& c : st.check->scenario.controllers) st.runs.push_back({c, {}, {}});
        st.first_item = item_count;
        item_count += st.runs.size() + st.check->frames.size() + st.check->pages.size();
    }
    simulate_all(states, options);

    std::optional<OutDir> out;
    if (!options.update) out.emplace(options.out);
    std::vector<ItemWork> items(item_count);
    std::vector<BaselineFile> metric_files;
    for (ScenarioState& st : states) judge_metrics(st, items, options, out ? &*out : nullptr, create_hint, metric_files);

    std::vector<RenderJob> jobs = plan_render_jobs(states, spec);
    ImageJudge judge(options.baseline, out ? &*out : nullptr, options.update, spec.image, create_hint);
    CheckSummary summary;
    if (!jobs.empty()) summary.renderer = render::gl_info().renderer;  // GlError: nothing can be drawn
    render_all(jobs, states, items, judge, options);

    const std::string baseline_by = options.update ? "" : baseline_renderer(options.baseline);
    if (!summary.renderer.empty() && !baseline_by.empty() && baseline_by != summary.renderer)
        summary.renderer_note = "the baselines were drawn by " + baseline_by + ", this check draws with " +
                                summary.renderer + ": images may differ beyond the tolerance";
    for (ItemWork& w : items) {
        if (!w.result.passed) ++summary.failed;
        if (!w.result.passed && w.result.kind != ItemKind::Metrics && !summary.renderer_note.empty())
            w.result.figures += " (baselines drawn by " + baseline_by + ", this check by " + summary.renderer + ")";
        summary.items.push_back(w.result);
    }
    if (options.update && summary.failed == 0) {
        // Item files in item order, each scenario's metrics.json with its metric items.
        std::vector<BaselineFile> files;
        std::size_t m = 0;
        for (const ScenarioState& st : states) {
            files.push_back(metric_files.at(m++));
            for (std::size_t i = st.first_item + st.runs.size();
                 i < st.first_item + st.runs.size() + st.check->frames.size() + st.check->pages.size(); ++i)
                files.push_back(std::move(items[i].file));
        }
        replace_baseline(options.baseline, files,
                         "Baselines of stickslip check (" + spec.file.filename().string() + "). Regenerate them with\n    " +
                             create_hint + "\nand look at the changed PNGs before committing them.\n" +
                             (summary.renderer.empty() ? "" : renderer_marker_line(summary.renderer)));
    }
    summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return summary;
}

}  // namespace stickslip::check
