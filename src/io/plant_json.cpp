#include "io/plant_json.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/schedule_json.hpp"
#include "sim/drill_string.hpp"

namespace stickslip {
namespace {

using json::Object;
using json::Range;
namespace lim = string_limits;

/// Keys only a string plant has; only the two-mass plant has J_b, c and k.
const std::vector<std::string> string_only_keys = {"sections", "material", "bha", "elements", "element_length_m",
                                                   "c_string", "c_mud_per_m"};

double read_J_r(Object& obj, const PlantParams& p) { return obj.number_or("J_r", p.J_r, Range::positive("kg m^2")); }

/// Table 1's top-drive and bit damping and bit friction: keys of both models. W_ob is a number
/// or a schedule (0: off bottom); the bit is its radius R_b or its size bit_diameter_m.
void read_damping_and_friction(Object& obj, PlantParams& p, Schedule& wob) {
    p.c_r = obj.number_or("c_r", p.c_r, Range::non_negative("N m s/rad"));
    p.c_b = obj.number_or("c_b", p.c_b, Range::non_negative("N m s/rad"));
    if (obj.has("W_ob")) {
        ScheduledValue w = read_scheduled(obj, "W_ob", Range::non_negative("N").at_most(plant_limits::max_W_ob_N));
        p.W_ob = w.final_value;
        wob = std::move(w.schedule);
    }
    if (obj.has("R_b") && obj.has("bit_diameter_m"))
        obj.fail("bit_diameter_m", "both R_b and bit_diameter_m given", "one of them: the bit's radius or its diameter");
    if (const auto d = obj.optional_number("bit_diameter_m", Range::positive("m").at_most(plant_limits::max_bit_diameter_m)))
        p.R_b = *d / 2.0;
    else
        p.R_b = obj.number_or("R_b", p.R_b, Range::positive("m"));
    p.mu_cb = obj.number_or("mu_cb", p.mu_cb, Range::non_negative(""));
    p.mu_sb = obj.number_or("mu_sb", p.mu_sb, Range::non_negative(""));
    p.gamma_b = obj.number_or("gamma_b", p.gamma_b, Range::non_negative(""));
    p.v_f = obj.number_or("v_f", p.v_f, Range::positive("rad/s"));
    p.D_v = obj.number_or("D_v", p.D_v, Range::positive("rad/s"));
    if (p.mu_cb > p.mu_sb)
        obj.fail(obj.has("mu_cb") ? "mu_cb" : "mu_sb",
                 "mu_cb = " + shortest_number(p.mu_cb) + " is greater than mu_sb = " + shortest_number(p.mu_sb),
                 "0 <= mu_cb <= mu_sb: kinetic friction does not exceed static friction");
}

void read_two_mass(Object& obj, PlantParams& p, Schedule& wob) {
    for (const std::string& key : string_only_keys)
        if (obj.has(key))
            obj.fail(key, "'" + key + "' is a key of the string plant",
                     "\"model\": \"string\" in the plant to give pipe sections; the two-mass plant has J_b, c and k");
    obj.allow_only({"model", "J_r", "J_b", "c", "k", "c_r", "c_b", "W_ob", "R_b", "bit_diameter_m", "mu_cb", "mu_sb",
                    "gamma_b", "v_f", "D_v"});
    p.J_r = read_J_r(obj, p);
    p.J_b = obj.number_or("J_b", p.J_b, Range::positive("kg m^2"));
    p.c = obj.number_or("c", p.c, Range::non_negative("N m s/rad"));
    p.k = obj.number_or("k", p.k, Range::positive("N m/rad"));
    read_damping_and_friction(obj, p, wob);
}

/// length_m, od_m, id_m of a pipe section or of the BHA, with 0 <= ID < OD.
PipeSection read_geometry(Object& o) {
    PipeSection g;
    g.length_m = o.number("length_m", Range::positive("m").at_most(lim::max_length_m));
    g.od_m = o.number("od_m", Range::positive("m").at_most(lim::max_diameter_m));
    g.id_m = o.number("id_m", Range::non_negative("m").at_most(lim::max_diameter_m));
    if (g.id_m >= g.od_m)
        o.fail("id_m", "id_m = " + shortest_number(g.id_m) + " m is not less than od_m = " + shortest_number(g.od_m) + " m",
               "an inner diameter 0 <= id_m < od_m, m (0: solid)");
    return g;
}

void read_material(Object& obj, PipeMaterial& m) {
    auto mat = obj.optional_object("material");
    if (!mat) return;
    mat->allow_only({"G_Pa", "rho_kg_m3"});
    m.G_Pa = mat->number_or("G_Pa", m.G_Pa, Range::positive("Pa").at_most(lim::max_G_Pa));
    m.rho_kg_m3 = mat->number_or("rho_kg_m3", m.rho_kg_m3, Range::non_negative("kg/m^3").at_most(lim::max_rho_kg_m3));
}

std::vector<PipeSection> read_sections(Object& obj) {
    const std::string expected = "an array of 1 to " + std::to_string(lim::max_sections) +
                                 " pipe sections {\"length_m\", \"od_m\", \"id_m\"}, top to bottom";
    const json::Value v = obj.require("sections", expected);
    const auto items = v.array(lim::max_sections);
    if (items.empty()) v.fail("no sections", expected);
    std::vector<PipeSection> sections;
    double total = 0.0;
    for (const json::Value& item : items) {
        Object o = item.object();
        o.allow_only({"length_m", "od_m", "id_m"});
        sections.push_back(read_geometry(o));
        total += sections.back().length_m;
    }
    if (total > lim::max_length_m)
        v.fail("the sections add up to " + shortest_number(total) + " m",
               "a string of at most " + shortest_number(lim::max_length_m) + " m");
    return sections;
}

/// "bha": {"J": kg m²} or a rigid section {"length_m", "od_m", "id_m"} of the string's material.
double read_bha(Object& obj, const PipeMaterial& m) {
    const std::string expected = "{\"J\": kg m^2} or a rigid section {\"length_m\", \"od_m\", \"id_m\"} (inertia "
                                 "rho I_p L, lumped at the bit)";
    Object b = obj.require("bha", expected).object();
    if (b.has("J")) {
        for (const char* key : {"length_m", "od_m", "id_m"})
            if (b.has(key)) b.fail(key, std::string("both J and ") + key + " given", "one of " + expected);
        b.allow_only({"J"});
        return b.number("J", Range::non_negative("kg m^2").at_most(lim::max_bha_J));
    }
    b.allow_only({"J", "length_m", "od_m", "id_m"});
    if (b.keys().empty()) b.fail("an empty object", expected);
    const PipeSection g = read_geometry(b);
    return m.rho_kg_m3 * polar_moment(g) * g.length_m;
}

/// "elements": N or "element_length_m": l (N = L / l rounded, at least one per section).
int read_elements(Object& obj, const std::vector<PipeSection>& sections, int fallback) {
    const int sections_n = static_cast<int>(sections.size());
    const std::string expected = "elements: a whole number from " + std::to_string(sections_n) + " (one per section) to " +
                                 std::to_string(lim::max_elements) + ", or element_length_m";
    if (obj.has("elements") && obj.has("element_length_m"))
        obj.fail("element_length_m", "both elements and element_length_m given", "one of them: " + expected);
    int n = fallback;
    std::string key = "elements";
    if (const auto l = obj.optional_number("element_length_m", Range::positive("m").at_most(lim::max_length_m))) {
        double total = 0.0;
        for (const PipeSection& s : sections) total += s.length_m;
        const double count = std::max(1.0, std::round(total / *l));
        if (count > lim::max_elements)
            obj.fail("element_length_m",
                     shortest_number(*l) + " m elements make " + shortest_number(count) + " elements of a " +
                         shortest_number(total) + " m string",
                     "at most " + std::to_string(lim::max_elements) + " elements: element_length_m >= " +
                         shortest_number(total / lim::max_elements) + " m");
        n = static_cast<int>(count);
        key = "element_length_m";
    } else {
        n = static_cast<int>(obj.optional_integer("elements", 1, lim::max_elements).value_or(fallback));
    }
    if (n < sections_n)
        obj.fail(key, std::to_string(n) + " elements for " + std::to_string(sections_n) + " sections", expected);
    return n;
}

void read_string(Object& obj, Scenario& s) {
    for (const char* key : {"J_b", "c", "k"})
        if (obj.has(key))
            obj.fail(key, std::string(key) + " given for a string plant",
                     "no J_b, c or k with \"model\": \"string\": they follow from the geometry (k = 1 / sum of "
                     "l / (G I_p), c = c_string, J_b = J_BHA + J_pipe / 3)");
    obj.allow_only({"model", "sections", "material", "bha", "elements", "element_length_m", "c_string", "c_mud_per_m",
                    "J_r", "c_r", "c_b", "W_ob", "R_b", "bit_diameter_m", "mu_cb", "mu_sb", "gamma_b", "v_f", "D_v"});
    StringParams sp;
    sp.sections = read_sections(obj);
    read_material(obj, sp.material);
    sp.J_bha = read_bha(obj, sp.material);
    sp.elements = read_elements(obj, sp.sections, sp.elements);
    sp.c_string = obj.number_or("c_string", sp.c_string, Range::non_negative("N m s/rad").at_most(lim::max_c_string));
    sp.c_mud_per_m = obj.number_or("c_mud_per_m", sp.c_mud_per_m, Range::non_negative("N m s/rad per m").at_most(lim::max_c_mud_per_m));
    PlantParams p;
    p.J_r = read_J_r(obj, p);
    read_damping_and_friction(obj, p, s.W_ob_schedule);

    // Every node needs inertia: massless pipe (rho = 0) only as a single element, a BHA of
    // zero inertia only on pipe with mass.
    const TorsionalChain chain = build_chain(sp, p);
    for (std::size_t i = 1; i < chain.inertia.size(); ++i)
        if (!(chain.inertia[i] > 0.0 && std::isfinite(chain.inertia[i]))) {
            const bool bit = i + 1 == chain.inertia.size();
            if (bit && sp.material.rho_kg_m3 > 0.0)
                obj.fail("bha", "the bit node has no inertia", "a BHA with J > 0, or pipe of density > 0");
            obj.fail(obj.has("material") ? "material" : "bha",
                     "node " + std::to_string(i) + " of " + std::to_string(chain.elements()) + " has no inertia",
                     "pipe of density rho_kg_m3 > 0, or massless pipe as a single element (elements: 1) with a BHA "
                     "of J > 0");
        }
    s.string = sp;
    s.plant = equivalent_two_mass(sp, p);
}

}  // namespace

const std::vector<std::string>& plant_model_names() {
    static const std::vector<std::string> names = {"two-mass", "string"};
    return names;
}

void read_plant(Object& root, Scenario& s) {
    auto obj = root.optional_object("plant");
    if (!obj) return;
    std::string model = "two-mass";
    if (auto v = obj->get("model")) {
        model = v->string(64);
        if (std::find(plant_model_names().begin(), plant_model_names().end(), model) == plant_model_names().end()) {
            std::string what = "unknown model '" + model + "'";
            if (const auto near = nearest_name(model, plant_model_names())) what += "; did you mean '" + *near + "'?";
            v->fail(what, "\"two-mass\" (docs/model.md section 1, the default) or \"string\" (pipe sections, docs/model.md section 8)");
        }
    }
    if (model == "string")
        read_string(*obj, s);
    else
        read_two_mass(*obj, s.plant, s.W_ob_schedule);
}

nlohmann::ordered_json plant_to_json(const Scenario& s) {
    const PlantParams& p = s.plant;
    const json::Json wob = s.W_ob_schedule.empty() ? json::Json(p.W_ob) : schedule_to_json(s.W_ob_schedule);
    if (!s.string)
        return {{"J_r", p.J_r},     {"J_b", p.J_b},     {"c", p.c},         {"k", p.k},         {"c_r", p.c_r},
                {"c_b", p.c_b},     {"W_ob", wob},      {"R_b", p.R_b},     {"mu_cb", p.mu_cb}, {"mu_sb", p.mu_sb},
                {"gamma_b", p.gamma_b}, {"v_f", p.v_f}, {"D_v", p.D_v}};
    const StringParams& sp = *s.string;
    nlohmann::ordered_json sections = nlohmann::ordered_json::array();
    for (const PipeSection& sec : sp.sections)
        sections.push_back({{"length_m", sec.length_m}, {"od_m", sec.od_m}, {"id_m", sec.id_m}});
    return {{"model", "string"},
            {"sections", sections},
            {"material", {{"G_Pa", sp.material.G_Pa}, {"rho_kg_m3", sp.material.rho_kg_m3}}},
            {"bha", {{"J", sp.J_bha}}},
            {"elements", sp.elements},
            {"c_string", sp.c_string},
            {"c_mud_per_m", sp.c_mud_per_m},
            {"J_r", p.J_r},     {"c_r", p.c_r},     {"c_b", p.c_b},         {"W_ob", wob},    {"R_b", p.R_b},
            {"mu_cb", p.mu_cb}, {"mu_sb", p.mu_sb}, {"gamma_b", p.gamma_b}, {"v_f", p.v_f},   {"D_v", p.D_v}};
}

}  // namespace stickslip
