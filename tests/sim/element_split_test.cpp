// elements_per_section: proportional to length, at least one per section, and exactly the
// element count asked for (the loader promises 1..400 elements).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "plants/string/drill_string.hpp"

namespace stickslip {
namespace {

TEST(ElementSplit, ExactlyTheCountAskedForWithAtLeastOnePerSection) {
    std::uint64_t seed = 12345;
    const auto next = [&] {  // a fixed LCG: the same sections on every platform
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(seed >> 11) / 9007199254740992.0;
    };
    for (int trial = 0; trial < 2000; ++trial) {
        StringParams s;
        const int m = 1 + static_cast<int>(next() * 100);
        for (int i = 0; i < m; ++i) s.sections.push_back({std::exp(-3.0 + 12.0 * next()), 0.127, 0.1086104});
        s.elements = m + static_cast<int>(next() * (401 - m));
        const std::vector<int> n = elements_per_section(s);
        ASSERT_EQ(std::accumulate(n.begin(), n.end(), 0), s.elements) << "trial " << trial << ", " << m << " sections";
        for (int k : n) ASSERT_GE(k, 1);
        EXPECT_EQ(build_chain(s, PlantParams{}).elements(), s.elements);
    }
}

TEST(ElementSplit, SharesFollowLength) {
    StringParams s;
    s.sections = {{2000.0, 0.127, 0.1086104}, {200.0, 0.14, 0.07}};
    s.elements = 20;
    EXPECT_EQ(elements_per_section(s), (std::vector<int>{18, 2}));  // 18.18 and 1.82
    s.sections = {{1.0, 0.127, 0.1}, {1.0, 0.127, 0.1}, {1.0, 0.127, 0.1}};
    s.elements = 2;
    EXPECT_EQ(elements_per_section(s), (std::vector<int>{1, 1, 1}));  // more sections than elements: one each
}

}  // namespace
}  // namespace stickslip
