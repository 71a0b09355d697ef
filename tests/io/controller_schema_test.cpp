// The scenario loader and writer are driven by the controller registry: each entry's gains
// round-trip through scenario_to_json, each required gain is refused when missing, and the
// list of controllers in the loader's messages is the registry's.
#include <gtest/gtest.h>

#include <string>

#include "io/scenario_json.hpp"
#include "io/scenario_writer.hpp"
#include "sim/controller_registry.hpp"
#include "scenario_refusal.hpp"

namespace stickslip {
namespace {

using testing::scenario_refusal;

const char* kControllerFile = "c.json";

// A 1 ms step: short enough for every entry's own filters (z-torque's T_lp = 1 ms needs <= 1/449 s).
std::string scenario_with(const std::string& controllers) {
    return R"({"name": "t", "drive": {"omega_ref": 9.32}, "solver": {"dt_s": 0.001}, "controllers": )" + controllers + "}";
}

std::string registry_list() {
    std::string list;
    for (const auto& n : closed_loop_controller_names()) list += (list.empty() ? "" : ", ") + n;
    return list;
}

/// A spec of the kind with every gain away from its default and every choice at its last value.
ControllerSpec unusual_spec(ControllerKind k) {
    ControllerSpec s = default_spec(k);
    const ControllerEntry& e = controller_entry(k);
    for (std::size_t i = 0; i < s.gains.size(); ++i) s.gains[i] = 0.375 + 1.5 * static_cast<double>(i);
    for (std::size_t i = 0; i < s.choices.size(); ++i) s.choices[i] = e.choices[i].values.back();
    return s;
}

TEST(ControllerSchema, EveryEntrysGainsRoundTripThroughTheWriter) {
    for (ControllerKind k : closed_loop_controllers()) {
        Scenario s = parse_scenario(scenario_with(R"({"pid": {"K_p": 1, "K_i": 1, "K_d": 1}})"), kControllerFile);
        s.controllers = {unusual_spec(k)};
        const Scenario back = parse_scenario(scenario_to_json(s).dump(2), kControllerFile);
        ASSERT_EQ(back.controllers.size(), 1u) << controller_name(k);
        EXPECT_EQ(back.controllers[0], s.controllers[0]) << controller_name(k);
    }
}

TEST(ControllerSchema, OptionalGainsTakeTheirDefaults) {
    for (ControllerKind k : closed_loop_controllers()) {
        const ControllerEntry& e = controller_entry(k);
        nlohmann::json block = nlohmann::json::object();
        for (const GainSpec& g : e.gains)
            if (!g.default_value) block[g.name] = 2.5;
        const Scenario s = parse_scenario(scenario_with(nlohmann::json{{e.name, block}}.dump()), kControllerFile);
        ControllerSpec expected = default_spec(k);
        for (const GainSpec& g : e.gains)
            if (!g.default_value) expected.set_gain(g.name, 2.5);
        EXPECT_EQ(s.controllers.at(0), expected) << e.name;
    }
}

TEST(ControllerSchema, EachRequiredGainIsRefusedWhenMissingOrOutOfRange) {
    for (ControllerKind k : closed_loop_controllers()) {
        const ControllerEntry& e = controller_entry(k);
        for (const GainSpec& missing : e.gains) {
            nlohmann::json block = nlohmann::json::object();
            for (const GainSpec& g : e.gains) block[g.name] = 1.0;
            const std::string path = std::string(kControllerFile) + ": $.controllers." + e.name + "." + missing.name + ":";
            block[missing.name] = -2.0;
            std::string m = scenario_refusal(scenario_with(nlohmann::json{{e.name, block}}.dump()), kControllerFile);
            EXPECT_NE(m.find(path), std::string::npos) << m;
            EXPECT_NE(m.find("-2 is out of range"), std::string::npos) << m;
            EXPECT_NE(m.find(missing.unit), std::string::npos) << m;
            if (missing.default_value) continue;
            // Derived from the two-mass plant alone (stiff-pi's K_i = 5 J_r): not required.
            if (missing.derive && missing.derive(DesignContext{PlantParams{}.J_r, {}, {}})) continue;
            block.erase(missing.name);
            m = scenario_refusal(scenario_with(nlohmann::json{{e.name, block}}.dump()), kControllerFile);
            EXPECT_NE(m.find(path), std::string::npos) << m;
            // A derived gain is refused on the two-mass plant for the design input it lacks.
            EXPECT_NE(m.find(missing.derive ? "is not written out" : "missing"), std::string::npos) << m;
        }
    }
}

TEST(ControllerSchema, TheLoadersListOfControllersIsTheRegistrys) {
    const std::string expected = "one or more of " + registry_list();
    for (const std::string& text : {scenario_with(R"({"pidd": {}})"), scenario_with("{}"), scenario_with("1")}) {
        const std::string m = scenario_refusal(text, kControllerFile);
        EXPECT_NE(m.find(expected), std::string::npos) << m;
        EXPECT_EQ(m.find("open-loop,"), std::string::npos) << m;
    }
    // Every closed-loop name is in the list and is accepted as a key.
    const std::string m = scenario_refusal(scenario_with(R"({"pidd": {}})"), kControllerFile);
    for (const auto& name : closed_loop_controller_names()) EXPECT_NE(m.find(name), std::string::npos) << name;
    EXPECT_NE(m.find("did you mean 'pid'?"), std::string::npos) << m;
    // A gain set refuses with the same list.
    try {
        parse_gain_set(R"({"controllers": {"pidd": {}}})", "g.json");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
}

TEST(ControllerSchema, UnknownKeysNameTheEntrysKeys) {
    // The allowed keys of a block are its choices and gains, in schema order.
    for (ControllerKind k : closed_loop_controllers()) {
        const ControllerEntry& e = controller_entry(k);
        const std::string m = scenario_refusal(scenario_with(nlohmann::json{{e.name, {{"zzz", 1}}}}.dump()), kControllerFile);
        std::string keys;
        for (const ChoiceSpec& c : e.choices) keys += (keys.empty() ? "" : ", ") + c.name;
        if (e.design_inputs) keys += (keys.empty() ? "" : ", ") + std::string("zeta, f_c");
        for (const GainSpec& g : e.gains) keys += (keys.empty() ? "" : ", ") + g.name;
        EXPECT_NE(m.find("$.controllers." + e.name + ".zzz: unknown key"), std::string::npos) << m;
        EXPECT_NE(m.find("one of: " + keys), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace stickslip
