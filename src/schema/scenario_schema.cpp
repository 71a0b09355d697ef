// Scenario files (docs/scenario-files.md) and gain-set files: the keys of scenario_json.cpp,
// schedule_json.cpp and user_controller_json.cpp, with their limits; the plant's from the
// plant table (io/plant_json.hpp).
#include <numbers>

#include "io/plant_json.hpp"
#include "io/scenario_json.hpp"
#include "io/schedule_json.hpp"
#include "io/user_controller_json.hpp"
#include "schema/schemas.hpp"
#include "sim/controller_registry.hpp"
#include "sim/plant.hpp"

namespace stickslip::schema {
namespace {

using json::Range;
namespace lim = scenario_limits;


Json initial() {
    const Range speed = Range::between(-lim::max_speed_rad_s, lim::max_speed_rad_s, "rad/s");
    return ObjectSchema("The state at t = 0 (at rest by default)")
        .key("omega_r", with_default(number("Top-drive speed", speed), 0))
        .key("omega_b", with_default(number("Bit speed", speed), 0))
        .key("twist", with_default(number("Twist phi_r - phi_b", Range::between(-lim::max_twist_rad, lim::max_twist_rad, "rad")), 0))
        .build();
}

Json drive() {
    const Range torque = Range::positive("N m").at_most(lim::max_torque_Nm);
    const double max_rpm = lim::max_speed_rad_s * 60.0 / (2.0 * std::numbers::pi);
    const Range speed = Range::non_negative("rad/s").at_most(lim::max_speed_rad_s);
    const Range rpm = Range::non_negative("rpm").at_most(max_rpm);
    Json forms = Json::array();
    for (const char* key : {"omega_ref", "rpm", "target_torque_Nm"}) forms.push_back({{"required", {key}}});
    forms.push_back({{"required", {"torque_Nm"}}, {"not", {{"required", {"ramp_s"}}}}});
    return ObjectSchema("How the top drive is driven: exactly one of omega_ref, rpm, target_torque_Nm (a speed drive, "
                        "with controllers) or torque_Nm (open loop)")
        .key("omega_ref", scheduled_schema("Speed reference omega_ref, ending above 0", speed,
                                    Range::positive("rad/s").at_most(lim::max_speed_rad_s)))
        .key("rpm", scheduled_schema("Speed reference in rev/min, instead of omega_ref, ending above 0", rpm,
                              Range::positive("rpm").at_most(max_rpm)))
        .key("ramp_s", with_default(number("Linear ramp of the speed reference from 0, < duration_s; speed drives "
                                           "without a schedule only",
                                           Range::non_negative("s")),
                                    0))
        .key("target_torque_Nm", number("Top-drive torque the steady state needs (omega_ref solved from it)", torque))
        .key("torque_Nm", number("Open loop: a constant top-drive torque", torque))
        .rule("oneOf", forms)
        .build();
}

Json observer() {
    const ObserverParams o;
    return ObjectSchema("The bit-speed observer's damping-optimum design (docs/model.md section 2)")
        .key("D_2", with_default(number("Damping-optimum ratio D_2", Range::positive("")), o.D_2))
        .key("D_3", with_default(number("Damping-optimum ratio D_3", Range::positive("")), o.D_3))
        .key("D_4", with_default(number("Damping-optimum ratio D_4", Range::positive("")), o.D_4))
        .key("T_e", with_default(number("Equivalent time constant T_e", Range::positive("s")), o.T_e))
        .build();
}

/// One built-in controller's block, as read_controller reads it.
Json controller_block(const ControllerEntry& e) {
    ObjectSchema o(e.display_name + ": " + e.blurb);
    for (const ChoiceSpec& c : e.choices)
        o.key(c.name, with_default(name_of(c.expected, c.values), c.values.front()));
    if (e.design_inputs) {
        o.key("zeta", number("Design input: the top pipe section's impedance (derived from a string plant)",
                             Range::positive("N m s/rad")));
        o.key("f_c", number("Design input: the string's first torsional mode, top clamped (derived from a string "
                            "plant)",
                            Range::positive("Hz")));
    }
    for (const GainSpec& g : e.gains) {
        const Range range = g.positive ? Range::positive(g.unit) : Range::non_negative(g.unit);
        Json s = number("Gain " + g.name, range);
        if (g.default_value) {
            o.key(g.name, with_default(std::move(s), *g.default_value));
        } else if (g.derive) {
            s["description"] = s["description"].get<std::string>() + " (default " + g.derived_as + ")";
            o.key(g.name, std::move(s));
        } else {
            s["description"] = s["description"].get<std::string>() + " (required)";
            o.required(g.name, std::move(s));
        }
    }
    return o.build();
}

/// A controller of the user's own: a plugin block (user_controller_json.cpp).
Json plugin_block() {
    namespace ul = user_controller_limits;
    Json box = array("Search box of stickslip tune: [low, high], 0 < low < high",
                     number("A bound", Range::positive("")), 2, 2);
    Json gain_object = ObjectSchema("A gain with its options")
                           .required("value", number("The gain", Range::any("")))
                           .key("scaled", with_default(boolean("A map's gain_scale multiplies it"), true))
                           .key("tune", box)
                           .build();
    Json gain = {{"description", "A gain: a number, or {\"value\", \"scaled\", \"tune\"}"},
                 {"anyOf", Json::array({number("The gain", Range::any("")), gain_object})}};
    Json gains = ObjectSchema("The gains, passed to the law by name").others(gain).build();
    gains["maxProperties"] = ul::max_gains;
    return ObjectSchema("A controller of your own (docs/own-controller.md): a plugin and its gains")
        .required("plugin", string("The plugin (.so), relative to this file", ul::max_path_length, 1))
        .required("sample_rate_hz", number("Sample rate of the law; a whole number of steps per sample",
                                           Range::positive("Hz").at_most(ul::max_sample_rate_hz)))
        .key("gains", gains)
        .build();
}

Json open_loop_controllers() {
    ObjectSchema o("With a torque drive: absent, or exactly {\"open-loop\": {}}");
    for (const ControllerEntry& e : controller_registry())
        if (e.torque_drive) o.required(e.name, ObjectSchema(e.display_name + ": " + e.blurb + " No keys.").build());
    return o.build();
}

}  // namespace

Json closed_loop_controllers() {
    std::string names;
    ObjectSchema o("");
    Json torque_names = Json::array();
    for (const ControllerEntry& e : controller_registry()) {
        if (e.torque_drive) {
            torque_names.push_back(e.name);
            continue;
        }
        names += (names.empty() ? "" : ", ") + e.name;
        o.key(e.name, controller_block(e));
    }
    o.others(plugin_block());
    Json s = o.build();
    s["description"] = "Controller name -> gains, run in file order: one or more of " + names +
                       ", or a controller of your own (a plugin block)";
    s["minProperties"] = 1;
    s["propertyNames"] = {{"pattern", kUserControllerNamePattern}, {"not", {{"enum", torque_names}}}};
    return s;
}

Json scenario_schema() {
    const Scenario defaults;
    ObjectSchema root("A scenario: the drill string, the drive and the controllers to compare; SI units");
    root.required("name", {{"type", "string"},
                           {"description", "1 to " + std::to_string(lim::max_name_length) +
                                               " characters from a-z 0-9 _ -, starting with a letter or digit (it "
                                               "names output files)"},
                           {"pattern", "^[a-z0-9][a-z0-9_-]{0," + std::to_string(lim::max_name_length - 1) + "}$"}});
    root.key("title", one_line("One line of text (default: the name)", lim::max_title_length));
    root.key("duration_s", with_default(number("Simulated time", Range::positive("s").at_most(lim::max_duration_s)),
                                        defaults.duration_s));
    root.key("plant", plant_schema());
    root.key("initial", initial());
    root.required("drive", drive());
    root.key("observer", observer());
    root.key("controllers", {{"description", "The controllers: name -> gains, or the path of a gain-set file "
                                             "relative to this file (e.g. \"gains/joint.json\"); with a torque drive "
                                             "absent or {\"open-loop\": {}}"}});
    root.key("torque_limit_Nm", number("Clamp on |T_m|, with PID anti-windup (default: none)", Range::positive("N m")));
    root.key("solver", ObjectSchema("The integrator (RK4)")
                           .key("dt_s", with_default(number("Step: 1/N s for a whole number N from " +
                                                                std::to_string(lim::min_steps_per_second) + " to " +
                                                                std::to_string(lim::max_steps_per_second),
                                                            Range::positive("s")),
                                                     1.0 / defaults.steps_per_second))
                           .build());
    root.key("output", ObjectSchema("The trace")
                           .key("rate_hz", with_default(number("Trace sample rate: steps per second / n for a whole n",
                                                               Range::positive("Hz")),
                                                        defaults.output_rate_hz))
                           .build());
    root.key("metrics", ObjectSchema("The metrics (docs/model.md section 6)")
                            .key("window_s", number("Window at the end of the run, <= duration_s (default 20, or "
                                                    "duration_s if shorter)",
                                                    Range::positive("s")))
                            .build());
    Json paths = string("The path of a gain-set file, relative to this file", lim::max_path_length, 1);
    root.rule("if", {{"properties", {{"drive", {{"required", {"torque_Nm"}}}}}}, {"required", {"drive"}}});
    root.rule("then", {{"properties", {{"controllers", open_loop_controllers()}}}});
    root.rule("else", {{"required", {"controllers"}},
                       {"properties", {{"controllers", {{"anyOf", Json::array({paths, closed_loop_controllers()})}}}}}});
    return document("stickslip scenario file", "docs/scenario-files.md", root);
}

Json gains_schema() {
    namespace gl = gain_set_limits;
    ObjectSchema root("A gain set: the controllers' gains, named by scenarios and maps instead of repeating them");
    root.key("description", string("A note", gl::max_description_length));
    root.key("tuned_on", array("The scenarios the gains were tuned on (names)",
                               string("A scenario name", lim::max_name_length), gl::max_tuned_on));
    root.key("budget", integer("The tuning budget (runs)", 1, gl::max_budget));
    root.key("objective", {{"type", "object"},
                           {"description", "A robust tune's objective: its statistic, uncertainty and the winners' "
                                           "robust and nominal costs (a note, not read)"}});
    Json controllers = closed_loop_controllers();
    root.required("controllers", controllers);
    return document("stickslip gain-set file", "docs/scenario-files.md#gain-set-files", root);
}

}  // namespace stickslip::schema
