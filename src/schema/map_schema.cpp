// Stick-slip map files (docs/maps.md): the keys of map/map_spec.cpp with its limits and its
// table of axis keys.
#include "map/map_spec.hpp"
#include "schema/schemas.hpp"
#include "sim/controller_registry.hpp"

namespace stickslip::schema {
namespace {

using json::Range;
namespace ml = map::map_limits;

Json axis() {
    std::vector<std::string> keys = map::axis_keys();
    keys.push_back(map::kGainScale);
    return ObjectSchema("One axis: a scenario key (or gain_scale) from `from` to `to` in `count` points")
        .required("key", name_of("The scenario key the axis varies, or gain_scale (every scaled gain times the value)", keys))
        .required("from", number("First value, in the key's unit; > 0 for a log axis and for gain_scale", Range::any("the key's unit")))
        .required("to", number("Last value, > from", Range::any("the key's unit")))
        .required("count", integer("Points on the axis", 2, ml::max_axis_count))
        .key("spacing", with_default(name_of("Linear or log spacing (log values rounded to 6 digits)", map::axis_spacings()),
                                     map::axis_spacings().front()))
        .build();
}

Json mark() {
    ObjectSchema o("A point drawn on the map: a label and a value for each axis's key");
    o.required("label", string("The label", ml::max_label_length));
    for (const std::string& key : map::axis_keys()) o.key(key, number("The point's " + key, Range::any("the key's unit")));
    o.key(map::kGainScale, number("The point's gain scale", Range::any("")));
    return o.build();
}

/// One uncertain parameter: a distribution by its "dist" (map/map_uncertainty.cpp).
Json uncertain_parameter() {
    const Range any = Range::any("the key's unit"), positive = Range::positive("the key's unit");
    const auto dist = [](const char* name) { return Json{{"const", name}}; };
    Json uniform = ObjectSchema("Uniform between low and high")
                       .required("dist", dist("uniform"))
                       .required("low", number("Lowest value", any))
                       .required("high", number("Highest value, > low", any))
                       .build();
    Json normal = ObjectSchema("Normal, truncated at low and high (both required; they keep at least 0.1 % of it)")
                      .required("dist", dist("normal"))
                      .required("mean", number("Mean", any))
                      .required("sd", number("Standard deviation", positive))
                      .required("low", number("Lower truncation", any))
                      .required("high", number("Upper truncation, > low", any))
                      .build();
    Json lognormal = ObjectSchema("Lognormal: median exp(sigma_log z), optionally truncated at low and high")
                         .required("dist", dist("lognormal"))
                         .required("median", number("Median", positive))
                         .required("sigma_log", number("Standard deviation of the logarithm", Range::positive("")))
                         .key("low", number("Lower truncation", positive))
                         .key("high", number("Upper truncation, > low", positive))
                         .build();
    return {{"description", "A distribution of the key's absolute value"}, {"oneOf", Json::array({uniform, normal, lognormal})}};
}

}  // namespace

Json uncertainty_schema(std::string_view what, std::string_view samples_what) {
    namespace ul = map::uncertainty_limits;
    // One distribution schema for every key (not one copy per key): the names as propertyNames.
    std::vector<std::string> plant_keys;
    for (const std::string& key : map::axis_keys())
        if (key.rfind("plant.", 0) == 0) plant_keys.push_back(key);
    ObjectSchema params("The uncertain plant keys (none an axis of the map), each with its distribution");
    params.others(uncertain_parameter()).rule("propertyNames", {{"enum", plant_keys}});
    return ObjectSchema(what)
        .required("samples", integer(samples_what, 1, ul::max_samples))
        .required("seed", integer("Seed of the draws", 0, (std::int64_t{1} << 53) - 1))
        .required("parameters", params.rule("minProperties", 1).rule("maxProperties", ul::max_parameters).build())
        .build();
}

/// A controller's name: one the registry knows, or one of the user's.
Json controller_name_schema(std::string_view what) {
    return {{"description", std::string(what)},
            {"anyOf", Json::array({{{"enum", closed_loop_controller_names()}},
                                   {{"type", "string"}, {"pattern", kUserControllerNamePattern}}})}};
}

Json map_schema() {
    ObjectSchema root("A stick-slip map: a base scenario, its controllers, one or two axes, marked points");
    root.key("title", string("Title of the map (default: \"Stick-slip map: \" and the scenario's title)", ml::max_title_length));
    root.required("scenario", string("The base scenario file, relative to this file; speed-driven", ml::max_path_length));
    root.key("gains", string("A gain-set file, relative to this file (default: the scenario's gains)", ml::max_path_length));
    root.key("controllers", unique_array("The controllers to map, each once, each with gains in the scenario or the gain "
                                         "set (default: all of them)",
                                         controller_name_schema("A controller"), ml::max_controllers, 1));
    root.required("axes", array("One or two axes; two different keys, the first varying slowest", axis(), ml::max_axes, 1));
    root.key("marks", array("Points drawn on the map", mark(), ml::max_marks));
    root.key("uncertainty", uncertainty_schema("An uncertain plant: every cell and controller also runs `samples` plants "
                                              "drawn from these distributions, with the controllers and the observer of "
                                              "the nominal one",
                                              "Samples per cell"));
    return document("stickslip map file", "docs/maps.md", root);
}

}  // namespace stickslip::schema
