// stiff-pi, soft-torque, z-torque: the industrial PI speed loops of docs/model.md §9, in the form of
// Aarsnes, di Meglio & Shor (2018, eqs 8-15):
//   e = ω_ref − LP(ω_r, T_enc) − Z τ_bp,   T_m = K_p e + K_i ∫e dt,
//   τ_bp = LP(τ_0, T_lp) − LP(LP(τ_0, T_lp), T_hp).
#include "sim/controllers/industrial.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace stickslip {
namespace {

class IndustrialPi final : public ControlLaw {
public:
    IndustrialPi(const IndustrialGains& g, const PlantParams& p) : g_(g), J_r_(p.J_r), c_r_(p.c_r) {}

    double torque(const ControlInput& in, const ControllerMemory& m) const override {
        const double e = error(in, m);
        return g_.K_p * e + g_.K_i * m.slot[kPiIntegralSlot];
    }

    void memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                      ControllerMemory& rates) const override {
        rates = {};
        // docs/model.md §9: the integrator is frozen while the torque limit clips T_m.
        rates.slot[kPiIntegralSlot] = saturation != 0 ? 0.0 : error(in, m);
        if (g_.T_enc > 0.0) rates.slot[kEncoderSlot] = (in.omega_r - m.slot[kEncoderSlot]) / g_.T_enc;
        if (g_.Z == 0.0) return;
        const double low = low_passed(in, m);
        // Estimated: d/dt [LP(τ̂_0) + J_r ω_r / T_lp] = (T_m − c_r ω_r − LP(τ̂_0)) / T_lp, so the
        // estimate needs no derivative of the measured speed.
        const double input = g_.source == PipeTorqueSource::Measured ? in.pipe_torque : in.top_torque - c_r_ * in.omega_r;
        rates.slot[kTorqueLowPassSlot] = (input - low) / g_.T_lp;
        rates.slot[kTorqueSlowSlot] = (low - m.slot[kTorqueSlowSlot]) / g_.T_hp;
    }

    // Filters start settled on the initial measurement, so t = 0 gives no band-pass kick.
    ControllerMemory initial_memory(const ControlInput& in) const override {
        ControllerMemory m;
        m.slot[kEncoderSlot] = in.omega_r;
        const double tau = g_.source == PipeTorqueSource::Measured ? in.pipe_torque : 0.0;
        m.slot[kTorqueLowPassSlot] = tau + (g_.source == PipeTorqueSource::Measured ? 0.0 : J_r_ * in.omega_r / g_.T_lp);
        m.slot[kTorqueSlowSlot] = tau;
        return m;
    }

private:
    double low_passed(const ControlInput& in, const ControllerMemory& m) const {
        const double held = m.slot[kTorqueLowPassSlot];
        return g_.source == PipeTorqueSource::Measured ? held : held - J_r_ * in.omega_r / g_.T_lp;
    }
    double error(const ControlInput& in, const ControllerMemory& m) const {
        const double speed = g_.T_enc > 0.0 ? m.slot[kEncoderSlot] : in.omega_r;
        const double band = g_.Z == 0.0 ? 0.0 : low_passed(in, m) - m.slot[kTorqueSlowSlot];
        return in.omega_ref - speed - g_.Z * band;
    }

    IndustrialGains g_;
    double J_r_, c_r_;
};

// Tune boxes around the textbook values of the paper-equivalent string (ζ = 296 N m s/rad,
// J_r = 2122 kg m²: stiff K_p = 29.6 kN m s/rad, soft K_p = 1.18 kN m s/rad, Z = 1/ζ).
GainSpec kp_spec(double times_zeta, const char* derived_as) {
    GainSpec g{"K_p", "N m s/rad", false, std::nullopt, true, TuneRange{100.0, 1.0e6}, "K_p", "N m s/rad", 0};
    g.derive = [times_zeta](const DesignContext& c) -> std::optional<double> {
        if (!c.zeta) return std::nullopt;
        return times_zeta * *c.zeta;
    };
    g.derived_as = derived_as;
    return g;
}

GainSpec ki_stiff_spec() {
    GainSpec g{"K_i", "N m/rad", false, std::nullopt, true, TuneRange{1.0, 1.0e6}, "K_i", "N m/rad", 0};
    g.derive = [](const DesignContext& c) -> std::optional<double> { return 5.0 * c.J_r; };
    g.derived_as = "5 J_r (per s^2)";
    return g;
}

GainSpec ki_soft_spec() {
    GainSpec g{"K_i", "N m/rad", false, std::nullopt, true, TuneRange{1.0, 1.0e6}, "K_i", "N m/rad", 0};
    g.derive = [](const DesignContext& c) -> std::optional<double> {
        if (!c.f_c_Hz) return std::nullopt;
        const double w = 2.0 * std::numbers::pi * *c.f_c_Hz;
        return w * w * c.J_r;
    };
    g.derived_as = "(2 pi f_c)^2 J_r";
    return g;
}

