// The exit-code table of docs/commands.md, command by command: 0 done, 1 runtime failure, 2 bad input
// (from whichever module: loader, flag, encoder settings, frame size, simulation options),
// 128 + signal interrupted (fault_test.cpp). Bad input is one mechanism: every module throws
// stickslip::InputError (or a subclass) and only main() maps it to 2.
#include <gtest/gtest.h>

#include <sstream>
#include <type_traits>

#include "child.hpp"
#include "base/input_error.hpp"
#include "io/scenario_json.hpp"
#include "sim/simulate.hpp"
#ifdef STICKSLIP_HAVE_RENDER
#include "render/frame_size.hpp"
#include "video/mp4_writer.hpp"
#endif

namespace stickslip::fault {
namespace {

const std::string kScenarios = (kSource / "scenarios").string() + "/";
const std::string kSmall = (kSource / "tests" / "report" / "fixtures" / "small").string() + "/";

struct Row {
    std::string what;
    std::vector<std::string> args;
    int code;
    std::string message;  ///< a fragment stderr must hold ("" = any)
    std::optional<rlim_t> file_size_limit;
};

class ExitCodes : public ::testing::Test {
protected:
    void SetUp() override {
        root = scratch();
        work = root / "work";
        fs::create_directories(work);
        write_text(root / "wild.json", R"({"name": "wild", "drive": {"omega_ref": 9.32},
            "controllers": {"pid": {"K_p": 1e9, "K_i": 0, "K_d": 0}}})");
        write_text(root / "typo.json", R"({"name": "t", "drive": {"omega_rf": 5}, "controllers": {"pid": {"K_p": 1, "K_i": 1, "K_d": 0}}})");
        const std::string uncertainty = R"("uncertainty": {"samples": 2, "seed": 1, "parameters": {"plant.J_b": {"dist": "uniform", "low": 337, "high": 411}}})";
        write_text(root / "robust.json", "{" + uncertainty + "}");
        write_text(root / "robust-q1.json", "{" + uncertainty + R"(, "statistic": {"quantile": 1}})");
        write_text(root / "typo-report.json", "{\"scenarios\": [\"" + kSmall + "nominal.json\"], \"pages\": [\"sumary\"]}");
        fs::create_directories(work / "not-a-report");
        write_text(work / "not-a-report" / "keep.txt", "mine");
    }
    void check(const std::vector<Row>& rows) {
        for (const Row& row : rows) {
            const auto before = entries(work);
            const Result r = run(row.args, Options{work, row.file_size_limit});
            EXPECT_EQ(r.exit_code, row.code) << row.what << "\n" << r.err;
            EXPECT_NE(r.err.find(row.message), std::string::npos) << row.what << ": '" << row.message << "' not in\n" << r.err;
            EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << row.what;
            if (row.code != 0) EXPECT_EQ(entries(work), before) << row.what << ": a failed run wrote something";
            for (const auto& e : entries(work))
                if (e != "not-a-report") fs::remove_all(work / e);
        }
    }
    fs::path root, work;
};

TEST_F(ExitCodes, Simulate) {
    const std::string nominal = kScenarios + "nominal.json";
    check({
        {"done", {"simulate", nominal, "--json", "r.json"}, 0, ""},
        {"diverged run", {"simulate", (root / "wild.json").string(), "--json", "r.json"}, 1, "diverged"},
        {"output write fails", {"simulate", nominal, "--json", "r.json"}, 1, "r.json", 16 << 10},
        {"bad scenario key", {"simulate", (root / "typo.json").string()}, 2, "did you mean 'omega_ref'"},
        {"missing scenario", {"simulate", (root / "none.json").string()}, 2, "none.json"},
        {"controller typo", {"simulate", nominal, "--controller", "pdi"}, 2, "did you mean 'pid'?"},
        {"rate not a divisor", {"simulate", nominal, "--rate", "7"}, 2, "--rate"},
        {"unknown flag", {"simulate", nominal, "--frobnicate"}, 2, "frobnicate"},
        {"flag value not a number", {"simulate", nominal, "--rate", "abc"}, 2, "--rate"},
    });
}

TEST_F(ExitCodes, Tune) {
    const std::string nominal = kScenarios + "nominal.json";
    check({
        {"done", {"tune", nominal, "--controller", "pid", "--budget", "10", "--out", "g.json"}, 0, ""},
        {"output write fails", {"tune", nominal, "--controller", "pid", "--budget", "10", "--out", "g.json"}, 1, "g.json", 64},
        {"controller typo", {"tune", nominal, "--controller", "smcc"}, 2, "did you mean 'smc'?"},
        {"budget too small", {"tune", nominal, "--budget", "5"}, 2, "--budget"},
        {"open-loop scenario", {"tune", kScenarios + "open-loop.json"}, 2, "open loop"},
        {"bad scenario key", {"tune", (root / "typo.json").string()}, 2, "omega_ref"},
        {"robust done", {"tune", nominal, "--controller", "pid", "--budget", "10", "--robust", (root / "robust.json").string(),
                         "--out", "g.json"}, 0, ""},
        {"robust quantile 1", {"tune", nominal, "--robust", (root / "robust-q1.json").string(), "--out", "g.json"}, 2,
         "robust-q1.json: $.statistic.quantile"},
        {"robust file missing", {"tune", nominal, "--robust", (root / "none.json").string()}, 2, "none.json"},
    });
}

TEST_F(ExitCodes, Modes) {
    const std::string nominal = kScenarios + "nominal.json";
    check({
        {"done", {"modes", nominal, "--json"}, 0, ""},
        {"bad scenario key", {"modes", (root / "typo.json").string()}, 2, "did you mean 'omega_ref'"},
        {"missing scenario", {"modes", (root / "none.json").string()}, 2, "none.json"},
        {"count out of range", {"modes", nominal, "--count", "0"}, 2, "--count"},
    });
}

#ifdef STICKSLIP_HAVE_RENDER
// A back end that cannot start (exit 1) needs the environment: tests/cli/gl_backend_cli_test.cpp.
TEST_F(ExitCodes, GlInfo) {
    check({
        {"done", {"gl-info"}, 0, ""},
        {"GL back end typo", {"gl-info", "--gl", "glx"}, 2, "--gl"},
        {"unknown flag", {"gl-info", "--frobnicate"}, 2, "frobnicate"},
    });
}

TEST_F(ExitCodes, Frame) {
    const std::string nominal = kScenarios + "nominal.json";
    check({
        {"done", {"frame", nominal, "--time", "5", "--size", "320x180", "--out", "f.png"}, 0, ""},
        {"output write fails", {"frame", nominal, "--time", "5", "--size", "320x180", "--out", "f.png"}, 1, "f.png", 4 << 10},
        {"time past the end", {"frame", nominal, "--time", "999", "--out", "f.png"}, 2, "--time"},
        {"odd size", {"frame", nominal, "--time", "5", "--size", "321x180", "--out", "f.png"}, 2, "--size"},
        {"GL back end typo", {"frame", nominal, "--time", "5", "--gl", "osmsa", "--out", "f.png"}, 2, "--gl"},
        {"controller typo", {"frame", nominal, "--time", "5", "--controller", "tf-smcc", "--out", "f.png"}, 2,
         "did you mean 'tf-smc'?"},
        {"bad scenario key", {"frame", (root / "typo.json").string(), "--time", "1", "--out", "f.png"}, 2, "omega_ref"},
    });
}

TEST_F(ExitCodes, Video) {
    const std::string nominal = kScenarios + "nominal.json";
    // A quick video; `size` and `preset` as given.
    auto args = [&](const std::string& size, const std::string& preset, std::vector<std::string> extra = {}) {
        std::vector<std::string> a = {"video", nominal, "--controller", "pid", "--size", size, "--preset", preset,
                                      "--speed", "20", "--out", "v.mp4"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    check({
        {"done", args("160x90", "ultrafast"), 0, ""},
        {"encoder output fails", args("160x90", "ultrafast"), 1, "v.mp4", 8 << 10},
        {"preset typo", args("160x90", "fsat"), 2, "did you mean 'fast'?"},
        {"crf out of range", args("160x90", "ultrafast", {"--crf", "99"}), 2, "crf"},
        {"size the renderer cannot take", args("16x16", "ultrafast"), 2, "16x16"},
        {"controller typo", {"video", nominal, "--controller", "pdi", "--out", "v.mp4"}, 2, "did you mean 'pid'?"},
        {"bad scenario key", {"video", (root / "typo.json").string(), "--out", "v.mp4"}, 2, "omega_ref"},
    });
}

TEST_F(ExitCodes, Report) {
    check({
        {"done", {"report", kSmall + "report.json", "--no-videos", "--out", "rep"}, 0, ""},
        {"output write fails", {"report", kSmall + "report.json", "--no-videos", "--out", "rep"}, 1, "report 'rep'", 64 << 10},
        {"page typo", {"report", (root / "typo-report.json").string(), "--out", "rep"}, 2, "did you mean 'summary'?"},
        {"folder that is not a report", {"report", kSmall + "report.json", "--out", "not-a-report"}, 2, "left alone"},
        {"missing report file", {"report", (root / "none.json").string(), "--out", "rep"}, 2, "none.json"},
    });
    EXPECT_EQ(read_text(work / "not-a-report" / "keep.txt"), "mine");
}

TEST_F(ExitCodes, Map) {
    const std::string small = (kSource / "tests" / "map" / "fixtures" / "small.json").string();
    check({
        {"done", {"map", small, "--out", "m", "--threads", "2"}, 0, ""},
        {"missing map file", {"map", (root / "none.json").string(), "--out", "m"}, 2, "none.json"},
        {"threads out of range", {"map", small, "--out", "m", "--threads", "999"}, 2, "--jobs 999: expected 0 (all cores) to 256"},
    });
    // A run whose controller fails is its cell's outcome: every file written and 0, or 1 with
    // --strict (tests/map/map_failed_cells_test.cpp has the rest).
    write_text(root / "flaky.json", R"({"name": "flaky", "duration_s": 3, "drive": {"omega_ref": 9.32},
        "controllers": {"my-law": {"plugin": ")" STICKSLIP_BINARY_DIR R"(/test-plugins/flaky.so", "sample_rate_hz": 100,
        "gains": {"K_p": 637, "K_i": 1880, "error_at": 6}}}})");
    write_text(root / "flaky-map.json", R"({"scenario": "flaky.json", "axes": [{"key": "drive.omega_ref", "from": 6,
        "to": 8, "count": 2}]})");
    for (const bool strict : {false, true}) {
        std::vector<std::string> args = {"map", (root / "flaky-map.json").string(), "--out", "f"};
        if (strict) args.push_back("--strict");
        const Result r = run(args, Options{work, std::nullopt});
        EXPECT_EQ(r.exit_code, strict ? 1 : 0) << r.err;
        EXPECT_NE(r.err.find("1 of 2 runs failed"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("terminate called"), std::string::npos);
        for (const char* f : {"map.json", "map.csv", "map.png"}) EXPECT_TRUE(fs::exists(work / "f" / f)) << f;
        fs::remove_all(work / "f");
    }
}
#endif

