#pragma once
// The torsional wave a break-away sends up a drill string, read off a string run's trace: when
// the front reaches each element, and how long it takes from the bit to the top, beside the
// model's own L/c (c = sqrt(G/rho), docs/model.md section 8). The wave view draws it; a test
// holds the measured transit to L/c.
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::lesson {

struct WaveFront {
    double slip_s = 0.0;               ///< the break-away the wave comes from, s
    /// Per element 1..N (index 0 is element 1, at the top): when its torque first leaves the
    /// line it was on before the break-away (fitted over the 0.2 s before it) by 1 % of the
    /// bit element's torque at the break-away, looked for from the arrival at the element
    /// below it on (the front climbs), s. NaN: not within the window.
    std::vector<double> arrival_s;
    std::vector<double> element_mid_m;  ///< depth of each element's middle, m
    double length_m = 0.0;              ///< L, top drive to bit, m
    double speed_m_s = 0.0;             ///< c = sqrt(G/rho), m/s
    bool reached_top() const { return !arrival_s.empty() && arrival_s.front() == arrival_s.front(); }
    /// The front's time from the bit element to the top element, s.
    double transit_s() const { return arrival_s.front() - arrival_s.back(); }
    /// The front's speed up the lower two-thirds of the string (a least-squares line of
    /// depth on arrival time), m/s: near the top the top drive's own ringing departs from the
    /// trend early. 0: too few arrivals.
    double front_speed_m_s() const;
    /// L/c, s: a lossless pipe's transit.
    double expected_s() const { return speed_m_s > 0 ? length_m / speed_m_s : 0.0; }
    /// The front's depth at time t, m: at the bit until the bit element's arrival, then up
    /// through the elements' arrivals to the top element; NaN before the break-away.
    double depth_at(double t_s) const;
};

/// The front of the wave the break-away at `slip_s` sends up a string run, looked for over
/// `window_s` after it. Needs a string trace (elements > 0).
WaveFront measure_wave_front(const Scenario& scenario, const Trace& trace, double slip_s, double window_s);

}  // namespace stickslip::lesson
