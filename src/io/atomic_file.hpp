#pragma once
// Output files appear complete or not at all: written under a temporary name in the same
// folder, then renamed over the final name.
#include <filesystem>
#include <string_view>

namespace stickslip {

/// Refuses (InputError) an output path whose folder is missing or not writable (tried by
/// creating and removing the temporary file), or which names a folder. Call before any
/// work so a refused run costs nothing.
void check_output_path(const std::filesystem::path& path, std::string_view what);

/// Temporary sibling name for `path`, unique to this process: ".NAME.partial-PID" (hidden,
/// never taken for a result).
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

/// Removes what killed runs (SIGKILL, power loss) left beside `path`: siblings named
/// ".NAME.partial-PID" whose process no longer exists. Returns how many were removed.
int remove_stale_partials(const std::filesystem::path& path);

/// Writes `content` to `path` atomically; RuntimeFailure on any I/O error.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace stickslip
