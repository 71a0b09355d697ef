#pragma once
// Scenarios built in code, so the simulator tests do not depend on the JSON loader.
#include <utility>

#include "sim/controller_registry.hpp"
#include "plants/string/drill_string.hpp"
#include "sim/scenario.hpp"
#include "plants/string/string_plant.hpp"

namespace stickslip::testing {

inline Scenario open_loop_scenario(int steps_per_second = 300) {
    Scenario s;
    s.name = "open-loop";
    s.drive.open_loop = true;
    s.drive.torque_Nm = 12000.0;
    s.controllers = {ControllerSpec{}};
    s.steps_per_second = steps_per_second;
    return s;
}

/// The kind with example gains: those of PID {2000, 500, 100, 20} and SMC {0.5, 1, 2, 1}
/// that it has; choices at their defaults.
inline ControllerSpec example_controller(ControllerKind kind) {
    ControllerSpec c = default_spec(kind);
    const std::pair<const char*, double> example[] = {{"K_p", 2000.0},  {"K_i", 500.0},   {"K_d", 100.0},
                                                       {"N", 20.0},      {"lambda", 0.5},  {"epsilon", 1.0},
                                                       {"eta", 2.0},     {"boundary", 1.0}};
    for (const auto& [name, value] : example)
        if (c.has_gain(name)) c.set_gain(name, value);
    return c;
}

inline Scenario closed_loop_scenario(double omega_ref = 9.32, int steps_per_second = 300) {
    Scenario s;
    s.name = "closed";
    s.drive.omega_ref = omega_ref;
    for (auto kind : {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid})
        s.controllers.push_back(example_controller(kind));
    s.steps_per_second = steps_per_second;
    return s;
}

constexpr double kFiveInchOd = 0.127, kFiveInchId = 0.1086104;  // 5" drill pipe, ID 4.276"

/// `length_m` of 5" pipe in `elements` elements, Table 1 for the rest.
inline StringParams five_inch(double length_m, int elements, double J_bha = 312.1) {
    StringParams s;
    s.sections = {{length_m, kFiveInchOd, kFiveInchId}};
    s.elements = elements;
    s.J_bha = J_bha;
    return s;
}

/// s on the string plant, with its equivalent two-mass design model (docs/model.md §8).
inline Scenario with_string(Scenario s, const StringParams& string) {
    use_string_plant(s, string);
    return s;
}

/// The kind with every gain the registry derives (docs/model.md §9) at its textbook value for the
/// scenario's plant; the rest at their defaults.
inline ControllerSpec textbook_controller(ControllerKind kind, const Scenario& s) {
    ControllerSpec c = default_spec(kind);
    const DesignContext design = design_context(s);
    for (const GainSpec& g : controller_entry(kind).gains)
        if (g.derive) c.set_gain(g.name, g.derive(design).value());
    return c;
}

}  // namespace stickslip::testing