TEST(ExitPolicy, EveryModulesBadInputIsAnInputError) {
    // One mechanism: main() maps InputError, and only InputError, to exit code 2.
    const Scenario s = parse_scenario(R"({"name": "t", "drive": {"omega_ref": 5}, "controllers": {"pid": {"K_p": 1, "K_i": 1, "K_d": 0}}})",
                                      "t.json");
    SimulateOptions bad_rate;
    bad_rate.output_rate_hz = 7.0;
    EXPECT_THROW(simulate(s, s.controllers.front(), bad_rate), InputError);
#ifdef STICKSLIP_HAVE_RENDER
    static_assert(std::is_base_of_v<InputError, video::EncoderSettingsError>);
    static_assert(std::is_base_of_v<InputError, render::InvalidFrameSize>);
    EXPECT_THROW(render::check_frame_size(65, 64), InputError);
    video::Mp4Writer::Settings settings;
    settings.width = 64;
    settings.height = 64;
    settings.preset = "medum";
    try {
        video::Mp4Writer::validate(settings);
        ADD_FAILURE() << "accepted preset 'medum'";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean 'medium'?"), std::string::npos) << e.what();
    }
#endif
}

// A mistyped command is named with its nearest (issue 28: CLI11 only said one was required).
TEST_F(ExitCodes, UnknownCommand) {
    check({
        {"command typo", {"simulat", kScenarios + "nominal.json"}, 2,
         "unknown command 'simulat'; did you mean 'simulate'?"},
        {"command typo with a dash", {"gl-inf"}, 2, "did you mean 'gl-info'?"},
        {"no such command", {"foo"}, 2, "unknown command 'foo' (commands: simulate, tune, modes"},
        {"no command", {}, 2, "A subcommand is required"},
    });
}

