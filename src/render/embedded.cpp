#include "render/embedded.hpp"

#include <stdexcept>
#include <string>

namespace stickslip::render::embedded {

extern const Asset font_assets[];
extern const std::size_t font_assets_count;
extern const Asset shader_assets[];
extern const std::size_t shader_assets_count;

namespace {
const Asset* find(const Asset* table, std::size_t count, std::string_view name) {
    for (std::size_t i = 0; i < count; ++i) {
        if (name == table[i].name) return &table[i];
    }
    return nullptr;
}
}  // namespace

std::span<const unsigned char> asset(std::string_view name) {
    const Asset* found = find(font_assets, font_assets_count, name);
    if (!found) found = find(shader_assets, shader_assets_count, name);
    if (!found) throw std::out_of_range("no embedded asset named '" + std::string(name) + "'");
    return {found->data, found->size};
}

std::string_view text_asset(std::string_view name) {
    const auto bytes = asset(name);
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace stickslip::render::embedded
