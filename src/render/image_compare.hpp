#pragma once
// Image comparison for golden-image tests (the renderer's and the report pages'), done the way
// Magnum, matplotlib and Skia do it: exact match first, then a tolerance, and on failure the
// actual, expected and an amplified difference written beside the build.
#include <cstddef>
#include <string>

#include "render/image.hpp"

namespace stickslip::render {

/// How different two renders of the same thing may be: llvmpipe's output moves by a few
/// levels between CPU models, a real regression moves many pixels by a lot.
struct CompareTolerance {
    int channel_threshold = 16;         ///< a pixel counts as different when a channel moves more, levels (0-255)
    double max_fraction_over = 0.0005;  ///< share of pixels allowed over the threshold, -
};

struct CompareResult {
    bool same_size = false;
    bool identical = false;
    int max_channel_delta = 0;          ///< largest |actual - expected| over all channels, levels
    double mean_channel_delta = 0.0;    ///< mean |actual - expected| over all channels, levels
    std::size_t pixels_over = 0;        ///< pixels with a channel delta above the threshold
    double fraction_over = 0.0;         ///< pixels_over / pixel count, -
    bool passed = false;                ///< identical, or within the tolerance

    /// One line with the figures, for test output.
    std::string summary() const;
};

CompareResult compare_images(const Image& actual, const Image& expected, const CompareTolerance& tolerance = {});

/// |actual - expected| per channel times `gain` (clamped), with pixels over the threshold
/// marked in magenta, over a dimmed copy of `expected` so the place is recognisable.
Image difference_image(const Image& actual, const Image& expected, int gain = 8, int channel_threshold = 16);

struct GoldenOptions {
    std::string golden_dir;        ///< where NAME.png baselines live (tests/golden)
    std::string diff_dir;          ///< where NAME-{actual,expected,diff}.png go on failure
    bool update = false;           ///< write the actual image as the new baseline and pass
    CompareTolerance tolerance;
};

struct GoldenOutcome {
    bool passed = false;
    bool updated = false;          ///< the baseline was (re)written
    CompareResult figures;
    std::string message;           ///< what happened, with paths and figures
};

/// Compares `actual` with golden_dir/NAME.png. Fails (with files in diff_dir) when the baseline
/// is missing or differs beyond the tolerance; with update set, writes the baseline instead.
GoldenOutcome check_golden(const std::string& name, const Image& actual, const GoldenOptions& options);

}  // namespace stickslip::render
