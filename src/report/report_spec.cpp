#include "report/report_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "base/input_error.hpp"
#include "base/input_file.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_json.hpp"
#include "io/user_controller_json.hpp"
#include "map/map_run.hpp"
#include "render/frame_size.hpp"
#include "sim/controller_registry.hpp"
#include "video/mp4_writer.hpp"

namespace stickslip::report {
namespace {

namespace fs = std::filesystem;
using json::Object;
using json::Range;
using json::Value;
namespace lim = report_limits;

constexpr PageKind kAllPages[] = {PageKind::Cover,  PageKind::Scenarios, PageKind::Summary, PageKind::Maps,
                                  PageKind::Claims, PageKind::Observer,  PageKind::BitLaw};
// Without "pages": the paper's six (the bit-law page is asked for by name: it has something to
// say only when the scenarios include a bit that cuts rock).
constexpr PageKind kDefaultPages[] = {PageKind::Cover,  PageKind::Scenarios, PageKind::Summary,
                                      PageKind::Maps,   PageKind::Claims,    PageKind::Observer};

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
}

std::string one_line(Object& obj, const std::string& key, std::size_t max_length) {
    std::string s = obj.string(key, max_length);
    for (const unsigned char ch : s)
        if (ch < 0x20 || ch == 0x7f) obj.fail(key, "the text contains a control character", "a single line of text");
    return s;
}

/// A name from a fixed list, refused with the nearest one as a hint.
std::string pick(const Value& v, const std::vector<std::string>& allowed, std::string_view what) {
    const std::string s = v.string(64);
    if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return s;
    std::string msg = "unknown " + std::string(what) + " " + json::Json(s).dump(-1, ' ', true, json::Json::error_handler_t::replace);
    if (const auto near = nearest_name(s, allowed)) msg += "; did you mean '" + *near + "'?";
    v.fail(msg, "one of: " + join(allowed));
}

void read_scenarios(Object& root, const fs::path& base_dir, ReportSpec& spec) {
    const auto items = root.array("scenarios", lim::max_scenarios);
    if (items.empty())
        root.fail("scenarios", "the list is empty",
                  "1 to " + std::to_string(lim::max_scenarios) + " scenario file paths, relative to the report file");
    for (const Value& item : items) {
        ScenarioEntry e;
        e.file_text = item.string(lim::max_path_length);
        if (e.file_text.empty()) item.fail("the path is empty", "a scenario file path, relative to the report file");
        const fs::path p(e.file_text);
        e.file = p.is_absolute() ? p : (base_dir / p).lexically_normal();
        if (const auto problem = input_file_problem(e.file))
            item.fail("no scenario file " + e.file.string() + " (" + *problem + ")",
                      "a scenario file path, relative to the report file");
        try {
            e.scenario = load_scenario(e.file, {.announce_plugins = false});  // those compared: read_controllers
        } catch (const InputError& err) {
            item.fail(std::string("bad scenario: ") + err.what());
        }
        for (const ScenarioEntry& other : spec.scenarios)
            if (other.scenario.name == e.scenario.name)
                item.fail("scenario name '" + e.scenario.name + "' is also the name of " + other.file_text,
                          "scenarios with distinct names (they name the output files)");
        spec.scenarios.push_back(std::move(e));
    }
}

void read_controllers(Object& root, ReportSpec& spec) {
    // The built-in closed-loop names, and the user controllers (plugins) the scenarios name.
    std::vector<std::string> closed = closed_loop_controller_names();
    std::vector<ControllerKind> kinds = closed_loop_controllers();
    for (const ScenarioEntry& e : spec.scenarios)
        for (const ControllerSpec& c : e.scenario.controllers)
            if (is_user_controller(c.kind) && std::find(closed.begin(), closed.end(), controller_name(c.kind)) == closed.end()) {
                closed.emplace_back(controller_name(c.kind));
                kinds.push_back(c.kind);
            }
    const auto items = root.optional_array("controllers", lim::max_controllers);
    if (!items) {
        // Without a list, a report compares the paper's four.
        spec.controllers = {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid};
    } else {
        if (items->empty()) root.fail("controllers", "the list is empty", "1 to " + std::to_string(lim::max_controllers) + " of: " + join(closed));
        for (const Value& item : *items) {
            const std::string name = pick(item, closed, "controller");
            const ControllerKind kind = kinds[static_cast<std::size_t>(std::find(closed.begin(), closed.end(), name) - closed.begin())];
            if (std::find(spec.controllers.begin(), spec.controllers.end(), kind) != spec.controllers.end())
                item.fail(std::string("controller '") + controller_name(kind) + "' is listed twice", "each controller once");
            spec.controllers.push_back(kind);
        }
    }
    // Every closed-loop scenario needs gains for every compared controller.
    for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
        const Scenario& s = spec.scenarios[i].scenario;
        if (s.drive.open_loop) continue;
        for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
            const ControllerKind kind = spec.controllers[c];
            const bool has = std::any_of(s.controllers.begin(), s.controllers.end(),
                                         [&](const ControllerSpec& cs) { return cs.kind == kind; });
            if (!has)
                json::fail_at(spec.file.string(), items ? "$.controllers[" + std::to_string(c) + "]" : "$.scenarios[" + std::to_string(i) + "]",
                              std::string("scenario ") + spec.scenarios[i].file_text + " has no gains for '" +
                                  controller_name(kind) + "'",
                              "every closed-loop scenario to list every compared controller under \"controllers\"");
        }
    }
    // The plugins the report runs, not every one its scenarios name.
    for (const ScenarioEntry& e : spec.scenarios) {
        std::vector<ControllerSpec> compared;
        for (const ControllerSpec& c : e.scenario.controllers)
            if (std::find(spec.controllers.begin(), spec.controllers.end(), c.kind) != spec.controllers.end())
                compared.push_back(c);
        announce_plugins(compared);
    }
}

