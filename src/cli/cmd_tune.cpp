// stickslip tune SCENARIO.json... [--controller NAME]... [--budget N] [--jobs N] [--robust FILE.json] [--out FILE.json]
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/flag_values.hpp"
#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "io/json_reader.hpp"
#include "io/results.hpp"
#include "io/scenario_json.hpp"
#include "io/step_check.hpp"
#include "sim/controller_registry.hpp"
#include "sim/sampled.hpp"
#include "tune/report.hpp"
#include "tune/robust.hpp"
#include "tune/search.hpp"

namespace stickslip::cli {
namespace {

constexpr int kMinBudget = 10;
constexpr int kMaxBudget = 1'000'000;
constexpr int kDefaultBudget = 2400;

struct TuneArgs {
    std::vector<std::string> scenarios;
    std::vector<std::string> controllers;
    int budget = kDefaultBudget;
    int threads = 0;
    std::string robust;  ///< a robust-tune file (tune/robust.hpp), or "": the nominal objective
    std::string out;
};

/// The registry's kinds with gains to tune (the closed-loop controllers), in registry order.
std::vector<ControllerKind> tunable_controllers() {
    std::vector<ControllerKind> kinds;
    for (ControllerKind k : all_controllers())
        if (!tuned_gains(k).empty()) kinds.push_back(k);
    return kinds;
}

std::vector<std::string> tunable_names() {
    std::vector<std::string> names;
    for (ControllerKind k : tunable_controllers()) names.emplace_back(controller_name(k));
    return names;
}

/// True when tune has something to search in the spec's gains.
bool has_searched_gains(const ControllerSpec& spec) {
    try {
        return !tune::search_space(spec).empty();
    } catch (const std::invalid_argument&) {
        return false;
    }
}

/// The scenarios' own controllers (plugins) with gains to search, each once, in the order they
/// first appear.
std::vector<ControllerSpec> user_controllers(const std::vector<Scenario>& scenarios) {
    std::vector<ControllerSpec> out;
    for (const Scenario& s : scenarios)
        for (const ControllerSpec& c : s.controllers)
            if (is_user_controller(c.kind) && has_searched_gains(c) &&
                std::none_of(out.begin(), out.end(), [&](const ControllerSpec& o) { return o.kind == c.kind; }))
                out.push_back(c);
    return out;
}

/// What to tune: the built-in kinds as they start (every gain at its default), a user's
/// controller from the scenario that names it (its law and its gains).
std::vector<ControllerSpec> chosen_controllers(const std::vector<std::string>& names,
                                               const std::vector<Scenario>& scenarios) {
    std::vector<ControllerSpec> all;
    for (ControllerKind k : tunable_controllers()) all.push_back(default_spec(k));
    for (const ControllerSpec& c : user_controllers(scenarios)) all.push_back(c);
    if (names.empty()) return all;
    std::vector<std::string> all_names;
    for (const ControllerSpec& c : all) all_names.emplace_back(controller_name(c.kind));
    const std::string list = join_names(all_names);
    std::vector<ControllerSpec> chosen;
    for (const auto& name : names) {
        const auto it = std::find(all_names.begin(), all_names.end(), name);
        if (it == all_names.end()) {
            for (const Scenario& s : scenarios)
                for (const ControllerSpec& c : s.controllers)
                    if (controller_name(c.kind) == name)
                        throw InputError("--controller " + name + ": it has no gains to tune (give its block \"gains\" "
                                         "with a positive value, or a \"tune\" box, for each gain to search)");
            const auto kind = controller_from_name(name);
            if (!kind || is_user_controller(*kind)) refuse_flag_value("--controller", "controller", name, all_names);
            std::string who = controller_entry(*kind).display_name;  // "Open loop" -> "open loop"
            std::transform(who.begin(), who.end(), who.begin(), [](unsigned char ch) { return std::tolower(ch); });
            throw InputError("--controller " + name + ": " + who + " has no gains to tune (choose " + list + ")");
        }
        const ControllerSpec& c = all[static_cast<std::size_t>(it - all_names.begin())];
        if (std::any_of(chosen.begin(), chosen.end(), [&](const ControllerSpec& o) { return o.kind == c.kind; }))
            throw InputError("--controller " + name + ": given twice");
        chosen.push_back(c);
    }
    return chosen;
}

/// A user controller must be the same law on every scenario that names it, and its rate must
/// fit every scenario's step: the search runs the first scenario's law on all of them.
void check_user_controller(const ControllerSpec& base, const std::vector<Scenario>& scenarios,
                           const std::vector<std::string>& files) {
    if (!base.sampled) return;
    const std::string name = controller_name(base.kind);
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        for (const ControllerSpec& c : scenarios[i].controllers)
            if (controller_name(c.kind) == name && c.sampled && c.sampled->identity() != base.sampled->identity())
                throw InputError("--controller " + name + ": " + files[i] + " gives '" + name + "' another law (" +
                                 c.sampled->origin() + ") than the first scenario naming it (" +
                                 base.sampled->origin() + "); tune one law at a time");
        checked_control_period_steps(scenarios[i].steps_per_second, base.sampled->sample_rate_hz(),
                                     files[i] + ": " + name);
    }
}

/// The controllers whose own filters every scenario's step can integrate. One named with
/// --controller that cannot run is refused; by default it is left out with a note.
std::vector<ControllerSpec> runnable_controllers(const std::vector<ControllerSpec>& bases,
                                                 const std::vector<Scenario>& scenarios,
                                                 const std::vector<std::string>& files, bool named) {
    std::vector<ControllerSpec> out;
    for (const ControllerSpec& base : bases) {
        const ControllerKind k = base.kind;
        check_user_controller(base, scenarios, files);
        ControllerSpec probe = base;  // as the search runs it: every searched gain nonzero
        for (const tune::Parameter& p : tune::search_space(base)) probe.set_gain(p.name, p.low);
        std::optional<StepProblem> problem;
        std::size_t at = 0;
        for (; at < scenarios.size() && !problem; ++at) problem = controller_step_problem(scenarios[at], probe, true);
        if (!problem) {
            out.push_back(base);
            continue;
        }
        const std::string why = files[at - 1] + ": " + problem->what + " (expected " + problem->expected + ")";
        if (named) throw InputError("--controller " + std::string(controller_name(k)) + ": " + why);
        std::fprintf(stderr, "stickslip: note: not tuning %s: %s\n", controller_name(k), why.c_str());
    }
    if (out.empty()) throw InputError("no controller can run at these scenarios' solver step (see the notes above)");
    return out;
}

/// The search boxes of every tunable kind, from the registry.
std::string tune_boxes() {
    std::string text;
    for (ControllerKind k : tunable_controllers()) {
        std::string box;
        for (const GainSpec* g : tuned_gains(k))
            box += (box.empty() ? "" : ", ") + g->name + " " + shortest_number(g->tune->low) + ".." +
                   shortest_number(g->tune->high);
        text += (text.empty() ? "" : "; ") + std::string(controller_name(k)) + ": " + box;
    }
    return text;
}

int run_tune(const TuneArgs& a) {
    if (a.budget < kMinBudget || a.budget > kMaxBudget)
        throw InputError("--budget " + std::to_string(a.budget) + ": expected " + std::to_string(kMinBudget) + " to " +
                         std::to_string(kMaxBudget) + " evaluations per controller");
    if (a.threads < 0 || a.threads > 256)
        throw InputError("--jobs " + std::to_string(a.threads) + ": expected 0 (all cores) to 256");
    std::vector<Scenario> scenarios;
    std::set<std::string> names;
    for (const auto& file : a.scenarios) {
        Scenario s = load_scenario(file);
        if (s.drive.open_loop)
            throw InputError(file + ": scenario '" + s.name +
                             "' is open loop (drive.torque_Nm); tune needs speed-driven scenarios");
        if (!names.insert(s.name).second) throw InputError(file + ": scenario '" + s.name + "' given twice");
        scenarios.push_back(std::move(s));
    }
    if (!a.out.empty()) check_output_path(a.out, "--out");
    const auto chosen = chosen_controllers(a.controllers, scenarios);
    const auto runnable = runnable_controllers(chosen, scenarios, a.scenarios, !a.controllers.empty());
    std::optional<tune::RobustObjective> robust;
    if (!a.robust.empty()) robust = tune::load_robust(a.robust, scenarios, a.scenarios);

    tune::SearchOptions options;
    options.budget = a.budget;
    options.robust = robust ? &*robust : nullptr;
    options.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const bool show = stderr_is_terminal();
    if (show)
        options.progress = [](const tune::Progress& p) {
            std::fprintf(stderr, "\r%-11s %-6s %5d/%d evaluations, best %.4f   ", controller_name(p.kind), p.phase,
                         p.evaluations, p.budget, p.best);
            std::fflush(stderr);
        };

    const auto started = std::chrono::steady_clock::now();
    std::vector<tune::SearchResult> results;
    for (const ControllerSpec& base : runnable) {
        results.push_back(tune::search_gains(base, scenarios, options));
        if (show) std::fputs("\n", stderr);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    std::string header = "Scenarios:";
    for (const auto& s : scenarios) header += " " + s.name;
    if (robust)
        std::printf("%s; budget %d evaluations per controller (each runs every scenario on the nominal plant and on "
                    "%d sampled plants); robust objective: the %s of the cost over the samples of %s; %.1f s on %d "
                    "threads\n\n",
                    header.c_str(), a.budget, robust->uncertainty.samples, tune::describe(robust->statistic).c_str(),
                    a.robust.c_str(), seconds, options.threads);
    else
        std::printf("%s; budget %d evaluations per controller (each runs every scenario); nominal objective (the "
                    "scenarios' own plant; --robust for an uncertain one); %.1f s on %d threads\n\n",
                    header.c_str(), a.budget, seconds, options.threads);
    std::fputs(tune::results_text(results, options.robust).c_str(), stdout);
    const std::string snippet = dump_json(tune::gain_set_json(results, scenarios, a.budget, options.robust));
    std::printf("\n%s", snippet.c_str());
    if (!a.out.empty()) write_file_atomically(a.out, snippet);
    return 0;
}

}  // namespace

void add_tune_command(CLI::App& app, std::function<int()>& action) {
    auto args = std::make_shared<TuneArgs>();
    // `stickslip --help` shows the one-line description; `tune --help` adds the objective.
    const std::string details =
        tune::describe_objective() +
        "\n\nSearch (deterministic, no randomness): half the budget on a Halton sequence over the log-scaled gain "
        "box (" + tune_boxes() + "; the other gains fixed at their defaults), then compass search in log space "
        "from the 3 best well-separated points, halving the step down to 0.01 decade. Gains are rounded to 3 "
        "significant digits before they are run. The scenarios' own gains are ignored. Prints the winners' "
        "objective terms and a gain-set file (which --out writes), for scenarios to name in \"controllers\"."
        "\n\nRobust objective (--robust FILE): every gain set also runs the scenarios on the plants FILE's "
        "\"uncertainty\" draws (a map's block; the same plants for every gain set; the controllers and the observer "
        "designed on the nominal plant), and the search minimises the \"statistic\" of the per-sample costs: "
        "\"mean\" (the default) or {\"quantile\": q}. The result gives the winners' robust and nominal costs.";
    CLI::App* cmd = app.add_subcommand(
        "tune", "Search one gain set per controller for all the scenarios given (same objective and budget for each)");
    cmd->footer(details);
    cmd->add_option("scenarios", args->scenarios, "Closed-loop scenario files (JSON) the gains must serve together")
        ->required();
    cmd->add_option("--controller", args->controllers,
                    "Tune only this controller (repeatable): " + join_names(tunable_names()) +
                        ", or a controller of your own that the scenarios name (default: all those the scenarios' "
                        "step can run)");
    cmd->add_option("--budget", args->budget,
                    "Distinct gain sets scored per controller (default " + std::to_string(kDefaultBudget) + ")");
    cmd->add_option("--jobs,--threads", args->threads,
                    "Worker threads (default 0: all cores); results do not depend on it (--threads: the same, its former name)");
    cmd->add_option("--robust", args->robust,
                    "Score every gain set over an uncertain plant: a robust-tune file (JSON) with \"uncertainty\" "
                    "(as a map's) and \"statistic\" (\"mean\", the default, or {\"quantile\": q})");
    cmd->add_option("--out", args->out, "Write the winning gains to FILE as a gain-set file (JSON) that scenarios refer to by path in \"controllers\"");
    cmd->callback([args, &action] { action = [args] { return run_tune(*args); }; });
}

}  // namespace stickslip::cli
