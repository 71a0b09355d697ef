#pragma once
// Shared by the check tests: scratch folders, a fixture scenario, running the built CLI and
// snapshots of folders (to prove what was, or was not, written).
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace stickslip::test {

namespace fs = std::filesystem;

/// A fresh folder for one test under the build tree.
inline fs::path scratch(const std::string& name) {
    const fs::path p = fs::path(STICKSLIP_BINARY_DIR) / "check-test" / name;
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
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << text;
}

/// The nominal scenario with its gains written out (as shipped when this test was written),
/// so the tests do not move when the shipped scenarios are retuned.
inline const char* kNominal = R"json({
  "name": "nominal",
  "title": "Nominal: 9.32 rad/s, W_ob 97.5 kN (paper fig 4)",
  "duration_s": 60,
  "drive": { "omega_ref": 9.32 },
  "controllers": {
    "pid":        { "K_p": 637, "K_i": 1880, "K_d": 1, "N": 20 },
    "smc":        { "lambda": 0.353, "epsilon": 0.391, "eta": 0.00891, "boundary": 1 },
    "tf-smc":     { "lambda": 0.42, "epsilon": 0.575, "eta": 0.344, "boundary": 1 },
    "tf-smc-pid": { "lambda": 0.825, "epsilon": 0.786, "eta": 0.35, "boundary": 1, "K_p": 70.7, "K_i": 1, "K_d": 3740, "N": 20 }
  }
})json";

inline const char* kOpenLoop = R"json({
  "name": "open-loop",
  "title": "Open loop: constant 12 kN m top-drive torque (paper fig 3)",
  "duration_s": 60,
  "drive": { "torque_Nm": 12000 }
})json";

struct Cli {
    int exit_code = -1;
    std::string out;  ///< stdout and stderr together
};

inline Cli run_cli(const std::string& args) {
    const std::string cmd = std::string(STICKSLIP_BINARY_DIR) + "/src/cli/stickslip " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    Cli r;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.out.append(buffer, n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// Every file under `dir` (relative path -> bytes), plus the modification time of each
/// entry so that a rewrite with the same bytes shows too.
using Snapshot = std::map<std::string, std::string>;
inline Snapshot snapshot(const fs::path& dir) {
    Snapshot s;
    if (!fs::exists(dir)) return s;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string rel = fs::relative(e.path(), dir).string();
        const auto stamp = std::to_string(e.last_write_time().time_since_epoch().count());
        s[rel] = (e.is_regular_file() ? read_text(e.path()) : std::string("<dir>")) + "@" + stamp;
    }
    return s;
}

/// The output line of an item ("FAIL  nominal/metrics pid  ..."), or "" if absent.
inline std::string item_line(const std::string& out, const std::string& id) {
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
        if (line.size() > 6 && line.compare(6, id.size() + 2, id + "  ") == 0) return line;
    return "";
}

inline int count_of(const std::string& text, const std::string& word) {
    int n = 0;
    for (std::size_t p = text.find(word); p != std::string::npos; p = text.find(word, p + word.size())) ++n;
    return n;
}

}  // namespace stickslip::test
