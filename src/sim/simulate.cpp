#include "sim/simulate.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "io/input_error.hpp"  // header only: a bad output rate is bad input (exit code 2)
#include "sim/controller.hpp"
#include "sim/dynamics.hpp"
#include "sim/metrics.hpp"
#include "sim/stepper.hpp"

namespace stickslip {
namespace {

// A drill string never turns this fast; past it the run has diverged.
constexpr double kRunawaySpeed = 1.0e3;   // rad/s
constexpr double kRunawayTorque = 1.0e9;  // N m

void check_state(const State& x, double top_torque, double t, ControllerKind kind) {
    const char* what = nullptr;
    double value = 0.0;
    for (int i = 0; i < kStateSize; ++i)
        if (!std::isfinite(x[i])) { what = "a non-finite state"; value = x[i]; }
    if (!what && std::abs(x[kOmegaB]) > kRunawaySpeed) { what = "runaway bit speed"; value = x[kOmegaB]; }
    if (!what && std::abs(x[kOmegaR]) > kRunawaySpeed) { what = "runaway top-drive speed"; value = x[kOmegaR]; }
    if (!what && !(std::abs(top_torque) <= kRunawayTorque)) { what = "runaway top-drive torque"; value = top_torque; }
    if (!what) return;
    char message[256];
    std::snprintf(message, sizeof message, "%s: simulation diverged at t = %.4f s (%s, value %g); "
                  "check the gains and the solver step", controller_name(kind), t, what, value);
    throw SimulationError(message, t);
}

void reserve(Trace& trace, std::size_t n) {
    for (auto* v : {&trace.t_s, &trace.omega_r, &trace.omega_b, &trace.twist, &trace.phi_r, &trace.phi_b,
                    &trace.T_m, &trace.T_f, &trace.omega_b_hat, &trace.T_f_hat, &trace.omega_ref})
        v->reserve(n);
    trace.stuck.reserve(n);
}

void record(Trace& trace, double t, const State& x, const Torques& q, const Reference& ref, bool stuck) {
    trace.t_s.push_back(t);
    trace.omega_r.push_back(x[kOmegaR]);
    trace.omega_b.push_back(x[kOmegaB]);
    trace.twist.push_back(x[kTwist]);
    trace.phi_r.push_back(x[kPhiR]);
    trace.phi_b.push_back(x[kPhiB]);
    trace.T_m.push_back(q.top);
    trace.T_f.push_back(q.friction);
    trace.omega_b_hat.push_back(x[kHatOmegaB]);
    trace.T_f_hat.push_back(x[kHatFriction]);
    trace.omega_ref.push_back(ref.value);
    trace.stuck.push_back(stuck ? 1 : 0);
}

}  // namespace

RunResult simulate(const Scenario& scenario, const ControllerSpec& spec, const SimulateOptions& options) {
    const int steps_per_second = scenario.steps_per_second;
    const double rate = options.output_rate_hz.value_or(scenario.output_rate_hz);
    const double per_sample = steps_per_second / rate;
    const long steps_per_sample = std::lround(per_sample);
    if (steps_per_sample < 1 || std::abs(per_sample - steps_per_sample) > 1e-9 * per_sample)
        throw InputError("output rate " + std::to_string(rate) + " Hz is not a whole divisor of the step rate " +
                         std::to_string(steps_per_second) + " steps/s");
    const long steps = std::lround(scenario.duration_s * steps_per_second);
    const double dt = 1.0 / steps_per_second;

    RunResult result;
    result.controller = spec.kind;
    result.observer = design_observer(scenario.plant, scenario.observer);
    const Controller controller(spec, scenario);
    const Dynamics dynamics(scenario, controller, result.observer.gains);
    const HybridStepper stepper(dynamics);

    State x{};
    x[kOmegaR] = scenario.initial.omega_r;
    x[kOmegaB] = scenario.initial.omega_b;
    x[kTwist] = scenario.initial.twist;
    BitMode mode = stepper.initial_mode(0.0, x);
    const ControllerMemory memory = controller.initial_memory(dynamics.control_input(0.0, x));
    for (int i = 0; i < kStateMemorySlots; ++i) x[kControllerMemory + i] = memory.slot[i];

    const std::size_t window = static_cast<std::size_t>(std::lround(scenario.metrics_window_s * steps_per_second)) + 1;
    std::optional<double> reference;
    if (!scenario.drive.open_loop) reference = scenario.drive.omega_ref;
    MetricAccumulator metrics(dt, static_cast<std::size_t>(steps) + 1, reference, window, scenario.plant.D_v);
    Trace& trace = result.trace;
    trace.rate_hz = rate;
    if (options.keep_trace) reserve(trace, steps / steps_per_sample + 1);

    for (long k = 0;; ++k) {
        const double t = static_cast<double>(k) / steps_per_second;  // integer time, no drift
        const double top = dynamics.top_torque(t, x);
        check_state(x, top, t, spec.kind);
        metrics.add(x[kOmegaB], top, x[kHatOmegaB]);
        if (options.keep_trace && k % steps_per_sample == 0)
            record(trace, t, x, dynamics.torques(t, x, mode), dynamics.reference(t), mode.stuck);
        if (k == steps) break;
        stepper.step(t, dt, x, mode);
    }

    result.metrics = metrics.finish();
    return result;
}

}  // namespace stickslip
