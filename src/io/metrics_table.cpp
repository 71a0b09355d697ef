#include "io/metrics_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim/controller_registry.hpp"
#include "sim/metrics.hpp"

namespace stickslip {
namespace {
/// The verdict as the table's last column shows it: stick-slip in capitals, to stand out.
const char* vibration_word(Vibration v) {
    return v == Vibration::StickSlip ? "STICK-SLIP" : v == Vibration::TorsionalOscillation ? "oscillation" : "suppressed";
}

std::string cell(double v, const char* format) {
    if (!std::isfinite(v)) return "-";
    char b[64];
    std::snprintf(b, sizeof b, format, v);
    return b;
}
}  // namespace

std::string metrics_table(const Scenario& scenario, const std::vector<RunResult>& runs) {
    std::string out;
    char line[512];
    if (scenario.drive.open_loop)
        std::snprintf(line, sizeof line, "%s: %s (open loop, T_m = %.0f N m, %.0f s; metrics over the last %.0f s)\n",
                      scenario.name.c_str(), scenario.title.c_str(), scenario.drive.torque_Nm,
                      scenario.duration_s, scenario.metrics_window_s);
    else
        std::snprintf(line, sizeof line, "%s: %s (omega_ref = %.3f rad/s, W_ob = %.0f N, %.0f s; metrics over the last %.0f s)\n",
                      scenario.name.c_str(), scenario.title.c_str(), scenario.drive.omega_ref,
                      scenario.plant.W_ob, scenario.duration_s, scenario.metrics_window_s);
    out += line;
    int width = 11;  // the controller column fits the longest name (a user's may be long)
    for (const RunResult& r : runs) width = std::max(width, static_cast<int>(std::strlen(controller_name(r.controller))));
    std::snprintf(line, sizeof line, "%-*s %8s %9s %10s %10s %7s %6s %10s %10s %9s %9s  %s\n", width, "controller",
                  "SSI", "p2p", "overshoot", "settling", "stick", "sticks", "T_m max", "T_m rms", "ITAE",
                  "obs RMSE", "verdict");
    out += line;
    std::snprintf(line, sizeof line, "%-*s %8s %9s %10s %10s %7s %6s %10s %10s %9s %9s\n", width, "", "-", "rad/s", "%",
                  "s", "%", "count", "N m", "N m", "rad s", "rad/s");
    out += line;
    for (const RunResult& r : runs) {
        const Metrics& m = r.metrics;
        std::snprintf(line, sizeof line, "%-*s %8s %9s %10s %10s %7s %6d %10s %10s %9s %9s  %s\n", width,
                      controller_name(r.controller), cell(m.ssi, "%.4f").c_str(), cell(m.p2p_rad_s, "%.3f").c_str(),
                      cell(m.overshoot_pct, "%.1f").c_str(),
                      m.settling_time_s ? cell(*m.settling_time_s, "%.2f").c_str() : "never",
                      cell(100.0 * m.stick_fraction, "%.1f").c_str(), m.stick_events,
                      cell(m.torque_max_Nm, "%.0f").c_str(), cell(m.torque_rms_Nm, "%.0f").c_str(),
                      cell(m.itae, "%.1f").c_str(), cell(m.observer_rmse_rad_s, "%.4f").c_str(),
                      vibration_word(vibration_of(m)));
        out += line;
    }
    return out;
}

std::string torque_warning(const Scenario& s, const RunResult& run) {
    char line[400];
    const Metrics& m = run.metrics;
    if (!s.torque_limit_Nm && m.torque_max_Nm > kImplausibleTopDriveTorque_Nm) {
        std::snprintf(line, sizeof line,
                      "stickslip: warning: %s on %s asks the top drive for %.0f kN m at its peak, with no torque limit: "
                      "no top drive gives that (30 to 70 kN m is typical); set torque_limit_Nm in the scenario",
                      controller_name(run.controller), s.name.c_str(), m.torque_max_Nm / 1000.0);
        return line;
    }
    if (s.torque_limit_Nm && m.torque_limited_s > 0.1 * s.duration_s) {
        std::snprintf(line, sizeof line,
                      "stickslip: warning: %s on %s held the top drive at its %.0f kN m limit for %.1f s of %g s",
                      controller_name(run.controller), s.name.c_str(), *s.torque_limit_Nm / 1000.0, m.torque_limited_s,
                      s.duration_s);
        return line;
    }
    return {};
}

}  // namespace stickslip
