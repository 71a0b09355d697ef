#include "sim/bit_state.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/metrics.hpp"

namespace stickslip {

const std::vector<std::string>& bit_state_names() {
    static const std::vector<std::string> names = {"off_bottom", "stick", "slip", "drilling"};
    return names;
}

const char* bit_state_label(BitState s) {
    switch (s) {
        case BitState::OffBottom: return "OFF BOTTOM";
        case BitState::Stick: return "STICK";
        case BitState::Slip: return "SLIP";
        case BitState::Drilling: return "DRILLING";
    }
    return "?";
}

namespace {

// A spell this long with the bit at the top drive's speed (within 10 %, or the stick band when
// that is wider) is drilling: in a stick-slip cycle the bit only passes that speed, on its way
// up to about twice it and back down to rest.
constexpr double kSteadySeconds = 2.0;
constexpr double kSteadyShare = 0.10;

}  // namespace

std::vector<BitState> bit_states(const Scenario& sc, const RunResult& run) {
    const Trace& t = run.trace;
    const std::size_t n = t.size();
    const double band = sc.plant.D_v;
    const bool cuts_rock = sc.bit_rock.has_value();
    const auto off_bottom = [&](std::size_t i) {
        if (cuts_rock) return i < t.off_bottom.size() && t.off_bottom[i] != 0.0;
        return friction_W_ob(sc, t.t_s[i]) <= 0.0;
    };
    const auto at_top_drive_speed = [&](std::size_t i) {
        return std::abs(t.omega_b[i] - t.omega_r[i]) <= std::max(kSteadyShare * std::abs(t.omega_r[i]), band);
    };
    std::vector<BitState> out(n, BitState::Drilling);
    int spells = 0;  // stuck spells on bottom
    for (std::size_t i = 0; i < n; ++i) {
        if (off_bottom(i)) out[i] = BitState::OffBottom;
        else if (bit_stuck(t.omega_b[i], band)) out[i] = BitState::Stick;
        spells += out[i] == BitState::Stick && (i == 0 || out[i - 1] != BitState::Stick);
    }
    // A run that sticks twice or more has a cycle, and one whose metrics say stick-slip ends in
    // it: its last slip is cut off by the end, not over.
    const bool ends_in_cycle = vibration_of(run.metrics) == Vibration::StickSlip && spells >= 2;
    // Each turning spell on bottom [a, b): the slip of a cycle when a stick comes before it and
    // one after it (or the run ends in a cycle), and the bit never turned steadily in between.
    for (std::size_t a = 0; a < n;) {
        if (out[a] != BitState::Drilling) {
            ++a;
            continue;
        }
        std::size_t b = a;
        bool steady = false;
        for (std::size_t from = a; b < n && out[b] == BitState::Drilling; ++b) {
            if (!at_top_drive_speed(b)) from = b + 1;
            else if (t.t_s[b] - t.t_s[from] >= kSteadySeconds) steady = true;
        }
        const bool stick_before = a > 0 && out[a - 1] == BitState::Stick;
        const bool stick_after = b < n && out[b] == BitState::Stick;
        if (stick_before && (stick_after || ends_in_cycle) && !steady)
            std::fill(out.begin() + std::ptrdiff_t(a), out.begin() + std::ptrdiff_t(b), BitState::Slip);
        a = b;
    }
    return out;
}

}  // namespace stickslip
