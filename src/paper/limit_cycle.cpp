#include "paper/limit_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace stickslip::paper {
namespace {

/// mean interval and max relative deviation of the intervals between event times.
void intervals(const std::vector<double>& t, std::optional<double>& period, std::optional<double>& spread) {
    if (t.size() < 2) return;
    const double mean = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    period = mean;
    if (t.size() < 3 || !(mean > 0.0)) return;
    double worst = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) worst = std::max(worst, std::abs((t[i] - t[i - 1]) - mean) / mean);
    spread = worst;
}

}  // namespace

LimitCycle analyse_limit_cycle(const Trace& trace, double window_s) {
    LimitCycle lc;
    const std::size_t n = std::min({trace.t_s.size(), trace.omega_b.size(), trace.omega_r.size()});
    if (n == 0) return lc;
    const double start = trace.t_s[n - 1] - window_s;
    std::size_t first = 0;
    while (first + 1 < n && trace.t_s[first] < start - 1e-9) ++first;
    lc.window_s = trace.t_s[n - 1] - trace.t_s[first];
    const bool have_stuck = trace.stuck.size() >= n;

    constexpr double inf = std::numeric_limits<double>::infinity();
    double b_sum = 0.0, r_sum = 0.0, r_low = inf, r_high = -inf;
    lc.bit_peak = -inf;
    std::size_t stuck = 0;
    std::vector<double> entries;
    for (std::size_t i = first; i < n; ++i) {
        b_sum += trace.omega_b[i];
        r_sum += trace.omega_r[i];
        lc.bit_peak = std::max(lc.bit_peak, trace.omega_b[i]);
        r_low = std::min(r_low, trace.omega_r[i]);
        r_high = std::max(r_high, trace.omega_r[i]);
        if (have_stuck && trace.stuck[i]) {
            ++stuck;
            if (i > first && !trace.stuck[i - 1]) entries.push_back(trace.t_s[i]);
        }
    }
    const double count = static_cast<double>(n - first);
    lc.bit_mean = b_sum / count;
    lc.top_mean = r_sum / count;
    lc.stick_share = stuck / count;
    lc.stick_entries = static_cast<int>(entries.size());
    intervals(entries, lc.period_s, lc.period_spread);
    lc.top_swing = lc.top_mean > 0.0 ? (r_high - r_low) / (2.0 * lc.top_mean) : 0.0;

    // Upward crossings of omega_r through its mean, with hysteresis against ripple.
    const double half = 0.5 * (r_high - r_low);
    if (half > 0.0) {
        const double up = lc.top_mean + rules::top_hysteresis * half;
        const double down = lc.top_mean - rules::top_hysteresis * half;
        int state = 0;  // -1 below `down`, +1 above `up`, 0 not yet known
        std::vector<double> rises;
        for (std::size_t i = first; i < n; ++i) {
            const double w = trace.omega_r[i];
            if (w > up) {
                if (state == -1) rises.push_back(trace.t_s[i]);
                state = 1;
            } else if (w < down) {
                state = -1;
            }
        }
        lc.top_cycles = static_cast<int>(rises.size());
        intervals(rises, lc.top_period_s, lc.top_period_spread);
    }
    return lc;
}

}  // namespace stickslip::paper
