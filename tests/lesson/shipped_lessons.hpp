#pragma once
// The lesson files shipped in reports/lessons/, which the tests hold to the lesson rules.
#include <algorithm>
#include <filesystem>
#include <vector>

namespace stickslip::lesson {

/// Every shipped lesson file, in name order.
inline std::vector<std::filesystem::path> shipped_lessons() {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(STICKSLIP_SOURCE_DIR) / "reports" / "lessons"))
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace stickslip::lesson
