// "plant": {"model": "string", ...}: pipe sections load into Scenario::string with the
// equivalent two-mass model in Scenario::plant; bad geometry and steps too long for the
// chain's highest mode are refused with the JSON path; the writer gives the same scenario back.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <string>

#include "base/input_error.hpp"
#include "io/results.hpp"
#include "io/scenario_json.hpp"
#include "io/scenario_writer.hpp"
#include "plants/string/drill_string.hpp"
#include "plants/string/string_plant.hpp"

namespace stickslip {
namespace {

constexpr const char* kStringFile = "string.json";
const std::string kPipe = R"({"length_m": 1991.5, "od_m": 0.127, "id_m": 0.1086104})";

/// A closed-loop scenario whose plant object holds `plant` (after "model": "string"), and `extra` top-level keys.
std::string string_doc(const std::string& plant, const std::string& extra = "") {
    std::string s = R"({"name": "s", "drive": {"omega_ref": 9.32}, "controllers": {"pid": {"K_p": 1, "K_i": 2, "K_d": 0}},
  "plant": {"model": "string")";
    if (!plant.empty()) s += ", " + plant;
    s += "}";
    if (!extra.empty()) s += ", " + extra;
    return s + "}\n";
}

std::string paper_string(const std::string& more = "") {
    return R"("sections": [)" + kPipe + R"(], "bha": {"J": 312.1})" + (more.empty() ? "" : ", " + more);
}

std::string string_refused(const std::string& text, std::initializer_list<std::string> fragments) {
    try {
        parse_scenario(text, kStringFile);
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind(kStringFile, 0), 0u) << m;
        for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "'" << f << "' not in: " << m;
        return m;
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return {};
}

TEST(StringPlant, PaperEquivalentStringLoadsWithItsTwoMassDesignModel) {
    const Scenario s = parse_scenario(string_doc(paper_string()), kStringFile);
    ASSERT_NE(string_params(s), nullptr);
    const StringParams& sp = *string_params(s);
    ASSERT_EQ(sp.sections.size(), 1u);
    EXPECT_EQ(sp.sections[0].length_m, 1991.5);
    EXPECT_EQ(sp.sections[0].id_m, 0.1086104);
    EXPECT_EQ(sp.J_bha, 312.1);
    // Defaults: steel, 20 elements, c_string = Table 1's c, no mud.
    EXPECT_EQ(sp.material.G_Pa, 79.3e9);
    EXPECT_EQ(sp.material.rho_kg_m3, 7850.0);
    EXPECT_EQ(sp.elements, 20);
    EXPECT_EQ(sp.c_string, 23.2);
    EXPECT_EQ(sp.c_mud_per_m, 0.0);
    // docs/model.md §8: G I_p / L = 473 N m/rad and J_BHA + J_pipe/3 = 374 kg m².
    EXPECT_NEAR(s.plant.k, 473.0, 0.5);
    EXPECT_NEAR(s.plant.J_b, 374.0, 0.5);
    EXPECT_EQ(s.plant.c, 23.2);
    EXPECT_EQ(s.plant.J_r, 2122.0);
    EXPECT_EQ(s.plant.W_ob, 97533.0);
}

TEST(StringPlant, TableOneKeysAndSectionsAndMaterialAreRead) {
    const Scenario s = parse_scenario(
        string_doc(R"("sections": [{"length_m": 2000, "od_m": 0.127, "id_m": 0.1086104}, {"length_m": 200, "od_m": 0.14, "id_m": 0.07}],
             "material": {"G_Pa": 80e9, "rho_kg_m3": 7800}, "bha": {"length_m": 100, "od_m": 0.2, "id_m": 0.07},
             "element_length_m": 110, "c_string": 30, "c_mud_per_m": 0.01, "J_r": 2000, "c_r": 400, "c_b": 40,
             "W_ob": 120000, "R_b": 0.15, "mu_cb": 0.4, "mu_sb": 0.7, "gamma_b": 0.8, "v_f": 1.1, "D_v": 0.002)"),
        kStringFile);
    ASSERT_NE(string_params(s), nullptr);
    const StringParams& sp = *string_params(s);
    EXPECT_EQ(sp.elements, 20);  // 2200 m / 110 m
    EXPECT_EQ(sp.material.G_Pa, 80e9);
    const double ip = std::numbers::pi / 32 * (std::pow(0.2, 4) - std::pow(0.07, 4));
    EXPECT_NEAR(sp.J_bha, 7800 * ip * 100, 1e-9 * sp.J_bha);  // a rigid BHA: rho I_p L
    EXPECT_EQ(sp.c_string, 30.0);
    EXPECT_EQ(sp.c_mud_per_m, 0.01);
    EXPECT_EQ(s.plant.c, 30.0);
    EXPECT_EQ(s.plant.J_r, 2000.0);
    EXPECT_EQ(s.plant.c_b, 40.0);
    EXPECT_EQ(s.plant.W_ob, 120000.0);
    EXPECT_EQ(s.plant.D_v, 0.002);
    const PlantParams eq = equivalent_two_mass(sp, s.plant);
    EXPECT_EQ(s.plant.k, eq.k);
    EXPECT_EQ(s.plant.J_b, eq.J_b);
}

TEST(StringPlant, MasslessPipeIsOneElementOnly) {
    // The one-element string that reproduces the two-mass plant (issue 9's test) loads.
    const Scenario s = parse_scenario(
        string_doc(R"("sections": [)" + kPipe + R"(], "bha": {"J": 374}, "material": {"rho_kg_m3": 0}, "elements": 1)"), kStringFile);
    EXPECT_EQ(s.plant.J_b, 374.0);
    string_refused(string_doc(paper_string(R"("material": {"rho_kg_m3": 0})")), {"$.plant.material:", "no inertia", "elements: 1"});
    string_refused(string_doc(R"("sections": [)" + kPipe + R"(], "bha": {"J": 0}, "material": {"rho_kg_m3": 0}, "elements": 1)"),
            {"$.plant.material:", "no inertia"});
}

TEST(StringPlant, AModulusSoSmallTheStiffnessUnderflowsIsRefused) {
    // Found by fuzz_dict: G_Pa 1.3e-303 is positive, but G I_p / l is subnormal, its compliance
    // infinite and the equivalent plant's k 0; the simulator would divide by it.
    string_refused(string_doc(paper_string(R"("material": {"G_Pa": 1.3e-303})")),
                   {"$.plant.material:", "element 1 of", "no torsional stiffness"});
    EXPECT_NO_THROW(parse_scenario(string_doc(paper_string(R"("material": {"G_Pa": 1e6})")), kStringFile));
}

TEST(StringPlant, BadGeometryIsRefusedWithItsPath) {
    string_refused(string_doc(R"("bha": {"J": 312.1})"), {"$.plant.sections:", "required key 'sections'", "top to bottom"});
    string_refused(string_doc(R"("sections": [], "bha": {"J": 312.1})"), {"$.plant.sections:", "no sections"});
    string_refused(string_doc(R"("sections": {}, "bha": {"J": 312.1})"), {"$.plant.sections:", "an array"});
    string_refused(string_doc(R"("sections": [{"length_m": 100, "od_m": 0.127, "id_m": 0.127}], "bha": {"J": 1})"),
            {"$.plant.sections[0].id_m:", "not less than od_m = 0.127"});
    string_refused(string_doc(R"("sections": [)" + kPipe + R"(, {"length_m": 0, "od_m": 0.127, "id_m": 0.1}], "bha": {"J": 1})"),
            {"$.plant.sections[1].length_m:", "> 0"});
    string_refused(string_doc(R"("sections": [{"length_m": 100, "od_m": -0.127, "id_m": 0.1}], "bha": {"J": 1})"),
            {"$.plant.sections[0].od_m:"});
    string_refused(string_doc(R"("sections": [{"length_m": 100, "od_m": 0.127}], "bha": {"J": 1})"),
            {"$.plant.sections[0].id_m:", "required"});
    string_refused(string_doc(R"("sections": [{"length_m": 100, "od_m": 0.127, "idm": 0.1}], "bha": {"J": 1})"),
            {"$.plant.sections[0].idm:", "did you mean 'id_m'?"});
    string_refused(string_doc(R"("sections": [{"length_m": 15000, "od_m": 0.127, "id_m": 0.1}, {"length_m": 15000, "od_m": 0.127, "id_m": 0.1}], "bha": {"J": 1})"),
            {"$.plant.sections:", "30000 m", "at most 20000 m"});
    string_refused(string_doc(R"("sections": [)" + kPipe + "]"), {"$.plant.bha:", "required key 'bha'"});
    string_refused(string_doc(R"("sections": [)" + kPipe + R"(], "bha": {})"), {"$.plant.bha:", "an empty object"});
    string_refused(string_doc(R"("sections": [)" + kPipe + R"(], "bha": {"J": 300, "length_m": 30})"),
            {"$.plant.bha.length_m:", "both J and length_m"});
    string_refused(string_doc(R"("sections": [)" + kPipe + R"(], "bha": {"J": -1})"), {"$.plant.bha.J:", ">= 0"});
    string_refused(string_doc(R"("sections": [)" + kPipe + R"(], "bha": {"length_m": 30, "od_m": 0.2, "id_m": 0.3})"),
            {"$.plant.bha.id_m:", "not less than od_m"});
    string_refused(string_doc(paper_string(R"("material": {"G_Pa": 0})")), {"$.plant.material.G_Pa:", "> 0"});
    string_refused(string_doc(paper_string(R"("material": {"G_pa": 1})")), {"$.plant.material.G_pa:", "did you mean 'G_Pa'?"});
    string_refused(string_doc(paper_string(R"("c_string": -1)")), {"$.plant.c_string:", ">= 0"});
    string_refused(string_doc(paper_string(R"("c_mud_per_m": -1)")), {"$.plant.c_mud_per_m:", ">= 0"});
}

TEST(StringPlant, ElementCountIsOneToFourHundredAndAtLeastOnePerSection) {
    string_refused(string_doc(paper_string(R"("elements": 0)")), {"$.plant.elements:"});
    string_refused(string_doc(paper_string(R"("elements": 401)")), {"$.plant.elements:", "400"});
    string_refused(string_doc(paper_string(R"("elements": 2.5)")), {"$.plant.elements:"});
    string_refused(string_doc(paper_string(R"("elements": 20, "element_length_m": 100)")),
            {"$.plant.element_length_m:", "both elements and element_length_m"});
    string_refused(string_doc(paper_string(R"("element_length_m": 1)")), {"$.plant.element_length_m:", "1992 elements", "at most 400"});
    string_refused(string_doc(R"("sections": [)" + kPipe + "," + kPipe + "," + kPipe + R"(], "bha": {"J": 1}, "elements": 2)"),
            {"$.plant.elements:", "2 elements for 3 sections"});
    EXPECT_EQ(string_params(parse_scenario(string_doc(paper_string(R"("element_length_m": 5000)")), kStringFile))->elements, 1);
}

TEST(StringPlant, ModelNamesAndTwoMassKeysAreChecked) {
    string_refused(string_doc(paper_string(R"("k": 473)")), {"$.plant.k:", "k given for a string plant", "follow from the geometry"});
    string_refused(string_doc(paper_string(R"("J_b": 374)")), {"$.plant.J_b:", "follow from the geometry"});
    string_refused(string_doc(paper_string(R"("c": 23.2)")), {"$.plant.c:", "c_string"});
    string_refused(string_doc(paper_string(R"("c_strin": 1)")), {"$.plant.c_strin:", "did you mean 'c_string'?"});
    std::string text = string_doc(paper_string());
    string_refused(std::regex_replace(text, std::regex("\"string\""), "\"strng\""),
            {"$.plant.model:", "unknown model 'strng'", "did you mean 'string'?"});
    string_refused(std::regex_replace(text, std::regex("\"model\": \"string\", "), ""),
            {"$.plant.sections:", "a key of the string plant", "\"model\": \"string\""});
    // "model": "two-mass" is the default and keeps today's keys.
    const Scenario two = parse_scenario(
        R"({"name": "t", "drive": {"omega_ref": 9.32}, "controllers": {"pid": {"K_p": 1, "K_i": 2, "K_d": 0}},
            "plant": {"model": "two-mass", "k": 500}})",
        kStringFile);
    EXPECT_EQ(string_params(two), nullptr);
    EXPECT_EQ(two.plant.k, 500.0);
}

