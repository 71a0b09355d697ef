// Finds and opens the drawing module (draw_module.hpp) relative to the executable itself,
// so that the build tree and an installed copy each use their own, with no environment.
#include <dlfcn.h>

#include <cstring>
#include <string>
#include <system_error>

#include "cli/draw_module.hpp"
#include "io/input_error.hpp"

namespace stickslip::cli {
namespace {
namespace fs = std::filesystem;

/// The executable's folder (symbolic links resolved: a link in ~/bin still finds the
/// installed module).
fs::path executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw RuntimeFailure("cannot find the stickslip executable (/proc/self/exe: " + ec.message() + ")");
    return exe.parent_path();
}

const DrawModule& load_draw_module() {
    const std::string file = find_draw_module().string();
    // RTLD_NOW: a symbol the module needs and the executable lacks fails here, with its name,
    // not later in the middle of a command.
    void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw RuntimeFailure(std::string("cannot load the drawing module: ") + ::dlerror());
    using Entry = const DrawModule* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "stickslip_draw_module"));
    if (!entry) throw RuntimeFailure(file + " is not stickslip's drawing module (no stickslip_draw_module)");
    const DrawModule* module = entry();
    if (!module || std::strcmp(module->build, kDrawModuleBuild) != 0)
        throw RuntimeFailure(file + " comes from another build (" + (module ? module->build : "?") + ", this is " +
                             kDrawModuleBuild + "): build or install the executable and the module together");
    return *module;  // never closed: its threads and static objects live to the end of the process
}

}  // namespace

fs::path find_draw_module() {
    const fs::path dir = executable_dir();
    const fs::path places[] = {dir / kDrawModuleFile, (dir / STICKSLIP_DRAW_MODULE_DIR / kDrawModuleFile).lexically_normal()};
    std::error_code ec;
    for (const fs::path& p : places)
        if (fs::is_regular_file(p, ec)) return p;
    throw RuntimeFailure(std::string("the drawing module ") + kDrawModuleFile + " is missing (looked for " +
                         places[0].string() + " and " + places[1].string() +
                         "); frame, video, report, check and map's map.png need it: build the stickslip target "
                         "again or reinstall");
}

const DrawModule& draw_module() {
    static const DrawModule& module = load_draw_module();
    return module;
}

}  // namespace stickslip::cli
