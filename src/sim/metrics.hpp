#pragma once
// docs/model.md §6 metrics from uniformly sampled true states, accumulated as the run goes so a
// sweep keeps O(1) memory per run (open loop buffers the bit speed: its reference, the
// window's mean speed, is known only at the end).
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "sim/simulate.hpp"

namespace stickslip {

/// docs/model.md §6: a run is suppressed iff its stick-slip severity is below this, -.
inline constexpr double kSuppressedSsi = 0.05;
/// A peak top-drive torque no top drive gives (their continuous drilling torque is 30 to 70 kN m):
/// a scenario without a torque limit that asks for more is warned about, N m.
inline constexpr double kImplausibleTopDriveTorque_Nm = 100.0e3;

/// What a run's metrics say of its torsional vibration. Stick-slip needs the bit to stick:
/// an SSI above kSuppressedSsi with no stuck time in the window is torsional oscillation
/// (ringing in the string's modes), not stick-slip.
enum class Vibration { Suppressed, TorsionalOscillation, StickSlip };
Vibration vibration_of(const Metrics& m);
/// "suppressed", "torsional oscillation", "stick-slip"
const char* vibration_name(Vibration v);

/// What a coupled run's metrics say of the bit's axial motion (docs/model.md §12): bit bounce
/// when the bit leaves the rock for more than kBounceShare of the window; axial stick-slip
/// when it stops axially for part of every cycle; not drilling when it stands all the time.
enum class AxialVibration { None, StickSlip, BitBounce, NotDrilling };
inline constexpr double kBounceShare = 0.01;
AxialVibration axial_vibration_of(const Metrics& m);
/// "", "axial stick-slip", "bit bounce", "not drilling"
const char* axial_vibration_name(AxialVibration v);

/// docs/model.md §6: oscillation_p2p_rad_s spans this long after the bit first reaches the reference, s.
inline constexpr double kOscillationSpan_s = 20.0;
/// docs/model.md §6: settling band around the reference, share of it.
inline constexpr double kSettlingBand = 0.05;

/// Feeds one sample per integrator step (sample i at t = i dt) and yields the metrics.
class MetricAccumulator {
public:
    /// `reference`: the target speed; nullopt for open loop (the window's mean bit speed is
    /// used instead). `samples`: how many samples the run gives (steps + 1).
    /// `window_samples`: how many trailing samples form the window W.
    MetricAccumulator(double dt_s, std::size_t samples, std::optional<double> reference,
                      std::size_t window_samples, double stick_band);

    /// `limited`: the torque limit clipped the controller's torque at this sample.
    void add(double omega_b, double top_torque, double omega_b_hat, bool limited = false);
    Metrics finish() const;

    // The reference-dependent metrics: settling, ITAE, overshoot peak, oscillation p2p.
    struct Tracking {
        double ref = 0.0, band = 0.0;
        std::size_t span = 0;              // samples of the oscillation span
        std::optional<std::size_t> last_outside, reached;
        bool starts_below = true;
        double itae = 0.0;
        double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
        void add(std::size_t i, double w, double dt);
    };
    /// What add() keeps. Public for runs batched across SIMD lanes (sim/batch), which keep the
    /// same sums per lane with the same operations and hand them back with resume().
    struct Sums {
        std::size_t count = 0;  // samples added
        Tracking tracking;
        double window_low = std::numeric_limits<double>::infinity(), window_high = -window_low, window_sum = 0.0;
        std::size_t window_stuck = 0;
        double peak = -std::numeric_limits<double>::infinity();
        bool was_stuck = false;
        int stick_events = 0;
        double torque_sq = 0.0, torque_peak = 0.0, error_sq = 0.0;
        std::size_t limited = 0;
    };
    const Sums& sums() const { return s_; }
    /// The first sample of the window W.
    std::size_t window_first() const { return window_first_; }
    /// Takes sums kept elsewhere for this run's samples (a run with a reference only).
    void resume(const Sums& sums) { s_ = sums; }

private:
    double dt_, stick_band_;
    std::size_t window_first_;
    std::optional<double> reference_;
    std::vector<double> open_loop_speeds_;  // only without a reference
    Sums s_;
};

/// Signals sampled every dt_s from t = 0 (sample i at t = i dt).
struct MetricSeries {
    double dt_s = 0.0;
    std::vector<double> omega_b;      ///< true bit speed, rad/s
    std::vector<double> top_torque;   ///< applied T_m, N m
    std::vector<double> omega_b_hat;  ///< observer bit speed, rad/s
};

/// The metrics of whole series (the accumulator fed every sample).
Metrics compute_metrics(const MetricSeries& series, std::optional<double> reference,
                        std::size_t window_samples, double stick_band);

}  // namespace stickslip
