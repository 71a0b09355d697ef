// schema_verdicts KIND AS FILE...: each FILE's bytes read by KIND's loader as if they were the
// file AS (its folder resolves the paths inside), one line per FILE: "accept FILE" or "refuse
// FILE MESSAGE". No plugin is opened (as in the fuzz targets). For tests/schema/validate.py,
// which compares the verdicts with the schemas'.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "base/input_error.hpp"
#include "io/scenario_json.hpp"
#include "map/map_spec.hpp"
#include "report/report_spec.hpp"

namespace {

using namespace stickslip;
namespace fs = std::filesystem;

void read(const std::string& kind, const std::string& text, const fs::path& as) {
    if (kind == "scenario") {
        parse_scenario(text, as.string(), ScenarioOptions{.controllers = true, .open_plugins = false});
    } else if (kind == "report") {
        report::parse_report(text, as.string(), as.parent_path());
    } else if (kind == "map") {
        std::ofstream(as, std::ios::binary | std::ios::trunc) << text;  // the map loader hashes its file's bytes
        map::load_map(as);
    } else {
        throw std::invalid_argument("no such kind: " + kind);
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: schema_verdicts scenario|report|map AS FILE...\n");
        return 2;
    }
    const std::string kind = argv[1];
    const fs::path as = argv[2];
    for (int i = 3; i < argc; ++i) {
        std::ifstream in(argv[i], std::ios::binary);
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        std::string message;
        try {
            read(kind, text, as);
        } catch (const InputError& e) {
            message = e.what();
            if (message.empty()) message = "(no message)";
        }
        for (char& c : message)
            if (c == '\n') c = ' ';
        std::printf("%s %s%s%s\n", message.empty() ? "accept" : "refuse", argv[i], message.empty() ? "" : " ", message.c_str());
    }
    return 0;
}
