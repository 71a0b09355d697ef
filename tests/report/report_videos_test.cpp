// The report's videos on one pipeline and on several at once: the same bytes (issue 11).
#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <thread>

#include "report/report_spec.hpp"
#include "report/report_videos.hpp"
#include "report/runs.hpp"
#include "report_test_util.hpp"

namespace stickslip::report {
namespace {

namespace fs = std::filesystem;

struct Rendered {
    int frames = 0;
    std::set<std::thread::id> printing_threads;  ///< threads that made a progress line
};

Rendered render_into(const ReportSpec& spec, const std::vector<ScenarioRuns>& runs, const fs::path& dir, int pipelines) {
    fs::create_directories(dir / "videos");
    Rendered out;
    std::mutex m;
    VideoJobs jobs;
    jobs.video = &spec.video;
    jobs.runs = &runs;
    jobs.dir = dir;
    jobs.pipelines = pipelines;
    jobs.say = [&](const std::string&) {
        std::lock_guard lock(m);
        out.printing_threads.insert(std::this_thread::get_id());
    };
    out.frames = render_videos(jobs);
    return out;
}

TEST(ReportVideos, SameBytesOnOneAndOnSeveralPipelines) {
    const ReportSpec spec = load_report(test::fixtures() / "small" / "report.json");
    const std::vector<ScenarioRuns> runs = simulate_report(spec);
    ASSERT_EQ(runs.size(), 4u);
    const fs::path base = test::scratch("videos-pipelines");
    const Rendered one = render_into(spec, runs, base / "one", 1);
    const Rendered four = render_into(spec, runs, base / "four", 4);
    EXPECT_EQ(one.frames, 4 * 60);
    EXPECT_EQ(four.frames, one.frames);
    // Each video's last progress line comes from the pipeline that made it: several threads
    // did, so the videos really were rendered at once.
    EXPECT_EQ(one.printing_threads.size(), 1u);
    EXPECT_GE(four.printing_threads.size(), 2u);
    for (const ScenarioRuns& r : runs) {
        for (const char* ext : {".mp4", ".png"}) {
            const fs::path file = fs::path("videos") / (r.scenario().name + ext);
            const std::string a = test::read_text(base / "one" / file);
            ASSERT_GT(a.size(), 1000u) << file;
            EXPECT_TRUE(a == test::read_text(base / "four" / file)) << file << " differs between 1 and 4 pipelines";
        }
    }
}

// Across processes too (a fresh glyph atlas in each): `report --jobs 4` against the shared
// small report, built with the default (one pipeline on a 2-core machine).
TEST(ReportVideos, CliJobsFlagKeepsTheBytes) {
    REQUIRE_CLI();
    const fs::path shared = test::shared_small_report();
    const fs::path dir = test::scratch("videos-jobs");
    const test::CliResult r = test::run_cli({"report", (test::fixtures() / "small" / "report.json").string(), "--out",
                                             (dir / "r").string(), "--jobs", "4"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* s : {"open-loop", "nominal", "low-speed", "high-wob"}) {
        for (const char* ext : {".mp4", ".png"}) {
            const fs::path file = fs::path("videos") / (std::string(s) + ext);
            const std::string a = test::read_text(shared / file);
            ASSERT_GT(a.size(), 1000u) << file;
            EXPECT_TRUE(a == test::read_text(dir / "r" / file)) << file << " differs with --jobs 4";
        }
    }
    const test::CliResult bad = test::run_cli({"report", (test::fixtures() / "small" / "report.json").string(), "--out",
                                               (dir / "bad").string(), "--jobs", "-1"});
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find("--jobs"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "bad"));
}

TEST(ReportVideos, PipelinesFromJobsAndVideos) {
    EXPECT_EQ(video_pipelines(3, 4), 3);
    EXPECT_EQ(video_pipelines(8, 4), 4);  // never more than the videos
    EXPECT_EQ(video_pipelines(2, 0), 1);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    EXPECT_EQ(video_pipelines(0, 64), static_cast<int>(std::max(1u, cores / kCoresPerPipeline)));
}

}  // namespace
}  // namespace stickslip::report
