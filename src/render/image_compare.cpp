#include "render/image_compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace stickslip::render {

std::string CompareResult::summary() const {
    if (!same_size) return "sizes differ";
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s: max channel delta %d, mean %.3f, %zu pixels over threshold (%.4f %%)",
                  identical ? "identical" : (passed ? "within tolerance" : "DIFFERENT"), max_channel_delta,
                  mean_channel_delta, pixels_over, fraction_over * 100.0);
    return line;
}

CompareResult compare_images(const Image& actual, const Image& expected, const CompareTolerance& tolerance) {
    CompareResult r;
    r.same_size = actual.width == expected.width && actual.height == expected.height &&
                  actual.rgb.size() == expected.rgb.size();
    if (!r.same_size) return r;
    r.identical = actual.rgb == expected.rgb;
    if (r.identical) {
        r.passed = true;
        return r;
    }
    const std::size_t pixels = actual.rgb.size() / 3;
    std::uint64_t total = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int pixel_max = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(actual.rgb[p * 3 + c]) - int(expected.rgb[p * 3 + c]));
            total += static_cast<std::uint64_t>(d);
            pixel_max = std::max(pixel_max, d);
        }
        r.max_channel_delta = std::max(r.max_channel_delta, pixel_max);
        if (pixel_max > tolerance.channel_threshold) ++r.pixels_over;
    }
    r.mean_channel_delta = pixels ? double(total) / double(pixels * 3) : 0.0;
    r.fraction_over = pixels ? double(r.pixels_over) / double(pixels) : 0.0;
    r.passed = r.fraction_over <= tolerance.max_fraction_over;
    return r;
}

Image difference_image(const Image& actual, const Image& expected, int gain, int channel_threshold) {
    if (actual.width != expected.width || actual.height != expected.height) {
        throw std::invalid_argument("difference_image: sizes differ");
    }
    Image diff(actual.width, actual.height);
    const std::size_t pixels = actual.rgb.size() / 3;
    for (std::size_t p = 0; p < pixels; ++p) {
        int pixel_max = 0;
        int d[3];
        for (int c = 0; c < 3; ++c) {
            d[c] = std::abs(int(actual.rgb[p * 3 + c]) - int(expected.rgb[p * 3 + c]));
            pixel_max = std::max(pixel_max, d[c]);
        }
        for (int c = 0; c < 3; ++c) {
            int v;
            if (pixel_max > channel_threshold) {
                v = c == 1 ? 0 : 255;  // magenta: over the threshold
            } else {
                const int background = expected.rgb[p * 3 + c] / 4;  // dimmed context
                v = std::min(255, background + d[c] * gain);
            }
            diff.rgb[p * 3 + c] = static_cast<std::uint8_t>(v);
        }
    }
    return diff;
}

GoldenOutcome check_golden(const std::string& name, const Image& actual, const GoldenOptions& options) {
    namespace fs = std::filesystem;
    GoldenOutcome out;
    const fs::path baseline = fs::path(options.golden_dir) / (name + ".png");
    if (options.update) {
        fs::create_directories(options.golden_dir);
        write_png(baseline.string(), actual);
        out.passed = true;
        out.updated = true;
        out.message = "updated baseline " + baseline.string();
        return out;
    }
    const fs::path diff_dir(options.diff_dir);
    const auto write_actual = [&] {
        fs::create_directories(diff_dir);
        const fs::path p = diff_dir / (name + "-actual.png");
        write_png(p.string(), actual);
        return p.string();
    };
    if (!fs::exists(baseline)) {
        out.message = "no baseline " + baseline.string() + " (actual written to " + write_actual() +
                      "); regenerate with STICKSLIP_UPDATE_GOLDEN=1";
        return out;
    }
    const Image expected = read_png(baseline.string());
    out.figures = compare_images(actual, expected, options.tolerance);
    if (out.figures.passed) {
        out.passed = true;
        out.message = name + ": " + out.figures.summary();
        return out;
    }
    std::string detail = out.figures.summary();
    if (!out.figures.same_size) {
        detail = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                 " vs baseline " + std::to_string(expected.width) + "x" + std::to_string(expected.height);
    }
    const std::string actual_path = write_actual();
    const fs::path expected_path = diff_dir / (name + "-expected.png");
    write_png(expected_path.string(), expected);
    std::string diff_note;
    if (out.figures.same_size) {
        const fs::path diff_path = diff_dir / (name + "-diff.png");
        write_png(diff_path.string(), difference_image(actual, expected, 8, options.tolerance.channel_threshold));
        diff_note = ", " + diff_path.string();
    }
    char limits[128];
    std::snprintf(limits, sizeof limits, " (tolerance: channel delta > %d on at most %.4f %% of pixels)",
                  options.tolerance.channel_threshold, options.tolerance.max_fraction_over * 100.0);
    out.message = name + ": " + detail + limits + "; wrote " + actual_path + ", " + expected_path.string() +
                  diff_note;
    return out;
}

}  // namespace stickslip::render
