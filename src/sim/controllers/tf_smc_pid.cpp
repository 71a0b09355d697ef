// tf-smc-pid: TF-SMC with a PID loop in parallel, the paper's proposal (fig 2).
#include "sim/controllers/parts.hpp"

namespace stickslip {

ControllerEntry tf_smc_pid_controller() {
    ControllerEntry e;
    e.name = "tf-smc-pid";
    e.display_name = "TF-SMC-PID";
    e.full_name = "torque-feedforward sliding-mode control plus PID";
    e.color_rgb = 0xD1344B;
    e.blurb = "TF-SMC with a PID loop in parallel: the paper's proposal (fig 2).";
    e.measures = "top-drive speed and torque (observer: bit speed, friction)";
    e.choices = {tf_form_choice()};
    e.gains = smc_gain_specs();
    for (GainSpec& g : pid_gain_specs()) e.gains.push_back(g);
    e.memory = pid_memory();
    for (MemorySlot& m : smc_memory()) e.memory.push_back(m);
    e.make_law = [](const ControllerSpec& spec, const Scenario& s) {
        const bool model_inverse = spec.choice("form") == "paper";
        // feedforward + sliding mode + PID: the order the paper's sum has always been added in.
        return sum_of(TorqueFeedforward(s.plant), SlidingMode(s.plant, smc_gains_of(spec), model_inverse),
                      Pid(pid_gains_of(spec)));
    };
    return e;
}

}  // namespace stickslip
