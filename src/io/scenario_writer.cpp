#include "io/scenario_writer.hpp"

#include "io/plant_json.hpp"
#include "io/results.hpp"
#include "io/schedule_json.hpp"
#include "io/user_controller_json.hpp"

namespace stickslip {
using nlohmann::ordered_json;

ordered_json scenario_to_json(const Scenario& s, bool self_contained) {
    ordered_json j;
    j["name"] = s.name;
    j["title"] = s.title;
    j["duration_s"] = s.duration_s;
    j["plant"] = plant_to_json(s);
    j["initial"] = {{"omega_r", s.initial.omega_r}, {"omega_b", s.initial.omega_b}, {"twist", s.initial.twist}};
    ordered_json drive;
    if (s.drive.open_loop) {
        drive["torque_Nm"] = s.drive.torque_Nm;
    } else {
        // The torque form is written as given: the loader derives omega_ref from it (eq 21).
        if (s.drive.target_torque_Nm)
            drive["target_torque_Nm"] = *s.drive.target_torque_Nm;
        else if (!s.drive.omega_ref_schedule.empty())
            drive["omega_ref"] = schedule_to_json(s.drive.omega_ref_schedule);
        else
            drive["omega_ref"] = s.drive.omega_ref;
        if (s.drive.omega_ref_schedule.empty()) drive["ramp_s"] = s.drive.ramp_s;
    }
    j["drive"] = drive;
    j["observer"] = {{"D_2", s.observer.D_2}, {"D_3", s.observer.D_3}, {"D_4", s.observer.D_4}, {"T_e", s.observer.T_e}};
    if (!s.gain_set.empty() && !self_contained) {
        j["controllers"] = s.gain_set;  // the gain-set file, as the scenario named it
    } else {
        ordered_json controllers = ordered_json::object();
        for (const ControllerSpec& c : s.controllers)
            controllers[controller_name(c.kind)] =
                c.sampled ? plugin_controller_to_json(c, self_contained) : controller_gains_to_json(c);
        j["controllers"] = controllers;
    }
    if (s.torque_limit_Nm) j["torque_limit_Nm"] = *s.torque_limit_Nm;
    j["solver"] = {{"dt_s", 1.0 / s.steps_per_second}};
    j["output"] = {{"rate_hz", s.output_rate_hz}};
    j["metrics"] = {{"window_s", s.metrics_window_s}};
    return j;
}

}  // namespace stickslip
