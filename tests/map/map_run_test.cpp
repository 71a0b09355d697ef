// Running a map on the shared runner: the same outcomes for any thread count, a shard's
// slice equal to the same jobs of the whole run, a diverging job a result.
#include <gtest/gtest.h>

#include "io/results.hpp"
#include "map/map_files.hpp"
#include "map/map_run.hpp"
#include "map_test_util.hpp"

namespace stickslip::map {
namespace {

run::Options threads(int n) {
    run::Options o;
    o.threads = n;
    return o;
}

std::string text_of(const std::vector<RunOutcome>& runs) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const RunOutcome& r : runs) j.push_back(outcome_to_json(r));
    return dump_json(j);
}

TEST(MapRun, SameOutcomesForOneAndTwoThreads) {
    const MapSpec m = load_map(test::fixtures() / "small.json");
    const auto one = run_map(m, 0, m.run_count(), threads(1));
    const auto two = run_map(m, 0, m.run_count(), threads(2));
    ASSERT_EQ(one.size(), 48u);
    EXPECT_EQ(text_of(one), text_of(two));
    // Not trivially equal: the map has both outcomes.
    int suppressed = 0;
    for (const RunOutcome& r : one) suppressed += r.suppressed();
    EXPECT_GT(suppressed, 0);
    EXPECT_LT(suppressed, 48);
}

TEST(MapRun, ShardSliceEqualsTheSameJobsOfTheWholeRun) {
    const MapSpec m = load_map(test::fixtures() / "gain.json");
    const auto all = run_map(m, 0, m.run_count(), threads(2));
    const ShardRange r = shard_range(m.run_count(), 1, 3);
    const auto part = run_map(m, r.first, r.end, threads(2));
    EXPECT_EQ(text_of(part), text_of({all.begin() + static_cast<long>(r.first), all.begin() + static_cast<long>(r.end)}));
}

TEST(MapRun, GainScaleChangesTheRun) {
    const MapSpec m = load_map(test::fixtures() / "gain.json");
    // Jobs: cell * 2 + controller; cells 1 and 5 are omega_ref 9 at gain scale 0.25 and 1.
    const RunOutcome quarter = run_job(m, 1 * 2), unit = run_job(m, 5 * 2);
    ASSERT_TRUE(quarter.metrics && unit.metrics);
    EXPECT_NE(quarter.metrics->itae, unit.metrics->itae);
    const ControllerSpec pid = m.controllers[0];
    EXPECT_EQ(unit.metrics->itae, simulate(m.cells[5], pid, {.output_rate_hz = {}, .keep_trace = false}).metrics.itae);
}

TEST(MapRun, DivergingJobIsAResultWithItsTime) {
    const auto dir = std::filesystem::path(STICKSLIP_BINARY_DIR) / "test-map" / "diverge-lib";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(test::fixtures() / "short.json", dir / "short.json");
    test::write_text(dir / "m.json", R"({"scenario": "short.json", "controllers": ["pid"],
        "axes": [{"key": "gain_scale", "from": 1, "to": 100000, "count": 2, "spacing": "log"}]})");
    const MapSpec m = load_map(dir / "m.json");
    const auto runs = run_map(m, 0, m.run_count(), threads(2));
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_TRUE(runs[0].metrics);
    EXPECT_FALSE(runs[0].diverged_at_s);
    EXPECT_FALSE(runs[1].metrics);
    ASSERT_TRUE(runs[1].diverged_at_s);
    EXPECT_GT(*runs[1].diverged_at_s, 0.0);
    EXPECT_LT(*runs[1].diverged_at_s, m.base.duration_s);
    EXPECT_NE(runs[1].error.find("diverged"), std::string::npos) << runs[1].error;
}

}  // namespace
}  // namespace stickslip::map
