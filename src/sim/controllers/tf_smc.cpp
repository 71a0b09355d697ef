// tf-smc: SMC plus the torque feedforward of the observed friction (eq 18), in two forms.
#include "sim/controllers/parts.hpp"

namespace stickslip {

ControllerEntry tf_smc_controller() {
    ControllerEntry e;
    e.name = "tf-smc";
    e.display_name = "TF-SMC";
    e.full_name = "torque-feedforward sliding-mode control";
    e.color_rgb = 0xD39200;
    e.blurb = "SMC plus torque feedforward of the observed bit friction (eq 18).";
    e.measures = "top-drive speed and torque (observer: bit speed, friction)";
    e.choices = {tf_form_choice()};
    e.gains = smc_gain_specs();
    e.memory = smc_memory();
    e.make_law = [](const ControllerSpec& spec, const Scenario& s) {
        // The reaching form keeps the feedforward T_mf instead of u_smc's model inverse (docs/model.md §3).
        const bool model_inverse = spec.choice("form") == "paper";
        return sum_of(TorqueFeedforward(s.plant), SlidingMode(s.plant, smc_gains_of(spec), model_inverse));
    };
    return e;
}

}  // namespace stickslip
