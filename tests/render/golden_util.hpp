#pragma once
// Golden-image checks for tests: baselines in tests/golden, failures written to
// <build>/golden-diff. Regenerate every baseline with
//     STICKSLIP_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "render/image_compare.hpp"

namespace stickslip::test {

inline render::GoldenOptions golden_options() {
    render::GoldenOptions o;
    o.golden_dir = std::string(STICKSLIP_SOURCE_DIR) + "/tests/golden";
    o.diff_dir = std::string(STICKSLIP_BINARY_DIR) + "/golden-diff";
    const char* update = std::getenv("STICKSLIP_UPDATE_GOLDEN");
    o.update = update && *update && std::string(update) != "0";
    return o;
}

inline void expect_golden(const std::string& name, const render::Image& actual) {
    const render::GoldenOutcome outcome = render::check_golden(name, actual, golden_options());
    EXPECT_TRUE(outcome.passed) << outcome.message;
    std::printf("[golden] %s\n", outcome.message.c_str());
}

}  // namespace stickslip::test
