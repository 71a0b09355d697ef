#include "lesson/lesson_spec.hpp"

#include <algorithm>
#include <cctype>

#include "io/json_reader.hpp"
#include "sim/trace.hpp"

namespace stickslip::lesson {
namespace {

namespace fs = std::filesystem;
using json::Object;
using json::Range;
using json::Value;

using namespace lesson_limits;

/// One of `names`, or an error with a did-you-mean.
std::size_t pick(const Value& v, const std::vector<std::string>& names, std::string_view what) {
    const std::string s = v.string(64);
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == s) return i;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    const auto near = nearest_name(s, names);
    v.fail("unknown " + std::string(what) + " '" + s + "'" + (near ? "; did you mean '" + *near + "'?" : ""),
           "one of " + list);
}

std::string controller_of(Object& o) {
    const auto v = o.get("controller");
    if (!v) return {};
    return v->string(64);  // checked against the clip's runs when the lesson is planned
}

Anchor read_anchor(const Value& v) {
    Anchor a;
    a.path = v.path();
    if (v.json().is_number()) {
        a.offset_s = v.number(Range::non_negative("s"));
        return a;
    }
    if (!v.json().is_object()) v.fail("expected a time in s or an event, e.g. {\"event\": \"slip\", \"n\": 1}");
    Object o = v.object();
    o.allow_only({"event", "n", "offset_s", "controller"});
    a.event = static_cast<Event>(1 + pick(o.require("event", "an event name"), event_names(), "event"));
    const auto n = o.optional_integer("n", 1, 100000);
    if (n && !counted(a.event)) o.fail("n", "only stick, slip, lift_off and land events are counted", "leave n out");
    a.n = static_cast<int>(n.value_or(1));
    a.offset_s = o.number_or("offset_s", 0.0, Range::between(-max_offset_s, max_offset_s, "s"));
    a.controller = controller_of(o);
    o.finish();
    return a;
}

std::string text(Object& o, std::string_view key) {
    std::string s = o.string(key, max_text);
    if (s.empty()) o.fail(key, "is empty", "some text");
    return s;
}

Assertion read_assertion(const Value& v) {
    Assertion a;
    a.path = v.path();
    Object o = v.object();
    o.allow_only({"state", "quantity", "value", "tolerance", "at_least", "at_most", "at", "over", "controller"});
    const bool state = o.has("state"), quantity = o.has("quantity");
    if (state == quantity)
        o.fail(state ? "names both a state and a quantity" : "names neither a state nor a quantity",
               "\"state\": one of off_bottom, stick, slip, drilling; or \"quantity\" with \"value\" and \"tolerance\", \"at_least\" or \"at_most\"");
    if (state) {
        a.state = static_cast<BitState>(pick(o.require("state", "a state"), bit_state_names(), "state"));
        for (const char* key : {"value", "tolerance", "at_least", "at_most"})
            if (o.has(key)) o.fail(key, "belongs to a quantity, and this asserts a state", "leave it out");
    } else {
        a.quantity = assertion_quantities()[pick(o.require("quantity", "a quantity"), assertion_quantities(), "quantity")];
        a.value = o.optional_number("value", Range::any(""));
        a.at_least = o.optional_number("at_least", Range::any(""));
        a.at_most = o.optional_number("at_most", Range::any(""));
        if (a.value) {
            if (a.at_least || a.at_most) o.fail("value", "comes with a tolerance, not with bounds", "value and tolerance, or at_least / at_most");
            a.tolerance = o.number("tolerance", Range::non_negative(""));
        } else if (o.has("tolerance")) {
            o.fail("tolerance", "needs a value", "\"value\" with it");
        }
        if (!a.value && !a.at_least && !a.at_most) o.fail("needs a value and tolerance, or a bound", "\"value\" and \"tolerance\", \"at_least\" or \"at_most\"");
    }
    if (const auto at = o.get("at")) a.at = read_anchor(*at);
    if (const auto over = o.get("over")) {
        if (a.at) o.fail("over", "is for a span, and this assertion is at one time", "leave out \"over\" or \"at\"");
        a.somewhere = pick(*over, {"all", "some"}, "over") == 1;
    }
    a.controller = controller_of(o);
    o.finish();
    return a;
}

std::vector<Assertion> read_assertions(Object& o) {
    std::vector<Assertion> out;
    for (const Value& v : o.optional_array("assert", max_items).value_or(std::vector<Value>{})) out.push_back(read_assertion(v));
    return out;
}

std::vector<Caption> read_captions(Object& o) {
    std::vector<Caption> out;
    for (const Value& v : o.optional_array("captions", max_items).value_or(std::vector<Value>{})) {
        Object c = v.object();
        c.allow_only({"from", "to", "text", "assert"});
        Caption caption{read_anchor(c.require("from", "a time")), read_anchor(c.require("to", "a time")), text(c, "text"),
                        read_assertions(c), v.path()};
        out.push_back(std::move(caption));
        c.finish();
    }
    return out;
}

/// A page named by `o`: "map": a map file, or "report": a report file with "page": one of its
/// pages (the slug is checked when the report is read).
PageRef read_page_ref(Object& o, const fs::path& dir) {
    PageRef r;
    r.path = o.path();
    const bool map = o.has("map"), report = o.has("report");
    const char* expected = "\"map\": a map file, or \"report\": a report file with \"page\": one of its pages";
    if (map == report) o.fail(map ? "names both a map and a report" : "names no page", expected);
    if (map) {
        if (o.has("page")) o.fail("page", "names a report's page, and this is a map", "leave page out");
        r.map = dir / o.string("map", max_path_length);
    } else {
        r.report = dir / o.string("report", max_path_length);
        r.page = o.string("page", 64);
    }
    return r;
}

/// The scenario and controllers of a clip or a card's still.
void read_run(Object& o, Shot& s, const fs::path& dir) {
    s.run_path = o.path();
    s.scenario = dir / o.string("scenario", max_path_length);
    for (const Value& v : o.optional_array("controllers", 8).value_or(std::vector<Value>{})) s.controllers.push_back(v.string(64));
}

void read_card(Object& o, Shot& s, const fs::path& dir) {
    o.allow_only({"kind", "chapter", "title", "lines", "picture", "duration_s", "captions"});
    s.title = text(o, "title");
    for (const Value& v : o.optional_array("lines", max_lines).value_or(std::vector<Value>{})) s.lines.push_back(v.string(max_text));
    if (auto p = o.optional_object("picture")) {
        // One list of keys for both kinds of picture, so that a typo gets the nearest of all.
        p->allow_only({"map", "report", "page", "scenario", "controllers", "at"});
        const bool still = p->has("scenario");
        const std::vector<std::string> others = still ? std::vector<std::string>{"map", "report", "page"}
                                                      : std::vector<std::string>{"controllers", "at"};
        for (const std::string& key : others)
            if (p->has(key))
                p->fail(key, still ? "belongs to a page, and this picture is a frame still (it has a scenario)"
                                   : "belongs to a frame still, and this picture has no scenario",
                        still ? "leave it out" : "\"scenario\" with it, or leave it out");
        if (still) {
            read_run(*p, s, dir);
            s.still_at = read_anchor(p->require("at", "a time in s or an event of the run"));
        } else {
            s.picture = read_page_ref(*p, dir);
        }
        p->finish();
    }
    s.duration_s = o.number("duration_s", Range::positive("s").at_most(max_shot_s));
    if (s.chapter.empty()) s.chapter = s.title;
}

/// A callout: "part" a rig part (or, the older form, a trace pointed at where it was at
/// "from"), or "trace" with an optional "at".
Callout read_callout(const Value& v) {
    Object c = v.object();
    c.allow_only({"from", "to", "part", "trace", "at", "element", "controller", "label"});
    Callout k;
    k.from = read_anchor(c.require("from", "a time"));
    k.to = read_anchor(c.require("to", "a time"));
    const bool part = c.has("part"), trace = c.has("trace");
    if (part == trace)
        c.fail(part ? "names both a part and a trace" : "names nothing to point at",
               "\"part\": bit, top_drive or pipe; or \"trace\": omega_b, omega_r, T_m or T_f");
    if (part) {
        k.part = static_cast<Part>(pick(c.require("part", "a part of the rig"), part_names(), "part"));
        if (is_trace(k.part)) {
            // The older form: a trace named as a part pointed at where it was at "from".
            if (c.has("at")) c.fail("at", "belongs to a trace", "\"trace\" instead of \"part\"");
            k.at = k.from;
        }
    } else {
        const std::vector<std::string> traces(part_names().begin() + static_cast<long>(Part::BitSpeed), part_names().end());
        k.part = static_cast<Part>(static_cast<std::size_t>(Part::BitSpeed) +
                                   pick(c.require("trace", "a trace"), traces, "trace"));
        if (const auto a = c.get("at")) k.at = read_anchor(*a);
    }
    if (part && !is_trace(k.part) && c.has("at")) c.fail("at", "belongs to a trace; a rig part is pointed at where it is drawn", "leave at out");
    k.element = static_cast<int>(c.optional_integer("element", 1, 100000).value_or(0));
    if (k.element && k.part != Part::Pipe) c.fail("element", "only a pipe callout names an element", "part \"pipe\"");
    k.controller = controller_of(c);
    k.label = text(c, "label");
    k.path = v.path();
    c.finish();
    return k;
}

void read_clip(Object& o, Shot& s, const fs::path& dir) {
    o.allow_only({"kind", "chapter", "scenario", "controllers", "view", "from", "to", "time_axis", "speed", "slow", "freezes",
                  "captions", "callouts"});
    read_run(o, s, dir);
    if (const auto v = o.get("view")) s.view = static_cast<Shot::View>(pick(*v, clip_view_names(), "view"));
    if (const auto v = o.get("from")) s.from = read_anchor(*v);
    if (const auto v = o.get("to")) s.to = read_anchor(*v);
    if (const auto v = o.get("time_axis")) s.whole_run_axis = pick(*v, {"window", "run"}, "time axis") == 1;
    s.speed = o.number_or("speed", 1.0, Range::positive("simulated s per video s").at_most(max_speed));
    for (const Value& v : o.optional_array("slow", max_items).value_or(std::vector<Value>{})) {
        Object w = v.object();
        w.allow_only({"from", "to", "speed"});
        s.slow.push_back({read_anchor(w.require("from", "a time")), read_anchor(w.require("to", "a time")),
                          w.number("speed", Range::positive("simulated s per video s").at_most(max_speed)), v.path()});
        w.finish();
    }
    for (const Value& v : o.optional_array("freezes", max_items).value_or(std::vector<Value>{})) {
        Object f = v.object();
        f.allow_only({"at", "duration_s", "caption", "assert"});
        Freeze z;
        z.at = read_anchor(f.require("at", "a time"));
        z.duration_s = f.number("duration_s", Range::positive("s").at_most(max_freeze_s));
        if (f.has("caption")) z.caption = text(f, "caption");
        z.asserts = read_assertions(f);
        for (const Assertion& a : z.asserts)
            if (a.at || a.somewhere) json::fail_at(f.file(), a.path, "a freeze's assertion is about its frame", "leave out \"at\" and \"over\"");
        z.path = v.path();
        s.freezes.push_back(z);
        f.finish();
    }
    for (const Value& v : o.optional_array("callouts", max_items).value_or(std::vector<Value>{})) {
        s.callouts.push_back(read_callout(v));
    }
}

/// A page's callout: a map cell, shown once the page is at rest at the zoom's end.
Callout read_page_callout(const Value& v, const Shot& shot) {
    Object c = v.object();
    c.allow_only({"from", "to", "cell", "label"});
    Callout k;
    k.path = v.path();
    const Range shot_time = Range::non_negative("s").at_most(shot.duration_s);
    k.from.offset_s = c.number("from", shot_time);
    k.from.path = k.path + ".from";
    k.to.offset_s = c.number("to", shot_time);
    k.to.path = k.path + ".to";
    if (!(k.to.offset_s > k.from.offset_s)) c.fail("to", "is not after from", "a time in s from the shot's start, after from");
    if (shot.zoom && k.from.offset_s < shot.zoom->to_s - 1e-9)
        c.fail("from", "is before the zoom ends (" + shortest_number(shot.zoom->to_s) + " s): the cell is still moving",
               "from >= the zoom's to_s");
    Object cell = c.object("cell");
    cell.allow_only({"controller", "x", "y"});
    CellRef r;
    r.controller = cell.string("controller", 64);
    r.x = cell.number("x", Range::any(""));
    r.y = cell.number_or("y", 0.0, Range::any(""));
    cell.finish();
    k.cell = r;
    k.label = text(c, "label");
    c.finish();
    return k;
}

void read_page(Object& o, Shot& s, const fs::path& dir) {
    o.allow_only({"kind", "chapter", "map", "report", "page", "duration_s", "zoom", "captions", "callouts"});
    s.page = read_page_ref(o, dir);
    s.duration_s = o.number("duration_s", Range::positive("s").at_most(max_shot_s));
    if (auto z = o.optional_object("zoom")) {
        z->allow_only({"center", "scale", "region", "from_s", "to_s"});
        Zoom zoom;
        if (z->has("region")) {
            for (const char* key : {"center", "scale"})
                if (z->has(key)) z->fail(key, "comes from the region when a zoom has one", "leave it out, or the region");
            const auto r = z->array("region", 4);
            if (r.size() != 4) z->fail("region", "needs four numbers", "[x0, y0, x1, y1] as fractions of the page, 0 to 1");
            for (const Value& v : r) zoom.region.push_back(v.number(Range::between(0, 1, "")));
            if (!(zoom.region[2] > zoom.region[0]) || !(zoom.region[3] > zoom.region[1]))
                z->fail("region", "must have x1 > x0 and y1 > y0", "[x0, y0, x1, y1], the top left corner first");
            zoom.center_x = 0.5 * (zoom.region[0] + zoom.region[2]);
            zoom.center_y = 0.5 * (zoom.region[1] + zoom.region[3]);
            // The region whole, with a margin of 4 % of the frame.
            zoom.scale = 0.96 / std::max(zoom.region[2] - zoom.region[0], zoom.region[3] - zoom.region[1]);
            if (zoom.scale > 8) z->fail("region", "is too small: it would be magnified more than 8x", "a larger region");
            zoom.scale = std::max(zoom.scale, 1.0);
        } else {
            const auto c = z->array("center", 2);
            if (c.size() != 2) z->fail("center", "needs two numbers", "[x, y] as fractions of the page, 0 to 1");
            zoom.center_x = c[0].number(Range::between(0, 1, ""));
            zoom.center_y = c[1].number(Range::between(0, 1, ""));
            zoom.scale = z->number("scale", Range::between(1, 8, "x"));
        }
        zoom.from_s = z->number_or("from_s", 0.0, Range::non_negative("s"));
        zoom.to_s = z->number_or("to_s", s.duration_s, Range::non_negative("s"));
        if (!(zoom.to_s > zoom.from_s) || zoom.to_s > s.duration_s)
            z->fail("to_s", "must be after from_s and within the shot (" + shortest_number(s.duration_s) + " s)", "");
        s.zoom = zoom;
        z->finish();
    }
    for (const Value& v : o.optional_array("callouts", max_items).value_or(std::vector<Value>{}))
        s.callouts.push_back(read_page_callout(v, s));
}

Lesson read(const json::Document& doc, const fs::path& file) {
    Lesson l;
    l.file = file.string();
    Object root = doc.root();
    root.allow_only({"$schema", "title", "fade_s", "shots"});
    root.optional_string("$schema");  // for editors (docs/schemas.md)
    l.title = root.string("title", max_text);
    l.fade_s = root.number_or("fade_s", 0.5, Range::between(0, 2, "s"));
    const fs::path dir = file.parent_path();
    const auto shots = root.array("shots", max_shots);
    if (shots.empty()) root.fail("shots", "is empty", "at least one shot");
    for (const Value& v : shots) {
        Object o = v.object();
        Shot s;
        s.path = v.path();
        s.kind = static_cast<Shot::Kind>(pick(o.require("kind", "card, clip or page"), shot_kind_names(), "shot kind"));
        if (const auto c = o.optional_string("chapter", max_text)) s.chapter = *c;
        switch (s.kind) {
            case Shot::Kind::Card: read_card(o, s, dir); break;
            case Shot::Kind::Clip: read_clip(o, s, dir); break;
            case Shot::Kind::Page: read_page(o, s, dir); break;
        }
        s.captions = read_captions(o);
        o.finish();
        l.shots.push_back(std::move(s));
    }
    root.finish();
    return l;
}

}  // namespace

