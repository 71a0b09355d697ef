#include "lesson/wave_front.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plants/string/drill_string.hpp"
#include "plants/string/string_plant.hpp"

namespace stickslip::lesson {
namespace {

constexpr double kTrendS = 0.2;       // s before the break-away the trend is fitted over
constexpr double kThreshold = 0.01;   // of the bit element's torque at the break-away

}  // namespace

double WaveFront::depth_at(double t) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (t < slip_s || arrival_s.empty()) return nan;
    // From the bit at the break-away to the bit element's arrival, then element by element up.
    double t0 = slip_s, d0 = length_m;
    for (std::size_t e = arrival_s.size(); e-- > 0;) {
        const double t1 = arrival_s[e], d1 = element_mid_m[e];
        if (!(t1 == t1)) return d0;  // not reached within the window: it stays where it was seen last
        if (t <= t1) return t1 > t0 ? d0 + (d1 - d0) * (t - t0) / (t1 - t0) : d1;
        t0 = t1;
        d0 = d1;
    }
    return element_mid_m.front();  // at the top element: arrived
}

double WaveFront::front_speed_m_s() const {
    double n = 0, mt = 0, md = 0;
    for (std::size_t e = 0; e < arrival_s.size(); ++e)
        if (element_mid_m[e] >= length_m / 3 && arrival_s[e] == arrival_s[e]) {
            ++n;
            mt += arrival_s[e];
            md += element_mid_m[e];
        }
    if (n < 3) return 0.0;
    mt /= n;
    md /= n;
    double stt = 0, std_ = 0;
    for (std::size_t e = 0; e < arrival_s.size(); ++e)
        if (element_mid_m[e] >= length_m / 3 && arrival_s[e] == arrival_s[e]) {
            stt += (arrival_s[e] - mt) * (arrival_s[e] - mt);
            std_ += (arrival_s[e] - mt) * (element_mid_m[e] - md);
        }
    return stt > 0 ? -std_ / stt : 0.0;  // depth falls as time goes on
}

WaveFront measure_wave_front(const Scenario& scenario, const Trace& trace, double slip_s, double window_s) {
    WaveFront w;
    w.slip_s = slip_s;
    const StringTrace& s = trace.string;
    const auto n = static_cast<std::size_t>(s.elements);
    w.length_m = s.node_depth_m.empty() ? 0.0 : s.node_depth_m.back();
    if (const StringParams* p = string_params(scenario)) w.speed_m_s = wave_speed(p->material);
    for (std::size_t e = 0; e < n; ++e) w.element_mid_m.push_back(0.5 * (s.node_depth_m[e] + s.node_depth_m[e + 1]));
    w.arrival_s.assign(n, std::numeric_limits<double>::quiet_NaN());
    const auto trend_n = static_cast<std::size_t>(std::lround(kTrendS * trace.rate_hz));
    std::size_t i0 = static_cast<std::size_t>(std::max(0L, std::lround(slip_s * trace.rate_hz)));
    // The slip event is the bit leaving the stick band (|omega_b| > D_v); the front leaves at
    // the break-away itself, the integrator's last stuck sample before it, which the trend
    // must end at (fitted past it, it bends with the front and the front reads late).
    // Looked for over the trend's span only: a bit that never stuck keeps the event's time.
    for (std::size_t k = i0; k < trace.stuck.size() && k + trend_n > i0 && k > 0; --k)
        if (trace.stuck[k]) {
            i0 = k;
            break;
        }
    if (n == 0 || i0 < trend_n || i0 >= trace.size()) return w;
    const std::size_t i1 = std::min(trace.size(), i0 + static_cast<std::size_t>(std::lround(window_s * trace.rate_hz)) + 1);
    const auto torque = [&](std::size_t k, std::size_t e) { return s.element_torque[k * n + e]; };
    const double threshold = kThreshold * std::abs(torque(i0, n - 1));
    std::size_t from = i0 + 1;
    for (std::size_t e = n; e-- > 0;) {
        // The element's torque as it was going before the break-away: a least-squares line.
        double mk = 0, mt = 0;
        for (std::size_t k = i0 - trend_n; k <= i0; ++k) {
            mk += double(k);
            mt += torque(k, e);
        }
        mk /= double(trend_n + 1);
        mt /= double(trend_n + 1);
        double sxy = 0, sxx = 0;
        for (std::size_t k = i0 - trend_n; k <= i0; ++k) {
            sxy += (double(k) - mk) * (torque(k, e) - mt);
            sxx += (double(k) - mk) * (double(k) - mk);
        }
        const double slope = sxy / sxx;
        std::size_t k = from;
        while (k < i1 && std::abs(torque(k, e) - (mt + slope * (double(k) - mk))) <= threshold) ++k;
        if (k == i1) break;  // the front is not here within the window, nor further up
        w.arrival_s[e] = trace.t_s[k];
        from = k;
    }
    return w;
}

}  // namespace stickslip::lesson
