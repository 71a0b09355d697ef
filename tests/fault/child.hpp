#pragma once
// Runs the built `stickslip` binary as a child process under injected faults: a file-size
// limit (RLIMIT_FSIZE), a signal at a chosen moment. stdout and stderr go to files.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace stickslip::fault {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

inline const std::string kCli = STICKSLIP_BINARY_DIR "/src/cli/stickslip";
inline const fs::path kSource = STICKSLIP_SOURCE_DIR;

inline std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

/// A fresh scratch folder under the build tree, named after the running test.
inline fs::path scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "test-fault" / (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct Options {
    fs::path cwd;                               ///< run in this folder (outputs are relative)
    std::optional<rlim_t> file_size_limit;      ///< RLIMIT_FSIZE, bytes
};

/// Starts the tool; stdout and stderr go to cwd/../NAME.out and .err (outside cwd, so the
/// folder holds only what the tool wrote).
inline pid_t spawn(const std::vector<std::string>& args, const Options& o, const std::string& log_name = "log") {
    const fs::path out = o.cwd.parent_path() / (o.cwd.filename().string() + "." + log_name + ".out");
    const fs::path err = o.cwd.parent_path() / (o.cwd.filename().string() + "." + log_name + ".err");
    std::fflush(stdout);  // else the child would flush the parent's buffered output again
    std::fflush(stderr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (::chdir(o.cwd.c_str()) != 0) ::_exit(126);
        if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
        if (o.file_size_limit) {
            // The logs are open already: only files the tool creates are limited... and the
            // logs too once they pass the limit, so keep them short (they are).
            const rlimit limit{*o.file_size_limit, *o.file_size_limit};
            ::setrlimit(RLIMIT_FSIZE, &limit);
        }
        std::vector<char*> argv{const_cast<char*>(kCli.c_str())};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(kCli.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

/// Exit code, or 1000 + signal for a child killed by a signal, -1 on timeout (then killed).
inline int wait_exit(pid_t pid, std::chrono::milliseconds timeout = std::chrono::minutes(5)) {
    const auto end = Clock::now() + timeout;
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        if (Clock::now() > end) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

struct Result {
    int exit_code = -1;
    std::string out, err;
};

inline Result run(const std::vector<std::string>& args, const Options& o) {
    Result r;
    r.exit_code = wait_exit(spawn(args, o));
    r.out = read_text(o.cwd.parent_path() / (o.cwd.filename().string() + ".log.out"));
    r.err = read_text(o.cwd.parent_path() / (o.cwd.filename().string() + ".log.err"));
    return r;
}

inline std::string err_of(const Options& o, const std::string& log_name = "log") {
    return read_text(o.cwd.parent_path() / (o.cwd.filename().string() + "." + log_name + ".err"));
}

/// True once process `pid` has a handler for `signal` (its /proc status "SigCgt" mask): the
/// tool has reached main() and a signal now tests the tool, not the loader.
inline bool catches(pid_t pid, int signal) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (signal - 1)) & 1u;
    return false;
}

/// Names in `dir` (not recursive), sorted.
inline std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// Waits until `ready` holds (polling every 10 ms) or the timeout passes.
inline bool wait_for(const std::function<bool()>& ready, std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (Clock::now() < end) {
        if (ready()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return ready();
}

/// True if some entry of `dir` has `fragment` in its name.
inline bool has_entry_containing(const fs::path& dir, const std::string& fragment) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().filename().string().find(fragment) != std::string::npos) return true;
    return false;
}

}  // namespace stickslip::fault
