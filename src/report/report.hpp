#pragma once
// The controller comparison report (see docs-report.md).
#include <filesystem>

namespace stickslip::report {

/// reports/paper.json in the source tree: the report `stickslip report` builds by default.
std::filesystem::path default_report_path();

}  // namespace stickslip::report
