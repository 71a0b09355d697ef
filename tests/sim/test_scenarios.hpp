#pragma once
// Scenarios built in code, so the simulator tests do not depend on the JSON loader.
#include "sim/scenario.hpp"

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

inline ControllerSpec example_controller(ControllerKind kind) {
    ControllerSpec c;
    c.kind = kind;
    c.pid = {2000.0, 500.0, 100.0, 20.0};
    c.smc = {0.5, 1.0, 2.0, 1.0};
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

}  // namespace stickslip::testing
