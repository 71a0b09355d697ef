#pragma once
// The one interface between the renderer and a GL implementation, and the run-time choice of
// one. Two back ends sit behind it: EGL with no surface (a GPU through EGL_EXT_platform_device,
// or llvmpipe through EGL_MESA_platform_surfaceless) and OSMesa (Mesa <= 25.0). Each opens its
// libraries only when chosen (gl_library.hpp), so a process loads one of them, never both
// unless asked to.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stickslip::render {

/// A GL failure at run time (no context, shader compile error, incomplete framebuffer).
struct GlError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A value of STICKSLIP_GL or STICKSLIP_EGL_DEVICE that is not one (bad input).
struct GlRequestError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

enum class GlBackend {
    Auto,    ///< an EGL hardware device, else EGL surfaceless, else OSMesa
    Egl,     ///< an EGL hardware device, else EGL surfaceless (llvmpipe when there is no GPU)
    OsMesa,  ///< OSMesa (llvmpipe)
};

/// "auto", "egl", "osmesa".
const char* gl_backend_name(GlBackend backend);
std::optional<GlBackend> parse_gl_backend(std::string_view name);

/// Which back end to start, and on which EGL device.
struct GlRequest {
    GlBackend backend = GlBackend::Auto;
    std::optional<int> egl_device;  ///< an index into EGL's device list (gl-info shows it)

    bool operator==(const GlRequest&) const = default;
};

/// The request of the environment: STICKSLIP_GL (auto, egl, osmesa; unset or empty: auto)
/// and STICKSLIP_EGL_DEVICE (a whole number). Throws GlRequestError for other values.
GlRequest gl_request_from_environment();

/// The back ends this build holds (CMake's STICKSLIP_OSMESA and STICKSLIP_EGL), in auto's order.
std::vector<GlBackend> gl_backends_built();

/// What a context runs on.
struct GlInfo {
    std::string backend;   ///< "EGL surfaceless", "EGL device 1 (/dev/dri/renderD128)", "OSMesa"
    std::string renderer;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;   ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
    std::string vendor;    ///< GL_VENDOR
    bool software = false; ///< llvmpipe or softpipe: no GPU behind it
};

/// An OpenGL 3.3+ core-profile context with no window. All drawing goes to framebuffer
/// objects the renderer makes, so the context needs no default framebuffer of its own.
class GlContext {
public:
    using Proc = void (*)();
    virtual ~GlContext();
    /// Makes the context current on the calling thread (cheap when it already is). A context
    /// of the other back end current on this thread is released first: both share Mesa's
    /// dispatch, and each API knows only its own contexts.
    void make_current();
    /// A GL entry point by name, or nullptr.
    virtual Proc proc_address(const char* name) const = 0;
    const GlInfo& info() const { return info_; }
    /// e.g. "EGL surfaceless: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6"
    std::string description() const;

    /// Held by a thread while it draws with this context, when the context is software (a
    /// GPU driver's contexts draw at once; the lock is then empty). Mesa 22.3's llvmpipe
    /// crashed inside its draws when contexts of one process drew on several threads at
    /// once: 5 `report --jobs 4` runs in 165 on 2 loaded cores. Its contexts take turns.
    [[nodiscard]] std::unique_lock<std::mutex> software_turn() const;

protected:
    /// `release` lets go of whatever context of this back end is current on the calling
    /// thread (the API's make-current with no context); it must not throw.
    explicit GlContext(void (*release)());
    virtual void bind() = 0;  ///< the API's make-current of this context; throws GlError
    /// Derived constructors call this once the context exists: makes it current and reads
    /// the GL strings into info().
    void start(std::string backend);
    /// Derived destructors call this first, while they can still unbind.
    void forget();
    /// Held while a context is created or destroyed: the turn of every context, software
    /// or not (it is not known before the context exists).
    [[nodiscard]] static std::unique_lock<std::mutex> lifecycle_turn();

private:
    GlInfo info_;
    std::uint64_t serial_;
    void (*release_)();
};

/// OSMesa core-profile context, at least `major.minor`. Throws GlError (also when this build
/// has no OSMesa back end, or libOSMesa cannot be opened).
std::unique_ptr<GlContext> create_osmesa_context(int major = 3, int minor = 3);

/// EGL, OpenGL 3.3 core, no surface: on device `device` of EGL's list when given, else on
/// EGL_MESA_platform_surfaceless. Throws GlError with the EGL error name or the missing
/// extension.
std::unique_ptr<GlContext> create_egl_context(std::optional<int> device = std::nullopt);

/// The back end `request` names (GlBackend's order). The first that starts in a process is
/// kept for later contexts of the same request, so every renderer of one run draws alike.
/// Throws GlError with each attempt's reason when none starts.
std::unique_ptr<GlContext> create_gl_context(const GlRequest& request);
/// The same for gl_request_from_environment() (GlRequestError for a bad value).
std::unique_ptr<GlContext> create_gl_context();

/// One device of EGL's list (EGL_EXT_device_enumeration), as gl-info shows it.
struct EglDevice {
    int index = 0;
    bool software = false;    ///< EGL_MESA_device_software: llvmpipe
    std::string drm_file;     ///< EGL_DRM_DEVICE_FILE_EXT or the render node, if any
    std::string extensions;   ///< the device's extension string
};

/// What EGL offers here: its devices, or why there is nothing (no library, no extension).
struct EglSurvey {
    std::string problem;            ///< empty when EGL's devices could be listed
    std::string client_extensions;  ///< EGL_EXTENSIONS of EGL_NO_DISPLAY
    std::vector<EglDevice> devices;
};
EglSurvey survey_egl();

/// The GL strings of the back end `request` gives, from a context made and dropped; kept for
/// the process (report footers, check's baseline marker). Throws GlError as create_gl_context.
GlInfo gl_info(const GlRequest& request);
GlInfo gl_info();

}  // namespace stickslip::render
