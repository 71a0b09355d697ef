// smc: integral sliding mode on the top-drive speed and the observed bit speed (eqs 19-20).
#include "sim/controllers/parts.hpp"

namespace stickslip {

ControllerEntry smc_controller() {
    ControllerEntry e;
    e.name = "smc";
    e.display_name = "SMC";
    e.full_name = "sliding-mode control";
    e.color_rgb = 0x1F9E89;
    e.blurb = "Integral sliding mode on top-drive speed and the observed bit speed.";
    e.measures = "top-drive speed and torque (observer: bit speed)";
    e.gains = smc_gain_specs();
    e.refused = {{"form", "form given for smc",
                  "form only for tf-smc and tf-smc-pid (the torque feedforward's two forms, docs/model.md section 3)"}};
    e.memory = smc_memory();
    e.make_law = [](const ControllerSpec& spec, const Scenario& s) {
        return sum_of(SlidingMode(s.plant, smc_gains_of(spec), true));
    };
    return e;
}

}  // namespace stickslip
