#include "map/map_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include "base/input_error.hpp"
#include "base/input_file.hpp"
#include "base/warnings.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_json.hpp"
#include "io/speed_check.hpp"
#include "io/user_controller_json.hpp"
#include "sim/controller_registry.hpp"
#include "sim/sampled.hpp"

namespace stickslip::map {
namespace {

using json::Object;
using json::Range;

/// The scenario's bit cuts rock on the lumped plant (its axial keys are W_0_N, mass_kg, ...).
bool lumped_axial(const Scenario& s) { return s.bit_rock && !s.model->distributed(); }

/// A numeric scenario key an axis may vary: its unit, display label and value in a scenario.
struct KeyInfo {
    const char* key;
    const char* unit;
    const char* label;
    double (*value)(const Scenario&);
};

constexpr double kRpmPerRadS = 60.0 / (2.0 * std::numbers::pi);

const KeyInfo kKeys[] = {
    {"drive.omega_ref", "rad/s", "ω_{ref}", [](const Scenario& s) { return s.drive.omega_ref; }},
    {"drive.rpm", "rpm", "ω_{ref}", [](const Scenario& s) { return s.drive.omega_ref * kRpmPerRadS; }},
    {"drive.ramp_s", "s", "ramp", [](const Scenario& s) { return s.drive.ramp_s; }},
    {"plant.W_ob", "N", "W_{ob}", [](const Scenario& s) { return s.plant.W_ob; }},
    {"plant.R_b", "m", "R_b", [](const Scenario& s) { return s.plant.R_b; }},
    {"plant.J_r", "kg m²", "J_r", [](const Scenario& s) { return s.plant.J_r; }},
    {"plant.J_b", "kg m²", "J_b", [](const Scenario& s) { return s.plant.J_b; }},
    {"plant.c", "N m s/rad", "c", [](const Scenario& s) { return s.plant.c; }},
    {"plant.k", "N m/rad", "k", [](const Scenario& s) { return s.plant.k; }},
    {"plant.c_r", "N m s/rad", "c_r", [](const Scenario& s) { return s.plant.c_r; }},
    {"plant.c_b", "N m s/rad", "c_b", [](const Scenario& s) { return s.plant.c_b; }},
    {"plant.mu_cb", "", "μ_{cb}", [](const Scenario& s) { return s.plant.mu_cb; }},
    {"plant.mu_sb", "", "μ_{sb}", [](const Scenario& s) { return s.plant.mu_sb; }},
    {"plant.gamma_b", "", "γ_b", [](const Scenario& s) { return s.plant.gamma_b; }},
    {"plant.v_f", "rad/s", "v_f", [](const Scenario& s) { return s.plant.v_f; }},
    {"plant.D_v", "rad/s", "D_v", [](const Scenario& s) { return s.plant.D_v; }},
    {"initial.omega_r", "rad/s", "ω_r(0)", [](const Scenario& s) { return s.initial.omega_r; }},
    {"initial.omega_b", "rad/s", "ω_b(0)", [](const Scenario& s) { return s.initial.omega_b; }},
    {"initial.twist", "rad", "Δφ(0)", [](const Scenario& s) { return s.initial.twist; }},
    {"observer.D_2", "", "D_2", [](const Scenario& s) { return s.observer.D_2; }},
    {"observer.D_3", "", "D_3", [](const Scenario& s) { return s.observer.D_3; }},
    {"observer.D_4", "", "D_4", [](const Scenario& s) { return s.observer.D_4; }},
    {"observer.T_e", "s", "T_e", [](const Scenario& s) { return s.observer.T_e; }},
    {"torque_limit_Nm", "N m", "T_{max}", [](const Scenario& s) { return s.torque_limit_Nm.value_or(NAN); }},
    // A bit that cuts rock (docs/model.md §12): NaN on a scenario without one.
    // The lumped plant's axial keys, and a string's hook load or autodriller set point.
    {"plant.axial.W_0_N", "N", "W_0", [](const Scenario& s) { return lumped_axial(s) ? s.bit_rock->axial.W_0_N : NAN; }},
    {"plant.axial.mass_kg", "kg", "M", [](const Scenario& s) { return lumped_axial(s) ? s.bit_rock->axial.mass_kg : NAN; }},
    {"plant.axial.damping_N_s_m", "N s/m", "c_a", [](const Scenario& s) {
         return lumped_axial(s) ? s.bit_rock->axial.damping_N_s_m : NAN;
     }},
    {"plant.axial.hook_load_N", "N", "hook load", [](const Scenario& s) {
         return s.bit_rock && s.model->distributed() && !s.bit_rock->string.block ? s.bit_rock->string.hook_load_N : NAN;
     }},
    {"plant.axial.autodriller.wob_N", "N", "WOB set point", [](const Scenario& s) {
         const auto& block = s.bit_rock ? s.bit_rock->string.block : std::nullopt;
         return s.model->distributed() && block && block->autodriller && block->driller.hold == Autodriller::Hold::WeightOnBit
                    ? block->driller.set_point
                    : NAN;
     }},
    {"plant.bit.wearflat_m", "m", "ℓ", [](const Scenario& s) { return s.bit_rock ? s.bit_rock->bit.wearflat_m : NAN; }},
    {"plant.bit.epsilon_Pa", "Pa", "ε", [](const Scenario& s) { return s.bit_rock ? s.bit_rock->bit.epsilon_Pa : NAN; }},
    {"duration_s", "s", "duration", [](const Scenario& s) { return s.duration_s; }},
    {"metrics.window_s", "s", "window", [](const Scenario& s) { return s.metrics_window_s; }},
};

const KeyInfo* find_key(const std::string& key) {
    for (const KeyInfo& k : kKeys)
        if (key == k.key) return &k;
    return nullptr;
}

std::string read_bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
    for (const unsigned char b : bytes) h = (h ^ b) * 0x100000001b3ull;
    return h;
}

std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

Axis read_axis(const json::Value& v, const Scenario& base) {
    Object o = v.object();
    o.allow_only({"key", "from", "to", "count", "spacing"});
    Axis a;
    a.key = o.string("key", 64);
    std::vector<std::string> known = axis_keys();
    known.push_back(kGainScale);
    if (a.key == kGainScale) {
        a.label = "gain scale";
    } else if (const KeyInfo* k = find_key(a.key)) {
        a.unit = k->unit;
        a.label = k->label;
        a.base = k->value(base);
        if (!std::isfinite(a.base))
            o.fail("key", "the base scenario has no " + a.key, "a key the base scenario sets, or gain_scale");
    } else {
        std::string what = "unknown axis key '" + a.key + "'";
        if (const auto near = nearest_name(a.key, known)) what += "; did you mean '" + *near + "'?";
        o.fail("key", what, "one of: " + join(known));
    }
    a.from = o.number("from", Range::any(a.unit));
    a.to = o.number("to", Range::any(a.unit));
    a.count = static_cast<int>(o.integer("count", 2, map_limits::max_axis_count, "points"));
    const std::vector<std::string>& spacings = axis_spacings();
    const std::string spacing = o.optional_string("spacing", 16).value_or(spacings.front());
    if (std::find(spacings.begin(), spacings.end(), spacing) == spacings.end())
        o.fail("spacing", "unknown spacing '" + spacing + "'", "\"linear\" or \"log\"");
    a.log = spacing == spacings[1];
    if (!(a.from < a.to))
        o.fail("to", "the range " + shortest_number(a.from) + " to " + shortest_number(a.to) +
                         " is empty or reversed", "to greater than from");
    if (a.log && !(a.from > 0.0))
        o.fail("from", "a log axis from " + shortest_number(a.from) + " passes through zero or below",
               "from > 0 for \"spacing\": \"log\"");
    if (a.key == kGainScale && !(a.from > 0.0))
        o.fail("from", "gain scale " + shortest_number(a.from) + " is not positive", "a factor > 0");
    o.finish();
    for (int i = 0; i < a.count; ++i) a.values.push_back(grid_value(a.from, a.to, a.count, a.log, i));
    return a;
}

/// The speed reference as the file gives it: under "omega_ref" (rad/s) or "rpm", and the
/// factor from the axis's unit to the file's.
std::pair<std::string, double> speed_key(const nlohmann::ordered_json& drive, const std::string& axis_leaf) {
    const bool axis_rpm = axis_leaf == "rpm";
    if (drive.contains("rpm")) return {"rpm", axis_rpm ? 1.0 : kRpmPerRadS};
    if (drive.contains("omega_ref") || !axis_rpm) return {"omega_ref", axis_rpm ? 1.0 / kRpmPerRadS : 1.0};
    return {"rpm", 1.0};
}

/// Sets a dotted key ("plant.W_ob") in a scenario document. A schedule there ([[t, v], ...])
/// is scaled to end at the value: the drilling sequence stays, its level moves. A speed axis
/// sets the speed in whichever unit the file gives it (omega_ref or rpm). std::domain_error for
/// a schedule that ends at 0, which no factor can move.
void set_key(nlohmann::ordered_json& j, const std::string& key, double value) {
    nlohmann::ordered_json* at = &j;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
        at = &(*at)[key.substr(start, dot - start)];
    std::string leaf = key.substr(start);
    if (key == "drive.omega_ref" || key == "drive.rpm") {
        const auto [file_leaf, factor] = speed_key(*at, leaf);
        leaf = file_leaf;
        value *= factor;
    }
    nlohmann::ordered_json& v = (*at)[leaf];
    if (!v.is_array()) {
        v = value;
        return;
    }
    const double last = v.back().at(1).get<double>();
    if (!(last != 0.0)) throw std::domain_error("the base scenario's " + key + " schedule ends at 0, which no axis can scale");
    for (auto& point : v) point[1] = point[1].get<double>() * (value / last);
    v.back()[1] = value;  // exactly the grid's value, whatever the rounding of the factor
}

/// The scenario of every cell: the base file with the axis values written in, read by the
/// scenario loader itself, so a cell is exactly what `simulate` gives on such a file.
std::vector<Scenario> build_cells(const MapSpec& m, const std::string& scenario_text, const Object& root) {
    std::vector<std::size_t> scenario_axes;
    for (std::size_t a = 0; a < m.axes.size(); ++a)
        if (m.axes[a].key != kGainScale) scenario_axes.push_back(a);
    std::vector<Scenario> cells;
    cells.reserve(m.axes.size() == 1 ? m.axes[0].values.size() : m.axes[0].values.size() * m.axes[1].values.size());
    const auto base_json = nlohmann::ordered_json::parse(scenario_text);
    const std::size_t n = m.axes.size() == 1 ? m.axes[0].values.size()
                                             : m.axes[0].values.size() * m.axes[1].values.size();
    for (std::size_t cell = 0; cell < n; ++cell) {
        if (scenario_axes.empty()) {
            cells.push_back(m.base);
            continue;
        }
        const std::vector<double> values = m.cell_values(cell);
        nlohmann::ordered_json j = base_json;
        std::string where;
        for (const std::size_t a : scenario_axes) {
            try {
                set_key(j, m.axes[a].key, values[a]);
            } catch (const std::domain_error& e) {
                root.fail("axes", e.what(), "a schedule that ends above 0, or another axis key");
            }
            where += (where.empty() ? "" : ", ") + m.axes[a].key + " = " + shortest_number(values[a]);
        }
        try {
            // The base scenario warned when it loaded, and the axes once: not once per cell.
            cells.push_back(parse_scenario(j.dump(), m.scenario_file.string(), {.warnings = false, .announce_plugins = false}));
        } catch (const InputError& e) {
            root.fail("axes", "the cell " + where + " makes an invalid scenario: " + e.what(),
                      "axis ranges inside the scenario keys' allowed ranges");
        }
    }
    return cells;
}

}  // namespace

