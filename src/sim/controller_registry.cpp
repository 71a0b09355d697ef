#include "sim/controller_registry.hpp"

#include <numbers>
#include <stdexcept>

#include "sim/modes.hpp"

namespace stickslip {

// Each entry lives in src/sim/controllers/<name>.cpp.
ControllerEntry open_loop_controller();
ControllerEntry pid_controller();
ControllerEntry smc_controller();
ControllerEntry tf_smc_controller();
ControllerEntry tf_smc_pid_controller();
ControllerEntry stiff_pi_controller();
ControllerEntry soft_torque_controller();
ControllerEntry z_torque_controller();

const std::vector<ControllerEntry>& controller_registry() {
    // Registry order is ControllerKind::index(): the paper's five first, in the paper's order,
    // at the positions ControllerKind's named constants give. New controllers go after them.
    static const std::vector<ControllerEntry> entries = {
        open_loop_controller(), pid_controller(),          smc_controller(),         tf_smc_controller(),
        tf_smc_pid_controller(), stiff_pi_controller(), soft_torque_controller(), z_torque_controller(),
    };
    return entries;
}

DesignContext design_context(const Scenario& s) {
    DesignContext c;
    c.J_r = s.plant.J_r;
    if (!s.string || s.string->sections.empty()) return c;
    c.zeta = impedance(s.string->sections.front(), s.string->material);
    const auto modes = natural_frequencies(build_chain(*s.string, s.plant), TopEnd::Clamped);
    if (!modes.empty()) c.f_c_Hz = modes.front() / (2.0 * std::numbers::pi);
    return c;
}

const ControllerEntry& controller_entry(ControllerKind kind) {
    const auto& all = controller_registry();
    if (kind.index() < 0 || static_cast<std::size_t>(kind.index()) >= all.size())
        throw std::out_of_range("no controller with registry index " + std::to_string(kind.index()));
    return all[static_cast<std::size_t>(kind.index())];
}

std::vector<ControllerKind> all_controllers() {
    std::vector<ControllerKind> kinds;
    for (std::size_t i = 0; i < controller_registry().size(); ++i) kinds.emplace_back(static_cast<int>(i));
    return kinds;
}

std::vector<ControllerKind> closed_loop_controllers() {
    std::vector<ControllerKind> kinds;
    for (ControllerKind k : all_controllers())
        if (!controller_entry(k).torque_drive) kinds.push_back(k);
    return kinds;
}

std::vector<std::string> closed_loop_controller_names() {
    std::vector<std::string> names;
    for (ControllerKind k : closed_loop_controllers()) names.push_back(controller_entry(k).name);
    return names;
}

std::vector<const GainSpec*> tuned_gains(ControllerKind kind) {
    std::vector<const GainSpec*> out;
    for (const GainSpec& g : controller_entry(kind).gains)
        if (g.tune) out.push_back(&g);
    return out;
}

const char* controller_name(ControllerKind kind) { return controller_entry(kind).name.c_str(); }

std::optional<ControllerKind> controller_from_name(const std::string& name) {
    for (ControllerKind k : all_controllers())
        if (controller_entry(k).name == name) return k;
    return std::nullopt;
}

const std::vector<std::string>& controller_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const ControllerEntry& e : controller_registry()) n.push_back(e.name);
        return n;
    }();
    return names;
}

// --- ControllerSpec: values located through the kind's schema ---

namespace {
template <class List>
std::size_t index_in(const List& list, std::string_view name, ControllerKind kind, const char* what) {
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].name == name) return i;
    throw std::out_of_range(std::string("controller ") + controller_name(kind) + " has no " + what + " '" +
                            std::string(name) + "'");
}
void check_sizes(const ControllerSpec& s) {
    const ControllerEntry& e = controller_entry(s.kind);
    if (s.gains.size() != e.gains.size() || s.choices.size() != e.choices.size())
        throw std::logic_error("controller " + e.name + ": spec does not fit its schema (make it with default_spec)");
}
}  // namespace

double ControllerSpec::gain(std::string_view name) const {
    const std::size_t i = index_in(controller_entry(kind).gains, name, kind, "gain");
    check_sizes(*this);
    return gains[i];
}

void ControllerSpec::set_gain(std::string_view name, double value) {
    const std::size_t i = index_in(controller_entry(kind).gains, name, kind, "gain");
    check_sizes(*this);
    gains[i] = value;
}

bool ControllerSpec::has_gain(std::string_view name) const {
    for (const GainSpec& g : controller_entry(kind).gains)
        if (g.name == name) return true;
    return false;
}

const std::string& ControllerSpec::choice(std::string_view name) const {
    const std::size_t i = index_in(controller_entry(kind).choices, name, kind, "choice");
    check_sizes(*this);
    return choices[i];
}

void ControllerSpec::set_choice(std::string_view name, std::string value) {
    const std::size_t i = index_in(controller_entry(kind).choices, name, kind, "choice");
    check_sizes(*this);
    choices[i] = std::move(value);
}

ControllerSpec default_spec(ControllerKind kind) {
    const ControllerEntry& e = controller_entry(kind);
    ControllerSpec s;
    s.kind = kind;
    for (const GainSpec& g : e.gains) s.gains.push_back(g.default_value.value_or(0.0));
    for (const ChoiceSpec& c : e.choices) s.choices.push_back(c.values.front());
    return s;
}

}  // namespace stickslip
