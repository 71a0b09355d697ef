#include "io/scenario_json.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <string>
#include <vector>

#include "base/input_error.hpp"
#include "base/warnings.hpp"
#include "bits/detournay/detournay_json.hpp"
#include "base/input_file.hpp"
#include "io/json_reader.hpp"
#include "io/plant_json.hpp"
#include "io/schedule_json.hpp"
#include "io/speed_check.hpp"
#include "io/step_check.hpp"
#include "io/user_controller_json.hpp"
#include "sim/controller_registry.hpp"
#include "sim/plant.hpp"

namespace stickslip {
namespace {

using json::Object;
using json::Range;
namespace lim = scenario_limits;

void read_name(Object& root, Scenario& s) {
    const std::string expected = "a string of 1 to " + std::to_string(lim::max_name_length) +
                                 " characters from a-z 0-9 _ -, starting with a letter or digit; it becomes a file name";
    s.name = root.require("name", expected).string(1 << 16);
    const bool chars_ok = std::all_of(s.name.begin(), s.name.end(), [](char ch) {
        return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    });
    if (s.name.empty() || s.name.size() > lim::max_name_length || !chars_ok || s.name[0] == '-' || s.name[0] == '_')
        root.fail("name", json::Json(s.name).dump(-1, ' ', true, json::Json::error_handler_t::replace) +
                              " is not a valid name", expected);

    s.title = root.optional_string("title", lim::max_title_length).value_or(s.name);
    for (const unsigned char ch : s.title)
        if (ch < 0x20 || ch == 0x7f) root.fail("title", "the title contains a control character", "a single line of text");
}

void read_initial(Object& root, InitialState& x) {
    auto obj = root.optional_object("initial");
    if (!obj) return;
    obj->allow_only({"omega_r", "omega_b", "twist"});
    const Range speed = Range::between(-lim::max_speed_rad_s, lim::max_speed_rad_s, "rad/s");
    x.omega_r = obj->number_or("omega_r", 0.0, speed);
    x.omega_b = obj->number_or("omega_b", 0.0, speed);
    x.twist = obj->number_or("twist", 0.0, Range::between(-lim::max_twist_rad, lim::max_twist_rad, "rad"));
}

/// solver.dt_s -> steps_per_second: 1/dt_s must be a whole number (integer time, DESIGN §4).
void read_solver(Object& root, Scenario& s) {
    auto obj = root.optional_object("solver");
    if (!obj) return;
    obj->allow_only({"dt_s"});
    const auto dt = obj->optional_number("dt_s", Range::positive("s"));
    if (!dt) return;
    const std::string expected = "1/N s for a whole number N from " + std::to_string(lim::min_steps_per_second) +
                                 " to " + std::to_string(lim::max_steps_per_second) + ", e.g. 0.01, 0.002, 0.001";
    const double steps = 1.0 / *dt;
    if (!(steps >= lim::min_steps_per_second - 0.5 && steps <= lim::max_steps_per_second + 0.5))
        obj->fail("dt_s", "dt_s = " + shortest_number(*dt) + " s is " + significant(steps, 6) + " steps per second",
                  expected);
    const long long n = std::llround(steps);
    if (std::abs(static_cast<double>(n) * *dt - 1.0) > 1e-9 || n < lim::min_steps_per_second ||
        n > lim::max_steps_per_second)
        obj->fail("dt_s", "dt_s = " + shortest_number(*dt) + " s is not 1/N for a whole number N",
                  expected + "; nearest: 1/" + std::to_string(n) + " = " + shortest_number(1.0 / static_cast<double>(n)));
    s.steps_per_second = static_cast<int>(n);
}

std::string whole_divisors(int n) {
    std::vector<int> low, high;
    for (int d = 1; d * d <= n; ++d)
        if (n % d == 0) {
            low.push_back(d);
            if (d != n / d) high.insert(high.begin(), n / d);
        }
    low.insert(low.end(), high.begin(), high.end());
    std::string s;
    for (int d : low) s += (s.empty() ? "" : ", ") + std::to_string(d);
    return s;
}

/// output.rate_hz: a whole number of integrator steps per trace sample.
void read_output(Object& root, Scenario& s) {
    auto obj = root.optional_object("output");
    if (obj) obj->allow_only({"rate_hz"});
    const auto rate = obj ? obj->optional_number("rate_hz", Range::positive("Hz")) : std::nullopt;
    const double sps = s.steps_per_second;
    if (!rate) return;  // the default: check_default_output, after the step checks
    const double per_sample = sps / *rate;
    const double n = std::round(per_sample);
    if (!(n >= 1.0 && n <= lim::max_steps) || std::abs(n * *rate - sps) > 1e-9 * sps)
        obj->fail("rate_hz", shortest_number(*rate) + " Hz is not a whole divisor of " + shortest_number(sps) +
                                 " steps per second",
                  shortest_number(sps) + " / n Hz for a whole number n; whole-number rates: " +
                      whole_divisors(s.steps_per_second));
    s.output_rate_hz = *rate;
}

/// Without output.rate_hz, the default rate must divide the step too (a dt_s of 0.004 s is 250
/// steps per second). Run after the step checks, whose messages say more about a bad step.
void check_default_output(Object& root, const Scenario& s) {
    const auto obj = root.optional_object("output");
    if (obj && obj->has("rate_hz")) return;
    const double sps = s.steps_per_second, d = s.output_rate_hz, m = std::round(sps / d);
    if (m >= 1.0 && std::abs(m * d - sps) <= 1e-9 * sps) return;
    json::fail_at(root.file(), "$.solver.dt_s",
                  "1/dt_s = " + shortest_number(sps) + " steps per second is not a whole multiple of the default "
                  "output.rate_hz = " + shortest_number(d) + " Hz",
                  "a dt_s with 1/dt_s a multiple of " + shortest_number(d) + ", or output.rate_hz, one of the "
                  "whole-number rates " + whole_divisors(s.steps_per_second));
}

/// Refuses runs whose trace would not fit in memory or whose step count is absurd.
void check_budget(Object& root, const Scenario& s) {
    const double samples = s.duration_s * s.output_rate_hz;
    if (samples > lim::max_trace_samples)
        root.fail(root.has("output") ? "output" : "duration_s",
                  shortest_number(s.duration_s) + " s at " + shortest_number(s.output_rate_hz) + " Hz is " +
                      significant(samples, 6) + " trace samples",
                  "at most " + significant(lim::max_trace_samples, 6) + " samples: shorten duration_s or lower output.rate_hz");
    const double steps = s.duration_s * s.steps_per_second;
    if (steps > lim::max_steps)
        root.fail(root.has("solver") ? "solver" : "duration_s",
                  shortest_number(s.duration_s) + " s at " + std::to_string(s.steps_per_second) + " steps per second is " +
                      significant(steps, 6) + " steps",
                  "at most " + significant(lim::max_steps, 6) + " steps: shorten duration_s or raise solver.dt_s");
}

void read_metrics(Object& root, Scenario& s) {
    // The window is the last 20 s (docs/model.md §6), or the whole of a shorter run.
    s.metrics_window_s = std::min(20.0, s.duration_s);
    auto obj = root.optional_object("metrics");
    if (!obj) return;
    obj->allow_only({"window_s"});
    s.metrics_window_s = obj->number_or("window_s", s.metrics_window_s, Range::positive("s").at_most(s.duration_s));
}

void read_drive(Object& root, Scenario& s, std::vector<std::string>& warnings) {
    const std::string forms = "exactly one of omega_ref (rad/s), rpm (rev/min), target_torque_Nm (N m) or torque_Nm (N m)";
    Object d = root.require("drive", "an object with " + forms).object();
    d.allow_only({"omega_ref", "rpm", "ramp_s", "target_torque_Nm", "torque_Nm"});
    std::vector<std::string> given;
    for (const char* key : {"omega_ref", "rpm", "target_torque_Nm", "torque_Nm"})
        if (d.has(key)) given.emplace_back(key);
    if (given.empty()) d.fail("no drive form given", forms);
    if (given.size() > 1) d.fail(given[1], "both '" + given[0] + "' and '" + given[1] + "' given", forms);

    const Range torque = Range::positive("N m").at_most(lim::max_torque_Nm);
    Drive& drive = s.drive;
    if (given[0] == "torque_Nm") {
        if (d.has("ramp_s"))
            d.fail("ramp_s", "ramp_s given with a torque drive",
                   "ramp_s only with omega_ref, rpm or target_torque_Nm: an open-loop torque is constant");
        drive.open_loop = true;
        drive.torque_Nm = d.number("torque_Nm", torque);
        return;
    }
    if (given[0] == "omega_ref" || given[0] == "rpm") {
        // A speed or a schedule of speeds; rpm is the driller's unit, one turn a minute.
        const bool rpm = given[0] == "rpm";
        const double max = rpm ? lim::max_speed_rad_s * 60.0 / (2.0 * std::numbers::pi) : lim::max_speed_rad_s;
        const double factor = rpm ? 2.0 * std::numbers::pi / 60.0 : 1.0;
        const std::string unit = rpm ? "rpm" : "rad/s";
        ScheduledValue w = read_scheduled(d, given[0], Range::non_negative(unit).at_most(max), factor);
        if (!(w.final_value > 0.0))
            d.fail(given[0], w.schedule.empty() ? "the speed reference is 0" : "the schedule ends at 0",
                   "a speed reference that ends above 0 (the metrics compare the bit speed with it)");
        if (!w.schedule.empty() && d.has("ramp_s"))
            d.fail("ramp_s", "ramp_s given with a schedule", "either a schedule or ramp_s (a schedule ramps as it says)");
        // A speed no rig turns is probably in the other unit: said, not refused. The fastest
        // value and the final one (a schedule may start slowly).
        double fastest = w.final_value;
        for (const SchedulePoint& p : w.schedule.points()) fastest = std::max(fastest, p.value);
        for (const double v : {fastest, w.final_value})
            if (const auto note = speed_warning(d.file() + ": " + d.path_of(given[0]), given[0], v / factor)) {
                warnings.push_back(*note);
                break;
            }
        drive.omega_ref = w.final_value;
        drive.omega_ref_schedule = std::move(w.schedule);
    } else {
        if (s.bit_rock)
            d.fail("target_torque_Nm", "target_torque_Nm given for a bit that cuts rock",
                   "omega_ref or rpm: target_torque_Nm solves the Karnopp law's steady state (docs/model.md section 1)");
        const double T = d.number("target_torque_Nm", torque);
        double w = std::nan("");
        std::string why;
        try {
            w = steady_speed_for_torque(s.plant, T);
        } catch (const std::exception& e) {
            why = std::string(": ") + e.what();
        }
        if (!(std::isfinite(w) && w > 0.0 && w <= lim::max_speed_rad_s))
            d.fail("target_torque_Nm",
                   shortest_number(T) + " N m gives no steady speed in (0, " + shortest_number(lim::max_speed_rad_s) +
                       "] rad/s" + why,
                   "a torque that holds a steady slip speed up to " + shortest_number(lim::max_speed_rad_s) +
                       " rad/s; the static breakaway torque mu_sb W_ob R_b is " +
                       significant(breakaway_torque(s.plant), 6) + " N m");
        drive.omega_ref = w;
        drive.target_torque_Nm = T;
    }
    drive.ramp_s = d.number_or("ramp_s", 0.0, Range::non_negative("s").below(s.duration_s));
}

void read_observer(Object& root, ObserverParams& o) {
    auto obj = root.optional_object("observer");
    if (!obj) return;
    obj->allow_only({"D_2", "D_3", "D_4", "T_e"});
    o.D_2 = obj->number_or("D_2", o.D_2, Range::positive(""));
    o.D_3 = obj->number_or("D_3", o.D_3, Range::positive(""));
    o.D_4 = obj->number_or("D_4", o.D_4, Range::positive(""));
    o.T_e = obj->number_or("T_e", o.T_e, Range::positive("s"));
}

void read_open_loop_controllers(Object& root, Scenario& s) {
    s.controllers = {ControllerSpec{ControllerKind::OpenLoop, {}, {}}};
    auto obj = root.optional_object("controllers");
    if (!obj) return;
    const std::string expected = "no \"controllers\" or exactly {\"open-loop\": {}} with a torque drive";
    const auto keys = obj->keys();
    if (keys.empty()) obj->fail("an empty object", expected);
    for (const auto& key : keys) {
        if (key == "open-loop") continue;
        if (obj->get(key)->json().is_object() && is_plugin_block(obj->object(key)))
            obj->fail(key, key + ": a controller of your own given with drive.torque_Nm",
                      expected + "; to run it, drive by speed: drive.omega_ref or drive.target_torque_Nm");
        if (controller_from_name(key))
            obj->fail(key, key + " given with drive.torque_Nm",
                      expected + "; to run " + key + ", drive by speed: drive.omega_ref or drive.target_torque_Nm");
        obj->allow_only({"open-loop"});  // reports the unknown name with a suggestion
    }
    Object o = obj->object("open-loop");
    o.allow_only({});
}

/// "an object with one or more of pid, smc, tf-smc, tf-smc-pid": the registry's closed-loop names.
std::string gains_expected() {
    std::string list;
    for (const auto& n : closed_loop_controller_names()) list += (list.empty() ? "" : ", ") + n;
    return "an object with one or more of " + list + ", or a controller of your own: \"NAME\": {\"plugin\": "
           "\"law.so\", \"sample_rate_hz\": 100, \"gains\": {...}}";
}

/// The design inputs a block may write out (entry.design_inputs): they override the plant's.
DesignContext read_design_inputs(Object& g, DesignContext c) {
    if (auto zeta = g.optional_number("zeta", Range::positive("N m s/rad"))) c.zeta = zeta;
    if (auto f_c = g.optional_number("f_c", Range::positive("Hz"))) c.f_c_Hz = f_c;
    return c;
}

/// A derived gain that is not written out and cannot be derived: say which input is missing.
[[noreturn]] void fail_underived(Object& g, const ControllerEntry& e, const GainSpec& gs, const DesignContext* c) {
    const std::string name = e.name + "'s " + gs.name;
    if (!c)
        g.fail(gs.name, name + " is not written out; it defaults to " + gs.derived_as +
                            " from the scenario's plant, and a gain-set file read on its own has none",
               "\"" + gs.name + "\" in " + gs.unit + ", or this gain set named by a scenario");
    const std::string needs = !c->zeta ? "zeta (the top pipe section's impedance, N m s/rad)"
                                       : "f_c (the string's first torsional mode, Hz)";
    g.fail(gs.name, name + " is not written out, and its default " + gs.derived_as + " needs " + needs +
                        ", which only a string plant gives",
           "on the two-mass plant, \"" + gs.name + "\" in " + gs.unit + ", or \"" + (!c->zeta ? "zeta" : "f_c") +
               "\" in this controller's block");
}

/// One controller's block, as its registry entry declares it: refused keys, then the allowed
/// keys (choices, design inputs, gains), then each choice and each gain in schema order.
/// `design`: the scenario's plant for derived gains; null for a gain-set file read on its own.
ControllerSpec read_controller(Object& g, ControllerKind kind, const DesignContext* design) {
    const ControllerEntry& e = controller_entry(kind);
    for (const RefusedKey& r : e.refused)
        if (g.has(r.key)) g.fail(r.key, r.what, r.expected);
    std::vector<std::string> allowed;
    for (const ChoiceSpec& c : e.choices) allowed.push_back(c.name);
    if (e.design_inputs) allowed.insert(allowed.end(), {"zeta", "f_c"});
    for (const GainSpec& gs : e.gains) allowed.push_back(gs.name);
    g.allow_only(allowed);
    ControllerSpec spec = default_spec(kind);
    for (std::size_t i = 0; i < e.choices.size(); ++i) {
        const ChoiceSpec& c = e.choices[i];
        const auto value = g.optional_string(c.name, 64);
        if (!value) continue;
        if (std::find(c.values.begin(), c.values.end(), *value) == c.values.end())
            g.fail(c.name, "unknown " + c.name + " '" + *value + "'", c.expected);
        spec.choices[i] = *value;
    }
    std::optional<DesignContext> context;
    if (e.design_inputs) context = read_design_inputs(g, design ? *design : DesignContext{});
    // Required gains have no default: a forgotten gain must not silently become zero.
    for (std::size_t i = 0; i < e.gains.size(); ++i) {
        const GainSpec& gs = e.gains[i];
        const Range range = gs.positive ? Range::positive(gs.unit) : Range::non_negative(gs.unit);
        if (gs.default_value) {
            spec.gains[i] = g.number_or(gs.name, *gs.default_value, range);
        } else if (gs.derive && !g.has(gs.name)) {
            const auto value = design && context ? gs.derive(*context) : std::nullopt;
            if (!value) fail_underived(g, e, gs, design && context ? &*context : nullptr);
            spec.gains[i] = *value;
        } else {
            spec.gains[i] = g.number(gs.name, range);
        }
    }
    return spec;
}

/// A closed-loop "controllers" object: controller name -> gains, in file order. A block that
/// names a plugin is a user controller (`scenario`: its step and design; null for a gain set
/// read on its own).
std::vector<ControllerSpec> read_gains(Object& obj, const DesignContext* design, const Scenario* scenario,
                                       std::vector<PluginBlock>& plugins) {
    const std::string expected = gains_expected();
    std::vector<ControllerSpec> specs;
    const auto keys = obj.keys();
    if (keys.empty()) obj.fail("an empty object: no controller to run", expected);
    for (const auto& key : keys) {
        const bool builtin = std::find(controller_names().begin(), controller_names().end(), key) !=
                             controller_names().end();
        if (!builtin && obj.get(key)->json().is_object()) {
            Object g = obj.object(key);
            if (is_plugin_block(g)) {
                for (const ControllerSpec& other : specs)
                    if (controller_name(other.kind) == key) obj.fail(key, "controller '" + key + "' given twice", expected);
                specs.push_back(read_plugin_controller(g, key, scenario, specs.size(), plugins));
                continue;
            }
        }
        const auto kind = builtin ? controller_from_name(key) : std::nullopt;
        if (kind && controller_entry(*kind).torque_drive)
            obj.fail(key, key + " given with a speed drive",
                     expected + "; " + key + " runs a constant torque: give drive.torque_Nm in a scenario of its own");
        if (!kind) {
            std::string what = "unknown controller '" + key + "'";
            if (const auto near = nearest_name(key, closed_loop_controller_names())) what += "; did you mean '" + *near + "'?";
            obj.fail(key, what, expected);
        }
        Object g = obj.object(key);
        specs.push_back(read_controller(g, *kind, design));
    }
    return specs;
}

std::vector<ControllerSpec> read_gain_set(const json::Document& doc, const DesignContext* design,
                                          const Scenario* scenario, std::vector<PluginBlock>& plugins) {
    Object root = doc.root();
    root.optional_string("$schema", lim::max_path_length);  // for editors (docs/schemas.md); ignored
    root.allow_only({"description", "tuned_on", "budget", "objective", "controllers"});
    root.optional_string("description", gain_set_limits::max_description_length);
    root.optional_object("objective");  // a robust tune's record of its objective and costs: a note, not read
    if (auto names = root.optional_array("tuned_on", gain_set_limits::max_tuned_on))
        for (const auto& v : *names) v.string(lim::max_name_length);
    root.optional_integer("budget", 1, gain_set_limits::max_budget);
    Object obj = root.require("controllers", gains_expected()).object();
    auto specs = read_gains(obj, design, scenario, plugins);
    root.finish();
    return specs;
}

/// "controllers": the gains inline, or the path of a gain-set file relative to the scenario file.
void read_closed_loop_controllers(Object& root, Scenario& s, std::vector<PluginBlock>& plugins) {
    const DesignContext design = design_context(s);
    const std::string expected = gains_expected() + ", or the path of a gain-set file relative to the scenario "
                                 "file (e.g. \"gains/joint.json\")";
    const json::Value v = root.require("controllers", expected);
    if (!v.json().is_string()) {
        if (!v.json().is_object()) v.fail("expected " + expected + ", found " + v.describe());
        Object obj = v.object();
        s.controllers = read_gains(obj, &design, &s, plugins);
        return;
    }
    const std::string text = v.string(lim::max_path_length);
    if (text.empty()) v.fail("the path is empty", expected);
    const std::filesystem::path file = std::filesystem::path(v.file()).parent_path() / text;
    if (const auto problem = input_file_problem(file)) v.fail("no gain-set file " + file.string() + " (" + *problem + ")", expected);
    try {
        s.controllers = read_gain_set(json::Document::load(file), &design, &s, plugins);
    } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (gain-set file named by " + v.file() + ": " + v.path() + ")");
    }
    s.gain_set = text;
}

Scenario read_scenario(const json::Document& doc, const ScenarioOptions& options) {
    Object root = doc.root();
    root.optional_string("$schema", lim::max_path_length);  // for editors (docs/schemas.md); ignored
    root.allow_only({"name", "title", "duration_s", "plant", "initial", "drive", "observer", "controllers",
                     "torque_limit_Nm", "solver", "output", "metrics"});
    Scenario s;
    read_name(root, s);
    s.duration_s = root.number_or("duration_s", s.duration_s, Range::positive("s").at_most(lim::max_duration_s));
    read_plant(root, s);
    read_initial(root, s.initial);
    read_solver(root, s);
    read_output(root, s);
    check_budget(root, s);
    check_string_step(root, s);
    check_axial_step(root, s);
    read_metrics(root, s);
    std::vector<std::string> warnings;
    read_drive(root, s, warnings);
    read_observer(root, s.observer);
    check_observer_step(root, s);
    s.torque_limit_Nm = root.optional_number("torque_limit_Nm", Range::positive("N m"));
    std::vector<PluginBlock> plugins;
    if (!options.controllers) {
        root.get("controllers");  // the plant alone: the key is allowed and not read
    } else if (s.drive.open_loop) {
        read_open_loop_controllers(root, s);
    } else {
        read_closed_loop_controllers(root, s, plugins);
    }
    if (options.controllers) check_controller_step(root, s);
    check_default_output(root, s);
    root.finish();
    if (options.warnings) {
        if (const auto note = convergence_warning(s, root.file())) warnings.push_back(root.file() + ": " + *note);
        if (const auto note = no_cut_warning(s, root.file())) warnings.push_back(*note);
        for (const std::string& w : warnings) warn(w);
    }
    // Only now, with the whole file checked, does any code of the user's run.
    if (options.open_plugins) open_plugins(s.controllers, plugins, &s, options.announce_plugins);
    open_user_autodriller(s, root.file(), options.open_plugins, options.announce_plugins);
    return s;
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file, const ScenarioOptions& options) {
    return read_scenario(json::Document::load(file), options);
}

Scenario parse_scenario(std::string_view text, std::string_view file_name, const ScenarioOptions& options) {
    return read_scenario(json::Document::parse(text, file_name), options);
}

std::vector<ControllerSpec> load_gain_set(const std::filesystem::path& file, const Scenario* plant,
                                          const ScenarioOptions& options) {
    const std::optional<DesignContext> design = plant ? std::optional(design_context(*plant)) : std::nullopt;
    std::vector<PluginBlock> plugins;
    auto specs = read_gain_set(json::Document::load(file), design ? &*design : nullptr, plant, plugins);
    if (options.open_plugins) open_plugins(specs, plugins, plant, options.announce_plugins);
    return specs;
}

std::vector<ControllerSpec> parse_gain_set(std::string_view text, std::string_view file_name) {
    std::vector<PluginBlock> plugins;
    auto specs = read_gain_set(json::Document::parse(text, file_name), nullptr, nullptr, plugins);
    open_plugins(specs, plugins, nullptr);
    return specs;
}

}  // namespace stickslip
