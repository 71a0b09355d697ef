// Issue 30, the pages: one number format, the table's peaks on the plot, one colour scale of
// the string torque for the cover and every video.
#include <gtest/gtest.h>

#include <cmath>

#include "render/frame.hpp"
#include "report/pages_detail.hpp"
#include "report/report_spec.hpp"
#include "report/runs.hpp"
#include "report/video_view.hpp"
#include "report_test_util.hpp"

namespace stickslip::report {
namespace {

const std::string kNumbersMinus = "\xE2\x88\x92";

TEST(PageNumbers, ThreeSignificantFiguresAndGainsInENotation) {
    EXPECT_EQ(sig(0.5453), "0.545");
    EXPECT_EQ(sig(-67114419.0), kNumbersMinus + "6.71e7");  // the observer's K_4
    EXPECT_EQ(sig(26562.0), "2.66e4");
    EXPECT_EQ(sig(39.593), "39.6");
    EXPECT_EQ(sig(-2244.7), kNumbersMinus + "2245");  // the whole part is never rounded away
    EXPECT_EQ(sig(9.32), "9.32");
    EXPECT_EQ(sig(9.996), "10.0");             // the rounded value sets the decimals
    EXPECT_EQ(sig(0.0019123), "0.00191");
    EXPECT_EQ(sig(8.66e-5), "8.66e" + kNumbersMinus + "5");
    EXPECT_EQ(sig(0.0), "0");
    EXPECT_EQ(sig(std::nan("")), "\xE2\x80\x94");
    EXPECT_EQ(sig_trimmed(0.25), "0.25");
    EXPECT_EQ(sig_trimmed(4.0), "4");
    EXPECT_EQ(sig_trimmed(2.0e5), "2e5");
    EXPECT_EQ(sig_decimals(29.99), 1);  // 29.99 kN m to three figures: 30.0
    EXPECT_EQ(sig_decimals(0.045), 4);
    EXPECT_EQ(sig_decimals(466.2), 0);
    EXPECT_EQ(sig_decimals(0.0), 0);
}

struct NumbersFixture {
    ReportSpec spec;
    std::vector<ScenarioRuns> runs;
};

const NumbersFixture& numbers_fixture() {
    static const NumbersFixture* f = [] {
        auto* x = new NumbersFixture;
        x->spec = load_report(test::fixtures() / "golden" / "report.json");
        x->runs = simulate_report(x->spec);
        return x;
    }();
    return *f;
}

const ScenarioRuns& numbers_scenario(const std::string& name) {
    for (const ScenarioRuns& r : numbers_fixture().runs)
        if (r.scenario().name == name) return r;
    throw std::runtime_error("no scenario " + name);
}

// Each table cell has three figures: a column spans decades (on the string pages SSI 1.05
// beside 0.000196), and one count of decimals per column showed the small ones as "0.00".
TEST(PageNumbers, TableCellsShowThreeFigures) {
    for (const ScenarioRuns& r : numbers_fixture().runs)
        for (const RunResult& run : r.runs)
            for (const detail::ShownMetric& col : detail::metric_columns()) {
                const std::string text = detail::metric_text(run.metrics, col);
                const double v = detail::metric_value(run.metrics, col) / col.scale;
                if (col.metric->kind != MetricKind::Real || !std::isfinite(v) || v == 0) continue;
                std::string digits;
                for (char ch : text.substr(0, text.find('e')))
                    if (ch >= '0' && ch <= '9') digits += ch;
                digits.erase(0, digits.find_first_not_of('0'));
                EXPECT_GE(digits.size(), 3u) << col.header << " " << text;
                if (std::abs(v) < 100) EXPECT_EQ(digits.size(), 3u) << col.header << " " << text;
            }
    EXPECT_EQ(sig_round(0.00019649), 0.000196);
    EXPECT_EQ(sig_round(29.99), 30.0);
}

// The table's peak |T_m| is over the whole run, t = 0 included; the plot marks each run's peak
// at the trace sample where it is. TF-SMC-PID's comes from the step at t = 0 (it was drawn on
// the y axis, unseen, while the visible curve peaked near 23 kN m).
TEST(PageNumbers, TorquePlotMarksTheTablesPeaks) {
    const ScenarioRuns& r = numbers_scenario("nominal");
    const std::vector<detail::TorquePeak> peaks = detail::torque_peaks(r);
    ASSERT_EQ(peaks.size(), r.runs.size());
    bool spike_at_start = false;
    for (std::size_t i = 0; i < peaks.size(); ++i) {
        const RunResult& run = r.runs[i];
        EXPECT_EQ(peaks[i].controller, run.controller);
        // The mark's value is the table's (what the cell shows, and within 0.5 %).
        EXPECT_NEAR(std::abs(peaks[i].torque_Nm), run.metrics.torque_max_Nm, 0.005 * run.metrics.torque_max_Nm)
            << detail::display_name(run.controller);
        if (run.controller == ControllerKind::TfSmcPid) spike_at_start = peaks[i].t_s < 0.05;
    }
    EXPECT_TRUE(spike_at_start) << "the fixture's TF-SMC-PID peak is no longer the t = 0 step: revisit the test";
}

// One string-torque colour scale: the cover's (every run of the report) is every video's.
TEST(PageNumbers, VideosUseTheCoversStringTorqueScale) {
    const NiceAxis cover = string_torque_scale(numbers_fixture().runs);
    int own_scale_differs = 0;
    for (const ScenarioRuns& r : numbers_fixture().runs) {
        const VideoView v(numbers_fixture().spec.video, r, cover);
        const render::FrameScales s = render::frame_scales(v.view());
        EXPECT_DOUBLE_EQ(s.string_torque.min, cover.min) << r.scenario().name;
        EXPECT_DOUBLE_EQ(s.string_torque.max, cover.max) << r.scenario().name;
        // Left to itself a closed-loop view scales to its own runs (0-15 kN m against the cover's 0-30).
        own_scale_differs += render::frame_scales(VideoView(numbers_fixture().spec.video, r).view()).string_torque.max != cover.max;
    }
    EXPECT_GE(own_scale_differs, 1) << "the fixture no longer tells the scales apart";
}

}  // namespace
}  // namespace stickslip::report