std::string key_label(const std::string& key) {
    const KeyInfo* k = find_key(key);
    return k ? k->label : key;
}

double key_value(const Scenario& scenario, const std::string& key) {
    const KeyInfo* k = find_key(key);
    return k ? k->value(scenario) : NAN;
}

const std::vector<std::string>& axis_spacings() {
    static const std::vector<std::string> names = {"linear", "log"};
    return names;
}

const std::vector<std::string>& axis_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const KeyInfo& info : kKeys) k.push_back(info.key);
        return k;
    }();
    return keys;
}

double grid_value(double from, double to, int count, bool log, int i) {
    if (i <= 0) return from;
    if (i >= count - 1) return to;
    const double share = static_cast<double>(i) / (count - 1);
    if (!log) return from + (to - from) * share;
    // Rounded so the grid does not depend on the last bit of the C library's pow.
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", from * std::pow(to / from, share));
    return std::strtod(text, nullptr);
}

std::vector<int> MapSpec::cell_indices(std::size_t cell) const {
    if (axes.size() == 1) return {static_cast<int>(cell)};
    const std::size_t inner = axes[1].values.size();
    return {static_cast<int>(cell / inner), static_cast<int>(cell % inner)};
}

std::vector<double> MapSpec::cell_values(std::size_t cell) const {
    const std::vector<int> idx = cell_indices(cell);
    std::vector<double> v;
    for (std::size_t a = 0; a < axes.size(); ++a) v.push_back(axes[a].values[static_cast<std::size_t>(idx[a])]);
    return v;
}

