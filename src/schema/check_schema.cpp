// Check files (docs/check.md): the keys of check/check_spec.cpp with its limits, the metric
// table (sim/metric_columns.hpp) and the renderer's frame sizes.
#include "check/check_spec.hpp"
#include "render/frame_size.hpp"
#include "schema/schemas.hpp"

namespace stickslip::schema {
namespace {

using json::Range;
namespace check_lim = check::check_limits;
using check::FrameItem;
using check::PageItem;
using check::MetricTolerance;
using check::metric_names;
using check::frame_views;
using check::check_pages;
using check::tolerance_words;

/// "WxH" (read_size): the digits only; evenness and the renderer's limits are the loader's.
Json size(std::string_view what) {
    return {{"type", "string"},
            {"description", std::string(what) + ": WIDTHxHEIGHT in pixels, even, " + std::to_string(render::kMinFrameSize) +
                                " to " + std::to_string(render::kMaxFrameSize) + " each"},
            {"maxLength", 32},
            {"pattern", "^[0-9]{1,5}x[0-9]{1,5}$"}};
}

Json tolerances(std::string_view what) {
    const MetricTolerance t;
    Json bounds = ObjectSchema("|new - old| <= abs + rel x |old|: either or both")
                      .key("abs", with_default(number("Absolute tolerance", Range::non_negative("the metric's unit")), t.abs))
                      .key("rel", with_default(number("Relative tolerance", Range::non_negative("")), t.rel))
                      .build();
    bounds["minProperties"] = 1;
    Json one = {{"description", "A tolerance, or \"ignore\" (computed, not compared)"},
                {"anyOf", Json::array({bounds, name_of("Not compared", tolerance_words())})}};
    ObjectSchema o(what);
    for (const std::string& name : metric_names()) o.key(name, one);
    return o.build();
}

Json frame() {
    return ObjectSchema("A still as `stickslip frame` draws it")
        .required("time", number("Simulated time, within the run", Range::non_negative("s")))
        .key("size", with_default(size("Image size"), std::to_string(FrameItem{}.width) + "x" + std::to_string(FrameItem{}.height)))
        .key("controller", string("One of the scenario's controllers: its single view", 64))
        .key("view", name_of("\"single\" (needs a controller when the scenario has several) or \"quad\" (every "
                             "controller; not with \"controller\")",
                             frame_views()))
        .build();
}

Json golden_page() {
    Json object = ObjectSchema("The scenario's report page at a size")
                      .required("page", name_of("The page", check_pages()))
                      .key("size", with_default(size("Page size, 16:9"), std::to_string(PageItem{}.width) + "x" + std::to_string(PageItem{}.height)))
                      .build();
    return {{"description", "A report page: \"scenario\" or {\"page\": \"scenario\", \"size\": \"WxH\"}"},
            {"anyOf", Json::array({name_of("The scenario's report page", check_pages()), object})}};
}

Json scenario_check() {
    return ObjectSchema("One scenario and what to hold of it")
        .required("scenario", string("A scenario file, relative to this file", check_lim::max_path_length, 1))
        .required("frames", array("Stills to hold as golden images, each once", frame(), check_lim::max_frames))
        .key("pages", array("Report pages to hold as golden images, each once", golden_page(), check_lim::max_pages))
        .key("metrics", tolerances("Tolerances of this scenario's metrics, over the file's"))
        .build();
}

}  // namespace

Json check_schema() {
    const render::CompareTolerance image;
    ObjectSchema root("A check: scenarios, their frames, report pages and metric tolerances, against baselines");
    root.required("scenarios", array("The scenarios, with distinct names", scenario_check(), check_lim::max_scenarios, 1));
    root.key("metrics", tolerances("Tolerances of every scenario's metrics, by name"));
    root.key("image_tolerance",
             ObjectSchema("The golden-image rule: exact, or this")
                 .key("channel_threshold", with_default(integer("A pixel differs when a channel moves more", 0, 255, "levels"),
                                                        image.channel_threshold))
                 .key("max_fraction_over", with_default(number("Share of the pixels allowed over the threshold",
                                                               Range::between(0.0, 1.0, "")),
                                                        image.max_fraction_over))
                 .build());
    return document("stickslip check file", "docs/check.md", root);
}

}  // namespace stickslip::schema
