// Lesson files (docs/lessons.md): the keys of lesson/lesson_spec.cpp, with its limits, shot
// kinds, event and part names.
#include "lesson/lesson_spec.hpp"
#include "schema/schemas.hpp"

namespace stickslip::schema {
namespace {

using json::Range;

using namespace lesson::lesson_limits;
constexpr int kMaxCount = 100000;  // n of an event, element of a pipe

Json text(std::string_view what) { return string(what, max_text, 1); }

/// A time: s, or an event of a run plus an offset (read_anchor).
Json anchor(std::string_view what) {
    Json event = ObjectSchema("An event of a run")
                     .required("event", name_of("The event", lesson::event_names()))
                     .key("n", with_default(integer("Which one (stick, slip, lift_off and land only)", 1, kMaxCount), 1))
                     .key("offset_s", with_default(number("After the event", Range::between(-max_offset_s, max_offset_s, "s")), 0))
                     .key("controller", string("The run whose event it is (default: the first)", 64))
                     .rule("if", {{"required", {"n"}}})
                     .rule("then", {{"properties", {{"event", {{"enum", {"stick", "slip", "lift_off", "land"}}}}}}})
                     .build();
    return {{"description", std::string(what) + ": a time in s or an event, e.g. {\"event\": \"slip\", \"n\": 1}"},
            {"anyOf", Json::array({number("A time", Range::non_negative("s")), event})}};
}

/// Facts a caption states about the run, checked against it (read_assertion).
Json assertions() {
    Json state = {{"required", {"state"}},
                  {"not", {{"anyOf", {{{"required", {"quantity"}}}, {{"required", {"value"}}}, {{"required", {"tolerance"}}},
                                      {{"required", {"at_least"}}}, {{"required", {"at_most"}}}}}}}};
    Json value = {{"required", {"quantity", "value", "tolerance"}},
                  {"not", {{"anyOf", {{{"required", {"state"}}}, {{"required", {"at_least"}}}, {{"required", {"at_most"}}}}}}}};
    Json bound = {{"required", {"quantity"}},
                  {"anyOf", {{{"required", {"at_least"}}}, {{"required", {"at_most"}}}}},
                  {"not", {{"anyOf", {{{"required", {"state"}}}, {{"required", {"value"}}}, {{"required", {"tolerance"}}}}}}}};
    Json a = ObjectSchema("A fact about the run under the caption: the bit's state, or a value within a tolerance or bounds")
                 .key("state", name_of("The bit's state, as the badge shows it", bit_state_names()))
                 .key("quantity", name_of("A trace column (SI units) or W_ob, the scenario's weight on bit", lesson::assertion_quantities()))
                 .key("value", number("The value", Range::any("")))
                 .key("tolerance", number("How far from the value it may be", Range::non_negative("")))
                 .key("at_least", number("A lower bound", Range::any("")))
                 .key("at_most", number("An upper bound", Range::any("")))
                 .key("at", anchor("At this time (default: over the caption's span)"))
                 .key("over", with_default(name_of("Over the span: at every sample (all) or at some (some)", {"all", "some"}), "all"))
                 .key("controller", string("The run (default: every run of the clip)", 64))
                 .build();
    a["oneOf"] = Json::array({state, value, bound});
    return array("Assertions checked against the run when the lesson is planned (clips only)", a, max_items);
}

Json captions() {
    return array("Lower-third captions; they may not overlap or run past the shot",
                 ObjectSchema("A caption over [from, to]")
                     .required("from", anchor("Start"))
                     .required("to", anchor("End"))
                     .required("text", text("The caption"))
                     .key("assert", assertions())
                     .build(),
                 max_items);
}

void run_keys(ObjectSchema& o, std::string_view what) {
    o.required("scenario", string(std::string(what) + ": a scenario file, relative to this file", max_path_length));
    o.key("controllers", array("Its controllers to show: one (single view), two (compare) or more (quad); default all",
                               string("A controller of the scenario", 64), 8));
}

/// "map": a map file, or "report" with "page": a report file's page (read_page_ref).
Json page_ref_rule() {
    return Json::array({{{"required", {"map"}}, {"not", {{"anyOf", {{{"required", {"report"}}}, {{"required", {"page"}}}}}}}},
                        {{"required", {"report", "page"}}, {"not", {{"required", {"map"}}}}}});
}

void page_ref_keys(ObjectSchema& o) {
    o.key("map", string("A map file, relative to this file: its page", max_path_length));
    o.key("report", string("A report file, relative to this file, with \"page\"", max_path_length));
    o.key("page", string("One of the report's pages: cover, a scenario's name, summary, map-NAME, claims, observer", 64));
}

Json card() {
    ObjectSchema picture("Beside the text: a page ({\"map\"} or {\"report\", \"page\"}) or a frame still "
                         "({\"scenario\", \"controllers\", \"at\"})");
    page_ref_keys(picture);
    run_keys(picture, "A frame still");
    picture.key("at", anchor("The still's time"));
    Json still = {{"required", {"scenario", "at"}},
                  {"not", {{"anyOf", {{{"required", {"map"}}}, {{"required", {"report"}}}, {{"required", {"page"}}}}}}}};
    Json page = {{"not", {{"anyOf", {{{"required", {"scenario"}}}, {{"required", {"controllers"}}}, {{"required", {"at"}}}}}}},
                 {"oneOf", page_ref_rule()}};
    Json p = picture.build();
    p.erase("required");
    p["oneOf"] = Json::array({still, page});
    return ObjectSchema("A card: a title and lines")
        .required("kind", {{"const", "card"}})
        .key("chapter", string("Chapter title (default: the title)", max_text))
        .required("title", text("The title"))
        .key("lines", array("Up to six lines", string("A line", max_text), max_lines))
        .key("picture", p)
        .required("duration_s", number("How long", Range::positive("s").at_most(max_shot_s)))
        .key("captions", captions())
        .build();
}

Json clip() {
    ObjectSchema o("A clip of a scenario's runs");
    o.required("kind", {{"const", "clip"}});
    o.key("chapter", string("Chapter title (default: the scenario's title)", max_text));
    run_keys(o, "The clip's runs");
    o.key("view", with_default(name_of("What the clip shows: the run's frames, or a string run's break-away wave "
                                       "(one controller, a slip in the window; no callouts)",
                                       lesson::clip_view_names()),
                               "run"));
    o.key("from", anchor("Start of the window shown (default 0)"));
    o.key("to", anchor("End of the window shown (default: the run's end)"));
    o.key("time_axis", with_default(name_of("The plots' time axis: the clip's window (with a margin) or the whole run",
                                            {"window", "run"}),
                                    "window"));
    o.key("speed", with_default(number("Simulated seconds per video second", Range::positive("s/s").at_most(max_speed)), 1));
    o.key("slow", array("Spans at their own speed; they may touch, not overlap",
                        ObjectSchema("A span")
                            .required("from", anchor("Start"))
                            .required("to", anchor("End"))
                            .required("speed", number("Its speed", Range::positive("s/s").at_most(max_speed)))
                            .build(),
                        max_items));
    o.key("freezes", array("Frames held, marked PAUSED",
                           ObjectSchema("A freeze")
                               .required("at", anchor("The frame"))
                               .required("duration_s", number("Held for", Range::positive("s").at_most(max_freeze_s)))
                               .key("caption", text("A caption"))
                               .key("assert", assertions())
                               .build(),
                           max_items));
    o.key("captions", captions());
    const std::vector<std::string> traces(lesson::part_names().begin() + static_cast<long>(lesson::Part::BitSpeed),
                                          lesson::part_names().end());
    o.key("callouts", array("Arrows and labels on what the view shows, placed by the tool where they cover nothing",
                            ObjectSchema("A callout over [from, to]: a part of the rig, or a trace")
                                .required("from", anchor("Start"))
                                .required("to", anchor("End"))
                                .key("part", name_of("A part of the rig (omega_b ... T_f: the older form of a trace "
                                                     "with at = from)",
                                                     lesson::part_names()))
                                .key("trace", name_of("A trace on its plot", traces))
                                .key("at", anchor("A trace's point the arrow ends on (drawn by from); without it the "
                                                  "trace's head as the clip plays"))
                                .key("element", integer("A string's pipe element (part pipe only)", 1, kMaxCount))
                                .key("controller", string("The tile (default: the first)", 64))
                                .required("label", text("The label"))
                                .rule("oneOf", Json::array({{{"required", {"part"}}}, {{"required", {"trace"}}}}))
                                .rule("if", {{"required", {"element"}}})
                                .rule("then", {{"properties", {{"part", {{"const", "pipe"}}}}}})
                                .build(),
                            max_items));
    return o.build();
}

Json page() {
    ObjectSchema o("A map's or a report's page, with an optional zoom");
    o.required("kind", {{"const", "page"}});
    o.key("chapter", string("Chapter title", max_text));
    page_ref_keys(o);
    o.required("duration_s", number("How long", Range::positive("s").at_most(max_shot_s)));
    const Json fraction = number("A fraction of the page", Range::between(0, 1, ""));
    o.key("zoom", ObjectSchema("A slow zoom from the whole page to `scale` around `center`, or onto `region`")
                      .key("center", {{"type", "array"},
                                      {"description", "[x, y], fractions of the page"},
                                      {"prefixItems", {number("x", Range::between(0, 1, "")), number("y", Range::between(0, 1, ""))}},
                                      {"minItems", 2},
                                      {"maxItems", 2}})
                      .key("scale", number("Magnification at the end", Range::between(1, 8, "")))
                      .key("region", {{"type", "array"},
                                      {"description", "[x0, y0, x1, y1], fractions of the page: shown whole at the end, the rest "
                                                      "faded out (instead of center and scale)"},
                                      {"items", fraction},
                                      {"minItems", 4},
                                      {"maxItems", 4}})
                      .rule("oneOf", Json::array({{{"required", {"center", "scale"}}, {"not", {{"required", {"region"}}}}},
                                                  {{"required", {"region"}}, {"not", {{"anyOf", {{{"required", {"center"}}}, {{"required", {"scale"}}}}}}}}}))
                      .key("from_s", with_default(number("Start, from the shot's start", Range::non_negative("s")), 0))
                      .key("to_s", number("End, after from_s and within the shot (default: its end)", Range::non_negative("s")))
                      .build());
    o.key("captions", captions());
    o.key("callouts", array("Arrows and labels on map cells of the page, shown at rest after the zoom, placed by the tool "
                            "where they cover nothing",
                            ObjectSchema("A callout over [from, to] on a map cell")
                                .required("from", number("Start, s from the shot's start (after the zoom's end)", Range::non_negative("s")))
                                .required("to", number("End, s from the shot's start", Range::non_negative("s")))
                                .required("cell", ObjectSchema("The map cell: the controller's panel and the cell's axis values")
                                                      .required("controller", string("The panel's controller", 64))
                                                      .required("x", number("The first axis' value (SI)", Range::any("")))
                                                      .key("y", number("The second axis' value (SI)", Range::any("")))
                                                      .build())
                                .required("label", text("The label"))
                                .build(),
                            max_items));
    o.rule("oneOf", page_ref_rule());
    return o.build();
}

}  // namespace

Json lesson_schema() {
    Json shot = {{"type", "object"},
                 {"description", "A shot: a card, a clip or a page"},
                 {"required", {"kind"}},
                 {"properties", {{"kind", name_of("The kind of shot", lesson::shot_kind_names())}}},
                 {"allOf", Json::array()}};
    const Json kinds[] = {card(), clip(), page()};
    for (std::size_t i = 0; i < lesson::shot_kind_names().size(); ++i)
        shot["allOf"].push_back({{"if", {{"properties", {{"kind", {{"const", lesson::shot_kind_names()[i]}}}}}, {"required", {"kind"}}}},
                                 {"then", kinds[i]}});
    ObjectSchema root("A training lesson: shots (cards, clips, pages) with captions, slow motion, freezes, callouts");
    root.required("title", string("Shown above every card's title", max_text));
    root.key("fade_s", with_default(number("Cross-fade into every shot but the first", Range::between(0, 2, "s")), 0.5));
    root.required("shots", array("The shots, in order", shot, max_shots, 1));
    return document("stickslip lesson file", "docs/lessons.md", root);
}

}  // namespace stickslip::schema
