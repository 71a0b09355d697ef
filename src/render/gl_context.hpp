#pragma once
// The one interface between the renderer and a GL implementation. The OSMesa back end is the
// only one today (Mesa 22); Mesa 25.1 dropped OSMesa, and an EGL-surfaceless back end needs
// only another implementation of this class.
#include <memory>
#include <stdexcept>
#include <string>

namespace stickslip::render {

/// A GL failure at run time (no context, shader compile error, incomplete framebuffer).
struct GlError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// An OpenGL 3.3+ core-profile context with no window. All drawing goes to framebuffer
/// objects the renderer makes, so the context needs no default framebuffer of its own.
class GlContext {
public:
    using Proc = void (*)();
    virtual ~GlContext() = default;
    /// Makes the context current on the calling thread (cheap when it already is).
    virtual void make_current() = 0;
    /// A GL entry point by name, or nullptr.
    virtual Proc proc_address(const char* name) const = 0;
    /// e.g. "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6"
    virtual std::string description() const = 0;
};

/// OSMesa core-profile context, at least `major.minor`. Throws GlError.
std::unique_ptr<GlContext> create_osmesa_context(int major = 3, int minor = 3);

/// The default back end (OSMesa).
std::unique_ptr<GlContext> create_gl_context();

}  // namespace stickslip::render
