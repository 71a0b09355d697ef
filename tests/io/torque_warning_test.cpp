// The top-drive torque warning of `stickslip simulate` (issue 18): no limit and a peak no
// top drive gives, or a limit that held the drive for a long share of the run.
#include <gtest/gtest.h>

#include "io/metrics_table.hpp"

namespace stickslip {
namespace {

RunResult run_with(double peak_Nm, double limited_s) {
    RunResult r;
    r.controller = ControllerKind::Pid;
    r.metrics.torque_max_Nm = peak_Nm;
    r.metrics.torque_limited_s = limited_s;
    return r;
}

TEST(TorqueWarning, NoLimitAndAnImplausiblePeak) {
    Scenario s;
    s.name = "string-nominal";
    s.duration_s = 60.0;
    EXPECT_EQ(torque_warning(s, run_with(70e3, 0.0)), "");  // a big top drive gives 70 kN m
    const std::string w = torque_warning(s, run_with(276e3, 0.0));
    EXPECT_NE(w.find("pid on string-nominal asks the top drive for 276 kN m"), std::string::npos) << w;
    EXPECT_NE(w.find("no torque limit"), std::string::npos) << w;
    EXPECT_NE(w.find("torque_limit_Nm"), std::string::npos) << w;
    EXPECT_EQ(w.find('\n'), std::string::npos);
}

TEST(TorqueWarning, ALimitHeldForMoreThanATenthOfTheRun) {
    Scenario s;
    s.name = "string-drilling-3000m-nominal";
    s.duration_s = 100.0;
    s.torque_limit_Nm = 50e3;
    EXPECT_EQ(torque_warning(s, run_with(50e3, 10.0)), "");  // a tenth: a start-up may do that
    const std::string w = torque_warning(s, run_with(50e3, 42.5));
    EXPECT_NE(w.find("50 kN m limit for 42.5 s of 100 s"), std::string::npos) << w;
}

}  // namespace
}  // namespace stickslip