void read_pages(Object& root, ReportSpec& spec) {
    const auto items = root.optional_array("pages", std::size(kAllPages));
    if (!items) {
        spec.pages.assign(std::begin(kDefaultPages), std::end(kDefaultPages));
        return;
    }
    if (items->empty()) root.fail("pages", "the list is empty", "1 or more of: " + join(page_names()));
    for (const Value& item : *items) {
        const std::string name = pick(item, page_names(), "page");
        PageKind kind = PageKind::Cover;
        for (PageKind k : kAllPages)
            if (name == page_name(k)) kind = k;
        if (std::find(spec.pages.begin(), spec.pages.end(), kind) != spec.pages.end())
            item.fail("page '" + name + "' is listed twice", "each page once");
        spec.pages.push_back(kind);
    }
}

void read_observer(Object& root, ReportSpec& spec) {
    std::vector<std::string> closed_names;
    for (const auto& e : spec.scenarios)
        if (!e.scenario.drive.open_loop) closed_names.push_back(e.scenario.name);
    std::vector<std::string> controller_list;
    for (ControllerKind k : spec.controllers) controller_list.emplace_back(controller_name(k));
    spec.observer_controller = spec.controllers.back();
    if (!closed_names.empty()) spec.observer_scenario = closed_names.front();
    auto obj = root.optional_object("observer");
    if (!obj) return;
    obj->allow_only({"scenario", "controller"});
    if (auto v = obj->get("scenario")) {
        if (closed_names.empty()) v->fail("the report has no closed-loop scenario", "a closed-loop scenario's name");
        spec.observer_scenario = pick(*v, closed_names, "closed-loop scenario");
    }
    if (auto v = obj->get("controller")) {
        const std::string name = pick(*v, controller_list, "controller");
        for (ControllerKind k : spec.controllers)
            if (name == controller_name(k)) spec.observer_controller = k;
    }
}

