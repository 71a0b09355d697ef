#pragma once
// A folder built under a temporary name and removed again unless it was put in place
// (a report, a baseline swap): a failed or interrupted run leaves nothing behind.
#include <filesystem>
#include <system_error>

namespace stickslip {

struct TemporaryFolder {
    std::filesystem::path path;
    bool keep = false;  ///< set once the folder was renamed into place
    ~TemporaryFolder() {
        if (keep || path.empty()) return;
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

}  // namespace stickslip
