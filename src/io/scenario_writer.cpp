#include "io/scenario_writer.hpp"

#include "io/results.hpp"

namespace stickslip {
using nlohmann::ordered_json;

ordered_json scenario_to_json(const Scenario& s) {
    ordered_json j;
    j["name"] = s.name;
    j["title"] = s.title;
    j["duration_s"] = s.duration_s;
    const PlantParams& p = s.plant;
    j["plant"] = {{"J_r", p.J_r},     {"J_b", p.J_b},     {"c", p.c},         {"k", p.k},         {"c_r", p.c_r},
                  {"c_b", p.c_b},     {"W_ob", p.W_ob},   {"R_b", p.R_b},     {"mu_cb", p.mu_cb}, {"mu_sb", p.mu_sb},
                  {"gamma_b", p.gamma_b}, {"v_f", p.v_f}, {"D_v", p.D_v}};
    j["initial"] = {{"omega_r", s.initial.omega_r}, {"omega_b", s.initial.omega_b}, {"twist", s.initial.twist}};
    ordered_json drive;
    if (s.drive.open_loop) {
        drive["torque_Nm"] = s.drive.torque_Nm;
    } else {
        // The torque form is written as given: the loader derives omega_ref from it (eq 21).
        if (s.drive.target_torque_Nm)
            drive["target_torque_Nm"] = *s.drive.target_torque_Nm;
        else
            drive["omega_ref"] = s.drive.omega_ref;
        drive["ramp_s"] = s.drive.ramp_s;
    }
    j["drive"] = drive;
    j["observer"] = {{"D_2", s.observer.D_2}, {"D_3", s.observer.D_3}, {"D_4", s.observer.D_4}, {"T_e", s.observer.T_e}};
    if (!s.gain_set.empty()) {
        j["controllers"] = s.gain_set;  // the gain-set file, as the scenario named it
    } else {
        ordered_json controllers = ordered_json::object();
        for (const ControllerSpec& c : s.controllers) controllers[controller_name(c.kind)] = controller_gains_to_json(c);
        j["controllers"] = controllers;
    }
    if (s.torque_limit_Nm) j["torque_limit_Nm"] = *s.torque_limit_Nm;
    j["solver"] = {{"dt_s", 1.0 / s.steps_per_second}};
    j["output"] = {{"rate_hz", s.output_rate_hz}};
    j["metrics"] = {{"window_s", s.metrics_window_s}};
    return j;
}

}  // namespace stickslip
