// Finds and opens the drawing modules (draw_module.hpp) relative to the executable itself,
// so that the build tree and an installed copy each use their own, with no environment.
#include <dlfcn.h>

#include <cstring>
#include <string>
#include <system_error>

#include "cli/draw_module.hpp"
#include "base/input_error.hpp"

namespace stickslip::cli {
namespace {
namespace fs = std::filesystem;

/// The executable's folder (symbolic links resolved: a link in ~/bin still finds the
/// installed modules).
fs::path executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw RuntimeFailure("cannot find the stickslip executable (/proc/self/exe: " + ec.message() + ")");
    return exe.parent_path();
}

/// Opens module `file` and returns what its entry `entry_name` returns, checked to come
/// from this build. Never closed: its threads and static objects live to the end.
template <class Module>
const Module& load(const char* file, const char* entry_name) {
    const std::string path = find_draw_module(file).string();
    // RTLD_NOW: a symbol the module needs and the executable lacks fails here, with its name,
    // not later in the middle of a command.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw RuntimeFailure(std::string("cannot load the drawing module: ") + ::dlerror());
    using Entry = const Module* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, entry_name));
    if (!entry) throw RuntimeFailure(path + " is not the drawing module stickslip expects (no " + entry_name + ")");
    const Module* module = entry();
    if (!module || std::strcmp(module->build, kDrawModuleBuild) != 0)
        throw RuntimeFailure(path + " comes from another build (" + (module ? module->build : "?") + ", this is " +
                             kDrawModuleBuild + "): build or install the executable and its modules together");
    return *module;
}

fs::path& module_dir() {
    static fs::path dir;
    return dir;
}

}  // namespace

void set_draw_module_dir(const fs::path& dir) { module_dir() = dir; }

fs::path find_draw_module(const char* file) {
    const fs::path dir = module_dir().empty() ? executable_dir() : module_dir();
    const fs::path places[] = {dir / file, (dir / STICKSLIP_DRAW_MODULE_DIR / file).lexically_normal()};
    std::error_code ec;
    for (const fs::path& p : places)
        if (fs::is_regular_file(p, ec)) return p;
    throw RuntimeFailure(std::string("the drawing module ") + file + " is missing (looked for " + places[0].string() +
                         " and " + places[1].string() +
                         "); frame, video, report, check and map's map.png need it: build the stickslip target "
                         "again or reinstall");
}

const RenderModule& render_module() {
    static const RenderModule& module = load<RenderModule>(kRenderModuleFile, "stickslip_render_module");
    return module;
}

const VideoModule& video_module() {
    static const VideoModule& module = load<VideoModule>(kVideoModuleFile, "stickslip_video_module");
    return module;
}

}  // namespace stickslip::cli

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer reads this hook from the executable at start-up, before any module is
// opened, so render/gl_context.cpp's definition (in the modules now) is not seen: the same
// suppressions, here. Mesa keeps a few small allocations per context made current until
// exit, glvnd its vendor tables; they are theirs, not ours.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libOSMesa.so\nleak:libgallium\nleak:libLLVM\nleak:libEGL_mesa.so\nleak:swrast_dri.so\n"
           "leak:libglapi.so\nleak:libEGL.so\nleak:libGLdispatch.so\n";
}
#endif
