#pragma once
// The GL back ends' shared libraries, opened at run time when a back end is chosen: the
// render module loads without either, a process maps only the one it uses, and a machine
// without one still draws with the other. Internal to src/render.
#include <string>

#include "render/gl_context.hpp"

namespace stickslip::render {

/// Opens `file` (a soname such as "libEGL.so.1") for back end `backend` ("egl", "osmesa")
/// and keeps it open for the process (Mesa's threads and exit handlers live in it). Throws
/// GlError naming the file, the loader's reason and the Debian package (`package`).
///
/// STICKSLIP_GL_HIDE=egl,osmesa (a comma-separated list) makes the named back ends'
/// libraries look absent, as on a machine without them: the tests' way to stand for one.
void* open_gl_library(const char* file, const char* backend, const char* package);

/// Whether STICKSLIP_GL_HIDE names `backend`.
bool gl_backend_hidden(const char* backend);

/// `name` in `library`, or nullptr.
void* gl_library_symbol(void* library, const char* name);

/// Whether the space-separated extension list `list` holds `name`.
bool has_extension(const std::string& list, const char* name);

}  // namespace stickslip::render
