#include "io/results.hpp"

#include "sim/controller_registry.hpp"

#include <charconv>
#include <cmath>

namespace stickslip {
using nlohmann::ordered_json;

namespace {
ordered_json number_or_null(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

struct Column {
    const char* name;
    const std::vector<double> Trace::*values;
};
constexpr Column kColumns[] = {
    {"t_s", &Trace::t_s},         {"omega_r", &Trace::omega_r},         {"omega_b", &Trace::omega_b},
    {"twist", &Trace::twist},     {"phi_r", &Trace::phi_r},             {"phi_b", &Trace::phi_b},
    {"T_m", &Trace::T_m},         {"T_f", &Trace::T_f},                 {"omega_b_hat", &Trace::omega_b_hat},
    {"T_f_hat", &Trace::T_f_hat}, {"omega_ref", &Trace::omega_ref},
};
}  // namespace

ordered_json metrics_to_json(const Metrics& m) {
    ordered_json j;
    j["ssi"] = number_or_null(m.ssi);
    j["p2p_rad_s"] = number_or_null(m.p2p_rad_s);
    j["overshoot_pct"] = number_or_null(m.overshoot_pct);
    j["settling_time_s"] = m.settling_time_s ? number_or_null(*m.settling_time_s) : ordered_json(nullptr);
    j["stick_fraction"] = number_or_null(m.stick_fraction);
    j["stick_events"] = m.stick_events;
    j["torque_max_Nm"] = number_or_null(m.torque_max_Nm);
    j["torque_rms_Nm"] = number_or_null(m.torque_rms_Nm);
    j["itae"] = number_or_null(m.itae);
    j["observer_rmse_rad_s"] = number_or_null(m.observer_rmse_rad_s);
    j["suppressed"] = m.suppressed;
    j["reference_rad_s"] = number_or_null(m.reference_rad_s);
    j["oscillation_p2p_rad_s"] =
        m.oscillation_p2p_rad_s ? number_or_null(*m.oscillation_p2p_rad_s) : ordered_json(nullptr);
    j["utr"] = number_or_null(m.utr);
    return j;
}

ordered_json observer_to_json(const ObserverDesign& d) {
    ordered_json j;
    j["gains"] = ordered_json::array({d.gains[0], d.gains[1], d.gains[2], d.gains[3]});
    j["poles"] = ordered_json::array();
    for (const auto& p : d.poles) j["poles"].push_back({p.real(), p.imag()});
    return j;
}

ordered_json controller_gains_to_json(const ControllerSpec& spec) {
    // The keys the loader reads, in its order: the kind's choices, then its gains.
    const ControllerEntry& e = controller_entry(spec.kind);
    ordered_json j = ordered_json::object();
    for (std::size_t i = 0; i < e.choices.size(); ++i) j[e.choices[i].name] = spec.choices.at(i);
    for (std::size_t i = 0; i < e.gains.size(); ++i) j[e.gains[i].name] = spec.gains.at(i);
    return j;
}

ordered_json results_to_json(const Scenario& scenario, const std::vector<ControllerSpec>& specs,
                             const std::vector<RunResult>& runs, bool with_trace) {
    ordered_json j;
    j["scenario"] = scenario.name;
    j["omega_ref_rad_s"] = scenario.drive.open_loop ? ordered_json(nullptr) : ordered_json(scenario.drive.omega_ref);
    j["results"] = ordered_json::array();
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const RunResult& run = runs[i];
        ordered_json r;
        r["controller"] = controller_name(run.controller);
        if (i < specs.size()) r["gains"] = controller_gains_to_json(specs[i]);
        r["observer"] = observer_to_json(run.observer);
        r["metrics"] = metrics_to_json(run.metrics);
        if (with_trace) {
            ordered_json t;
            t["rate_hz"] = run.trace.rate_hz;
            for (const Column& c : kColumns) t[c.name] = run.trace.*c.values;
            t["stuck"] = ordered_json::array();
            for (unsigned char s : run.trace.stuck) t["stuck"].push_back(s != 0);
            r["trace"] = std::move(t);
        }
        j["results"].push_back(std::move(r));
    }
    return j;
}

std::string dump_json(const ordered_json& j) { return j.dump(1) + "\n"; }

std::string format_exact(double value) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

std::string results_to_csv(const std::vector<RunResult>& runs) {
    std::string out = "controller";
    for (const Column& c : kColumns) out += std::string(",") + c.name;
    out += ",stuck\n";
    for (const RunResult& run : runs) {
        const char* name = controller_name(run.controller);
        for (std::size_t i = 0; i < run.trace.size(); ++i) {
            out += name;
            for (const Column& c : kColumns) {
                out += ',';
                out += format_exact((run.trace.*c.values)[i]);
            }
            out += run.trace.stuck[i] ? ",1\n" : ",0\n";
        }
    }
    return out;
}

}  // namespace stickslip