/// The "e.g. dt_s = 1/N" of a step-check message.
long long suggested_steps(const std::string& message) {
    std::smatch m;
    if (!std::regex_search(message, m, std::regex("e\\.g\\. dt_s = 1/([0-9]+) s"))) return -1;
    return std::stoll(m[1]);
}

TEST(StringPlant, StepTooLongForTheHighestModeIsRefusedWithOneThatWorks) {
    // 3000 m in 400 elements: 847 rad/s waves, and d_i = 400 c_string makes a real
    // eigenvalue near -53000 1/s that RK4 at 1/300 s cannot take.
    const std::string plant = R"("sections": [{"length_m": 3000, "od_m": 0.127, "id_m": 0.1086104}], "bha": {"J": 312.1}, "elements": 400)";
    const std::string m = string_refused(string_doc(plant, R"("duration_s": 10)"),
                                  {"$.solver.dt_s:", "the default dt_s = 1/300 s is too long for this string's highest mode",
                                   "847.55 rad/s", "RK4 is stable up to", "output.rate_hz = 100 Hz"});
    const long long n = suggested_steps(m);
    ASSERT_GT(n, 300) << m;
    EXPECT_EQ(n % 100, 0) << "the output rate must stay a whole divisor";
    const auto with_step = [&](long long steps) {
        return string_doc(plant, R"("duration_s": 10, "solver": {"dt_s": )" + format_exact(1.0 / static_cast<double>(steps)) + "}");
    };
    EXPECT_NO_THROW(parse_scenario(with_step(n), kStringFile));
    // The longest step that works is named too, and one step per second fewer is refused.
    std::smatch least;
    ASSERT_TRUE(std::regex_search(m, least, std::regex("dt_s <= 1/([0-9]+) s"))) << m;
    const long long l = std::stoll(least[1]);
    EXPECT_LE(l, n);
    string_refused(with_step(l - 1), {"$.solver.dt_s:", "dt_s = 1/" + std::to_string(l - 1) + " s is too long"});

    // A non-integer output rate: the suggestion keeps it a whole divisor.
    const std::string m2 = string_refused(string_doc(plant, R"("duration_s": 10, "solver": {"dt_s": 0.0025}, "output": {"rate_hz": 12.5})"),
                                   {"$.solver.dt_s:", "dt_s = 1/400 s is too long"});
    const long long n2 = suggested_steps(m2);
    ASSERT_GT(n2, 0) << m2;
    EXPECT_NO_THROW(parse_scenario(
        string_doc(plant, R"("duration_s": 10, "output": {"rate_hz": 12.5}, "solver": {"dt_s": )" +
                       format_exact(1.0 / static_cast<double>(n2)) + "}"),
        kStringFile));
    // The paper-equivalent string at 20 elements runs at the default step.
    EXPECT_NO_THROW(parse_scenario(string_doc(paper_string()), kStringFile));
    // A step no allowed one can meet: 20 elements of 1e-16 m ask for ~1e20 steps per second,
    // which overflowed a long long (undefined behaviour), and the search for a step that keeps
    // the output rate then counted up from LLONG_MIN: the loader hung (tests/fuzz/regressions/dict/).
    string_refused(string_doc(R"("sections": [{"length_m": 1.94e-15, "od_m": 0.127, "id_m": 0.1086104}], "bha": {"J": 312.1}, "elements": 20)"),
                   {"$.solver.dt_s:", "is too long for this string's highest mode", "below the shortest allowed (1/1000000 s)"});
}

