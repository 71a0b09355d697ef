#pragma once
// Shared by the frame tests: every label inside the frame and none overlapping another.
#include <gtest/gtest.h>

#include "render/canvas.hpp"

namespace stickslip::render::testing {

inline void expect_clean_text(const Canvas& c) {
    const auto& texts = c.list().texts;
    ASSERT_FALSE(texts.empty());
    for (std::size_t i = 0; i < texts.size(); ++i) {
        const Rect& a = texts[i].bounds;
        EXPECT_TRUE(c.bounds().contains(a)) << "'" << texts[i].text << "' leaves the frame";
        for (std::size_t j = i + 1; j < texts.size(); ++j) {
            // Shrink by a pixel: boxes include line spacing, touching is fine.
            EXPECT_FALSE(a.inset(1).intersects(texts[j].bounds.inset(1)))
                << "'" << texts[i].text << "' overlaps '" << texts[j].text << "'";
        }
    }
}

}  // namespace stickslip::render::testing