// One name for how much runs at once (issue 28: --jobs for report, --threads for the others).
TEST(ExitPolicy, ParallelismIsJobsEverywhere) {
    const fs::path dir = scratch();
    fs::create_directories(dir / "work");
    std::vector<std::string> commands = {"tune"};
#ifdef STICKSLIP_HAVE_RENDER
    for (const char* c : {"map", "check", "video", "lesson", "report"}) commands.emplace_back(c);
#endif
    for (const std::string& c : commands) {
        const Result r = run({c, "--help"}, Options{dir / "work", std::nullopt});
        ASSERT_EQ(r.exit_code, 0) << c;
        EXPECT_NE(r.out.find("  --jobs"), std::string::npos) << c << " --help:\n" << r.out;
        const auto threads = r.out.find("--threads");  // only as the alias, beside --jobs
        if (threads != std::string::npos) EXPECT_EQ(r.out.find("--jobs,--threads"), threads - 7) << c << ":\n" << r.out;
    }
}

TEST(ExitPolicy, HelpListsEachCommandOnOneLine) {
    const fs::path dir = scratch();
    fs::create_directories(dir / "work");
    const Result r = run({"--help"}, Options{dir / "work", std::nullopt});
    ASSERT_EQ(r.exit_code, 0);
    const std::string subcommands = r.out.substr(r.out.find("Subcommands:"));
    std::vector<std::string> lines;
    std::stringstream in(subcommands);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) lines.push_back(line);
    ASSERT_GE(lines.size(), 3u) << subcommands;  // the heading and at least simulate and tune
    // Each line names a command ("  name   description"); no continuation lines.
    for (std::size_t i = 1; i < lines.size(); ++i)
        EXPECT_TRUE(lines[i].size() > 2 && lines[i].rfind("  ", 0) == 0 && lines[i][2] != ' ') << lines[i];
    const Result tune = run({"tune", "--help"}, Options{dir / "work", std::nullopt});
    EXPECT_NE(tune.out.find("Objective"), std::string::npos) << "the objective belongs in tune --help";
}

}  // namespace
}  // namespace stickslip::fault
