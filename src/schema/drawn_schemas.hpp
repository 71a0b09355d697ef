#pragma once
// The schemas of the files the drawing commands read (report, check, lesson), as text: built in
// stickslip-video.so, beside those loaders and their tables (draw_module.hpp).
#include <string>

namespace stickslip::schema {

/// `stickslip schema KIND`'s output for report, check or lesson; empty for another kind.
std::string drawn_schema_text(const std::string& kind);

}  // namespace stickslip::schema
