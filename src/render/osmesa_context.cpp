// OSMesa back end of GlContext. The only file that includes OSMesa's header.
#include <GL/osmesa.h>

#include <cstdlib>
#include <mutex>
#include <vector>

#include "render/gl_context.hpp"

namespace stickslip::render {

namespace {

// llvmpipe rasterises on the calling thread with LP_NUM_THREADS=0. Its own threads cost more
// than they give here: a frame is many small draws and copies, each handed to the threads and
// waited for, while x264 wants the other cores (quad 720p: 7.6 ms of CPU a frame with them,
// 4.1 ms without). Set before the first context, when Mesa reads it; a user's value wins.
void render_on_calling_thread() {
    static std::once_flag once;
    std::call_once(once, [] { setenv("LP_NUM_THREADS", "0", 0); });
}

class OsMesaContext final : public GlContext {
public:
    OsMesaContext(int major, int minor) {
        render_on_calling_thread();
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                               OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
        context_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!context_) {
            throw GlError("cannot create an OSMesa OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                          " core-profile context (is libOSMesa from Mesa >= 20 installed?)");
        }
        make_current();
        using GetString = const unsigned char* (*)(unsigned int);
        const auto get_string = reinterpret_cast<GetString>(proc_address("glGetString"));
        if (get_string) {
            const auto* renderer = get_string(0x1F01);  // GL_RENDERER
            const auto* version = get_string(0x1F02);   // GL_VERSION
            description_ = std::string("OSMesa: ") + (renderer ? reinterpret_cast<const char*>(renderer) : "?") +
                           ", " + (version ? reinterpret_cast<const char*>(version) : "?");
        }
    }
    ~OsMesaContext() override {
        if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }

    void make_current() override {
        if (OSMesaGetCurrentContext() == context_) return;
        // OSMesa needs a colour buffer to bind; the renderer draws into its own FBOs, so a
        // tiny one will do.
        if (!OSMesaMakeCurrent(context_, buffer_.data(), 0x1401 /* GL_UNSIGNED_BYTE */, kBufferSize, kBufferSize)) {
            throw GlError("OSMesaMakeCurrent failed");
        }
    }

    Proc proc_address(const char* name) const override {
        return reinterpret_cast<Proc>(OSMesaGetProcAddress(name));
    }

    std::string description() const override { return description_; }

private:
    static constexpr int kBufferSize = 16;
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(kBufferSize * kBufferSize * 4);
    std::string description_ = "OSMesa";
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(int major, int minor) {
    return std::make_unique<OsMesaContext>(major, minor);
}

std::unique_ptr<GlContext> create_gl_context() { return create_osmesa_context(3, 3); }

}  // namespace stickslip::render

#if defined(__SANITIZE_ADDRESS__)
// OSMesa keeps a few small allocations per context made current (its framebuffer records)
// until exit; they are Mesa's, not ours. LeakSanitizer reads this hook at start-up.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libOSMesa.so\nleak:libgallium\nleak:libLLVM\n";
}
#endif
