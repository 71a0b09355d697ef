// The entry of stickslip-video.so for `stickslip schema report|check|lesson`.
#include "schema/drawn_schemas.hpp"

#include "schema/schemas.hpp"

namespace stickslip::schema {

std::string drawn_schema_text(const std::string& kind) {
    if (kind == "report") return text(report_schema());
    if (kind == "check") return text(check_schema());
    if (kind == "lesson") return text(lesson_schema());
    return {};
}

}  // namespace stickslip::schema
