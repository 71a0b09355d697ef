#include "sim/bit_state.hpp"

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

std::vector<BitState> bit_states(const Scenario& sc, const RunResult& run) {
    const Trace& t = run.trace;
    const std::size_t n = t.size();
    const double band = sc.plant.D_v;
    const bool cuts_rock = sc.bit_rock.has_value();
    const auto off_bottom = [&](std::size_t i) {
        if (cuts_rock) return i < t.off_bottom.size() && t.off_bottom[i] != 0.0;
        return friction_W_ob(sc, t.t_s[i]) <= 0.0;
    };
    const bool stick_slip_run = vibration_of(run.metrics) == Vibration::StickSlip;
    std::vector<BitState> out(n, BitState::Drilling);
    // Backwards: whether a stuck sample (on bottom) comes later.
    bool sticks_later = false;
    for (std::size_t i = n; i-- > 0;) {
        if (off_bottom(i)) out[i] = BitState::OffBottom;
        else if (bit_stuck(t.omega_b[i], band)) out[i] = BitState::Stick;
        else out[i] = sticks_later ? BitState::Slip : BitState::Drilling;  // slip needs a stick before, too: below
        if (out[i] == BitState::Stick) sticks_later = true;
        if (out[i] == BitState::OffBottom) sticks_later = false;
    }
    // The stuck spells: a run that sticks twice or more has a cycle, and one whose metrics say
    // stick-slip ends in it (its last slip is cut off by the end, not over).
    int spells = 0;
    for (std::size_t i = 0; i < n; ++i) spells += out[i] == BitState::Stick && (i == 0 || out[i - 1] != BitState::Stick);
    const bool ends_in_cycle = stick_slip_run && spells >= 2;
    bool stuck_before = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (out[i] == BitState::Stick) stuck_before = true;
        else if (out[i] == BitState::OffBottom) stuck_before = false;
        else if (!stuck_before) out[i] = BitState::Drilling;
        else if (out[i] == BitState::Drilling && ends_in_cycle) out[i] = BitState::Slip;
    }
    return out;
}

}  // namespace stickslip
