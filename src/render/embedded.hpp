#pragma once
// Files compiled into the library at build time (shaders/*.glsl, assets/fonts/*.ttf), so the
// binaries run from any working directory with no environment variables.
#include <cstddef>
#include <span>
#include <string_view>

namespace stickslip::render::embedded {

struct Asset {
    const char* name;            ///< file name, e.g. "scene.frag.glsl"
    const unsigned char* data;   ///< the bytes, followed by one zero byte
    std::size_t size;            ///< bytes, without the trailing zero
};

/// The bytes of an embedded file by its file name; throws std::out_of_range if absent.
std::span<const unsigned char> asset(std::string_view name);

/// An embedded text file (a shader) as a string view.
std::string_view text_asset(std::string_view name);

}  // namespace stickslip::render::embedded
