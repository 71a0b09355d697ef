#pragma once
// Pieces shared by the subcommands.
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::cli {

/// The scenario's controllers, or the named subset in the order given. InputError for a
/// name that is unknown or has no gains in the scenario.
std::vector<ControllerSpec> select_controllers(const Scenario& scenario, const std::vector<std::string>& names,
                                               const std::string& scenario_file);

/// Runs each controller (in parallel; results in the given order, identical to a serial run).
std::vector<RunResult> run_controllers(const Scenario& scenario, const std::vector<ControllerSpec>& specs,
                                       const SimulateOptions& options);

/// "a, b, c": names for help texts and messages.
std::string join_names(const std::vector<std::string>& names);

/// True when stderr is a terminal (progress lines are printed only then).
bool stderr_is_terminal();

/// The progress line of a command that renders frames ("video: frame 10/750  ..."), redrawn in
/// place, ended with a newline at the last frame.
void print_frame_progress(const char* command, int done, int total, double elapsed_s);

}  // namespace stickslip::cli
