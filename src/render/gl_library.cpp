#include "render/gl_library.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string_view>

namespace stickslip::render {

bool gl_backend_hidden(const char* backend) {
    const char* hide = std::getenv("STICKSLIP_GL_HIDE");
    if (!hide) return false;
    std::string_view rest(hide);
    while (!rest.empty()) {
        const std::size_t comma = rest.find(',');
        if (rest.substr(0, comma) == backend) return true;
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    return false;
}

void* open_gl_library(const char* file, const char* backend, const char* package) {
    if (gl_backend_hidden(backend))
        throw GlError(std::string(file) + " cannot be opened (hidden by STICKSLIP_GL_HIDE=" + std::getenv("STICKSLIP_GL_HIDE") +
                      "); it comes with the Debian package " + package);
    // RTLD_LOCAL: its symbols stay out of the process's namespace (OSMesa and EGL's Mesa both
    // define GL entry points); every function is looked up by name.
    void* library = ::dlopen(file, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        const char* why = ::dlerror();
        throw GlError(std::string(file) + " cannot be opened (" + (why ? why : "unknown reason") +
                      "); it comes with the Debian package " + package);
    }
    return library;
}

void* gl_library_symbol(void* library, const char* name) { return ::dlsym(library, name); }

bool has_extension(const std::string& list, const char* name) {
    const std::string_view n(name);
    std::size_t at = 0;
    while ((at = list.find(n, at)) != std::string::npos) {
        const std::size_t end = at + n.size();
        if ((at == 0 || list[at - 1] == ' ') && (end == list.size() || list[end] == ' ')) return true;
        at = end;
    }
    return false;
}

}  // namespace stickslip::render
