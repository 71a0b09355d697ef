#pragma once
// Shared by the map tests: the small fixture maps, a fresh folder per test, running the
// built CLI (to the end, or in the background to interrupt it), reading files.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/run_cli.hpp"

namespace stickslip::map::test {

namespace fs = std::filesystem;
using stickslip::testing::kCli;
using stickslip::testing::Outcome;

/// tests/map/fixtures: short.json (the nominal plant, 30 s runs, 10 s window), small.json
/// (3 x 4 cells of omega_ref x W_ob, every controller), gain.json (5 log gain scales x 2 omega_ref).
inline fs::path fixtures() { return fs::path(STICKSLIP_SOURCE_DIR) / "tests" / "map" / "fixtures"; }

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

/// `stickslip ARGS` to the end, stdout and stderr together; `env` ("A=1 B=2") prefixes it.
inline Outcome run(const std::string& args, const std::string& env = "") {
    FILE* pipe = popen((env + " " + kCli + " " + args + " 2>&1").c_str(), "r");
    std::string out;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Starts `stickslip ARGS` in the background, stdout and stderr to `log`.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> argv_s = {kCli};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        std::vector<char*> argv;
        for (auto& a : argv_s) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    return pid;
}

/// Exit code, or 128 + the signal that ended it.
inline int wait_exit(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);  // a death by signal, not a handled exit
}

/// A fresh folder per test under the build tree, with the fixture files copied in (so a test
/// may edit them).
class MapDir : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::path(STICKSLIP_BINARY_DIR) / "test-map" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir);
        fs::create_directories(dir);
        for (const char* f : {"short.json", "small.json", "gain.json"}) fs::copy_file(fixtures() / f, dir / f);
    }
    std::string path(const std::string& name) const { return (dir / name).string(); }
    fs::path dir;
};

}  // namespace stickslip::map::test
