#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stickslip {

Metrics compute_metrics(const MetricSeries& s, std::optional<double> reference,
                        std::size_t window_samples, double stick_band) {
    Metrics m;
    const std::size_t n = s.omega_b.size();
    if (n == 0) return m;
    const std::size_t first = n - std::min(n, std::max<std::size_t>(window_samples, 1));

    double low = std::numeric_limits<double>::infinity(), high = -low, sum = 0.0;
    std::size_t stuck = 0;
    for (std::size_t i = first; i < n; ++i) {
        const double w = s.omega_b[i];
        low = std::min(low, w);
        high = std::max(high, w);
        sum += w;
        if (std::abs(w) < stick_band) ++stuck;
    }
    const double count = static_cast<double>(n - first);
    const double mean = sum / count;
    m.p2p_rad_s = high - low;
    // A bit that never turns has no meaningful severity: NaN (written as null), not suppressed.
    m.ssi = mean > 0.0 ? m.p2p_rad_s / (2.0 * mean) : std::numeric_limits<double>::quiet_NaN();
    m.suppressed = m.ssi < 0.05;
    m.stick_fraction = stuck / count;

    const double ref = reference.value_or(mean);
    m.reference_rad_s = ref;
    const double band = 0.05 * std::abs(ref);
    double peak = -std::numeric_limits<double>::infinity();
    std::optional<std::size_t> last_outside;
    double itae = 0.0, torque_sq = 0.0, error_sq = 0.0, torque_peak = 0.0;
    bool was_stuck = std::abs(s.omega_b[0]) < stick_band;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = s.omega_b[i];
        peak = std::max(peak, w);
        if (std::abs(w - ref) > band) last_outside = i;
        if (i > 0) itae += (i * s.dt_s) * std::abs(ref - w) * s.dt_s;
        const bool is_stuck = std::abs(w) < stick_band;
        if (is_stuck && !was_stuck) ++m.stick_events;
        was_stuck = is_stuck;
        torque_sq += s.top_torque[i] * s.top_torque[i];
        torque_peak = std::max(torque_peak, std::abs(s.top_torque[i]));
        const double e = s.omega_b_hat[i] - w;
        error_sq += e * e;
    }
    m.overshoot_pct = ref > 0.0 ? std::max(0.0, (peak - ref) / ref * 100.0) : 0.0;
    if (!last_outside) m.settling_time_s = 0.0;
    else if (*last_outside + 1 < n) m.settling_time_s = (*last_outside + 1) * s.dt_s;
    m.itae = itae;
    m.torque_max_Nm = torque_peak;
    m.torque_rms_Nm = std::sqrt(torque_sq / n);
    m.observer_rmse_rad_s = std::sqrt(error_sq / n);
    return m;
}

}  // namespace stickslip
