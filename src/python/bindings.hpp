#pragma once
// What the binding files share: JSON <-> Python, the Scenario wrapper, the controllers a call
// names, and running native work with the GIL released.
#include <pybind11/pybind11.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scenario.hpp"

namespace stickslip::python {

namespace py = pybind11;

/// JSON as Python: objects as dict (key order kept), arrays as list, null as None.
py::object to_python(const nlohmann::ordered_json& j);
/// A Python value (dict, list, tuple, str, int, float, bool, None) as JSON; TypeError naming
/// `where` for anything else (a JSON path, e.g. "$.plant.W_ob").
nlohmann::ordered_json to_json(py::handle value, const std::string& where = "$");

/// A loaded scenario and the file relative paths in it resolve against (gain sets, plugins).
struct PyScenario {
    Scenario scenario;
    std::string file;  ///< the scenario file, or "<dict>" (in base_dir) for from_dict
};

/// The controllers a call runs: None for the scenario's; a list of names among them; or a
/// dict name -> None (the scenario's), a block as in a scenario file (a built-in's gains, a
/// plugin), or a Python controller (an object with sample_rate_hz and __call__).
std::vector<ControllerSpec> resolve_controllers(const PyScenario& s, py::handle controllers);

/// fn() on a worker thread with the GIL released; this thread checks Python's signals every
/// 50 ms and raises stickslip's interrupt flag on Ctrl-C (the work then stops as the CLI's
/// does, and KeyboardInterrupt is raised here).
void run_interruptible(const std::function<void()>& fn);

void bind_scenario(py::module_& m);
void bind_controllers(py::module_& m);
void bind_simulate(py::module_& m);
void bind_cosim(py::module_& m);
void bind_draw(py::module_& m);

}  // namespace stickslip::python
