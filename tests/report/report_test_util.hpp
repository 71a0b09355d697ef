#pragma once
// Shared by the report tests: fixture paths, running the built CLI, reading files.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "render/image_compare.hpp"

namespace stickslip::test {

namespace fs = std::filesystem;

inline fs::path fixtures() { return fs::path(STICKSLIP_SOURCE_DIR) / "tests" / "report" / "fixtures"; }
inline fs::path cli_binary() { return fs::path(STICKSLIP_BINARY_DIR) / "src" / "cli" / "stickslip"; }

/// A fresh folder for one test's output under the build tree.
inline fs::path scratch(const std::string& name) {
    const fs::path p = fs::path(STICKSLIP_BINARY_DIR) / "report-test" / name;
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

inline std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

struct CliResult {
    int exit_code = -1;
    std::string err;  ///< stderr
    std::string out;  ///< stdout
};

/// Starts the CLI with stdout and stderr in files (so stderr is not a terminal); returns its pid.
inline pid_t spawn_cli(const std::vector<std::string>& args, const fs::path& out_file, const fs::path& err_file) {
    std::vector<std::string> argv_s = {cli_binary().string()};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(o, 1);
        ::dup2(e, 2);
        std::vector<char*> argv;
        for (auto& a : argv_s) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    return pid;
}

inline int wait_exit(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);  // a death by signal, not a handled exit
}

/// Runs the CLI to the end.
inline CliResult run_cli(const std::vector<std::string>& args) {
    static int counter = 0;
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "report-test";
    fs::create_directories(dir);
    const fs::path out = dir / ("cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter) + ".out");
    const fs::path err = dir / ("cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".err");
    CliResult r;
    r.exit_code = wait_exit(spawn_cli(args, out, err));
    r.out = read_text(out);
    r.err = read_text(err);
    fs::remove(out);
    fs::remove(err);
    return r;
}

/// Skips the test when the CLI has not been built (ctest builds it first once the lead adds
/// add_dependencies(test_report stickslip)).
#define REQUIRE_CLI()                                                                                   \
    do {                                                                                                \
        if (!std::filesystem::exists(::stickslip::test::cli_binary()))                                  \
            GTEST_FAIL() << "build the CLI first: " << ::stickslip::test::cli_binary() << " is missing"; \
    } while (0)

/// The small fixture report (tests/report/fixtures/small) built by the CLI, shared by the
/// tests that only read it. ctest runs each test in its own process, so it is kept on disk and
/// rebuilt when the CLI binary or a fixture changes (under a lock: tests may run in parallel).
/// `build_stderr` receives the build's stderr when this call built it.
inline fs::path shared_small_report(std::string* build_stderr = nullptr, int* exit_code = nullptr) {
    const fs::path base = fs::path(STICKSLIP_BINARY_DIR) / "report-test" / "shared";
    fs::create_directories(base);
    const int lock = ::open((base / "lock").c_str(), O_RDWR | O_CREAT, 0644);
    ::flock(lock, LOCK_EX);
    std::string stamp;
    const auto add = [&](const fs::path& p) {
        struct stat st {};
        ::stat(p.c_str(), &st);
        stamp += p.string() + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
                 std::to_string(st.st_mtim.tv_nsec) + "\n";
    };
    add(cli_binary());
    // The drawing modules beside it (a renderer change alone must rebuild the report too).
    for (const char* module : {"stickslip-render.so", "stickslip-video.so"}) add(cli_binary().parent_path() / module);
    for (const auto& e : fs::recursive_directory_iterator(fixtures() / "small")) add(e.path());
    const fs::path out = base / "small";
    if (read_text(base / "stamp") != stamp || !fs::exists(out / "index.html")) {
        fs::remove(base / "stamp");
        const CliResult r = run_cli({"report", (fixtures() / "small" / "report.json").string(), "--out", out.string()});
        if (build_stderr) *build_stderr = r.err;
        if (exit_code) *exit_code = r.exit_code;
        EXPECT_EQ(r.exit_code, 0) << r.err;
        if (r.exit_code == 0) write_text(base / "stamp", stamp);
    } else if (exit_code) {
        *exit_code = 0;
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
    return out;
}

/// Golden pages: baselines in tests/golden/report, failures in <build>/golden-diff/report.
/// Regenerate every baseline with  STICKSLIP_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
inline render::GoldenOptions report_golden_options() {
    render::GoldenOptions o;
    o.golden_dir = std::string(STICKSLIP_SOURCE_DIR) + "/tests/golden/report";
    o.diff_dir = std::string(STICKSLIP_BINARY_DIR) + "/golden-diff/report";
    const char* update = std::getenv("STICKSLIP_UPDATE_GOLDEN");
    o.update = update && *update && std::string(update) != "0";
    return o;
}

}  // namespace stickslip::test
