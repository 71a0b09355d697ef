#include "check/image_item.hpp"

#include <cstdio>
#include <optional>
#include <system_error>

namespace stickslip::check {
namespace {

namespace fs = std::filesystem;

std::string stem_of(const std::string& name) { return fs::path(name).stem().string(); }

std::string size_text(const render::Image& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); }

std::string as_string(const std::vector<std::uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

}  // namespace

std::string image_figures(const render::CompareResult& r, const render::CompareTolerance& t) {
    if (r.identical) return "identical";
    char line[256];
    std::snprintf(line, sizeof line,
                  "%zu pixels off by more than %d levels (%.4g %%, at most %.4g %% allowed), largest delta %d levels",
                  r.pixels_over, t.channel_threshold, r.fraction_over * 100.0, t.max_fraction_over * 100.0,
                  r.max_channel_delta);
    return line;
}

ImageJudge::ImageJudge(fs::path baseline, OutDir* out, bool update, render::CompareTolerance tolerance,
                       std::string create_hint)
    : baseline_(std::move(baseline)), out_(out), update_(update), tolerance_(tolerance), create_hint_(std::move(create_hint)) {}

ItemWork ImageJudge::error(const std::string& scenario, const std::string& name, ItemKind kind, const std::string& why) const {
    ItemWork w;
    w.result.scenario = scenario;
    w.result.name = name;
    w.result.kind = kind;
    w.result.figures = why;
    w.error = true;
    return w;
}

ItemWork ImageJudge::judge(const std::string& scenario, const std::string& name, ItemKind kind,
                           const render::Image& actual) const {
    ItemWork w;
    ItemResult& r = w.result;
    r.scenario = scenario;
    r.name = name;
    r.kind = kind;
    const fs::path file = baseline_ / scenario / name;
    std::error_code ec;
    const bool exists = fs::exists(file, ec);
    std::optional<render::Image> expected;
    std::string problem;
    if (exists) {
        try {
            expected = render::read_png(file.string());
        } catch (const std::exception& e) {
            problem = std::string("cannot read the baseline: ") + e.what();
        }
    }
    const render::CompareResult cmp = expected ? render::compare_images(actual, *expected, tolerance_) : render::CompareResult{};
    const std::string figures = !expected ? problem
                                : cmp.same_size ? image_figures(cmp, tolerance_)
                                                : "size " + size_text(actual) + ", baseline " + size_text(*expected);

    if (update_) {
        // An image within tolerance keeps its old bytes: an update on another CPU does not
        // rewrite every PNG for llvmpipe's few levels.
        r.passed = true;
        w.file.path = scenario + "/" + name;
        if (expected && cmp.passed) {
            w.file.bytes = read_bytes(file);
            r.update_note = "kept";
            r.figures = "unchanged within tolerance (" + figures + ")";
        } else {
            w.file.bytes = as_string(render::encode_png(actual));
            r.update_note = "written";
            r.figures = !exists ? "new baseline" : "changed: " + figures;
        }
        return w;
    }

    if (expected && cmp.passed) {
        r.passed = true;
        r.figures = cmp.identical ? figures : "within tolerance: " + figures;
        return w;
    }
    // A failure: the pictures for the person reading the CI log.
    const fs::path folder = out_->folder(scenario);
    const std::string stem = stem_of(name);
    const fs::path actual_file = folder / (stem + "-actual.png");
    render::write_png(actual_file.string(), actual);
    r.files.push_back(actual_file.string());
    if (!exists) {
        r.missing = true;
        r.figures = "no baseline " + file.string() + "; create it with: " + create_hint_;
        return w;
    }
    r.figures = figures;
    if (!expected) return w;
    const fs::path expected_file = folder / (stem + "-expected.png");
    render::write_png(expected_file.string(), *expected);
    r.files.push_back(expected_file.string());
    if (cmp.same_size) {
        const fs::path diff_file = folder / (stem + "-diff.png");
        render::write_png(diff_file.string(), render::difference_image(actual, *expected, 8, tolerance_.channel_threshold));
        r.files.push_back(diff_file.string());
        r.diff_file = diff_file.string();
    }
    return w;
}

}  // namespace stickslip::check