double MapSpec::gain_scale(std::size_t cell) const {
    const std::vector<double> v = cell_values(cell);
    for (std::size_t a = 0; a < axes.size(); ++a)
        if (axes[a].key == kGainScale) return v[a];
    return 1.0;
}

std::string scenario_with_keys(std::string_view scenario_text, const std::vector<std::pair<std::string, double>>& keys) {
    auto j = nlohmann::ordered_json::parse(scenario_text);
    for (const auto& [key, value] : keys) set_key(j, key, value);
    return j.dump();
}

ControllerSpec scale_gains(const ControllerSpec& spec, double factor) {
    // The gains the registry entry marks as scaled; shape parameters (N, Phi) stay.
    ControllerSpec s = spec;
    const ControllerEntry& e = controller_entry(spec.kind);
    for (std::size_t i = 0; i < e.gains.size(); ++i)
        if (e.gains[i].scaled) s.gains.at(i) *= factor;
    return s;
}

namespace {

MapSpec read_map(const json::Document& doc, const std::filesystem::path& file, const std::string& map_text) {
    Object root = doc.root();
    root.optional_string("$schema", map_limits::max_path_length);  // for editors (docs/schemas.md); ignored
    root.allow_only({"title", "scenario", "gains", "controllers", "axes", "marks", "uncertainty"});
    MapSpec m;
    m.file = file;
    m.name = file.stem().string();

    const std::string scenario_name = root.string("scenario", map_limits::max_path_length);
    m.scenario_file = file.parent_path() / scenario_name;
    if (const auto problem = input_file_problem(m.scenario_file))
        root.fail("scenario", "no scenario file " + m.scenario_file.string() + " (" + *problem + ")",
                  "a scenario file path, relative to the map file");
    try {
        m.base = load_scenario(m.scenario_file, {.announce_plugins = false});  // the map's own announced below
    } catch (const InputError& e) {  // name the map file and key too (found by tests/fuzz/fuzz_map)
        root.fail("scenario", std::string("bad scenario: ") + e.what());
    }
    if (m.base.drive.open_loop)
        root.fail("scenario", "scenario '" + m.base.name + "' is open loop (drive.torque_Nm)",
                  "a speed-driven scenario: a map compares controllers at fixed gains");

    // The gains: the base scenario's, or a gain-set file's (a gain protocol, docs/model.md §7).
    std::vector<ControllerSpec> gains = m.base.controllers;
    std::string gain_source = m.scenario_file.string();
    std::vector<std::filesystem::path> gain_files;
    if (!m.base.gain_set.empty()) gain_files.push_back(m.scenario_file.parent_path() / m.base.gain_set);
    if (auto g = root.get("gains")) {
        const std::filesystem::path gain_file = file.parent_path() / g->string(map_limits::max_path_length);
        if (const auto problem = input_file_problem(gain_file))
            g->fail("no gain-set file " + gain_file.string() + " (" + *problem + ")",
                    "a gain-set file path, relative to the map file");
        gains = load_gain_set(gain_file, &m.base, {.announce_plugins = false});
        gain_source = gain_file.string();
        gain_files.push_back(gain_file);
    }
    std::vector<std::string> available;
    for (const auto& c : gains) available.push_back(controller_name(c.kind));
    if (auto names = root.optional_array("controllers", map_limits::max_controllers)) {
        if (names->empty()) root.fail("controllers", "the list is empty", "1 or more controller names");
        for (const json::Value& v : *names) {
            const std::string name = v.string(64);
            const auto it = std::find(available.begin(), available.end(), name);
            if (it == available.end()) {
                std::string what = "controller '" + name + "' has no gains in " + gain_source;
                if (const auto near = nearest_name(name, available)) what += "; did you mean '" + *near + "'?";
                v.fail(what, "one of: " + join(available));
            }
            const ControllerSpec& spec = gains[static_cast<std::size_t>(it - available.begin())];
            for (const auto& c : m.controllers)
                if (c.kind == spec.kind) v.fail("controller '" + name + "' is listed twice", "each controller once");
            m.controllers.push_back(spec);
        }
    } else {
        m.controllers = gains;
    }
    announce_plugins(m.controllers);  // the plugins this map runs, not every one its scenario names

    const auto axes = root.array("axes", map_limits::max_axes + 1);
    if (axes.empty() || axes.size() > map_limits::max_axes)
        root.fail("axes", std::to_string(axes.size()) + " axes", "one or two axis objects");
    for (const json::Value& v : axes) {
        m.axes.push_back(read_axis(v, m.base));
        // A speed axis beyond what rigs turn is probably in the other unit: said once, not refused.
        const Axis& a = m.axes.back();
        if (a.key == "drive.omega_ref" || a.key == "drive.rpm")
            for (const double end : {a.to, a.from})
                if (const auto note = speed_warning(v.file() + ": " + v.path(), a.key.substr(6), end, true)) {
                    warn(*note);
                    break;
                }
    }
    if (m.axes.size() == 2 && m.axes[0].key == m.axes[1].key)
        axes[1].fail("the key '" + m.axes[1].key + "' is already the first axis", "two different keys");
    long runs = static_cast<long>(m.controllers.size());
    for (const Axis& a : m.axes) runs *= a.count;
    if (runs > map_limits::max_runs)
        root.fail("axes", std::to_string(runs) + " runs (cells x controllers)",
                  "at most " + std::to_string(map_limits::max_runs) + " runs");

    if (auto marks = root.optional_array("marks", map_limits::max_marks)) {
        for (const json::Value& v : *marks) {
            Object o = v.object();
            Mark mark;
            mark.label = o.string("label", map_limits::max_label_length);
            for (const Axis& a : m.axes) mark.at.push_back(o.number(a.key, Range::any(a.unit)));
            o.finish();
            m.marks.push_back(std::move(mark));
        }
    }
    m.title = root.optional_string("title", map_limits::max_title_length).value_or("Stick-slip map: " + m.base.title);
    const std::string scenario_text = read_bytes(m.scenario_file);
    if (auto u = root.optional_object("uncertainty")) {
        std::vector<std::string> axis_keys_in_use;
        for (const Axis& a : m.axes) axis_keys_in_use.push_back(a.key);
        m.uncertainty = read_uncertainty(*u, axis_keys_in_use, scenario_text, m.scenario_file);
        m.scenario_text = scenario_text;
    }
    root.finish();

    m.hash = fnv1a(fnv1a(0xcbf29ce484222325ull, map_text), scenario_text);
    // The gains count too: a gain-set file edited between shards is another spec.
    for (const auto& g : gain_files) m.hash = fnv1a(m.hash, read_bytes(g));
    // And a plugin's code: rebuilt between shards, it is another spec.
    for (const ControllerSpec& c : m.controllers)
        if (c.sampled)
            for (const auto& [key, value] : c.sampled->provenance())
                if (key == "sha256") m.hash = fnv1a(m.hash, value);
    m.cells = build_cells(m, scenario_text, root);
    return m;
}

}  // namespace

MapSpec load_map(const std::filesystem::path& file) {
    const json::Document doc = json::Document::load(file);
    return read_map(doc, file, read_bytes(file));
}

MapSpec parse_map(std::string_view text, const std::filesystem::path& file) {
    return read_map(json::Document::parse(text, file.string()), file, std::string(text));
}

}  // namespace stickslip::map
