// Scenario files (docs/scenario-files.md) and gain-set files: the keys of scenario_json.cpp,
// plant_json.cpp, schedule_json.cpp and user_controller_json.cpp, with their limits.
#include <numbers>

#include "io/plant_json.hpp"
#include "io/scenario_json.hpp"
#include "io/schedule_json.hpp"
#include "io/user_controller_json.hpp"
#include "schema/schemas.hpp"
#include "sim/controller_registry.hpp"
#include "sim/drill_string.hpp"
#include "sim/plant.hpp"

namespace stickslip::schema {
namespace {

using json::Range;
namespace lim = scenario_limits;

/// A number or a schedule [[t_s, value], ...] (read_scheduled) whose values are in `range`.
Json scheduled(std::string_view what, const Range& range, const Range& single) {
    Json point = {{"type", "array"},
                  {"description", "[t_s, value]: a time in s, >= 0, and the value then"},
                  {"prefixItems", {number("Time, from the start of the run", Range::non_negative("s")),
                                   number(what, range)}},
                  {"minItems", 2},
                  {"maxItems", 2}};
    Json list = array("A schedule: [t_s, value] points, the first at t = 0, times strictly increasing, linear in "
                      "between, the last value held",
                      point, schedule_limits::max_points, 1);
    list["prefixItems"] = Json::array({{{"prefixItems", Json::array({{{"const", 0}}})}}});
    return {{"description", std::string(what) + ": a number or a schedule"},
            {"anyOf", Json::array({number(what, single), list})}};
}

/// Keys of both plant models: top drive, bit damping and bit friction (read_damping_and_friction).
void both_models(ObjectSchema& o) {
    const PlantParams p;
    o.key("J_r", with_default(number("Top-drive inertia J_r", Range::positive("kg m^2")), p.J_r));
    o.key("c_r", with_default(number("Top-drive viscous damping c_r", Range::non_negative("N m s/rad")), p.c_r));
    o.key("c_b", with_default(number("Bit viscous damping c_b", Range::non_negative("N m s/rad")), p.c_b));
    const Range wob = Range::non_negative("N").at_most(plant_limits::max_W_ob_N);
    o.key("W_ob", with_default(scheduled("Weight on bit W_ob (0: off bottom)", wob, wob), p.W_ob));
    o.key("R_b", with_default(number("Bit radius R_b", Range::positive("m")), p.R_b));
    o.key("bit_diameter_m", number("Bit diameter, instead of R_b (R_b is half of it)",
                                   Range::positive("m").at_most(plant_limits::max_bit_diameter_m)));
    o.key("mu_cb", with_default(number("Coulomb (kinetic) friction coefficient mu_cb, <= mu_sb", Range::non_negative("")), p.mu_cb));
    o.key("mu_sb", with_default(number("Static friction coefficient mu_sb", Range::non_negative("")), p.mu_sb));
    o.key("gamma_b", with_default(number("Stribeck decay gamma_b", Range::non_negative("")), p.gamma_b));
    o.key("v_f", with_default(number("Stribeck velocity v_f", Range::positive("rad/s")), p.v_f));
    o.key("D_v", with_default(number("Karnopp stick band D_v", Range::positive("rad/s")), p.D_v));
}

/// R_b or bit_diameter_m, not both.
const Json kOneBitSize = {{"not", {{"required", {"R_b", "bit_diameter_m"}}}}};

Json model_key(const std::string& model) {
    return {{"description", "The plant model: \"two-mass\" (docs/model.md section 1, the default) or \"string\" "
                            "(pipe sections, docs/model.md section 8)"},
            {"const", model}};
}

Json two_mass_plant() {
    const PlantParams p;
    ObjectSchema o("The two-mass plant (docs/model.md section 1), Table 1 of the paper by default");
    o.key("model", model_key(plant_model_names().front()));
    o.key("J_r", {});
    o.key("J_b", with_default(number("Bit and BHA inertia J_b", Range::positive("kg m^2")), p.J_b));
    o.key("c", with_default(number("String damping c", Range::non_negative("N m s/rad")), p.c));
    o.key("k", with_default(number("String torsional stiffness k", Range::positive("N m/rad")), p.k));
    both_models(o);
    o.rule("not", kOneBitSize["not"]);
    return o.build();
}

/// length_m, od_m, id_m of a pipe section or a rigid BHA (read_geometry).
Json geometry(std::string_view what) {
    namespace sl = string_limits;
    return ObjectSchema(what)
        .required("length_m", number("Length", Range::positive("m").at_most(sl::max_length_m)))
        .required("od_m", number("Outer diameter", Range::positive("m").at_most(sl::max_diameter_m)))
        .required("id_m", number("Inner diameter, < od_m (0: solid)", Range::non_negative("m").at_most(sl::max_diameter_m)))
        .build();
}

Json string_plant() {
    namespace sl = string_limits;
    const StringParams sp;
    const PipeMaterial m;
    ObjectSchema o("A drill string of pipe sections (docs/model.md section 8)");
    o.required("model", model_key(plant_model_names()[1]));
    o.required("sections", array("Pipe sections, top to bottom, together at most " + shortest_number(sl::max_length_m) +
                                     " m",
                                 geometry("A pipe section"), sl::max_sections, 1));
    o.key("material", ObjectSchema("The pipe's material (steel by default)")
                          .key("G_Pa", with_default(number("Shear modulus", Range::positive("Pa").at_most(sl::max_G_Pa)), m.G_Pa))
                          .key("rho_kg_m3", with_default(number("Density (0: massless pipe, only with elements 1)",
                                                                Range::non_negative("kg/m^3").at_most(sl::max_rho_kg_m3)),
                                                         m.rho_kg_m3))
                          .build());
    Json bha_J = ObjectSchema("The BHA as its inertia")
                     .required("J", number("BHA inertia (0 only on pipe with mass)",
                                           Range::non_negative("kg m^2").at_most(sl::max_bha_J)))
                     .build();
    o.required("bha", {{"description", "The BHA, lumped at the bit: {\"J\": kg m^2} or a rigid section of the "
                                       "material {\"length_m\", \"od_m\", \"id_m\"}"},
                       {"oneOf", Json::array({bha_J, geometry("The BHA as a rigid section of the material")})}});
    o.key("elements", with_default(integer("Pipe elements, at least one per section", 1, sl::max_elements), sp.elements));
    o.key("element_length_m", number("Target element length, instead of elements",
                                     Range::positive("m").at_most(sl::max_length_m)));
    o.key("c_string", with_default(number("Series damping of the whole string (the two-mass c)",
                                          Range::non_negative("N m s/rad").at_most(sl::max_c_string)),
                                   sp.c_string));
    o.key("c_mud_per_m", with_default(number("Viscous drag of the mud on the pipe",
                                             Range::non_negative("N m s/rad per m").at_most(sl::max_c_mud_per_m)),
                                      sp.c_mud_per_m));
    both_models(o);
    o.rule("allOf", Json::array({kOneBitSize, {{"not", {{"required", {"elements", "element_length_m"}}}}}}));
    return o.build();
}

Json plant() {
    return {{"type", "object"},
            {"description", "The drill string: the two-mass plant (the default) or \"model\": \"string\" with pipe "
                            "sections; every key optional but a string's sections and bha"},
            {"if", {{"properties", {{"model", {{"const", plant_model_names()[1]}}}}}, {"required", {"model"}}}},
            {"then", string_plant()},
            {"else", two_mass_plant()}};
}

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
        .key("omega_ref", scheduled("Speed reference omega_ref, ending above 0", speed,
                                    Range::positive("rad/s").at_most(lim::max_speed_rad_s)))
        .key("rpm", scheduled("Speed reference in rev/min, instead of omega_ref, ending above 0", rpm,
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
    root.key("plant", plant());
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
    Json controllers = closed_loop_controllers();
    root.required("controllers", controllers);
    return document("stickslip gain-set file", "docs/scenario-files.md#gain-set-files", root);
}

}  // namespace stickslip::schema
