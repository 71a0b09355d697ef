#pragma once
// Fixed-step simulation of one controller on one scenario.
#include <array>
#include <complex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario.hpp"
#include "trace.hpp"

namespace stickslip {

/// docs/model.md §6, on the true states, evaluated at every integrator step.
struct Metrics {
    double ssi = 0.0;                        ///< (max - min) / (2 mean) of omega_b over the window, -
    double p2p_rad_s = 0.0;                  ///< max - min of omega_b over the window, rad/s
    double overshoot_pct = 0.0;              ///< max(0, max omega_b - ref) / ref * 100, %
    std::optional<double> settling_time_s;   ///< 5 % band entered for good; nullopt if never
    double stick_fraction = 0.0;             ///< share of the window with |omega_b| < D_v, -
    int stick_events = 0;                    ///< entries into stick over the run
    double torque_max_Nm = 0.0;              ///< max |T_m| over the run, N m
    double torque_rms_Nm = 0.0;              ///< RMS of T_m over the run, N m
    double itae = 0.0;                       ///< integral of t |ref - omega_b| dt, rad s
    double observer_rmse_rad_s = 0.0;        ///< RMS of omega_b_hat - omega_b, rad/s
    bool suppressed = false;                 ///< ssi < kSuppressedSsi (0.05, sim/metrics.hpp)
    double reference_rad_s = 0.0;            ///< the speed the metrics compare with, rad/s
    /// max - min of omega_b over the 20 s after omega_b first reaches the reference (the
    /// transient oscillation; shorter if the run ends first); nullopt if never reached, rad/s
    std::optional<double> oscillation_p2p_rad_s;
    /// (ref - min omega_b) / ref over the window: the under-speed ratio of docs/model.md §7 (1: the bit
    /// stops); NaN for a reference <= 0, -
    double utr = 0.0;
    /// How long the torque limit clipped the drive over the run, s (0 without a limit)
    double torque_limited_s = 0.0;
};

struct ObserverDesign {
    std::array<double, 4> gains{};                  ///< K1..K4
    std::vector<std::complex<double>> poles;        ///< eigenvalues of A - K C
};

struct RunResult {
    ControllerKind controller = ControllerKind::OpenLoop;
    ObserverDesign observer;
    Metrics metrics;
    Trace trace;
};

/// A run that blew up (non-finite or runaway state): a runtime failure, exit code 1.
struct SimulationError : std::runtime_error {
    SimulationError(const std::string& message, double time) : std::runtime_error(message), time_s(time) {}
    double time_s;  ///< simulated time of the blow-up, s
};

struct SimulateOptions {
    std::optional<double> output_rate_hz;  ///< overrides the scenario's rate
    bool keep_trace = true;                ///< false: metrics only (for sweeps)
};

/// Runs one controller of the scenario from its initial state to duration_s. InputError
/// (exit code 2) for an output rate that does not divide the step rate.
RunResult simulate(const Scenario& scenario, const ControllerSpec& controller,
                   const SimulateOptions& options = {});

/// Observer gains placing the poles of A - K C on the damping-optimum polynomial (docs/model.md §2).
ObserverDesign design_observer(const PlantParams& plant, const ObserverParams& observer);

}  // namespace stickslip