GainSpec encoder_spec() {
    return {"T_enc", "s", false, IndustrialGains{}.T_enc, false, std::nullopt, "T_{enc}", "s", 0};
}

IndustrialGains gains_of(const ControllerSpec& s) {
    IndustrialGains g;
    g.K_p = s.gain("K_p");
    g.K_i = s.gain("K_i");
    g.T_enc = s.gain("T_enc");
    if (s.has_gain("Z")) {
        g.Z = s.gain("Z");
        g.T_lp = s.gain("T_lp");
        g.T_hp = s.gain("T_hp");
        g.source = s.choice("pipe_torque") == "estimated" ? PipeTorqueSource::Estimated : PipeTorqueSource::Measured;
    }
    return g;
}

double fastest_pole(const ControllerSpec& s) {
    const IndustrialGains g = gains_of(s);
    double pole = g.T_enc > 0.0 ? 1.0 / g.T_enc : 0.0;
    if (g.Z != 0.0) pole = std::max(pole, 1.0 / g.T_lp);
    return pole;
}

ControllerEntry industrial_entry() {
    ControllerEntry e;
    e.design_inputs = true;
    e.memory = {{kPiIntegralSlot, "pi_integral", "rad"}, {kEncoderSlot, "encoder_speed", "rad/s"}};
    e.fastest_pole_1_s = fastest_pole;
    e.make_law = [](const ControllerSpec& spec, const Scenario& s) { return make_industrial_pi(gains_of(spec), s.plant); };
    return e;
}

}  // namespace

std::shared_ptr<const ControlLaw> make_industrial_pi(const IndustrialGains& gains, const PlantParams& design) {
    return std::make_shared<const IndustrialPi>(gains, design);
}

double reflection_coefficient(double K_p, double K_i, double J_r, double zeta, double f_Hz) {
    const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f_Hz);
    const std::complex<double> C = K_p + K_i / s + J_r * s;
    return std::abs((C - zeta) / (C + zeta));
}

ControllerEntry stiff_pi_controller() {
    ControllerEntry e = industrial_entry();
    e.name = "stiff-pi";
    e.display_name = "Stiff PI";
    e.full_name = "stiff proportional-integral speed loop";
    e.color_rgb = 0x8FA3BF;
    e.blurb = "The rigs' usual stiff PI speed loop: holds the top still, so torsional waves reflect (r = 0.98).";
    e.measures = "top-drive speed";
    e.gains = {kp_spec(100.0, "100 zeta"), ki_stiff_spec(), encoder_spec()};
    return e;
}

ControllerEntry soft_torque_controller() {
    ControllerEntry e = industrial_entry();
    e.name = "soft-torque";
    e.display_name = "SoftTorque";
    e.color_rgb = 0x93B51C;
    e.blurb = "Soft PI tuned on the string's first mode f_c: the top gives way and absorbs it (r = 0.6 at f_c).";
    e.measures = "top-drive speed";
    e.gains = {kp_spec(4.0, "4 zeta"), ki_soft_spec(), encoder_spec()};
    return e;
}

ControllerEntry z_torque_controller() {
    ControllerEntry e = industrial_entry();
    e.name = "z-torque";
    e.display_name = "Z-Torque";
    e.color_rgb = 0x00A6D6;
    e.blurb = "Stiff PI plus band-passed pipe-torque feedback Z = 1/\xCE\xB6: the top matches the pipe's impedance.";
    e.measures = "top-drive speed and pipe torque at the top";
    e.choices = {{"pipe_torque",
                  {"measured", "estimated"},
                  "\"measured\" (the top element's torque, the default) or \"estimated\" (T_m - c_r w_r - J_r dw_r/dt)",
                  1}};
    GainSpec z{"Z", "rad/(N m s)", false, std::nullopt, true, TuneRange{1.0e-5, 0.1}, "Z", "rad/(N m s)", 1};
    z.derive = [](const DesignContext& c) -> std::optional<double> {
        if (!c.zeta) return std::nullopt;
        return 1.0 / *c.zeta;
    };
    z.derived_as = "1/zeta";
    e.gains = {kp_spec(100.0, "100 zeta"),
               ki_stiff_spec(),
               z,
               {"T_lp", "s", true, IndustrialGains{}.T_lp, false, std::nullopt, "T_{lp}", "s", 1},
               {"T_hp", "s", true, IndustrialGains{}.T_hp, false, std::nullopt, "T_{hp}", "s", 1},
               encoder_spec()};
    e.memory.push_back({kTorqueLowPassSlot, "torque_low_pass", "N m"});
    e.memory.push_back({kTorqueSlowSlot, "torque_slow", "N m"});
    return e;
}

}  // namespace stickslip
