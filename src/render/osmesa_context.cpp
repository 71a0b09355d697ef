// OSMesa back end of GlContext (Mesa <= 25.0). The only file that includes OSMesa's header;
// libOSMesa.so.8 is opened when the first OSMesa context is made.
#include <GL/osmesa.h>

#include <mutex>
#include <vector>

#include "render/gl_context.hpp"
#include "render/gl_library.hpp"

namespace stickslip::render {

namespace {

struct OsMesaApi {
    decltype(&OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) MakeCurrent = nullptr;
    decltype(&OSMesaDestroyContext) DestroyContext = nullptr;
    decltype(&OSMesaGetProcAddress) GetProcAddress = nullptr;
};

/// libOSMesa's entry points, opened once; GlError (every time) if it cannot be.
const OsMesaApi& osmesa() {
    static std::once_flag once;
    static OsMesaApi api;
    static std::string problem;
    std::call_once(once, [] {
        try {
            void* lib = open_gl_library("libOSMesa.so.8", "osmesa", "libosmesa6");
            const auto load = [&](auto& fn, const char* name) {
                fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(gl_library_symbol(lib, name));
                if (!fn) throw GlError(std::string("libOSMesa.so.8 has no ") + name + " (Mesa >= 20 needed)");
            };
            load(api.CreateContextAttribs, "OSMesaCreateContextAttribs");
            load(api.MakeCurrent, "OSMesaMakeCurrent");
            load(api.DestroyContext, "OSMesaDestroyContext");
            load(api.GetProcAddress, "OSMesaGetProcAddress");
        } catch (const GlError& e) {
            problem = e.what();
        }
    });
    if (!problem.empty()) throw GlError(problem);
    return api;
}

void release_osmesa() { osmesa().MakeCurrent(nullptr, nullptr, 0, 0, 0); }

class OsMesaContext final : public GlContext {
public:
    OsMesaContext(int major, int minor) : GlContext(release_osmesa) {
        const auto turn = lifecycle_turn();
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                               OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
        context_ = osmesa().CreateContextAttribs(attribs, nullptr);
        if (!context_) {
            throw GlError("cannot create an OSMesa OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                          " core-profile context (is libOSMesa from Mesa >= 20 installed?)");
        }
        start("OSMesa");
    }
    ~OsMesaContext() override {
        const auto turn = lifecycle_turn();
        forget();
        osmesa().DestroyContext(context_);
    }

    Proc proc_address(const char* name) const override {
        return reinterpret_cast<Proc>(osmesa().GetProcAddress(name));
    }

private:
    void bind() override {
        // OSMesa needs a colour buffer to bind; the renderer draws into its own FBOs, so a
        // tiny one will do.
        if (!osmesa().MakeCurrent(context_, buffer_.data(), 0x1401 /* GL_UNSIGNED_BYTE */, kBufferSize, kBufferSize)) {
            throw GlError("OSMesaMakeCurrent failed");
        }
    }

    static constexpr int kBufferSize = 16;
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(kBufferSize * kBufferSize * 4);
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(int major, int minor) {
    return std::make_unique<OsMesaContext>(major, minor);
}

}  // namespace stickslip::render
