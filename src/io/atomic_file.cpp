#include "io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "io/input_error.hpp"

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
        throw InputError(std::string(what) + " '" + name + "': folder '" + folder.string() + "' does not exist");
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw InputError(std::string(what) + " '" + name + "': folder '" + folder.string() +
                         "' is not writable (" + std::strerror(errno) + ")");
}

fs::path temporary_sibling(const fs::path& path) {
    fs::path tmp = path;
    tmp.replace_filename("." + path.filename().string() + ".partial-" + std::to_string(::getpid()));
    return tmp;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
    const fs::path tmp = temporary_sibling(path);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw RuntimeFailure("cannot create '" + tmp.string() + "': " + std::strerror(errno));
    const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    const int saved = errno;
    if (std::fclose(f) != 0 || !written) {
        std::remove(tmp.c_str());
        throw RuntimeFailure("cannot write '" + path.string() + "': " + std::strerror(written ? errno : saved));
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        throw RuntimeFailure("cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + ec.message());
    }
}

}  // namespace stickslip
