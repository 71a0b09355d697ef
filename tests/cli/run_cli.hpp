#pragma once
// Runs the built `stickslip` binary and captures its exit code and output.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace stickslip::testing {

inline const std::string kCli = STICKSLIP_BINARY_DIR "/src/cli/stickslip";
inline const std::string kScenarios = STICKSLIP_SOURCE_DIR "/scenarios/";  // the shipped scenarios

struct Outcome {
    int exit_code;
    std::string out;  ///< stdout and stderr together
};

inline Outcome run_cli(const std::string& args) {
    FILE* pipe = popen((kCli + " " + args + " 2>&1").c_str(), "r");
    std::string out;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace stickslip::testing