TEST(StringPlant, WriterGivesTheSameScenarioBack) {
    const std::string text =
        string_doc(R"("sections": [{"length_m": 2000, "od_m": 0.127, "id_m": 0.1086104}, {"length_m": 200, "od_m": 0.14, "id_m": 0.07}],
             "material": {"G_Pa": 80e9, "rho_kg_m3": 7800}, "bha": {"length_m": 100, "od_m": 0.2, "id_m": 0.07},
             "element_length_m": 73.3, "c_string": 30, "c_mud_per_m": 0.01, "J_r": 2000, "W_ob": 120000)");
    const Scenario first = parse_scenario(text, kStringFile);
    const std::string written = dump_json(scenario_to_json(first));
    const Scenario second = parse_scenario(written, kStringFile);
    ASSERT_NE(string_params(second), nullptr);
    const StringParams &a = *string_params(first), &b = *string_params(second);
    ASSERT_EQ(a.sections.size(), b.sections.size());
    for (std::size_t i = 0; i < a.sections.size(); ++i) {
        EXPECT_EQ(a.sections[i].length_m, b.sections[i].length_m);
        EXPECT_EQ(a.sections[i].od_m, b.sections[i].od_m);
        EXPECT_EQ(a.sections[i].id_m, b.sections[i].id_m);
    }
    EXPECT_EQ(a.material.G_Pa, b.material.G_Pa);
    EXPECT_EQ(a.material.rho_kg_m3, b.material.rho_kg_m3);
    EXPECT_EQ(a.J_bha, b.J_bha);
    EXPECT_EQ(a.elements, b.elements);
    EXPECT_EQ(b.elements, 30);  // 2200 m / 73.3 m, written as the count
    EXPECT_EQ(a.c_string, b.c_string);
    EXPECT_EQ(a.c_mud_per_m, b.c_mud_per_m);
    EXPECT_EQ(first.plant.k, second.plant.k);
    EXPECT_EQ(first.plant.J_b, second.plant.J_b);
    EXPECT_EQ(first.plant.J_r, second.plant.J_r);
    EXPECT_EQ(first.plant.W_ob, second.plant.W_ob);
    EXPECT_EQ(dump_json(scenario_to_json(second)), written);
    EXPECT_NE(written.find("\"model\": \"string\""), std::string::npos) << written;
    EXPECT_EQ(written.find("\"k\""), std::string::npos) << "a string plant's k follows from the geometry";
}

}  // namespace
}  // namespace stickslip
