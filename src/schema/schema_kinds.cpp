#include <algorithm>

#include "schema/schemas.hpp"

namespace stickslip::schema {

const std::vector<std::string>& schema_kinds() {
    static const std::vector<std::string> kinds = {"scenario", "report", "map", "gains", "check", "lesson", "tune"};
    return kinds;
}

bool drawn_kind(const std::string& kind) { return kind == "report" || kind == "check" || kind == "lesson"; }

std::optional<Json> local_schema(const std::string& kind) {
    if (kind == "scenario") return scenario_schema();
    if (kind == "gains") return gains_schema();
    if (kind == "map") return map_schema();
    if (kind == "tune") return tune_schema();
    return std::nullopt;
}

}  // namespace stickslip::schema