void read_video(Object& root, ReportSpec& spec) {
    VideoSettings& v = spec.video;
    auto obj = root.optional_object("video");
    if (obj) {
        obj->allow_only({"enabled", "width", "height", "fps", "speed", "crf", "preset", "threads"});
        v.enabled = obj->optional_boolean("enabled").value_or(v.enabled);
        v.width = static_cast<int>(obj->optional_integer("width", render::kMinFrameSize, render::kMaxFrameSize, "px").value_or(v.width));
        v.height = static_cast<int>(obj->optional_integer("height", render::kMinFrameSize, render::kMaxFrameSize, "px").value_or(v.height));
        v.fps = static_cast<int>(obj->optional_integer("fps", 1, lim::max_fps, "frames/s").value_or(v.fps));
        v.speed = obj->number_or("speed", v.speed, Range::positive("simulated s per video s").at_most(lim::max_speed));
        v.crf = static_cast<int>(obj->optional_integer("crf", 0, 51).value_or(v.crf));
        v.preset = obj->optional_string("preset", 32).value_or(v.preset);
        v.threads = static_cast<int>(obj->optional_integer("threads", 0, 64).value_or(v.threads));
        const auto path = [&](const char* key) { return obj->has(key) ? obj->path_of(key) : obj->path(); };
        for (const char* key : {"width", "height"}) {
            const int n = key[0] == 'w' ? v.width : v.height;
            if (n % 2 != 0)
                json::fail_at(spec.file.string(), path(key), std::string(key) + " " + std::to_string(n) + " is odd",
                              "an even number of pixels (H.264 4:2:0)");
        }
        try {
            render::check_frame_size(v.width, v.height);
            video::Mp4Writer::validate(encoder_settings(v));
        } catch (const InputError& e) {  // frame size or encoder settings: add the file and path
            json::fail_at(spec.file.string(), obj->path(), std::string("video settings refused: ") + e.what());
        }
    }
    if (!v.enabled) return;
    // Integer time (DESIGN §4): a frame falls on a trace sample.
    for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
        const Scenario& s = spec.scenarios[i].scenario;
        const double per_frame = v.speed * s.output_rate_hz / v.fps;
        if (per_frame < 1.0 - 1e-9 || std::abs(per_frame - std::round(per_frame)) > 1e-9 * per_frame) {
            const std::string where = !obj                 ? std::string("$.video")
                                      : obj->has("speed") ? obj->path_of("speed")
                                      : obj->has("fps")   ? obj->path_of("fps")
                                                          : obj->path();
            char per[32];
            std::snprintf(per, sizeof per, "%.4g", per_frame);
            json::fail_at(spec.file.string(), where,
                          "speed " + shortest_number(v.speed) + " x output rate " + shortest_number(s.output_rate_hz) +
                              " Hz of " + spec.scenarios[i].file_text + " / fps " + std::to_string(v.fps) + " = " + per +
                              " trace samples per frame",
                          "a whole number >= 1 of samples per frame, e.g. speed = n x fps / rate_hz");
        }
        const double frames = std::floor(s.duration_s * s.output_rate_hz / std::round(per_frame) + 1e-9) + 1;
        if (frames > lim::max_video_frames)
            json::fail_at(spec.file.string(), obj ? obj->path() : "$", spec.scenarios[i].file_text + " would need " +
                          shortest_number(frames) + " video frames",
                          "at most " + shortest_number(lim::max_video_frames) + " frames per video (raise speed)");
    }
}

/// "maps": each a map file path, or {"map": path, "protocol": "joint" | "design-point"}.
void read_maps(Object& root, const fs::path& base_dir, ReportSpec& spec) {
    const auto items = root.optional_array("maps", lim::max_maps);
    if (!items) return;
    for (const Value& item : *items) {
        MapEntry e;
        if (item.json().is_object()) {
            Object o = item.object();
            e.file_text = o.string("map", lim::max_path_length);
            if (auto p = o.get("protocol")) e.protocol = pick(*p, gain_protocols(), "gain protocol");
            o.finish();
        } else {
            e.file_text = item.string(lim::max_path_length);
        }
        const fs::path p(e.file_text);
        const fs::path file = p.is_absolute() ? p : (base_dir / p).lexically_normal();
        if (const auto problem = input_file_problem(file))
            item.fail("no map file " + e.file_text + " (" + *problem + ")", "a map file path, relative to the report file");
        try {
            e.spec = map::load_map(file);
        } catch (const InputError& err) {  // name the report file and path too, as for scenarios
            item.fail(std::string("bad map: ") + err.what());
        }
        // An envelope map's robust claims compare the controllers sample by sample.
        e.spec.keep_sample_verdicts = !e.protocol.empty() && e.spec.uncertainty.has_value();
        if (!e.protocol.empty())
            for (const char* key : {"drive.omega_ref", "plant.W_ob"}) {
                const int a = map::find_axis(e.spec, key);
                if (a < 0 || e.spec.axes[a].log)
                    item.fail("map " + e.file_text + " has no linear " + key + " axis",
                              "an envelope map (drive.omega_ref x plant.W_ob, linear) for a gain protocol's claims C3e/C4e");
            }
        for (const MapEntry& other : spec.maps)
            if (other.spec.name == e.spec.name)
                item.fail("a second map named '" + e.spec.name + "'", "map files with distinct names (they name the output files)");
        spec.maps.push_back(std::move(e));
    }
}

