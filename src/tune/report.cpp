#include "tune/report.hpp"

#include <cstdio>
#include <optional>

#include "io/results.hpp"
#include "io/user_controller_json.hpp"

namespace stickslip::tune {

nlohmann::ordered_json gain_set_json(const std::vector<SearchResult>& results, const std::vector<Scenario>& scenarios,
                                     int budget) {
    nlohmann::ordered_json block = nlohmann::ordered_json::object();
    // A plugin's block names its file absolutely: the gain-set file may be written anywhere.
    for (const auto& r : results)
        block[controller_name(r.kind)] =
            r.best.spec.sampled ? plugin_controller_to_json(r.best.spec, true) : controller_gains_to_json(r.best.spec);
    nlohmann::ordered_json j;
    j["description"] = "Gains found by stickslip tune (same objective and budget for every controller)";
    j["tuned_on"] = nlohmann::ordered_json::array();
    for (const Scenario& s : scenarios) j["tuned_on"].push_back(s.name);
    j["budget"] = budget;
    j["controllers"] = std::move(block);
    return j;
}

namespace {

std::string terms_row(const char* label, const ObjectiveTerms& t, const std::optional<Metrics>& m = std::nullopt) {
    char line[320];
    int n = std::snprintf(line, sizeof line, "  %-12s %9.3f %10.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f", label,
                          t.total(), t.stick_slip, t.settling, t.overshoot, t.p2p, t.itae, t.torque, t.diverged);
    if (m) {
        char settle[32] = "never";
        if (m->settling_time_s) std::snprintf(settle, sizeof settle, "%.2f", *m->settling_time_s);
        std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), "  | %8.4f %8s %8.1f %9.0f", m->ssi, settle,
                      m->overshoot_pct, m->torque_max_Nm);
    }
    return std::string(line) + "\n";
}

}  // namespace

std::string results_text(const std::vector<SearchResult>& results) {
    std::string out;
    char line[512];
    for (const auto& r : results) {
        std::snprintf(line, sizeof line, "%s: objective %.4f after %d evaluations (%d global, %d local)\n",
                      controller_name(r.kind), r.best.total(), r.evaluations, r.global_evaluations,
                      r.local_evaluations);
        out += line;
        out += "  gains:";
        for (std::size_t i = 0; i < r.space.size(); ++i) {
            std::snprintf(line, sizeof line, " %s = %s %s%s", r.space[i].name.c_str(),
                          format_exact(r.best_values[i]).c_str(), r.space[i].unit.c_str(),
                          i + 1 < r.space.size() ? ";" : "");
            out += line;
        }
        out += "\n";
        std::snprintf(line, sizeof line, "  %-12s %9s %10s %9s %9s %9s %9s %9s %9s  | %8s %8s %8s %9s\n", "scenario",
                      "total", "stick-slip", "settling", "overshoot", "p2p", "itae", "torque", "diverged", "ssi",
                      "settle s", "over. %", "T_m max");
        out += line;
        for (const auto& s : r.best.scenarios) out += terms_row(s.scenario.c_str(), s.terms, s.metrics);
        out += terms_row("sum", r.best.terms);
        for (const auto& s : r.best.scenarios)
            if (!s.error.empty()) out += "  " + s.scenario + ": " + s.error + "\n";
        out += "  global samples that suppress stick-slip:";
        for (std::size_t k = 0; k < r.global_suppressed.size() && k < r.best.scenarios.size(); ++k) {
            std::snprintf(line, sizeof line, " %s %d,", r.best.scenarios[k].scenario.c_str(), r.global_suppressed[k]);
            out += line;
        }
        std::snprintf(line, sizeof line, " all at once %d (of %d)\n", r.global_suppressed_all, r.global_evaluations);
        out += line;
    }
    return out;
}

}  // namespace stickslip::tune
