#pragma once
// The controller registry: one entry per controller kind, holding everything the rest of the
// program needs to know about it -- gains schema, memory layout, law, name, colour, tune ranges
// and cover-page text. The loader, writer, tuner, maps and report read these entries; none of
// them names a kind. To add a controller: write src/sim/controllers/<name>.cpp with a function
// returning its entry, and list it in src/sim/controller_registry.cpp (docs/developer.md, "Adding a controller").
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/controller.hpp"

namespace stickslip {

/// Search box of one gain for `stickslip tune`, log10-scaled.
struct TuneRange {
    double low = 0.0;   ///< > 0, in the gain's unit
    double high = 0.0;  ///< > low, in the gain's unit
    bool operator==(const TuneRange&) const = default;
};

/// What a gain's default may be derived from (docs/model.md §9): the scenario's plant, and the two
/// design inputs a controller block may write out ("zeta", "f_c").
struct DesignContext {
    double J_r = 0.0;              ///< top-drive inertia, kg m²
    std::optional<double> zeta;    ///< impedance of the top pipe section, N m s/rad (string plants, or written out)
    std::optional<double> f_c_Hz;  ///< the string's first torsional mode, top clamped, Hz (string plants, or written out)
};

/// A default computed from the design context; nullopt when an input it needs is unknown.
using DerivedGain = std::function<std::optional<double>(const DesignContext&)>;

/// One number in the kind's "controllers" block of a scenario file.
struct GainSpec {
    std::string name;            ///< JSON key, e.g. "K_p"
    std::string unit;            ///< SI unit as messages print it, ASCII, e.g. "N m s^2/rad"
    bool positive = false;       ///< true: must be > 0; false: must be >= 0
    std::optional<double> default_value;  ///< nullopt: required (a forgotten gain must not become 0)
    bool scaled = true;          ///< a map's gain_scale axis multiplies it (false for shape parameters)
    std::optional<TuneRange> tune;  ///< searched by `stickslip tune`; nullopt: held at its default
    std::string symbol;          ///< cover page, UTF-8 (e.g. "λ"); empty: not printed
    std::string display_unit;    ///< cover page, UTF-8 (e.g. "rad/s²")
    int cover_line = 0;          ///< cover page: gains with the same line print together
    /// Set (with no default_value): not written out, the gain is derived from the scenario.
    DerivedGain derive = {};
    std::string derived_as = {};  ///< how, for messages and the docs, e.g. "100 zeta"
};

/// A named choice among strings in the kind's block (e.g. tf-smc's "form").
struct ChoiceSpec {
    std::string name;                 ///< JSON key
    std::vector<std::string> values;  ///< allowed values; the first is the default
    std::string expected;             ///< the "expected ..." part of the message for an unknown value
    int cover_line = 0;               ///< cover page: printed as "<value> <name>" first on this line
};

/// A key the kind refuses with its own message instead of "unknown key".
struct RefusedKey {
    std::string key;
    std::string what;      ///< e.g. "form given for smc"
    std::string expected;  ///< e.g. "form only for tf-smc and tf-smc-pid ..."
};

/// One controller-memory slot the kind's law uses.
struct MemorySlot {
    int slot = 0;      ///< index into ControllerMemory::slot, < kControllerMemorySlots
    std::string name;  ///< e.g. "pid_integral"
    std::string unit;  ///< e.g. "rad"
};

struct ControllerEntry {
    std::string name;          ///< scenario files and command line, e.g. "tf-smc-pid"
    std::string display_name;  ///< pages and videos, e.g. "TF-SMC-PID"
    /// The name an abbreviation stands for, given once where the cover introduces it, e.g.
    /// "sliding-mode control"; empty when display_name is already words ("Open loop").
    std::string full_name;
    std::uint32_t color_rgb = 0;  ///< line, bar and title colour, 0xRRGGBB
    std::string blurb;         ///< one line on what it does (cover page, index.html)
    std::string measures;      ///< what it feeds back, e.g. "top-drive speed" (cover page)
    /// true: runs only with a torque drive (drive.torque_Nm); false: needs a speed drive.
    bool torque_drive = false;
    std::vector<ChoiceSpec> choices;  ///< read before the gains, in this order
    std::vector<GainSpec> gains;      ///< read and written in this order
    std::vector<RefusedKey> refused;
    std::vector<MemorySlot> memory;
    /// true: the block may write out the design inputs "zeta" and "f_c" (DesignContext).
    bool design_inputs = false;
    /// The fastest real pole of the law's own filters for these gains, 1/s (0: none). The
    /// loader refuses a solver step RK4 cannot integrate it with.
    std::function<double(const ControllerSpec&)> fastest_pole_1_s;
    /// Builds the law; the spec's gains are already checked against the schema.
    std::function<std::shared_ptr<const ControlLaw>(const ControllerSpec&, const Scenario&)> make_law;
};

/// The design context of a scenario's plant: ζ and f_c are known for a string plant only.
DesignContext design_context(const Scenario& scenario);

/// The built-in entries, in registry order (ControllerKind::index()). User controllers
/// (user_controller) follow them and are not in this list.
const std::vector<ControllerEntry>& controller_registry();
/// The entry of a kind, built in or a user's (a user's lives as long as a kind of it);
/// std::out_of_range for a handle outside the registry.
const ControllerEntry& controller_entry(const ControllerKind& kind);
/// Every built-in kind, in registry order.
std::vector<ControllerKind> all_controllers();
/// The kinds that run with a speed drive, in registry order (the closed-loop controllers).
std::vector<ControllerKind> closed_loop_controllers();
/// Their names.
std::vector<std::string> closed_loop_controller_names();
/// The searched gains of a kind (those with a tune range), in schema order.
std::vector<const GainSpec*> tuned_gains(ControllerKind kind);

/// One gain of a user controller's block ("gains"), in file order. Its value is in the spec.
struct UserGain {
    std::string name;               ///< the block's key, passed to the law as is
    bool scaled = true;             ///< a map's gain_scale multiplies it
    std::optional<TuneRange> tune;  ///< searched by `stickslip tune`; nullopt: held
    bool operator==(const UserGain&) const = default;
};

/// The kind of the user controller `name` (a sampled law: a plugin, a Python object) with
/// these gains. Made on first use; while a kind of it is alive, the same name and gains give
/// the same kind again, other gains a new kind that the name then stands for. Its entry has
/// the name as display name, a colour of user_controller_colours() (the next one for each new
/// name, in the order names first appear in the process; the name's own with other gains),
/// the held torque as memory, and runs the law of the spec's SampledSource (the law is the
/// spec's, not the kind's: two scenarios may give one name different laws). The kind holds its
/// entry (controller_entry's reference lives as long as a kind of it): the registry keeps only
/// the user controllers in use, so there is no limit to how many a process makes. Thread-safe.
ControllerKind user_controller(const std::string& name, const std::vector<UserGain>& gains);
/// How many user controllers are in use now (held by a kind); for tests.
std::size_t live_user_controllers();
/// True for a kind made by user_controller.
bool is_user_controller(const ControllerKind& kind);
/// The palette of user controllers' colours (0xRRGGBB), in the order new names take them; the
/// seventh name takes the first again.
std::span<const std::uint32_t> user_controller_colours();

/// What is wrong with `name` as a user controller's name (nullopt: nothing): 1 to 64 of a-z 0-9
/// and '-', starting with a letter or digit, and not a built-in's name. It names files, table
/// rows and plot legends, where '_' would print as a subscript.
std::optional<std::string> user_controller_name_problem(const std::string& name);

}  // namespace stickslip
