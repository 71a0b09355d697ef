#include "sim/controller.hpp"

#include <algorithm>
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
}

}  // namespace stickslip
