// EGL back end of GlContext: an OpenGL 3.3 core context with no surface, on a device of
// EGL_EXT_platform_device (a GPU, or Mesa's software device) or on
// EGL_MESA_platform_surfaceless. Through libglvnd: libEGL.so.1 for EGL, libOpenGL.so.0 for
// GL, never libGL.so (GLX). Every platform enum is used only once its extension is seen.
#define EGL_NO_X11 1
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <mutex>

#include "render/gl_context.hpp"
#include "render/gl_library.hpp"

#ifndef EGL_DRM_RENDER_NODE_FILE_EXT
#define EGL_DRM_RENDER_NODE_FILE_EXT 0x3377
#endif

namespace stickslip::render {

namespace {

const char* egl_error_name(EGLint e) {
    switch (e) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
        case EGL_BAD_DEVICE_EXT: return "EGL_BAD_DEVICE_EXT";
        default: return "an unknown EGL error";
    }
}

struct EglApi {
    void* opengl = nullptr;  // libOpenGL.so.0
    PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
    PFNEGLGETERRORPROC GetError = nullptr;
    PFNEGLQUERYSTRINGPROC QueryString = nullptr;
    PFNEGLINITIALIZEPROC Initialize = nullptr;
    PFNEGLBINDAPIPROC BindAPI = nullptr;
    PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
    PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
    PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
    PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
    PFNEGLGETCURRENTDISPLAYPROC GetCurrentDisplay = nullptr;
    PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
    PFNEGLRELEASETHREADPROC ReleaseThread = nullptr;
    // Extensions, present only when their names are in client_extensions.
    PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplay = nullptr;
    PFNEGLQUERYDEVICESEXTPROC QueryDevices = nullptr;
    PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceString = nullptr;
    std::string client_extensions;

