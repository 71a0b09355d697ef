// open-loop: a constant top-drive torque, no feedback (the raw system; scenario C1).
#include "sim/controllers/parts.hpp"

namespace stickslip {

ControllerEntry open_loop_controller() {
    ControllerEntry e;
    e.name = "open-loop";
    e.display_name = "Open loop";
    e.color_rgb = 0x52606D;
    e.blurb = "Constant top-drive torque, no feedback (the raw system).";
    e.measures = "nothing";
    e.torque_drive = true;
    e.make_law = [](const ControllerSpec&, const Scenario& s) { return sum_of(ConstantTorque(s.drive.torque_Nm)); };
    return e;
}

}  // namespace stickslip
