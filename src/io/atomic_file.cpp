#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "base/input_error.hpp"
#include "base/interrupt.hpp"

namespace stickslip {
namespace fs = std::filesystem;

void check_output_path(const fs::path& path, std::string_view what) {
    const std::string name = path.string();
    if (name.empty()) throw InputError(std::string(what) + ": empty output path");
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw InputError(std::string(what) + " '" + name + "' is a folder; expected a file name");
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::is_directory(folder, ec))
        throw InputError(std::string(what) + " '" + name + "': folder '" + folder.string() +
                         (fs::exists(folder, ec) ? "' is not a folder" : "' does not exist"));
    // Tried for real: permission bits do not tell for root, read-only mounts or /proc. An
    // unnamed O_TMPFILE leaves nothing behind, not even a new folder mtime; where the file
    // system has no O_TMPFILE, the temporary name is created and removed at once.
    int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
    if (fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR)) {
        const fs::path probe = temporary_sibling(path);
        fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
        if (fd >= 0) ::unlink(probe.c_str());
    }
    if (fd < 0)
        throw InputError(std::string(what) + " '" + name + "': cannot create files in folder '" + folder.string() +
                         "' (" + std::strerror(errno) + ")");
    ::close(fd);
}

fs::path temporary_sibling(const fs::path& path) {
    fs::path tmp = path;
    tmp.replace_filename("." + path.filename().string() + ".partial-" + std::to_string(::getpid()));
    return tmp;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
    const fs::path tmp = temporary_sibling(path);
    const RemoveOnSignal remove_on_signal(tmp.string());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f)
        throw RuntimeFailure("cannot write '" + path.string() + "': cannot create '" + tmp.string() +
                             "': " + std::strerror(errno));
    // A full disk or a file-size limit (EFBIG; SIGXFSZ is ignored) shows up here or at fclose.
    const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
    const int saved = errno;
    if (std::fclose(f) != 0 || !written) {
        const int why = written ? errno : saved;
        std::remove(tmp.c_str());
        throw RuntimeFailure("cannot write '" + path.string() + "': " + std::strerror(why));
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        throw RuntimeFailure("cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + ec.message());
    }
}

namespace {
bool is_stale_partial(const fs::path& candidate, const fs::path& path) {
    std::string prefix = ".";  // appended, not "." + string: GCC 12 -Wrestrict false positive
    prefix += path.filename().string();
    prefix += ".partial-";
    const std::string name = candidate.filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
    const std::string digits = name.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return false;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    // Only a process that no longer exists; a live one (even an unrelated one reusing the
    // number) keeps its file.
    return pid > 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}
}  // namespace

int remove_stale_partials(const fs::path& path) {
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    int removed = 0;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        if (is_stale_partial(it->path(), path)) removed += fs::remove_all(it->path(), ec) > 0 ? 1 : 0;
    return removed;
}

}  // namespace stickslip
