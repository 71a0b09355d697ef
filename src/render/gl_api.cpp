#include "render/gl_api.hpp"

namespace stickslip::render {

void GlApi::load(const GlContext& context) {
#define STICKSLIP_GL_LOAD(UPPER, Name)                                                  \
    Name = reinterpret_cast<PFNGL##UPPER##PROC>(context.proc_address("gl" #Name));       \
    if (!Name) throw GlError("GL entry point gl" #Name " is missing");
    STICKSLIP_GL_FUNCTIONS(STICKSLIP_GL_LOAD)
#undef STICKSLIP_GL_LOAD
}

}  // namespace stickslip::render
