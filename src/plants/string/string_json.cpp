#include "io/bit_json.hpp"
#include "plants/string/string_json.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "plants/string/string_plant.hpp"

namespace stickslip {
namespace {

using json::Object;
using json::Range;
namespace string_lim = string_limits;

const char* const kString = "string";

/// length_m, od_m, id_m of a pipe section or of the BHA, with 0 <= ID < OD.
PipeSection read_geometry(Object& o) {
    PipeSection g;
    g.length_m = o.number("length_m", Range::positive("m").at_most(string_lim::max_length_m));
    g.od_m = o.number("od_m", Range::positive("m").at_most(string_lim::max_diameter_m));
    g.id_m = o.number("id_m", Range::non_negative("m").at_most(string_lim::max_diameter_m));
    if (g.id_m >= g.od_m)
        o.fail("id_m", "id_m = " + shortest_number(g.id_m) + " m is not less than od_m = " + shortest_number(g.od_m) + " m",
               "an inner diameter 0 <= id_m < od_m, m (0: solid)");
    return g;
}

void read_material(Object& obj, PipeMaterial& m) {
    auto mat = obj.optional_object("material");
    if (!mat) return;
    mat->allow_only({"G_Pa", "rho_kg_m3"});
    m.G_Pa = mat->number_or("G_Pa", m.G_Pa, Range::positive("Pa").at_most(string_lim::max_G_Pa));
    m.rho_kg_m3 = mat->number_or("rho_kg_m3", m.rho_kg_m3, Range::non_negative("kg/m^3").at_most(string_lim::max_rho_kg_m3));
}

std::vector<PipeSection> read_sections(Object& obj) {
    const std::string expected = "an array of 1 to " + std::to_string(string_lim::max_sections) +
                                 " pipe sections {\"length_m\", \"od_m\", \"id_m\"}, top to bottom";
    const json::Value v = obj.require("sections", expected);
    const auto items = v.array(string_lim::max_sections);
    if (items.empty()) v.fail("no sections", expected);
    std::vector<PipeSection> sections;
    double total = 0.0;
    for (const json::Value& item : items) {
        Object o = item.object();
        o.allow_only({"length_m", "od_m", "id_m"});
        sections.push_back(read_geometry(o));
        total += sections.back().length_m;
    }
    if (total > string_lim::max_length_m)
        v.fail("the sections add up to " + shortest_number(total) + " m",
               "a string of at most " + shortest_number(string_lim::max_length_m) + " m");
    return sections;
}

/// "bha": {"J": kg m², "mass_kg": kg} or a rigid section {"length_m", "od_m", "id_m"} of the
/// string's material; its mass matters only to a bit that cuts rock (docs/model.md §12).
void read_bha(Object& obj, StringParams& sp) {
    const PipeMaterial& m = sp.material;
    const std::string expected = "{\"J\": kg m^2} (and its \"mass_kg\") or a rigid section {\"length_m\", \"od_m\", \"id_m\"} "
                                 "(inertia rho I_p L and mass rho A L, lumped at the bit)";
    Object b = obj.require("bha", expected).object();
    if (b.has("J")) {
        for (const char* key : {"length_m", "od_m", "id_m"})
            if (b.has(key)) b.fail(key, std::string("both J and ") + key + " given", "one of " + expected);
        b.allow_only({"J", "mass_kg"});
        sp.J_bha = b.number("J", Range::non_negative("kg m^2").at_most(string_lim::max_bha_J));
        sp.bha_mass_kg = b.number_or("mass_kg", 0.0, Range::non_negative("kg").at_most(string_lim::max_bha_mass_kg));
        return;
    }
    b.allow_only({"J", "length_m", "od_m", "id_m"});
    if (b.keys().empty()) b.fail("an empty object", expected);
    const PipeSection g = read_geometry(b);
    sp.J_bha = m.rho_kg_m3 * polar_moment(g) * g.length_m;
    sp.bha_mass_kg = m.rho_kg_m3 * section_area(g) * g.length_m;
}

/// "elements": N or "element_length_m": l (N = L / l rounded, at least one per section).
int read_elements(Object& obj, const std::vector<PipeSection>& sections, int fallback) {
    const int sections_n = static_cast<int>(sections.size());
    const std::string expected = "elements: a whole number from " + std::to_string(sections_n) + " (one per section) to " +
                                 std::to_string(string_lim::max_elements) + ", or element_length_m";
    if (obj.has("elements") && obj.has("element_length_m"))
        obj.fail("element_length_m", "both elements and element_length_m given", "one of them: " + expected);
    int n = fallback;
    std::string key = "elements";
    if (const auto l = obj.optional_number("element_length_m", Range::positive("m").at_most(string_lim::max_length_m))) {
        double total = 0.0;
        for (const PipeSection& s : sections) total += s.length_m;
        const double count = std::max(1.0, std::round(total / *l));
        if (count > string_lim::max_elements)
            obj.fail("element_length_m",
                     shortest_number(*l) + " m elements make " + shortest_number(count) + " elements of a " +
                         shortest_number(total) + " m string",
                     "at most " + std::to_string(string_lim::max_elements) + " elements: element_length_m >= " +
                         shortest_number(total / string_lim::max_elements) + " m");
        n = static_cast<int>(count);
        key = "element_length_m";
    } else {
        n = static_cast<int>(obj.optional_integer("elements", 1, string_lim::max_elements).value_or(fallback));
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
    allow_only_keys_of(obj, kString);
    StringParams sp;
    sp.sections = read_sections(obj);
    read_material(obj, sp.material);
    read_bha(obj, sp);
    sp.elements = read_elements(obj, sp.sections, sp.elements);
    sp.c_string = obj.number_or("c_string", sp.c_string, Range::non_negative("N m s/rad").at_most(string_lim::max_c_string));
    sp.c_mud_per_m = obj.number_or("c_mud_per_m", sp.c_mud_per_m, Range::non_negative("N m s/rad per m").at_most(string_lim::max_c_mud_per_m));
    PlantParams p;
    p.J_r = read_J_r(obj, p);
    read_damping_and_friction(obj, p, s.W_ob_schedule);
    read_bit_and_axial(obj, s, AxialModel::String);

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
    // Every element must have a stiffness whose compliance is a number: G I_p / l underflows
    // for a modulus or a diameter so small that no pipe has it, which the ranges let through.
    for (std::size_t i = 0; i < chain.stiffness.size(); ++i)
        if (!(std::isfinite(1.0 / chain.stiffness[i]) && std::isfinite(chain.stiffness[i])))
            obj.fail(obj.has("material") ? "material" : "sections",
                     "element " + std::to_string(i + 1) + " of " + std::to_string(chain.elements()) +
                         " has no torsional stiffness (G I_p / l = " + shortest_number(chain.stiffness[i]) + " N m/rad)",
                     "a shear modulus G_Pa and pipe diameters that give each element a stiffness > 0 (steel: G_Pa 79.3e9)");
    s.plant = p;
    use_string_plant(s, sp);
}

nlohmann::ordered_json write_string(const Scenario& s) {
    const StringParams& sp = *string_params(s);
    const PlantParams& p = s.plant;
    nlohmann::ordered_json sections = nlohmann::ordered_json::array();
    for (const PipeSection& sec : sp.sections)
        sections.push_back({{"length_m", sec.length_m}, {"od_m", sec.od_m}, {"id_m", sec.id_m}});
    nlohmann::ordered_json j = {{"model", kString},
                                {"sections", sections},
                                {"material", {{"G_Pa", sp.material.G_Pa}, {"rho_kg_m3", sp.material.rho_kg_m3}}},
                                {"bha", s.bit_rock && sp.bha_mass_kg > 0.0 ? nlohmann::ordered_json{{"J", sp.J_bha}, {"mass_kg", sp.bha_mass_kg}}
                                                             : nlohmann::ordered_json{{"J", sp.J_bha}}},
                                {"elements", sp.elements},
                                {"c_string", sp.c_string},
                                {"c_mud_per_m", sp.c_mud_per_m},
                                {"J_r", p.J_r}};
    write_damping_and_friction(s, j);
    write_bit_and_axial(s, AxialModel::String, j);
    return j;
}

/// length_m, od_m, id_m of a pipe section or a rigid BHA (read_geometry).
schema::Json geometry_schema(std::string_view what) {
    using namespace schema;
    namespace sl = string_limits;
    return ObjectSchema(what)
        .required("length_m", number("Length", Range::positive("m").at_most(sl::max_length_m)))
        .required("od_m", number("Outer diameter", Range::positive("m").at_most(sl::max_diameter_m)))
        .required("id_m", number("Inner diameter, < od_m (0: solid)", Range::non_negative("m").at_most(sl::max_diameter_m)))
        .build();
}

schema::Json string_schema() {
    using namespace schema;
    namespace sl = string_limits;
    const StringParams sp;
    const PipeMaterial m;
    ObjectSchema o("A drill string of pipe sections (docs/model.md section 8)");
    o.required("model", model_key_schema(kString));
    o.required("sections", array("Pipe sections, top to bottom, together at most " + shortest_number(sl::max_length_m) +
                                     " m",
                                 geometry_schema("A pipe section"), sl::max_sections, 1));
    o.key("material", ObjectSchema("The pipe's material (steel by default)")
                          .key("G_Pa", with_default(number("Shear modulus", Range::positive("Pa").at_most(sl::max_G_Pa)), m.G_Pa))
                          .key("rho_kg_m3", with_default(number("Density (0: massless pipe, only with elements 1)",
                                                                Range::non_negative("kg/m^3").at_most(sl::max_rho_kg_m3)),
                                                         m.rho_kg_m3))
                          .build());
    Json bha_J = ObjectSchema("The BHA as its inertia")
                     .required("J", number("BHA inertia (0 only on pipe with mass)",
                                           Range::non_negative("kg m^2").at_most(sl::max_bha_J)))
                     .key("mass_kg", with_default(number("BHA mass (the axial motion of a bit that cuts rock)",
                                                         Range::non_negative("kg").at_most(sl::max_bha_mass_kg)),
                                                  0.0))
                     .build();
    o.required("bha", {{"description", "The BHA, lumped at the bit: {\"J\": kg m^2} or a rigid section of the "
                                       "material {\"length_m\", \"od_m\", \"id_m\"}"},
                       {"oneOf", Json::array({bha_J, geometry_schema("The BHA as a rigid section of the material")})}});
    o.key("elements", with_default(integer("Pipe elements, at least one per section", 1, sl::max_elements), sp.elements));
    o.key("element_length_m", number("Target element length, instead of elements",
                                     Range::positive("m").at_most(sl::max_length_m)));
    o.key("c_string", with_default(number("Series damping of the whole string (the two-mass c)",
                                          Range::non_negative("N m s/rad").at_most(sl::max_c_string)),
                                   sp.c_string));
    o.key("c_mud_per_m", with_default(number("Viscous drag of the mud on the pipe",
                                             Range::non_negative("N m s/rad per m").at_most(sl::max_c_mud_per_m)),
                                      sp.c_mud_per_m));
    shared_keys_schema(o);
    bit_and_axial_schema(o, AxialModel::String);
    o.rule("allOf", Json::array({one_bit_size_schema(), {{"not", {{"required", {"elements", "element_length_m"}}}}}}));
    return o.build();
}

}  // namespace

PlantFormat string_format() {
    return {kString,
            "pipe sections, docs/model.md section 8",
            {"model", "sections", "material", "bha", "elements", "element_length_m", "c_string", "c_mud_per_m", "J_r",
             "c_r", "c_b", "W_ob", "R_b", "bit_diameter_m", "mu_cb", "mu_sb", "gamma_b", "v_f", "D_v", "bit", "axial"},
            read_string,
            write_string,
            string_schema};
}

}  // namespace stickslip
