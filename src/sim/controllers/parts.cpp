#include "sim/controllers/parts.hpp"

namespace stickslip {

std::unique_ptr<ControlPart> make_constant_torque(double t) { return std::make_unique<ConstantTorque>(t); }
std::unique_ptr<ControlPart> make_pid(const PidGains& g) { return std::make_unique<Pid>(g); }
std::unique_ptr<ControlPart> make_sliding_mode(const PlantParams& p, const SmcGains& g, bool with_model_inverse) {
    return std::make_unique<SlidingMode>(p, g, with_model_inverse);
}
std::unique_ptr<ControlPart> make_torque_feedforward(const PlantParams& p) {
    return std::make_unique<TorqueFeedforward>(p);
}

// Tune boxes: log10 ranges wide enough to hold "effectively off" at the low end and "beyond
// what the torque budget allows" at the high end. J_r = 2122 kg m², so K_p = 2122 N m s/rad is
// a 1 rad/s top-drive bandwidth and J_r x 10 rad/s² = 21 kN m of switching torque. The
// boundary layer Phi and the filter bandwidth N are shape parameters: neither scaled nor tuned.
std::vector<GainSpec> smc_gain_specs() {
    return {
        {"lambda", "1/s", false, std::nullopt, true, TuneRange{0.01, 10.0}, "\xCE\xBB", "1/s", 0},
        {"epsilon", "rad/s^2", false, std::nullopt, true, TuneRange{0.001, 10.0}, "\xCE\xB5", "rad/s\xC2\xB2", 0},
        {"eta", "1/s", false, std::nullopt, true, TuneRange{0.001, 100.0}, "\xCE\xB7", "1/s", 0},
        {"boundary", "rad/s", true, SmcGains{}.boundary, false, std::nullopt, "\xCE\xA6", "rad/s", 0},
    };
}

std::vector<GainSpec> pid_gain_specs() {
    return {
        {"K_p", "N m s/rad", false, std::nullopt, true, TuneRange{10.0, 1.0e5}, "K_p", "N m s/rad", 1},
        {"K_i", "N m/rad", false, std::nullopt, true, TuneRange{1.0, 1.0e5}, "K_i", "N m/rad", 1},
        {"K_d", "N m s^2/rad", false, std::nullopt, true, TuneRange{1.0, 1.0e4}, "K_d", "N m s\xC2\xB2/rad", 1},
        {"N", "1/s", true, PidGains{}.N, false, std::nullopt, "N", "1/s", 1},
    };
}

ChoiceSpec tf_form_choice() {
    return {"form",
            {"paper", "reaching"},
            "\"paper\" (T_mf + u_smc as published, the default) or \"reaching\" (T_mf + only the reaching part of u_smc)",
            0};
}

std::vector<MemorySlot> pid_memory() {
    return {{kPidIntegralSlot, "pid_integral", "rad"}, {kPidFilterSlot, "pid_filter", "rad/s"}};
}
std::vector<MemorySlot> smc_memory() { return {{kSmcSigmaSlot, "smc_sigma", "rad"}}; }

PidGains pid_gains_of(const ControllerSpec& s) { return {s.gain("K_p"), s.gain("K_i"), s.gain("K_d"), s.gain("N")}; }
SmcGains smc_gains_of(const ControllerSpec& s) {
    return {s.gain("lambda"), s.gain("epsilon"), s.gain("eta"), s.gain("boundary")};
}

}  // namespace stickslip
