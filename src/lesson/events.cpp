#include "lesson/events.hpp"

#include <algorithm>

#include "io/json_reader.hpp"
#include "sim/bit_state.hpp"

namespace stickslip::lesson {

std::vector<double> event_times(Event event, const Scenario& scenario, const Trace& trace) {
    std::vector<double> out;
    const std::size_t n = trace.size();
    switch (event) {
        case Event::Time: break;
        case Event::Stick:
        case Event::Slip: {
            // The metrics' and the badge's rule (sim/bit_state.hpp), so that a caption anchored
            // to a stick or a slip sees the badge change there.
            const bool to_stuck = event == Event::Stick;
            const double band = scenario.plant.D_v;
            for (std::size_t i = 1; i < n; ++i) {
                const bool stuck = bit_stuck(trace.omega_b[i], band);
                if (stuck != bit_stuck(trace.omega_b[i - 1], band) && stuck == to_stuck) out.push_back(trace.t_s[i]);
            }
            break;
        }
        case Event::LiftOff:
        case Event::Land: {  // off_bottom: a bit that cuts rock's column (absent otherwise: no events)
            const bool to_off = event == Event::LiftOff;
            for (std::size_t i = 1; i < std::min(n, trace.off_bottom.size()); ++i)
                if (trace.off_bottom[i] != trace.off_bottom[i - 1] && (trace.off_bottom[i] != 0.0) == to_off)
                    out.push_back(trace.t_s[i]);
            break;
        }
        case Event::ReachRef:
            for (std::size_t i = 0; i < std::min(n, trace.omega_ref.size()); ++i)
                if (trace.omega_ref[i] > 0.0 && trace.omega_b[i] >= trace.omega_ref[i]) {
                    out.push_back(trace.t_s[i]);
                    break;
                }
            break;
        case Event::PeakBitSpeed:
            if (n) out.push_back(trace.t_s[std::size_t(std::max_element(trace.omega_b.begin(), trace.omega_b.end()) - trace.omega_b.begin())]);
            break;
        case Event::TagBottom:
            if (!scenario.W_ob_schedule.empty()) {
                const double t = scenario.W_ob_schedule.first_rise_from_zero();
                if (t >= 0.0) out.push_back(t);
            }
            break;
    }
    return out;
}

std::optional<double> resolve(const Anchor& a, const Scenario& scenario, const Trace& trace) {
    if (a.event == Event::Time) return a.offset_s;
    const std::vector<double> times = event_times(a.event, scenario, trace);
    const std::size_t k = counted(a.event) ? std::size_t(a.n - 1) : 0;
    if (k >= times.size()) return std::nullopt;
    return times[k] + a.offset_s;
}

std::string describe(const Anchor& a) {
    if (a.event == Event::Time) return shortest_number(a.offset_s) + " s";
    std::string s = event_name(a.event);
    if (counted(a.event)) s += " " + std::to_string(a.n);
    if (a.offset_s != 0.0) s += (a.offset_s > 0 ? " + " : " - ") + shortest_number(std::abs(a.offset_s)) + " s";
    if (!a.controller.empty()) s += " of " + a.controller;
    return s;
}

}  // namespace stickslip::lesson
