#pragma once
// Shipped scenarios as the build under test reads them. scenarios/own-controller.json names
// the example plugin in ../build/plugins/, the README's build folder; a test build elsewhere
// (build-asan/, a developer's /tmp/b) has the plugin in its own plugins/ folder.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "io/scenario_json.hpp"

namespace stickslip::testing {

inline std::string shipped_scenario_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string shipped = "\"../build/plugins/", here = "\"" STICKSLIP_BINARY_DIR "/plugins/";
    for (std::size_t at = text.find(shipped); at != std::string::npos; at = text.find(shipped, at))
        text.replace(at, shipped.size(), here);
    return text;
}

inline Scenario load_shipped_scenario(const std::filesystem::path& file) {
    return parse_scenario(shipped_scenario_text(file), file.string());
}

}  // namespace stickslip::testing
