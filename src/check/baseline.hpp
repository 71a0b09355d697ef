#pragma once
// The folders of `stickslip check`: the baseline folder (read by a check, replaced as a
// whole by --update, and only if it carries the marker file a check wrote) and the output
// folder of failing items (actual, expected and diff images).
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace stickslip::check {

/// Marks a folder as baselines written by `stickslip check --update`.
inline constexpr const char* kBaselineMarker = ".stickslip-check";
/// Marks a folder as the failure output of a check (so the next check may clear it).
inline constexpr const char* kOutMarker = ".stickslip-check-out";

/// Where failing items go unless --out says: DIR-diff beside the baseline folder DIR.
std::filesystem::path default_out_dir(const std::filesystem::path& baseline);

/// Refuses (InputError) a baseline folder that is a file, or an existing non-empty folder
/// without the marker (for a check: it is not a baseline folder; for --update: it would be
/// overwritten). With update, the folder's parent must be writable (the new folder is built
/// beside it). A missing folder is accepted (a check then reports every item missing).
void check_baseline_dir(const std::filesystem::path& dir, bool update);

/// Refuses (InputError) an output folder that is or holds the baseline folder, lies inside
/// it, is a file, or is an existing non-empty folder that a check did not write.
void check_out_dir(const std::filesystem::path& out, const std::filesystem::path& baseline);

/// Refuses (InputError) an output file (`what`: "--junit") inside the baseline folder,
/// which only --update may write.
void check_outside_baseline(const std::filesystem::path& file, const std::filesystem::path& baseline,
                            const std::string& what);

/// The output folder of failing items. Clears an earlier check's folder on construction and
/// creates folders only when a file is written, so a passing check leaves none.
class OutDir {
public:
    explicit OutDir(std::filesystem::path dir);
    const std::filesystem::path& path() const { return dir_; }
    /// Folder for files of `sub` ("nominal"), created (with the marker) if need be. Thread-safe.
    std::filesystem::path folder(const std::string& sub);

private:
    std::filesystem::path dir_;
    std::mutex mutex_;
};

/// A file of a new baseline folder: path relative to the folder, and its bytes.
struct BaselineFile {
    std::string path;
    std::string bytes;
};

/// Writes a complete new baseline folder (the files and the marker) under a temporary name
/// beside `dir`, then puts it in place with one atomic exchange (rename(2) RENAME_EXCHANGE;
/// two renames where the file system lacks it) and removes the old one. RuntimeFailure on
/// I/O errors; the old folder is then untouched.
void replace_baseline(const std::filesystem::path& dir, const std::vector<BaselineFile>& files,
                      const std::string& marker_text);

/// The marker's line naming the GL renderer (GL_RENDERER) that drew a baseline folder's
/// images: frames differ between renderers (a GPU antialiases otherwise than llvmpipe), so a
/// check says when it draws with another one.
std::string renderer_marker_line(const std::string& renderer);
/// The renderer the marker of baseline folder `dir` names; empty when it names none (no
/// images, baselines older than the line, or no folder).
std::string baseline_renderer(const std::filesystem::path& dir);

/// The bytes of a file; RuntimeFailure if it cannot be read.
std::string read_bytes(const std::filesystem::path& file);

}  // namespace stickslip::check
