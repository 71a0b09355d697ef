#include "render/frame_axial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bits/detournay/detournay_bit.hpp"

namespace stickslip::render {

namespace {

// The bit's highest lift after its first cut, drawn at most this high, scene units.
constexpr double kLiftRoom = 1.4;
constexpr double kExaggerations[] = {1, 2, 5, 10, 20, 50};
constexpr double kNoLiftExaggeration = 10;

AxialSeries series_of(const Trace& t, int blades) {
    AxialSeries s;
    const std::size_t n = std::min({t.size(), t.U_b.size(), t.h_b.size(), t.d_cut.size(), t.off_bottom.size()});
    s.hole_m.resize(n);
    s.bit_lift_m.resize(n);
    s.rock_lift_m.resize(n);
    s.rop_m_per_h.resize(n);
    s.W_b_kN.resize(std::min(n, t.W_b.size()));
    s.first_contact = n;
    double hole = -std::numeric_limits<double>::infinity();
    // The depth drilled: the deepest the bit has cut (its depth while on bottom), for the ROP.
    std::vector<double> drilled(n);
    double cut = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        // Off bottom the rock is h_b below the bit; cutting, the bit is d_n into it.
        const bool off = t.off_bottom[i] != 0.0;
        const double rock = off ? t.U_b[i] + t.h_b[i] : t.U_b[i] - t.d_cut[i] / blades;
        hole = std::max({hole, rock, off ? rock : t.U_b[i]});
        s.hole_m[i] = hole;
        s.bit_lift_m[i] = hole - t.U_b[i];
        s.rock_lift_m[i] = hole - rock;
        if (!off && s.first_contact == n) s.first_contact = i;
        if (!off) cut = std::isnan(cut) ? t.U_b[i] : std::max(cut, t.U_b[i]);
        drilled[i] = cut;
    }
    // Before its first cut the bit has drilled nothing.
    for (std::size_t i = 0; i < std::min(s.first_contact, n); ++i) drilled[i] = s.first_contact < n ? drilled[s.first_contact] : 0.0;
    const auto window = static_cast<std::size_t>(std::max(1L, std::lround(t.rate_hz)));
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = i >= window ? i - window : 0;
        const double span = t.t_s[i] - t.t_s[j];
        s.rop_m_per_h[i] = span > 0 ? (drilled[i] - drilled[j]) / span * 3600.0 : 0.0;
    }
    for (std::size_t i = 0; i < s.W_b_kN.size(); ++i) s.W_b_kN[i] = t.W_b[i] / 1000.0;
    return s;
}

// Three significant figures: "97.5", "100", "343".
std::string kN(double newtons) {
    char buf[32];
    const double k = newtons / 1000.0;
    std::snprintf(buf, sizeof buf, "%.*f", std::abs(k) >= 99.95 || k == 0.0 ? 0 : std::abs(k) >= 9.995 ? 1 : 2, k);
    return buf;
}

// "100 kN", or "0 → 100 kN" for a schedule from its first to its last value.
std::string load_words(double value_N, const Schedule& schedule) {
    if (schedule.empty() || schedule.points().front().value == schedule.final_value()) return kN(value_N) + " kN";
    return kN(schedule.points().front().value) + " \xE2\x86\x92 " + kN(schedule.final_value()) + " kN";
}

}  // namespace

AxialView axial_view(const Scenario& scenario, const std::vector<const Trace*>& traces) {
    AxialView v;
    if (!scenario.bit_rock || traces.empty()) return v;
    for (const Trace* t : traces)
        if (t->U_b.empty() || t->h_b.empty()) return v;
    v.coupled = true;
    v.rigid_string = !scenario.model->distributed();
    v.blades = scenario.bit_rock->bit.blades;
    v.units_per_m = kDrawnBitRadius / scenario.bit_rock->bit.radius_m;
    double highest = 0.0;  // m, the bit's highest lift after its first cut, over every run
    for (const Trace* t : traces) {
        v.runs.push_back(series_of(*t, v.blades));
        const AxialSeries& s = v.runs.back();
        const std::size_t from = s.first_contact < s.hole_m.size() ? s.first_contact : 0;
        for (std::size_t i = from; i < s.bit_lift_m.size(); ++i) highest = std::max(highest, s.bit_lift_m[i]);
    }
    v.exaggeration = kNoLiftExaggeration;
    if (highest > 0.0) {
        v.exaggeration = kExaggerations[0];
        for (double g : kExaggerations)
            if (g * v.units_per_m * highest <= kLiftRoom) v.exaggeration = g;
    }
    return v;
}

SceneAxial scene_axial(const AxialView& v, std::size_t run, std::size_t sample) {
    SceneAxial a;
    if (!v.coupled || run >= v.runs.size()) return a;
    const AxialSeries& s = v.runs[run];
    if (s.hole_m.empty()) return a;
    const std::size_t i = std::min(sample, s.hole_m.size() - 1);
    const double scale = v.exaggeration * v.units_per_m;
    a.bit_lift = static_cast<float>(std::min<double>(scale * s.bit_lift_m[i], kMaxAxialLift));
    a.rock_lift = static_cast<float>(std::min<double>(scale * s.rock_lift_m[i], kMaxAxialLift));
    // The layers to the bit's own scale, not exaggerated: the hole deepens by the bit's radius
    // in a few seconds to a minute of drilling.
    a.strata = static_cast<float>(v.units_per_m * (s.hole_m[i] - s.hole_m.front()));
    a.rigid_string = v.rigid_string;
    return a;
}

std::vector<float> off_bottom_lifts(const std::vector<BitState>& states, const std::vector<double>& t_s) {
    const std::size_t n = std::min(states.size(), t_s.size());
    const auto off = [&](std::size_t i) { return states[i] == BitState::OffBottom; };
    bool any = false;
    for (std::size_t i = 0; i < n && !any; ++i) any = off(i);
    if (!any) return {};
    // Each off-bottom sample's time to the nearest on-bottom one, before or after it.
    constexpr double kNever = std::numeric_limits<double>::infinity();
    std::vector<double> away(n, 0.0);
    double on = -kNever;
    for (std::size_t i = 0; i < n; ++i) {
        if (!off(i)) on = t_s[i];
        else away[i] = t_s[i] - on;
    }
    on = kNever;
    std::vector<float> lift(n, 0.0f);
    for (std::size_t i = n; i-- > 0;) {
        if (!off(i)) {
            on = t_s[i];
            continue;
        }
        const double d = std::min(away[i], on - t_s[i]);
        lift[i] = static_cast<float>(kOffBottomLift * std::min(1.0, d / kBitLowering_s));
    }
    return lift;
}

std::string coupled_load_text(const Scenario& sc) {
    const BitRock& b = *sc.bit_rock;
    if (!sc.model->distributed()) return "W_0 " + load_words(b.axial.W_0_N, b.axial.W_0_schedule);
    const StringAxial& s = b.string;
    if (!s.block) return "hook load " + load_words(s.hook_load_N, s.hook_load_schedule);
    if (!s.block->autodriller) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "block lowered at %g m/s", s.block->speed_m_s);
        return buf;
    }
    const Autodriller& d = s.block->driller;
    if (d.hold == Autodriller::Hold::WeightOnBit)
        return "autodriller holds WOB " + load_words(d.set_point, d.set_point_schedule);
    char buf[64];
    std::snprintf(buf, sizeof buf, "autodriller holds ROP %.0f m/h", d.set_point * 3600.0);
    return buf;
}

std::string exaggeration_text(double g) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "\xC3\x97%g", g);
    return buf;
}

}  // namespace stickslip::render
