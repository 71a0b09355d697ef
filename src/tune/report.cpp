#include "tune/report.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "io/results.hpp"
#include "io/user_controller_json.hpp"

namespace stickslip::tune {

nlohmann::ordered_json gain_set_json(const std::vector<SearchResult>& results, const std::vector<Scenario>& scenarios,
                                     int budget, const RobustObjective* robust) {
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
    if (robust) {
        nlohmann::ordered_json o;
        o["kind"] = "robust";
        o["statistic"] = statistic_to_json(robust->statistic);
        o["uncertainty"] = map::uncertainty_to_json(robust->uncertainty);
        o["uncertainty"].erase("interval");  // a map's probabilities' interval: none here
        nlohmann::ordered_json cost = nlohmann::ordered_json::object();
        for (const auto& r : results)
            cost[controller_name(r.kind)] = {{"robust", r.best.objective()}, {"nominal", r.best.total()}};
        o["cost"] = std::move(cost);
        j["objective"] = std::move(o);
    }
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

/// The robust score's lines: the samples' costs and how many suppress stick-slip per scenario.
std::string samples_text(const RobustScore& score, const RobustObjective& robust,
                         const std::vector<ScenarioScore>& scenarios) {
    std::string out;
    char line[512];
    const std::vector<double>& c = score.sample_costs;
    std::snprintf(line, sizeof line, "  cost over the %zu samples: mean %.4f, median %.4f, 0.9 quantile %.4f, worst %.4f\n",
                  c.size(), statistic_value({}, c), statistic_value({0.5}, c), statistic_value({0.9}, c),
                  *std::max_element(c.begin(), c.end()));
    out += line;
    out += "  sampled plants that suppress stick-slip:";
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
        std::snprintf(line, sizeof line, " %s %d of %d%s", scenarios[k].scenario.c_str(), score.suppressed[k],
                      robust.uncertainty.samples, k + 1 < scenarios.size() ? "," : "");
        out += line;
    }
    int diverged = 0;
    for (const int d : score.diverged) diverged += d;
    if (diverged) out += "; " + std::to_string(diverged) + " sample runs diverged";
    return out + "\n";
}

}  // namespace

std::string results_text(const std::vector<SearchResult>& results, const RobustObjective* robust) {
    std::string out;
    char line[512];
    for (const auto& r : results) {
        if (robust && r.best.robust)
            std::snprintf(line, sizeof line,
                          "%s: robust objective %.4f (%s over %d samples), nominal %.4f, after %d evaluations "
                          "(%d global, %d local)\n",
                          controller_name(r.kind), r.best.objective(), describe(robust->statistic).c_str(),
                          robust->uncertainty.samples, r.best.total(), r.evaluations, r.global_evaluations,
                          r.local_evaluations);
        else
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
        if (robust && r.best.robust) out += "  on the nominal plant:\n";
        std::snprintf(line, sizeof line, "  %-12s %9s %10s %9s %9s %9s %9s %9s %9s  | %8s %8s %8s %9s\n", "scenario",
                      "total", "stick-slip", "settling", "overshoot", "p2p", "itae", "torque", "diverged", "ssi",
                      "settle s", "over. %", "T_m max");
        out += line;
        for (const auto& s : r.best.scenarios) out += terms_row(s.scenario.c_str(), s.terms, s.metrics);
        out += terms_row("sum", r.best.terms);
        for (const auto& s : r.best.scenarios)
            if (!s.error.empty()) out += "  " + s.scenario + ": " + s.error + "\n";
        if (robust && r.best.robust) out += samples_text(*r.best.robust, *robust, r.best.scenarios);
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
