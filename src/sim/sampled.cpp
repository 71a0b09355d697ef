#include "sim/sampled.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <vector>

#include "sim/controller.hpp"
#include "sim/controller_registry.hpp"

namespace stickslip {
namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

/// Shortest text that reads back as exactly v (a step to copy into a file).
std::string exact(double v) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

/// Held torque: constant over each step; the run loop writes it at every sample instant.
class HeldTorque final : public ControlLaw {
public:
    double torque(const ControlInput&, const ControllerMemory& m) const override { return m.slot[kHeldTorqueSlot]; }
    void memory_rates(const ControlInput&, const ControllerMemory&, int, ControllerMemory& rates) const override {
        rates = {};
    }
    ControllerMemory initial_memory(const ControlInput&) const override { return {}; }
};

}  // namespace

stickslip_design sampled_design(const Scenario& s, long period_steps) {
    const PlantParams& p = s.plant;
    const DesignContext c = design_context(s);
    return {p.J_r, p.J_b, p.k, p.c, p.c_r, p.c_b, c.zeta.value_or(0.0), c.f_c_Hz.value_or(0.0),
            s.torque_limit_Nm.value_or(std::numeric_limits<double>::infinity()),
            static_cast<double>(period_steps) / s.steps_per_second};
}

std::optional<long> control_period_steps(int steps_per_second, double sample_rate_hz) {
    if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) return std::nullopt;
    const double per = steps_per_second / sample_rate_hz;
    const double n = std::round(per);
    if (n < 1.0 || n > 1e9 || std::abs(n - per) > 1e-9 * per) return std::nullopt;
    return static_cast<long>(n);
}

std::pair<std::string, std::string> sample_rate_problem(int sps, double rate) {
    const std::string what = "sample_rate_hz = " + number(rate) +
                             " Hz: its period is not a whole multiple of the solver step 1/" + std::to_string(sps) + " s";
    // The whole-number rates sps / n: the first few, and the nearest on either side.
    std::vector<int> whole;
    for (int n = 1; n <= sps; ++n)
        if (sps % n == 0) whole.push_back(sps / n);
    std::string list;
    for (std::size_t i = 0; i < whole.size() && i < 8; ++i) list += (i ? ", " : "") + std::to_string(whole[i]);
    std::string expected = "a rate whose period is a whole number of steps: " + list + (whole.size() > 8 ? ", ..." : "") + " Hz";
    std::optional<int> below, above;
    for (int r : whole) {
        if (r <= rate && (!below || r > *below)) below = r;
        if (r >= rate && (!above || r < *above)) above = r;
    }
    if (below || above) {
        expected += " (nearest:";
        if (above) expected += " " + std::to_string(*above) + " Hz";
        if (below && above) expected += " or";
        if (below) expected += " " + std::to_string(*below) + " Hz";
        expected += ")";
    }
    const double whole_rate = std::round(rate);
    if (std::abs(whole_rate - rate) < 1e-9 * rate && whole_rate >= 1.0 && whole_rate <= 1e6) {
        const long lcm = std::lcm(static_cast<long>(sps), static_cast<long>(whole_rate));
        if (lcm <= 1'000'000)
            expected += ", or solver.dt_s = 1/" + std::to_string(lcm) + " s (write " +
                        exact(1.0 / static_cast<double>(lcm)) + ") for " + number(rate) + " Hz";
    }
    return {what, expected};
}

long checked_control_period_steps(int sps, double rate, const std::string& who) {
    if (const auto steps = control_period_steps(sps, rate)) return *steps;
    const auto [what, expected] = sample_rate_problem(sps, rate);
    throw InputError(who + ": " + what + " (expected " + expected + ")");
}

bool runs_concurrently(const std::vector<ControllerSpec>& specs) {
    for (const ControllerSpec& s : specs)
        if (s.sampled && !s.sampled->concurrent()) return false;
    return true;
}

std::shared_ptr<const ControlLaw> held_torque_law() {
    static const auto law = std::make_shared<const HeldTorque>();
    return law;
}

}  // namespace stickslip