const std::vector<std::string>& clip_view_names() {
    static const std::vector<std::string> names = {"run", "wave"};
    return names;
}

const std::vector<std::string>& shot_kind_names() {
    static const std::vector<std::string> names = {"card", "clip", "page"};
    return names;
}

const std::vector<std::string>& event_names() {
    static const std::vector<std::string> names = {"stick", "slip", "reach_ref", "peak_bit_speed", "tag_bottom", "lift_off", "land"};
    return names;
}

const char* event_name(Event e) { return e == Event::Time ? "time" : event_names()[static_cast<std::size_t>(e) - 1].c_str(); }

const std::vector<std::string>& part_names() {
    static const std::vector<std::string> names = {"bit", "top_drive", "pipe", "omega_b", "omega_r", "T_m", "T_f"};
    return names;
}

const std::vector<std::string>& assertion_quantities() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const TraceColumn& c : kTraceColumns)
            if (std::string_view(c.name) != "t_s") out.emplace_back(c.name);
        out.emplace_back("W_ob");
        return out;
    }();
    return names;
}

int caption_words(const std::string& text) {
    int words = 0;
    bool counted = false;  // the piece so far has been counted
    for (const char ch : text) {
        const auto b = static_cast<unsigned char>(ch);
        if (b == ' ' || b == '\t' || b == '\n' || b == '\r') {
            counted = false;
            continue;
        }
        // A letter or a digit, or the lead byte of a two-byte UTF-8 letter (Latin, Greek: ω);
        // not a dash or an arrow (three-byte punctuation and symbols).
        const bool letter = std::isalnum(b) || (b >= 0xC3 && b <= 0xDF);
        if (letter && !counted) {
            ++words;
            counted = true;
        }
    }
    return words;
}

Lesson load_lesson(const fs::path& file) { return read(json::Document::load(file), file); }

Lesson parse_lesson(const std::string& text, const fs::path& file) {
    return read(json::Document::parse(text, file.string()), file);
}

}  // namespace stickslip::lesson