void read_lessons(Object& root, const fs::path& base_dir, ReportSpec& spec) {
    const auto list = root.optional_array("lessons", lim::max_lessons);
    if (!list) return;
    for (const Value& v : *list) {
        const fs::path file = base_dir / v.string();
        if (const auto problem = input_file_problem(file))
            v.fail("no such lesson file " + file.string() + " (" + *problem + ")", "a lesson file (JSON)");
        lesson::Lesson l = lesson::load_lesson(file);
        for (const lesson::Lesson& other : spec.lessons)
            if (fs::path(other.file).stem() == file.stem())
                v.fail("a second lesson named '" + file.stem().string() + "'", "lesson files with different names");
        spec.lessons.push_back(std::move(l));
    }
}

ReportSpec read_report(const json::Document& doc, const fs::path& base_dir) {
    ReportSpec spec;
    spec.file = doc.file();
    Object root = doc.root();
    root.optional_string("$schema");  // for editors (docs/schemas.md); ignored
    root.allow_only({"title", "subtitle", "scenarios", "controllers", "pages", "observer", "video", "maps", "lessons"});
    if (root.has("title")) spec.title = one_line(root, "title", lim::max_title_length);
    if (root.has("subtitle")) spec.subtitle = one_line(root, "subtitle", lim::max_subtitle_length);
    read_scenarios(root, base_dir, spec);
    read_controllers(root, spec);
    read_pages(root, spec);
    read_observer(root, spec);
    read_video(root, spec);
    read_maps(root, base_dir, spec);
    read_lessons(root, base_dir, spec);
    root.finish();
    return spec;
}

}  // namespace

const char* page_name(PageKind kind) {
    switch (kind) {
        case PageKind::Cover: return "cover";
        case PageKind::Scenarios: return "scenarios";
        case PageKind::Summary: return "summary";
        case PageKind::Maps: return "maps";
        case PageKind::Claims: return "claims";
        case PageKind::Observer: return "observer";
        case PageKind::BitLaw: return "bit-law";
    }
    return "?";
}

const std::vector<std::string>& page_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (PageKind k : kAllPages) n.emplace_back(page_name(k));
        return n;
    }();
    return names;
}

ReportSpec load_report(const fs::path& file) {
    const json::Document doc = json::Document::load(file);
    return read_report(doc, file.parent_path().empty() ? fs::path(".") : file.parent_path());
}

ReportSpec parse_report(std::string_view text, std::string_view file_name, const fs::path& base_dir) {
    const json::Document doc = json::Document::parse(text, file_name);
    return read_report(doc, base_dir);
}

video::Mp4Writer::Settings encoder_settings(const VideoSettings& video) {
    video::Mp4Writer::Settings s;
    s.width = video.width;
    s.height = video.height;
    s.fps = video.fps;
    s.crf = video.crf;
    s.preset = video.preset;
    s.threads = video.threads;
    return s;
}

render::VideoTiming video_timing(const VideoSettings& video) { return {video.fps, video.speed}; }

int video_frame_count(const VideoSettings& video, const Scenario& scenario) {
    return video_timing(video).frame_count(scenario.duration_s);
}

}  // namespace stickslip::report