    std::string error() const { return egl_error_name(GetError()); }
    bool has(const char* extension) const { return has_extension(client_extensions, extension); }
};

/// glvnd's libEGL and libOpenGL, opened once; GlError (every time) if they cannot be.
const EglApi& egl() {
    static std::once_flag once;
    static EglApi api;
    static std::string problem;
    std::call_once(once, [] {
        try {
            void* lib = open_gl_library("libEGL.so.1", "egl", "libegl1");
            api.opengl = open_gl_library("libOpenGL.so.0", "egl", "libopengl0");
            const auto load = [&](auto& fn, const char* name) {
                fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(gl_library_symbol(lib, name));
                if (!fn) throw GlError(std::string("libEGL.so.1 has no ") + name + " (EGL 1.4 or later needed)");
            };
            load(api.GetProcAddress, "eglGetProcAddress");
            load(api.GetError, "eglGetError");
            load(api.QueryString, "eglQueryString");
            load(api.Initialize, "eglInitialize");
            load(api.BindAPI, "eglBindAPI");
            load(api.ChooseConfig, "eglChooseConfig");
            load(api.CreateContext, "eglCreateContext");
            load(api.DestroyContext, "eglDestroyContext");
            load(api.MakeCurrent, "eglMakeCurrent");
            load(api.GetCurrentDisplay, "eglGetCurrentDisplay");
            load(api.GetCurrentContext, "eglGetCurrentContext");
            load(api.ReleaseThread, "eglReleaseThread");
            // EGL_EXT_client_extensions: without it this query fails and there are none.
            const char* ext = api.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
            api.client_extensions = ext ? ext : "";
            const auto extension_fn = [&](auto& fn, const char* name) {
                fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(api.GetProcAddress(name));
            };
            if (api.has("EGL_EXT_platform_base")) extension_fn(api.GetPlatformDisplay, "eglGetPlatformDisplayEXT");
            if (api.has("EGL_EXT_device_base") ||
                (api.has("EGL_EXT_device_enumeration") && api.has("EGL_EXT_device_query"))) {
                extension_fn(api.QueryDevices, "eglQueryDevicesEXT");
                extension_fn(api.QueryDeviceString, "eglQueryDeviceStringEXT");
            }
        } catch (const GlError& e) {
            problem = e.what();
        }
    });
    if (!problem.empty()) throw GlError(problem);
    return api;
}

/// Why EGL cannot give platform `platform`: the extensions it lacks, or "" when it can.
std::string missing_for_platform(const EglApi& api, const char* platform) {
    std::string missing;
    for (const char* e : {"EGL_EXT_platform_base", platform})
        if (!api.has(e)) missing += std::string(missing.empty() ? "" : " and ") + e;
    if (missing.empty() && !api.GetPlatformDisplay) return "eglGetPlatformDisplayEXT is missing";
    if (missing.empty()) return "";
    const std::string seen = api.client_extensions.empty() ? "none" : api.client_extensions;
    return "EGL lacks " + missing + " (client extensions: " + seen +
           "; is Mesa's EGL, libegl-mesa0, installed?)";
}

std::vector<EGLDeviceEXT> query_devices(const EglApi& api) {
    EGLint count = 0;
    if (!api.QueryDevices || !api.QueryDevices(0, nullptr, &count) || count <= 0) return {};
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    if (!api.QueryDevices(count, devices.data(), &count)) return {};
    devices.resize(static_cast<std::size_t>(count));
    return devices;
}

EglDevice describe_device(const EglApi& api, EGLDeviceEXT device, int index) {
    EglDevice d;
    d.index = index;
    const char* ext = api.QueryDeviceString(device, EGL_EXTENSIONS);
    d.extensions = ext ? ext : "";
    d.software = has_extension(d.extensions, "EGL_MESA_device_software");
    const char* file = nullptr;
    if (has_extension(d.extensions, "EGL_EXT_device_drm_render_node"))
        file = api.QueryDeviceString(device, EGL_DRM_RENDER_NODE_FILE_EXT);
    if (!file && has_extension(d.extensions, "EGL_EXT_device_drm"))
        file = api.QueryDeviceString(device, EGL_DRM_DEVICE_FILE_EXT);
    d.drm_file = file ? file : "";
    return d;
}

void release_egl() {
    const EglApi& api = egl();
    const EGLDisplay display = api.GetCurrentDisplay();
    if (display != EGL_NO_DISPLAY) api.MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

class EglContext final : public GlContext {
public:
    /// `display` is initialised here and never terminated: terminating it would end every
    /// other context on it, and EGL gives the same display to every caller.
    EglContext(EGLDisplay display, std::string backend) : GlContext(release_egl), display_(display) {
        const auto turn = lifecycle_turn();
        const EglApi& api = egl();
        if (display_ == EGL_NO_DISPLAY) throw GlError("eglGetPlatformDisplayEXT failed: " + api.error());
        EGLint major = 0, minor = 0;
        if (!api.Initialize(display_, &major, &minor)) throw GlError("eglInitialize failed: " + api.error());
        const char* ext = api.QueryString(display_, EGL_EXTENSIONS);
        const std::string extensions = ext ? ext : "";
        if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
            throw GlError("the EGL display lacks EGL_KHR_surfaceless_context (a context without a surface)");
        if ((major == 1 && minor < 5) && !has_extension(extensions, "EGL_KHR_create_context"))
            throw GlError("the EGL display (EGL " + std::to_string(major) + "." + std::to_string(minor) +
                          ") lacks EGL_KHR_create_context (core-profile contexts)");
        if (!api.BindAPI(EGL_OPENGL_API)) throw GlError("eglBindAPI(EGL_OPENGL_API) failed: " + api.error());
        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
            // Pbuffer configs: a device display has no windows, and the default asks for them.
            const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
            EGLint found = 0;
            if (!api.ChooseConfig(display_, want, &config, 1, &found) || found < 1)
                throw GlError("no EGL config renders OpenGL (eglChooseConfig: " + api.error() + ")");
        }
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context_ = api.CreateContext(display_, config, EGL_NO_CONTEXT, attribs);
        if (context_ == EGL_NO_CONTEXT)
            throw GlError("eglCreateContext (OpenGL 3.3 core profile) failed: " + api.error());
        try {
            start(std::move(backend));
        } catch (...) {
            forget();
            api.DestroyContext(display_, context_);
            throw;
        }
    }
    ~EglContext() override {
        const auto turn = lifecycle_turn();
        forget();
        const EglApi& api = egl();
        api.DestroyContext(display_, context_);
        // With no context left current, free this thread's EGL state now rather than in a
        // thread-exit destructor: a video pipeline's thread ends right after, and glvnd 1.6's
        // clean-up at thread exit was seen to crash when several pipelines' threads end at once.
        if (api.GetCurrentContext() == EGL_NO_CONTEXT) api.ReleaseThread();
    }

    Proc proc_address(const char* name) const override {
        // Core GL from libOpenGL (glvnd's dispatch to the current context's vendor), the rest
        // from EGL.
        if (void* f = gl_library_symbol(egl().opengl, name)) return reinterpret_cast<Proc>(f);
        return reinterpret_cast<Proc>(egl().GetProcAddress(name));
    }

private:
    void bind() override {
        const EglApi& api = egl();
        api.BindAPI(EGL_OPENGL_API);
        if (!api.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw GlError("eglMakeCurrent failed: " + api.error());
    }

    EGLDisplay display_;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

EglSurvey survey_egl() {
    EglSurvey s;
    try {
        const EglApi& api = egl();
        s.client_extensions = api.client_extensions;
        if (!api.QueryDevices) {
            s.problem = "EGL lacks EGL_EXT_device_enumeration and EGL_EXT_device_query (client extensions: " +
                        (s.client_extensions.empty() ? std::string("none") : s.client_extensions) + ")";
            return s;
        }
        const std::vector<EGLDeviceEXT> devices = query_devices(api);
        for (std::size_t i = 0; i < devices.size(); ++i) s.devices.push_back(describe_device(api, devices[i], int(i)));
    } catch (const GlError& e) {
        s.problem = e.what();
    }
    return s;
}

std::unique_ptr<GlContext> create_egl_context(std::optional<int> device) {
    const EglApi& api = egl();
    if (!device) {
        if (const std::string missing = missing_for_platform(api, "EGL_MESA_platform_surfaceless"); !missing.empty())
            throw GlError(missing);
        const EGLDisplay display = api.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        return std::make_unique<EglContext>(display, "EGL surfaceless");
    }
    if (const std::string missing = missing_for_platform(api, "EGL_EXT_platform_device"); !missing.empty())
        throw GlError(missing);
    if (!api.QueryDevices) throw GlError("EGL lacks EGL_EXT_device_enumeration (cannot list devices)");
    const std::vector<EGLDeviceEXT> devices = query_devices(api);
    if (*device < 0 || static_cast<std::size_t>(*device) >= devices.size()) {
        std::string seen;
        for (std::size_t i = 0; i < devices.size(); ++i) {
            const EglDevice d = describe_device(api, devices[i], int(i));
            seen += (seen.empty() ? "" : ", ") + std::to_string(i) + ": " +
                    (d.software ? "software" : d.drm_file.empty() ? "hardware" : d.drm_file);
        }
        throw GlError("EGL device " + std::to_string(*device) + " does not exist: EGL sees " +
                      std::to_string(devices.size()) + (devices.size() == 1 ? " device" : " devices") +
                      (seen.empty() ? "" : " (" + seen + ")"));
    }
    const EglDevice d = describe_device(api, devices[static_cast<std::size_t>(*device)], *device);
    const EGLDisplay display = api.GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(*device)], nullptr);
    return std::make_unique<EglContext>(
        display, "EGL device " + std::to_string(*device) + " (" + (d.software ? "software" : d.drm_file.empty() ? "hardware" : d.drm_file) + ")");
}

}  // namespace stickslip::render
