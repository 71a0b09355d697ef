// The GlContext base (which context is current on a thread), the environment's request and
// the run-time choice of a back end.
#include "render/gl_context.hpp"

#include <atomic>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <utility>

#include "render/gl_library.hpp"

namespace stickslip::render {

namespace {

// The context current on this thread, by serial number (a destroyed context's address may
// come back for a new one), and how to release it: OSMesa and EGL both bind Mesa's one GL
// dispatch, and neither knows of the other's contexts.
struct Current {
    std::uint64_t serial = 0;
    void (*release)() = nullptr;
};
thread_local Current current;
std::atomic<std::uint64_t> next_serial{1};
std::mutex turn_mutex;  // see GlContext::software_turn

bool is_software(const std::string& renderer) {
    return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
}

// An attempt of the choice: EGL device i, EGL surfaceless, or OSMesa.
struct Step {
    enum Kind { EglDevice, EglSurfaceless, OsMesa } kind;
    int device = 0;
};

std::string step_name(const Step& s) {
    switch (s.kind) {
        case Step::EglDevice: return "EGL device " + std::to_string(s.device);
        case Step::EglSurfaceless: return "EGL surfaceless";
        case Step::OsMesa: return "OSMesa";
    }
    return "?";
}

std::unique_ptr<GlContext> start_step(const Step& s) {
    switch (s.kind) {
        case Step::EglDevice: return create_egl_context(s.device);
        case Step::EglSurfaceless: return create_egl_context();
        case Step::OsMesa: return create_osmesa_context(3, 3);
    }
    throw GlError("unknown GL back end");
}

bool built(GlBackend b) {
    for (GlBackend x : gl_backends_built())
        if (x == b) return true;
    return false;
}

/// The attempts a request makes, in order; a named device is the only EGL attempt.
std::vector<Step> steps_of(const GlRequest& r, std::string& skipped) {
    std::vector<Step> steps;
    const bool egl = r.backend != GlBackend::OsMesa;
    if (egl && r.egl_device) {
        steps.push_back({Step::EglDevice, *r.egl_device});
        return steps;  // a device asked for by number: that one or an error, never another
    }
    if (egl && built(GlBackend::Egl)) {
        const EglSurvey survey = survey_egl();
        for (const EglDevice& d : survey.devices)
            if (!d.software) steps.push_back({Step::EglDevice, d.index});
        steps.push_back({Step::EglSurfaceless});
    } else if (egl) {
        skipped = "EGL: not in this build (configured with STICKSLIP_EGL=OFF or without libegl-dev)";
        if (r.backend == GlBackend::Egl) steps.push_back({Step::EglSurfaceless});  // fails, saying so
    }
    if (r.backend != GlBackend::Egl) steps.push_back({Step::OsMesa});
    return steps;
}

std::mutex choice_mutex;
std::vector<std::pair<GlRequest, Step>> chosen;  // the step that started first, per request

}  // namespace

const char* gl_backend_name(GlBackend backend) {
    switch (backend) {
        case GlBackend::Auto: return "auto";
        case GlBackend::Egl: return "egl";
        case GlBackend::OsMesa: return "osmesa";
    }
    return "?";
}

std::optional<GlBackend> parse_gl_backend(std::string_view name) {
    for (GlBackend b : {GlBackend::Auto, GlBackend::Egl, GlBackend::OsMesa})
        if (name == gl_backend_name(b)) return b;
    return std::nullopt;
}

GlRequest gl_request_from_environment() {
    GlRequest r;
    if (const char* gl = std::getenv("STICKSLIP_GL"); gl && *gl) {
        const auto b = parse_gl_backend(gl);
        if (!b) throw GlRequestError(std::string("STICKSLIP_GL=") + gl + ": expected auto, egl or osmesa");
        r.backend = *b;
    }
    if (const char* dev = std::getenv("STICKSLIP_EGL_DEVICE"); dev && *dev) {
        const std::string_view text(dev);
        int index = -1;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
        if (ec != std::errc{} || end != text.data() + text.size() || index < 0)
            throw GlRequestError(std::string("STICKSLIP_EGL_DEVICE=") + dev +
                                 ": expected a device number from 0 (stickslip gl-info lists EGL's devices)");
        if (r.backend == GlBackend::OsMesa)
            throw GlRequestError(std::string("STICKSLIP_EGL_DEVICE=") + dev + " names an EGL device, but the back end is osmesa");
        r.egl_device = index;
    }
    return r;
}

std::vector<GlBackend> gl_backends_built() {
    std::vector<GlBackend> b;
#if STICKSLIP_HAVE_EGL
    b.push_back(GlBackend::Egl);
#endif
#if STICKSLIP_HAVE_OSMESA
    b.push_back(GlBackend::OsMesa);
#endif
    return b;
}

GlContext::~GlContext() = default;

void GlContext::make_current() {
    if (current.serial == serial_) return;
    // The other back end's context would keep Mesa's dispatch; one of the same back end is
    // simply replaced by bind().
    if (current.release && current.release != release_) current.release();
    current = {};
    bind();
    current = {serial_, release_};
}

std::string GlContext::description() const { return info_.backend + ": " + info_.renderer + ", " + info_.version; }

GlContext::GlContext(void (*release)()) : serial_(next_serial++), release_(release) {
    // llvmpipe rasterises on the calling thread with LP_NUM_THREADS=0. Its own threads cost
    // more than they give here: a frame is many small draws and copies, each handed to the
    // threads and waited for, while x264 wants the other cores (quad 720p: 7.6 ms of CPU a
    // frame with them, 4.1 ms without). Set before the first context, when Mesa reads it; a
    // user's value wins.
    static std::once_flag once;
    std::call_once(once, [] { setenv("LP_NUM_THREADS", "0", 0); });
}

void GlContext::start(std::string backend) {
    make_current();
    using GetString = const unsigned char* (*)(unsigned int);
    const auto get_string = reinterpret_cast<GetString>(proc_address("glGetString"));
    const auto text = [&](unsigned int name) -> std::string {
        const unsigned char* s = get_string ? get_string(name) : nullptr;
        return s ? reinterpret_cast<const char*>(s) : "?";
    };
    info_.backend = std::move(backend);
    info_.vendor = text(0x1F00);    // GL_VENDOR
    info_.renderer = text(0x1F01);  // GL_RENDERER
    info_.version = text(0x1F02);   // GL_VERSION
    info_.software = is_software(info_.renderer);
}

std::unique_lock<std::mutex> GlContext::software_turn() const {
    return info_.software ? std::unique_lock(turn_mutex) : std::unique_lock<std::mutex>();
}

std::unique_lock<std::mutex> GlContext::lifecycle_turn() { return std::unique_lock(turn_mutex); }

void GlContext::forget() {
    if (current.serial != serial_) return;
    release_();
    current = {};
}

std::unique_ptr<GlContext> create_gl_context(const GlRequest& request) {
    {
        std::lock_guard lock(choice_mutex);
        for (const auto& [r, step] : chosen)
            if (r == request) return start_step(step);
    }
    std::string skipped;
    const std::vector<Step> steps = steps_of(request, skipped);
    std::string reasons = skipped;
    for (const Step& s : steps) {
        try {
            std::unique_ptr<GlContext> context = start_step(s);
            std::lock_guard lock(choice_mutex);
            chosen.emplace_back(request, s);
            return context;
        } catch (const GlError& e) {
            reasons += (reasons.empty() ? "" : "; ") + step_name(s) + ": " + e.what();
        }
    }
    const std::string what = request.backend == GlBackend::Auto ? "no GL back end could start"
                                                                  : std::string("the GL back end ") +
                                                                        gl_backend_name(request.backend) + " could not start";
    throw GlError(what + " (" + reasons + ")");
}

std::unique_ptr<GlContext> create_gl_context() { return create_gl_context(gl_request_from_environment()); }

GlInfo gl_info(const GlRequest& request) {
    static std::mutex mutex;
    static std::vector<std::pair<GlRequest, GlInfo>> known;
    {
        std::lock_guard lock(mutex);
        for (const auto& [r, info] : known)
            if (r == request) return info;
    }
    const GlInfo info = create_gl_context(request)->info();
    std::lock_guard lock(mutex);
    known.emplace_back(request, info);
    return info;
}

GlInfo gl_info() { return gl_info(gl_request_from_environment()); }

#if !STICKSLIP_HAVE_OSMESA
std::unique_ptr<GlContext> create_osmesa_context(int, int) {
    throw GlError("this build has no OSMesa back end (configured with STICKSLIP_OSMESA=OFF or without libosmesa6-dev)");
}
#endif

#if !STICKSLIP_HAVE_EGL
std::unique_ptr<GlContext> create_egl_context(std::optional<int>) {
    throw GlError("this build has no EGL back end (configured with STICKSLIP_EGL=OFF or without libegl-dev)");
}
EglSurvey survey_egl() {
    EglSurvey s;
    s.problem = "this build has no EGL back end";
    return s;
}
#endif

}  // namespace stickslip::render

#if defined(__SANITIZE_ADDRESS__)
// Mesa keeps a few small allocations per context made current (its framebuffer records)
// until exit, and glvnd its vendor tables; they are theirs, not ours. LeakSanitizer reads
// this hook at start-up.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libOSMesa.so\nleak:libgallium\nleak:libLLVM\nleak:libEGL_mesa.so\nleak:swrast_dri.so\n"
           "leak:libglapi.so\nleak:libEGL.so\nleak:libGLdispatch.so\n";
}
#endif
