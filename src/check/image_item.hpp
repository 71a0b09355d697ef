#pragma once
// One image item of a check against its baseline PNG: the renderer's golden rule (exact,
// then the tolerance), the figures for the item line and, for a failure, the actual,
// expected and amplified difference images in the output folder.
#include <filesystem>
#include <string>

#include "check/baseline.hpp"
#include "check/check_run.hpp"
#include "render/image.hpp"
#include "render/image_compare.hpp"

namespace stickslip::check {

/// An item's result and, with update, its new baseline file.
struct ItemWork {
    ItemResult result;
    BaselineFile file;   ///< update: the bytes to keep (old, within tolerance) or write (new)
    bool error = false;  ///< the item could not be produced (a run or the rendering failed)
};

/// Thread-safe: jobs judge their images concurrently.
class ImageJudge {
public:
    ImageJudge(std::filesystem::path baseline, OutDir* out, bool update, render::CompareTolerance tolerance,
               std::string create_hint);

    /// `actual` against BASELINE/scenario/name.
    ItemWork judge(const std::string& scenario, const std::string& name, ItemKind kind, const render::Image& actual) const;
    /// An item that could not be rendered.
    ItemWork error(const std::string& scenario, const std::string& name, ItemKind kind, const std::string& why) const;

private:
    std::filesystem::path baseline_;
    OutDir* out_;
    bool update_;
    render::CompareTolerance tolerance_;
    std::string create_hint_;
};

/// "identical", or "N pixels off by more than T levels (x %, at most y % allowed), largest delta D levels".
std::string image_figures(const render::CompareResult& r, const render::CompareTolerance& t);

}  // namespace stickslip::check
