// pid: PID on the measured top-drive speed (docs/model.md §3).
#include "sim/controllers/parts.hpp"

namespace stickslip {

ControllerEntry pid_controller() {
    ControllerEntry e;
    e.name = "pid";
    e.display_name = "PID";
    e.full_name = "proportional-integral-derivative control";
    e.color_rgb = 0x8E5BB5;
    e.blurb = "PID on the measured top-drive speed only; the bit is not observed.";
    e.measures = "top-drive speed";
    e.gains = pid_gain_specs();
    e.memory = pid_memory();
    e.make_law = [](const ControllerSpec& spec, const Scenario&) { return sum_of(Pid(pid_gains_of(spec))); };
    return e;
}

}  // namespace stickslip
