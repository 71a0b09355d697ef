#include "sim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sim/controller_registry.hpp"

namespace stickslip {

Controller::Controller(const ControllerSpec& spec, const Scenario& scenario) : kind_(spec.kind) {
    const ControllerEntry& e = controller_entry(spec.kind);
    if (spec.gains.size() != e.gains.size() || spec.choices.size() != e.choices.size())
        throw std::invalid_argument("controller " + e.name + ": " + std::to_string(spec.gains.size()) + " gains and " +
                                    std::to_string(spec.choices.size()) + " choices given, its schema has " +
                                    std::to_string(e.gains.size()) + " and " + std::to_string(e.choices.size()) +
                                    " (make the spec with default_spec)");
    for (std::size_t i = 0; i < e.choices.size(); ++i) {
        const auto& allowed = e.choices[i].values;
        if (std::find(allowed.begin(), allowed.end(), spec.choices[i]) == allowed.end())
            throw std::invalid_argument("controller " + e.name + ": " + e.choices[i].name + " '" + spec.choices[i] +
                                        "' is not one of its values");
    }
    for (const MemorySlot& m : e.memory) memory_slots_ = std::max(memory_slots_, m.slot + 1);
    law_ = e.make_law(spec, scenario);
    if (is_user_controller(spec.kind) != static_cast<bool>(spec.sampled))
        throw std::invalid_argument("controller " + e.name + (spec.sampled ? ": a built-in kind given a sampled law"
                                                                             : ": a user controller without its law"));
    if (!spec.sampled) return;
    period_steps_ = checked_control_period_steps(scenario.steps_per_second, spec.sampled->sample_rate_hz(), e.name);
    std::vector<std::string> keys;
    for (const GainSpec& g : e.gains) keys.push_back(g.name);
    sampled_ = spec.sampled->create(e.name, sampled_design(scenario, period_steps_), keys, spec.gains);
}

Controller::Controller(ControllerKind kind) : kind_(kind), memory_slots_(kHeldTorqueSlot + 1), law_(held_torque_law()) {}

double Controller::sample(const stickslip_measurement& m) {
    const double torque = sampled_->step(m);
    if (!std::isfinite(torque)) {
        char message[200];
        std::snprintf(message, sizeof message, "%s: the torque at t = %.4f s is not finite (%g); the run stopped",
                      controller_name(kind_), m.t_s, torque);
        throw ControllerFailure(message, m.t_s);
    }
    return torque;
}

}  // namespace stickslip
