// What a map writes: outcomes read back exactly from their JSON (shards rely on it), the
// shard cut, the CSV's header contract.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "base/input_error.hpp"
#include "io/results.hpp"
#include "map/map_files.hpp"
#include "map_test_util.hpp"

namespace stickslip::map {
namespace {

using nlohmann::ordered_json;

/// Through the bytes a shard holds: dump, parse, read.
RunOutcome round_trip(const RunOutcome& r) { return outcome_from_json(ordered_json::parse(dump_json(outcome_to_json(r)))); }

/// Equal, NaN equal to NaN, -0 distinct from +0.
void expect_same(double a, double b, const char* what) {
    if (std::isnan(a)) {
        EXPECT_TRUE(std::isnan(b)) << what << ": " << b;
        return;
    }
    EXPECT_EQ(a, b) << what;
    EXPECT_EQ(std::signbit(a), std::signbit(b)) << what;
}

void expect_same(const RunOutcome& a, const RunOutcome& b) {
    EXPECT_EQ(a.diverged_at_s, b.diverged_at_s);
    EXPECT_EQ(a.error, b.error);
    ASSERT_EQ(a.metrics.has_value(), b.metrics.has_value());
    if (!a.metrics) return;
    const Metrics &x = *a.metrics, &y = *b.metrics;
    expect_same(x.ssi, y.ssi, "ssi");
    expect_same(x.p2p_rad_s, y.p2p_rad_s, "p2p_rad_s");
    expect_same(x.overshoot_pct, y.overshoot_pct, "overshoot_pct");
    EXPECT_EQ(x.settling_time_s, y.settling_time_s);
    expect_same(x.stick_fraction, y.stick_fraction, "stick_fraction");
    EXPECT_EQ(x.stick_events, y.stick_events);
    expect_same(x.torque_max_Nm, y.torque_max_Nm, "torque_max_Nm");
    expect_same(x.torque_rms_Nm, y.torque_rms_Nm, "torque_rms_Nm");
    expect_same(x.itae, y.itae, "itae");
    expect_same(x.observer_rmse_rad_s, y.observer_rmse_rad_s, "observer_rmse_rad_s");
    EXPECT_EQ(x.suppressed, y.suppressed);
    expect_same(x.reference_rad_s, y.reference_rad_s, "reference_rad_s");
    EXPECT_EQ(x.oscillation_p2p_rad_s, y.oscillation_p2p_rad_s);
    expect_same(x.utr, y.utr, "utr");
    expect_same(x.torque_limited_s, y.torque_limited_s, "torque_limited_s");
}

Metrics awkward_metrics() {
    Metrics m;
    m.ssi = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
    m.p2p_rad_s = 1.0 / 3.0;
    m.overshoot_pct = 5e-324;  // the smallest subnormal
    m.settling_time_s = 12.345678901234567;
    m.stick_fraction = 0.0;
    m.stick_events = 7;
    m.torque_max_Nm = std::numeric_limits<double>::max();
    m.torque_rms_Nm = 9876.54321;
    m.itae = 2.5e-17;
    m.observer_rmse_rad_s = 0.049999999999999996;  // just below the suppression threshold
    m.suppressed = true;
    m.reference_rad_s = 9.32;
    m.oscillation_p2p_rad_s = 0.7;
    m.utr = -0.8679696776706038;
    m.torque_limited_s = 38.002;
    return m;
}

TEST(MapFiles, OutcomeReadsBackExactly) {
    RunOutcome r;
    r.metrics = awkward_metrics();
    expect_same(round_trip(r), r);
}

TEST(MapFiles, NanSsiAndNullSettlingReadBack) {
    // A bit stuck for the whole window: mean speed 0, ssi NaN; never settled, never reached.
    RunOutcome r;
    Metrics m = awkward_metrics();
    m.ssi = std::numeric_limits<double>::quiet_NaN();
    m.utr = std::numeric_limits<double>::quiet_NaN();
    m.suppressed = false;
    m.settling_time_s.reset();
    m.oscillation_p2p_rad_s.reset();
    r.metrics = m;
    const auto j = outcome_to_json(r);
    EXPECT_TRUE(j.at("ssi").is_null());
    EXPECT_TRUE(j.at("settling_time_s").is_null());
    EXPECT_TRUE(j.at("diverged_at_s").is_null());
    const RunOutcome back = round_trip(r);
    expect_same(back, r);
    EXPECT_FALSE(back.suppressed());
}

TEST(MapFiles, DivergedRunReadsBack) {
    RunOutcome r;
    r.diverged_at_s = 1.0 / 300.0;
    r.error = "pid: simulation diverged at t = 0.0033 s (runaway top-drive torque, value 1.98246e+09)";
    const auto j = outcome_to_json(r);
    EXPECT_EQ(j.at("diverged_at_s").get<double>(), 1.0 / 300.0);
    EXPECT_FALSE(j.contains("ssi"));
    const RunOutcome back = round_trip(r);
    expect_same(back, r);
    EXPECT_FALSE(back.suppressed());
}

TEST(MapFiles, RunWithNeitherMetricsNorDivergenceIsRefused) {
    EXPECT_THROW(outcome_from_json(ordered_json::parse(R"({"diverged_at_s": null})")), RuntimeFailure);
    EXPECT_THROW(outcome_from_json(ordered_json::parse(R"({"ssi": 0.1, "diverged_at_s": null})")), std::exception);
}

TEST(MapFiles, ShardsCoverEveryRunOnceInOrder) {
    for (const std::size_t runs : {0u, 1u, 5u, 48u, 4756u})
        for (const std::size_t count : {1u, 2u, 3u, 7u, 16u, 48u, 100u}) {
            SCOPED_TRACE(std::to_string(runs) + " runs in " + std::to_string(count));
            std::size_t next = 0, smallest = runs, largest = 0;
            for (std::size_t i = 0; i < count; ++i) {
                const ShardRange r = shard_range(runs, i, count);
                EXPECT_EQ(r.index, i);
                EXPECT_EQ(r.count, count);
                EXPECT_EQ(r.first, next);  // contiguous: no gap, no overlap
                ASSERT_LE(r.first, r.end);
                next = r.end;
                smallest = std::min(smallest, r.end - r.first);
                largest = std::max(largest, r.end - r.first);
            }
            EXPECT_EQ(next, runs);
            EXPECT_LE(largest - smallest, 1u);
        }
}

TEST(MapFiles, ShardFilesAreNamedByIndexAndCount) {
    EXPECT_EQ(shard_file("out", shard_range(48, 2, 3)), std::filesystem::path("out/shards/shard-0002-of-0003.json"));
    std::set<std::filesystem::path> names;
    for (std::size_t i = 0; i < 12; ++i) names.insert(shard_file("d", shard_range(48, i, 12)));
    EXPECT_EQ(names.size(), 12u);
}

TEST(MapFiles, CsvHeaderHasTheContractColumns) {
    const MapSpec m = load_map(test::fixtures() / "small.json");
    std::vector<RunOutcome> runs(m.run_count());
    for (std::size_t j = 0; j < runs.size(); ++j) {
        Metrics met = awkward_metrics();
        met.suppressed = j % 3 == 0;
        runs[j].metrics = met;
    }
    runs[5] = RunOutcome{};
    runs[5].diverged_at_s = 2.5;
    std::istringstream csv(map_csv(m, runs));
    std::string header, line;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("controller,drive.omega_ref,plant.W_ob,", 0), 0u) << header;
    for (const char* col : {",ssi,", ",utr,", ",suppressed,", ",diverged_at_s"})
        EXPECT_NE(header.find(col), std::string::npos) << col << " in " << header;
    int rows = 0, yes = 0, no = 0;
    while (std::getline(csv, line)) {
        ++rows;
        yes += line.find(",true,") != std::string::npos;
        no += line.find(",false,") != std::string::npos;
    }
    EXPECT_EQ(rows, 48);
    EXPECT_EQ(yes, 16);  // jobs 0, 3, ..., 45
    EXPECT_EQ(no, 32);
}

}  // namespace
}  // namespace stickslip::map
