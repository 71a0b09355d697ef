#include "sim/metrics.hpp"

#include "sim/bit_state.hpp"

#include <algorithm>
#include <cmath>

namespace stickslip {

MetricAccumulator::MetricAccumulator(double dt_s, std::size_t samples, std::optional<double> reference,
                                     std::size_t window_samples, double stick_band)
    : dt_(dt_s),
      stick_band_(stick_band),
      window_first_(samples - std::min(samples, std::max<std::size_t>(window_samples, 1))),
      reference_(reference) {
    s_.tracking.span = static_cast<std::size_t>(std::llround(kOscillationSpan_s / dt_s));
    if (reference) {
        s_.tracking.ref = *reference;
        s_.tracking.band = kSettlingBand * std::abs(*reference);
    } else {
        open_loop_speeds_.reserve(samples);
    }
}

void MetricAccumulator::Tracking::add(std::size_t i, double w, double dt) {
    if (std::abs(w - ref) > band) last_outside = i;
    if (i > 0) itae += (i * dt) * std::abs(ref - w) * dt;
    if (i == 0) starts_below = w < ref;
    if (!reached && (starts_below ? w >= ref : true)) reached = i;
    if (reached && i <= *reached + span) {
        low = std::min(low, w);
        high = std::max(high, w);
    }
}

void MetricAccumulator::add(double w, double top_torque, double omega_b_hat, bool limited) {
    s_.limited += limited;
    const std::size_t i = s_.count++;
    if (i >= window_first_) {
        s_.window_low = std::min(s_.window_low, w);
        s_.window_high = std::max(s_.window_high, w);
        s_.window_sum += w;
        if (bit_stuck(w, stick_band_)) ++s_.window_stuck;
    }
    s_.peak = std::max(s_.peak, w);
    const bool is_stuck = bit_stuck(w, stick_band_);
    if (i == 0) s_.was_stuck = is_stuck;
    if (is_stuck && !s_.was_stuck) ++s_.stick_events;
    s_.was_stuck = is_stuck;
    s_.torque_sq += top_torque * top_torque;
    s_.torque_peak = std::max(s_.torque_peak, std::abs(top_torque));
    const double e = omega_b_hat - w;
    s_.error_sq += e * e;
    if (reference_) s_.tracking.add(i, w, dt_);
    else open_loop_speeds_.push_back(w);
}

Metrics MetricAccumulator::finish() const {
    Metrics m;
    const std::size_t n = s_.count;
    if (n == 0) return m;
    const double count = static_cast<double>(n - std::min(window_first_, n));
    const double mean = s_.window_sum / count;
    m.p2p_rad_s = s_.window_high - s_.window_low;
    // A bit that never turns has no meaningful severity: NaN (written as null), not suppressed.
    m.ssi = mean > 0.0 ? m.p2p_rad_s / (2.0 * mean) : std::numeric_limits<double>::quiet_NaN();
    m.suppressed = m.ssi < kSuppressedSsi;
    m.stick_fraction = s_.window_stuck / count;
    m.stick_events = s_.stick_events;

    Tracking tracking = s_.tracking;
    if (!reference_) {  // open loop: the reference is the window's mean, known only now
        tracking.ref = mean;
        tracking.band = kSettlingBand * std::abs(mean);
        for (std::size_t i = 0; i < open_loop_speeds_.size(); ++i) tracking.add(i, open_loop_speeds_[i], dt_);
    }
    const double ref = tracking.ref;
    m.reference_rad_s = ref;
    m.utr = ref > 0.0 ? (ref - s_.window_low) / ref : std::numeric_limits<double>::quiet_NaN();
    m.overshoot_pct = ref > 0.0 ? std::max(0.0, (s_.peak - ref) / ref * 100.0) : 0.0;
    if (!tracking.last_outside) m.settling_time_s = 0.0;
    else if (*tracking.last_outside + 1 < n) m.settling_time_s = (*tracking.last_outside + 1) * dt_;
    if (tracking.reached) m.oscillation_p2p_rad_s = tracking.high - tracking.low;
    m.itae = tracking.itae;
    m.torque_max_Nm = s_.torque_peak;
    m.torque_rms_Nm = std::sqrt(s_.torque_sq / n);
    m.torque_limited_s = static_cast<double>(s_.limited) * dt_;
    m.observer_rmse_rad_s = std::sqrt(s_.error_sq / n);
    return m;
}

Metrics compute_metrics(const MetricSeries& s, std::optional<double> reference, std::size_t window_samples,
                        double stick_band) {
    MetricAccumulator acc(s.dt_s, s.omega_b.size(), reference, window_samples, stick_band);
    for (std::size_t i = 0; i < s.omega_b.size(); ++i) acc.add(s.omega_b[i], s.top_torque[i], s.omega_b_hat[i]);
    return acc.finish();
}

Vibration vibration_of(const Metrics& m) {
    if (m.suppressed) return Vibration::Suppressed;
    return m.stick_fraction > 0.0 ? Vibration::StickSlip : Vibration::TorsionalOscillation;
}

const char* vibration_name(Vibration v) {
    switch (v) {
        case Vibration::Suppressed: return "suppressed";
        case Vibration::TorsionalOscillation: return "torsional oscillation";
        case Vibration::StickSlip: return "stick-slip";
    }
    return "?";
}

AxialVibration axial_vibration_of(const Metrics& m) {
    if (!m.coupled) return AxialVibration::None;
    if (m.off_bottom_share.value_or(0.0) > kBounceShare) return AxialVibration::BitBounce;
    const double stuck = m.axial_stuck_share.value_or(0.0);
    if (stuck >= 1.0 - kBounceShare) return AxialVibration::NotDrilling;
    return stuck > kBounceShare ? AxialVibration::StickSlip : AxialVibration::None;
}

const char* axial_vibration_name(AxialVibration v) {
    switch (v) {
        case AxialVibration::None: return "";
        case AxialVibration::StickSlip: return "axial stick-slip";
        case AxialVibration::BitBounce: return "bit bounce";
        case AxialVibration::NotDrilling: return "not drilling";
    }
    return "?";
}

}  // namespace stickslip
