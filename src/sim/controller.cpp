#include "sim/controller.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace stickslip {
namespace {

class ConstantTorque final : public ControlPart {
public:
    explicit ConstantTorque(double torque) : torque_(torque) {}
    double torque(const ControlInput&, const ControllerMemory&) const override { return torque_; }
    void memory_rates(const ControlInput&, const ControllerMemory&, int, ControllerMemory&) const override {}

private:
    double torque_;
};

// Top-drive speed feedback only: u = K_p e + K_i ∫e + K_d de/dt filtered with bandwidth N.
class Pid final : public ControlPart {
public:
    explicit Pid(const PidGains& g) : g_(g) {}
    double torque(const ControlInput& in, const ControllerMemory& m) const override {
        const double e = in.omega_ref - in.omega_r;
        return g_.K_p * e + g_.K_i * m.pid_integral + g_.K_d * g_.N * (e - m.pid_filter);
    }
    void memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                      ControllerMemory& rates) const override {
        const double e = in.omega_ref - in.omega_r;
        // Conditional integration: hold the integral while the limit clips in e's direction.
        const bool winding_up = (saturation > 0 && e > 0.0) || (saturation < 0 && e < 0.0);
        rates.pid_integral += winding_up ? 0.0 : e;
        rates.pid_filter += g_.N * (e - m.pid_filter);
    }
    // The filter starts at the initial error, so a step reference gives no derivative kick.
    void initialise(const ControlInput& in, ControllerMemory& m) const override {
        m.pid_filter = in.omega_ref - in.omega_r;
    }

private:
    PidGains g_;
};

// Integral sliding mode on the observer estimates (paper eqs 19-20, SPEC §3).
class SlidingMode final : public ControlPart {
public:
    SlidingMode(const PlantParams& p, const SmcGains& g, bool with_model_inverse)
        : p_(p), g_(g), model_inverse_(with_model_inverse) {}
    double torque(const ControlInput& in, const ControllerMemory& m) const override {
        const double w_r = in.omega_r, w_b = in.estimate.omega_b;
        const double s = (w_r - in.omega_ref) + g_.lambda * m.smc_sigma;
        const double sat = std::clamp(s / g_.boundary, -1.0, 1.0);
        const double reaching = p_.J_r * (in.omega_ref_rate - g_.lambda * (2.0 * w_r - w_b - in.omega_ref) -
                                          g_.epsilon * sat - g_.eta * s);
        if (!model_inverse_) return reaching;
        // Same order of additions as eq 20 is written, so the paper form keeps its bytes.
        return (p_.c + p_.c_r) * w_r - p_.c * w_b + p_.k * in.estimate.twist + reaching;
    }
    void memory_rates(const ControlInput& in, const ControllerMemory&, int,
                      ControllerMemory& rates) const override {
        rates.smc_sigma += (in.omega_r - in.omega_ref) + (in.omega_r - in.estimate.omega_b);
    }

private:
    PlantParams p_;
    SmcGains g_;
    bool model_inverse_;
};

// Steady-state torque for the reference with the estimated friction (paper eq 18).
class TorqueFeedforward final : public ControlPart {
public:
    explicit TorqueFeedforward(const PlantParams& p) : viscous_(p.c_r + p.c_b) {}
    double torque(const ControlInput& in, const ControllerMemory&) const override {
        return in.omega_ref * viscous_ + in.estimate.friction;
    }
    void memory_rates(const ControlInput&, const ControllerMemory&, int, ControllerMemory&) const override {}

private:
    double viscous_;
};

}  // namespace

std::unique_ptr<ControlPart> make_constant_torque(double t) { return std::make_unique<ConstantTorque>(t); }
std::unique_ptr<ControlPart> make_pid(const PidGains& g) { return std::make_unique<Pid>(g); }
std::unique_ptr<ControlPart> make_sliding_mode(const PlantParams& p, const SmcGains& g, bool with_model_inverse) {
    return std::make_unique<SlidingMode>(p, g, with_model_inverse);
}
std::unique_ptr<ControlPart> make_torque_feedforward(const PlantParams& p) {
    return std::make_unique<TorqueFeedforward>(p);
}

struct Controller::Parts {
    std::optional<ConstantTorque> constant;
    std::optional<TorqueFeedforward> feedforward;
    std::optional<SlidingMode> sliding;
    std::optional<Pid> pid;
};

Controller::Controller(const ControllerSpec& spec, const Scenario& scenario) : kind_(spec.kind) {
    const PlantParams& p = scenario.plant;
    // The reaching form keeps the feedforward T_mf instead of u_smc's model inverse (SPEC §3).
    const bool model_inverse = spec.form == TfSmcForm::Paper;
    auto parts = std::make_shared<Parts>();
    switch (spec.kind) {
        case ControllerKind::OpenLoop: parts->constant.emplace(scenario.drive.torque_Nm); break;
        case ControllerKind::Pid: parts->pid.emplace(spec.pid); break;
        case ControllerKind::Smc: parts->sliding.emplace(p, spec.smc, true); break;
        case ControllerKind::TfSmc:
            parts->feedforward.emplace(p);
            parts->sliding.emplace(p, spec.smc, model_inverse);
            break;
        case ControllerKind::TfSmcPid:
            parts->feedforward.emplace(p);
            parts->sliding.emplace(p, spec.smc, model_inverse);
            parts->pid.emplace(spec.pid);
            break;
    }
    parts_ = std::move(parts);
}

// The same summation order as the parts' list always had: feedforward, sliding mode, PID.
double Controller::torque(const ControlInput& in, const ControllerMemory& m) const {
    const Parts& p = *parts_;
    double sum = 0.0;
    if (p.constant) sum += p.constant->torque(in, m);
    if (p.feedforward) sum += p.feedforward->torque(in, m);
    if (p.sliding) sum += p.sliding->torque(in, m);
    if (p.pid) sum += p.pid->torque(in, m);
    return sum;
}

void Controller::memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                              ControllerMemory& rates) const {
    const Parts& p = *parts_;
    rates = {};
    if (p.sliding) p.sliding->memory_rates(in, m, saturation, rates);
    if (p.pid) p.pid->memory_rates(in, m, saturation, rates);
}

ControllerMemory Controller::initial_memory(const ControlInput& in) const {
    ControllerMemory m;
    if (parts_->pid) parts_->pid->initialise(in, m);
    return m;
}

namespace {
constexpr std::array<const char*, 5> kNames = {"open-loop", "pid", "smc", "tf-smc", "tf-smc-pid"};
}

const char* controller_name(ControllerKind kind) { return kNames[static_cast<int>(kind)]; }

std::optional<ControllerKind> controller_from_name(const std::string& name) {
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (name == kNames[i]) return static_cast<ControllerKind>(i);
    return std::nullopt;
}

bool has_tf_form(ControllerKind kind) { return kind == ControllerKind::TfSmc || kind == ControllerKind::TfSmcPid; }

const char* tf_smc_form_name(TfSmcForm form) { return form == TfSmcForm::Paper ? "paper" : "reaching"; }

std::optional<TfSmcForm> tf_smc_form_from_name(const std::string& name) {
    if (name == "paper") return TfSmcForm::Paper;
    if (name == "reaching") return TfSmcForm::Reaching;
    return std::nullopt;
}

const std::vector<std::string>& controller_names() {
    static const std::vector<std::string> names(kNames.begin(), kNames.end());
    return names;
}

}  // namespace stickslip
