// In the drawing modules: the GL back end a command draws with (started before its work),
// and `stickslip gl-info`.
#include <cstdio>
#include <string>

#include "cli/draw_module.hpp"
#include "base/input_error.hpp"
#include "render/gl_context.hpp"

namespace stickslip::cli {
namespace {

render::GlRequest request_or_input_error() {
    try {
        return render::gl_request_from_environment();
    } catch (const render::GlRequestError& e) {
        throw InputError(e.what());
    }
}

std::string built_list() {
    std::string s;
    for (render::GlBackend b : render::gl_backends_built()) s += (s.empty() ? "" : ", ") + std::string(render::gl_backend_name(b));
    return s;
}

}  // namespace

void start_gl_backend() { (void)render::gl_info(request_or_input_error()); }

int run_gl_info() {
    const render::GlRequest request = request_or_input_error();
    std::string asked = render::gl_backend_name(request.backend);
    if (request.egl_device) asked += ", EGL device " + std::to_string(*request.egl_device);
    std::printf("%-12s %s\n", "request", asked.c_str());
    std::printf("%-12s %s\n", "built", built_list().c_str());
    const render::EglSurvey survey = render::survey_egl();
    if (!survey.problem.empty()) {
        std::printf("%-12s none: %s\n", "EGL devices", survey.problem.c_str());
    } else {
        std::printf("%-12s %zu\n", "EGL devices", survey.devices.size());
        for (const render::EglDevice& d : survey.devices)
            std::printf("  %-3d %-8s %s%s%s\n", d.index, d.software ? "software" : "hardware", d.drm_file.c_str(),
                        d.drm_file.empty() ? "" : "  ", d.extensions.c_str());
    }
    std::fflush(stdout);
    const render::GlInfo info = render::gl_info(request);  // GlError: exit 1, after what was seen
    std::printf("%-12s %s\n", "back end", info.backend.c_str());
    std::printf("%-12s %s\n", "GL_RENDERER", info.renderer.c_str());
    std::printf("%-12s %s\n", "GL_VERSION", info.version.c_str());
    std::printf("%-12s %s\n", "GL_VENDOR", info.vendor.c_str());
    return 0;
}

}  // namespace stickslip::cli
