#include "report/bit_law.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/frame.hpp"
#include "sim/metrics.hpp"

namespace stickslip::report {

namespace {

bool same_rows(const PlantTable& a, const PlantTable& b) {
    if (a.rows.size() != b.rows.size()) return false;
    for (std::size_t i = 0; i < a.rows.size(); ++i)
        if (a.rows[i].symbol != b.rows[i].symbol || a.rows[i].value != b.rows[i].value) return false;
    return true;
}

bool twins(const ScenarioRuns& a, const ScenarioRuns& b) {
    const Scenario &s = a.scenario(), &t = b.scenario();
    return s.model->name() == t.model->name() && same_rows(s.model->parameters(s), t.model->parameters(t)) &&
           s.drive.open_loop == t.drive.open_loop && s.drive.omega_ref == t.drive.omega_ref &&
           s.drive.ramp_s == t.drive.ramp_s && s.drive.omega_ref_schedule == t.drive.omega_ref_schedule &&
           s.duration_s == t.duration_s && s.metrics_window_s == t.metrics_window_s && a.specs == b.specs;
}

std::string name_of(ControllerKind k) { return render::controller_display_name(k); }

std::string join_names(const std::vector<ControllerKind>& kinds) {
    if (kinds.empty()) return "none";
    std::string out;
    for (std::size_t i = 0; i < kinds.size(); ++i)
        out += (i == 0 ? "" : i + 1 == kinds.size() ? " and " : ", ") + name_of(kinds[i]);
    return out;
}

std::string num(double v, int decimals) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// "1 scenario", "3 scenarios".
std::string count(std::size_t n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

struct Range {
    double lo = INFINITY, hi = -INFINITY;
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool empty() const { return lo > hi; }
};

// The twins: which controllers suppress stick-slip with each law.
Finding cures(const ScenarioRuns& f, const ScenarioRuns& r, const std::vector<TwinRow>& rows) {
    std::vector<ControllerKind> friction_cures, both, rock_only;
    Finding x;
    x.key = "cures";
    x.scenario = r.scenario().name;
    for (const TwinRow& row : rows) {
        const bool a = row.friction == Vibration::Suppressed, b = row.rock == Vibration::Suppressed;
        if (a) friction_cures.push_back(row.controller);
        if (a && b) both.push_back(row.controller);
        if (!a && b) rock_only.push_back(row.controller);
        x.values.push_back({"ssi", f.scenario().name, row.controller, row.friction_ssi, "-"});
        x.values.push_back({"ssi", r.scenario().name, row.controller, row.rock_ssi, "-"});
    }
    char buf[400];
    if (friction_cures.empty()) {
        const std::string rock_says = rock_only.empty() ? "none does either"
                                                        : join_names(rock_only) + (rock_only.size() == 1 ? " does" : " do");
        std::snprintf(buf, sizeof buf, "%s: no controller suppresses stick-slip with the friction law; with the bit that cuts rock (%s) %s.",
                      f.scenario().name.c_str(), r.scenario().name.c_str(), rock_says.c_str());
    } else {
        std::snprintf(buf, sizeof buf, "%s: %zu of the %s that suppress%s stick-slip with the friction law also %s with the bit that cuts rock (%s).",
                      f.scenario().name.c_str(), both.size(), count(friction_cures.size(), "controller").c_str(),
                      friction_cures.size() == 1 ? "es" : "", both.size() == 1 ? "does" : "do", r.scenario().name.c_str());
    }
    x.headline = buf;
    x.detail = (rock_only.empty() ? std::string() : "Suppressed with the rock only: " + join_names(rock_only) + ". ") +
               "Suppressed: SSI < " + num(kSuppressedSsi, 2) + " over the last " + num(r.scenario().metrics_window_s, 0) +
               " s (the table above).";
    return x;
}

}  // namespace

std::vector<Twins> find_twins(const std::vector<ScenarioRuns>& runs) {
    std::vector<Twins> out;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (!runs[i].scenario().bit_rock) continue;
        for (std::size_t j = 0; j < runs.size(); ++j)
            if (!runs[j].scenario().bit_rock && twins(runs[j], runs[i])) {
                out.push_back({static_cast<int>(j), static_cast<int>(i)});
                break;
            }
    }
    return out;
}

std::string bit_law_words(const Scenario& s) {
    return s.bit_rock ? "Detournay bit\xE2\x80\x93rock law (the bit cuts rock)" : "Karnopp friction law (Stribeck)";
}

BitLawFindings bit_law_findings(const std::vector<ScenarioRuns>& runs) {
    BitLawFindings out;
    out.twins = find_twins(runs);
    for (const Twins& t : out.twins) {
        const ScenarioRuns &f = runs[static_cast<std::size_t>(t.friction)], &r = runs[static_cast<std::size_t>(t.rock)];
        std::vector<TwinRow> rows;
        for (std::size_t k = 0; k < f.runs.size() && k < r.runs.size(); ++k) {
            const Metrics &a = f.runs[k].metrics, &b = r.runs[k].metrics;
            rows.push_back({f.runs[k].controller, vibration_of(a), vibration_of(b), a.ssi, b.ssi});
        }
        out.findings.push_back(cures(f, r, rows));
        out.rows.push_back(std::move(rows));
    }
    // One finding per question, over every scenario whose bit cuts rock, its numbers per scenario.
    Finding axial{"axial", "", "", "", {}}, torsion{"torsional", "", "", "", {}}, bounce{"bounce", "", "", "", {}},
        drilling{"drilling", "", "", "", {}}, beyond{"beyond-top-drive", "", "", "", {}};
    std::vector<std::string> stuck_axially, never_stuck, sticking, bouncing;
    struct BeyondGroup {
        std::vector<ControllerKind> kinds;
        std::vector<std::string> scenarios;
        Range peak;
    };
    std::vector<BeyondGroup> beyond_groups;
    std::vector<double> spreads;
    double widest_spread = 0.0, rop_spread = 0.0;
    std::string widest, rop_widest;
    for (const ScenarioRuns& r : runs) {
        const Scenario& s = r.scenario();
        std::vector<ControllerKind> too_much;
        Range peak;
        for (const RunResult& run : r.runs)
            if (run.metrics.torque_max_Nm > bit_law_rules::top_drive_torque_Nm) {
                too_much.push_back(run.controller);
                peak.add(run.metrics.torque_max_Nm);
                beyond.values.push_back({"torque_max_Nm", s.name, run.controller, run.metrics.torque_max_Nm, "N m"});
            }
        if (!too_much.empty()) {
            // Scenarios with the same controllers over the limit share one entry.
            auto it = std::find_if(beyond_groups.begin(), beyond_groups.end(), [&](const auto& g) { return g.kinds == too_much; });
            if (it == beyond_groups.end()) it = beyond_groups.insert(beyond_groups.end(), {too_much, {}, {}});
            it->scenarios.push_back(s.name);
            it->peak.add(peak.lo);
            it->peak.add(peak.hi);
        }
        if (!s.bit_rock || r.runs.empty()) continue;
        Range stuck, off, stick, ssi, rop, mse;
        int sticks = 0;
        for (const RunResult& run : r.runs) {
            const Metrics& m = run.metrics;
            stuck.add(m.axial_stuck_share.value_or(NAN));
            off.add(m.off_bottom_share.value_or(NAN));
            stick.add(m.stick_fraction);
            ssi.add(m.ssi);
            rop.add(m.rop_m_per_h.value_or(NAN));
            mse.add(m.mse_MPa.value_or(NAN));
            sticks += vibration_of(m) == Vibration::StickSlip;
            axial.values.push_back({"axial_stuck_share", s.name, run.controller, m.axial_stuck_share.value_or(NAN), "-"});
            bounce.values.push_back({"off_bottom_share", s.name, run.controller, m.off_bottom_share.value_or(NAN), "-"});
            torsion.values.push_back({"stick_fraction", s.name, run.controller, m.stick_fraction, "-"});
            drilling.values.push_back({"rop_m_per_h", s.name, run.controller, m.rop_m_per_h.value_or(NAN), "m/h"});
            drilling.values.push_back({"mse_MPa", s.name, run.controller, m.mse_MPa.value_or(NAN), "MPa"});
        }
        if (!stuck.empty() && stuck.hi > kBounceShare) {
            stuck_axially.push_back(s.name + " " + num(100 * stuck.lo, 0) + "\xE2\x80\x93" + num(100 * stuck.hi, 0) + " %");
            spreads.push_back(stuck.hi - stuck.lo);
            if (stuck.hi - stuck.lo > widest_spread) widest_spread = stuck.hi - stuck.lo, widest = s.name;
        }
        if (!off.empty() && off.hi > kBounceShare)
            bouncing.push_back(s.name + " " + num(100 * off.lo, 1) + "\xE2\x80\x93" + num(100 * off.hi, 1) + " % off bottom");
        (sticks == 0 ? never_stuck : sticking)
            .push_back(s.name + (sticks == 0 ? " (SSI " : " (" + std::to_string(sticks) + " of " + std::to_string(r.runs.size()) + ", SSI ") +
                       num(ssi.lo, 2) + "\xE2\x80\x93" + num(ssi.hi, 2) + ")");
        if (!rop.empty() && rop.hi - rop.lo > rop_spread)
            rop_spread = rop.hi - rop.lo, rop_widest = s.name + ", " + num(rop.lo, 0) + " to " + num(rop.hi, 0) + " m/h";
        if (!rop.empty())
            drilling.detail += (drilling.detail.empty() ? "" : "; ") + s.name + " " + num(rop.lo, 0) + "\xE2\x80\x93" +
                               num(rop.hi, 0) + " m/h" + (mse.empty() ? "" : ", " + num(mse.lo, 0) + "\xE2\x80\x93" + num(mse.hi, 0) + " MPa");
    }
    const auto list = [](const std::vector<std::string>& items) {
        std::string out;
        for (const std::string& i : items) out += (out.empty() ? "" : "; ") + i;
        return out;
    };
    if (!stuck_axially.empty()) {
        std::sort(spreads.begin(), spreads.end());
        const double others = spreads.size() > 1 ? spreads[spreads.size() - 2] : 0.0;
        axial.headline = "The bit sticks axially on " + count(stuck_axially.size(), "scenario") + " under every controller; " +
                         (widest_spread < bit_law_rules::axial_spread
                              ? "the controllers change its share by less than " + num(100 * bit_law_rules::axial_spread, 0) +
                                    " points (at most " + num(100 * widest_spread, 1) + ")."
                              : "the controllers change its share by up to " + num(100 * widest_spread, 0) + " points on " + widest +
                                    (spreads.size() > 1 ? ", by at most " + num(100 * others, 0) + " on the others." : "."));
        axial.detail = "Share of the window axially stuck, lowest to highest controller: " + list(stuck_axially) + ".";
        out.findings.push_back(std::move(axial));
    }
    if (!never_stuck.empty() || !sticking.empty()) {
        torsion.headline = never_stuck.empty() ? "With the bit cutting rock, every scenario keeps torsional stick-slip for some controller."
                                               : "Under no controller does the bit that cuts rock stick torsionally on " +
                                                     std::to_string(never_stuck.size()) + " of the " +
                                                     count(never_stuck.size() + sticking.size(), "scenario") +
                                                     ": its speed oscillates instead.";
        torsion.detail = "No stick: " + (never_stuck.empty() ? std::string("none") : list(never_stuck)) +
                         ". Torsional stick-slip (controllers): " + (sticking.empty() ? std::string("none") : list(sticking)) + ".";
        out.findings.push_back(std::move(torsion));
    }
    if (!bouncing.empty()) {
        bounce.headline = "A bit bounces (off bottom more than " + num(100 * kBounceShare, 0) + " % of the window) on " + list(bouncing) +
                          ", under every controller.";
        bounce.detail = "Off bottom: the depth of cut is negative, the bit carries no weight and no torque.";
        out.findings.push_back(std::move(bounce));
    }
    if (!drilling.detail.empty()) {
        drilling.headline = "The controllers' rates of penetration differ by up to " + num(rop_spread, 0) +
                            " m/h on one scenario (" + rop_widest + ").";
        drilling.detail = "Rate of penetration and MSE over the window, lowest to highest controller: " + drilling.detail + ".";
        out.findings.push_back(std::move(drilling));
    }
    if (!beyond_groups.empty()) {
        std::vector<std::string> groups;
        for (const BeyondGroup& g : beyond_groups) {
            std::string names;
            for (const std::string& n : g.scenarios) names += (names.empty() ? "" : ", ") + n;
            groups.push_back(join_names(g.kinds) + " on " + names + " (" + num(g.peak.lo / 1000.0, 0) +
                             (g.peak.hi > g.peak.lo ? "\xE2\x80\x93" + num(g.peak.hi / 1000.0, 0) : "") + " kN m)");
        }
        beyond.headline = "Some controllers ask more of the top drive than any gives (" +
                          num(bit_law_rules::top_drive_torque_Nm / 1000.0, 0) +
                          " kN m): read those rows as their law's, not a rig's (no scenario sets a torque limit).";
        beyond.detail = "Peak |T_m|: " + list(groups) + ".";
        out.findings.push_back(std::move(beyond));
    }
    return out;
}

}  // namespace stickslip::report
