// docs/model.md §6 metric definitions on synthetic signals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/metrics.hpp"

namespace stickslip {
namespace {

// 10 s at 100 Hz: value(t) for the bit, constant torque, observer offset.
MetricSeries series(double (*bit)(double), double torque = 5.0, double observer_offset = 0.0) {
    MetricSeries s;
    s.dt_s = 0.01;
    for (int i = 0; i <= 1000; ++i) {
        const double t = i * s.dt_s;
        s.omega_b.push_back(bit(t));
        s.top_torque.push_back(torque);
        s.omega_b_hat.push_back(bit(t) + observer_offset);
    }
    return s;
}

TEST(Metrics, SeverityAndPeakToPeakOverTheWindow) {
    const auto s = series([](double t) { return t < 5.0 ? 0.0 : 10.0 + std::sin(2.0 * std::numbers::pi * t); });
    const Metrics m = compute_metrics(s, 10.0, 401, 1e-3);  // window: last 4 s
    EXPECT_NEAR(m.p2p_rad_s, 2.0, 1e-6);
    EXPECT_NEAR(m.ssi, 2.0 / (2.0 * 10.0), 1e-4);
    EXPECT_FALSE(m.suppressed);
    EXPECT_EQ(m.stick_fraction, 0.0);
}

TEST(Metrics, SuppressedBelowFivePercentSeverity) {
    const auto s = series([](double t) { return 10.0 + 0.4 * std::sin(2.0 * std::numbers::pi * t); });
    EXPECT_TRUE(compute_metrics(s, 10.0, 401, 1e-3).suppressed);  // ssi = 0.8 / 20 = 0.04
}

TEST(Metrics, OvershootAndSettling) {
    // Rises to 12 at t = 1 s, settles inside 10 ± 0.5 from t = 3 s on.
    const auto s = series([](double t) { return t < 1.0 ? 0.0 : (t < 3.0 ? 12.0 : 10.2); });
    const Metrics m = compute_metrics(s, 10.0, 401, 1e-3);
    EXPECT_NEAR(m.overshoot_pct, 20.0, 1e-9);
    ASSERT_TRUE(m.settling_time_s.has_value());
    EXPECT_NEAR(*m.settling_time_s, 3.0, 1e-9);
}

TEST(Metrics, NeverSettledIsNull) {
    const auto s = series([](double t) { return t < 9.995 ? 10.0 : 20.0; });
    EXPECT_FALSE(compute_metrics(s, 10.0, 401, 1e-3).settling_time_s.has_value());
}

TEST(Metrics, StickFractionAndEvents) {
    // Three stick phases, each 0.5 s of every 2 s; the window covers the last 4 s (two of them).
    const auto s = series([](double t) { return std::fmod(t, 2.0) < 1.5 || t < 2.0 ? 8.0 : 0.0; });
    const Metrics m = compute_metrics(s, 8.0, 400, 1e-3);
    EXPECT_EQ(m.stick_events, 4);  // at t = 3.5, 5.5, 7.5, 9.5
    EXPECT_NEAR(m.stick_fraction, 0.25, 0.01);
}

TEST(Metrics, TorqueItaeAndObserverError) {
    const auto s = series([](double) { return 9.0; }, -7.0, 0.5);
    const Metrics m = compute_metrics(s, 10.0, 401, 1e-3);
    EXPECT_DOUBLE_EQ(m.torque_max_Nm, 7.0);
    EXPECT_NEAR(m.torque_rms_Nm, 7.0, 1e-12);
    EXPECT_NEAR(m.observer_rmse_rad_s, 0.5, 1e-12);
    EXPECT_NEAR(m.itae, 10.0 * 10.0 / 2.0, 0.06);  // ∫ t * 1 dt over 10 s (rectangle rule)
}

TEST(Metrics, OpenLoopUsesTheWindowMeanAsReference) {
    const auto s = series([](double t) { return 6.0 + std::sin(2.0 * std::numbers::pi * t); });
    const Metrics m = compute_metrics(s, std::nullopt, 401, 1e-3);
    EXPECT_NEAR(m.reference_rad_s, 6.0, 0.01);
    EXPECT_NEAR(m.overshoot_pct, 100.0 / 6.0, 0.2);
}

TEST(Metrics, BitThatNeverTurnsHasUndefinedSeverity) {
    const auto s = series([](double) { return 0.0; });
    const Metrics m = compute_metrics(s, 5.0, 401, 1e-3);
    EXPECT_TRUE(std::isnan(m.ssi));
    EXPECT_FALSE(m.suppressed);
    EXPECT_EQ(m.stick_fraction, 1.0);
}

}  // namespace
}  // namespace stickslip

namespace stickslip {
namespace {

// 30 s at 100 Hz: reaches the reference at t = 2 s, swings ±3 until t = 8 s, then ±0.5.
MetricSeries long_series(double (*bit)(double)) {
    MetricSeries s;
    s.dt_s = 0.01;
    for (int i = 0; i <= 3000; ++i) {
        s.omega_b.push_back(bit(i * s.dt_s));
        s.top_torque.push_back(1.0);
        s.omega_b_hat.push_back(bit(i * s.dt_s));
    }
    return s;
}

TEST(Metrics, OscillationPeakToPeakSpansTwentySecondsFromFirstReachingTheReference) {
    const auto s = long_series([](double t) {
        if (t < 2.0) return 5.0 * t;                                   // rises to 10 at t = 2
        return 10.0 + (t < 8.0 ? 3.0 : 0.5) * std::sin(2.0 * std::numbers::pi * t);  // swing shrinks at 8 s
    });
    const Metrics m = compute_metrics(s, 10.0, 501, 1e-3);
    ASSERT_TRUE(m.oscillation_p2p_rad_s.has_value());
    EXPECT_NEAR(*m.oscillation_p2p_rad_s, 6.0, 1e-3);  // the ±3 swing lies in [2, 22] s
    EXPECT_NEAR(m.p2p_rad_s, 1.0, 1e-3);               // the residual, last 5 s
}

TEST(Metrics, OscillationPeakToPeakExcludesWhatComesAfterItsSpan) {
    const auto s = long_series([](double t) { return t < 1.0 ? 10.0 * t : (t < 23.0 ? 10.0 : 14.0); });
    const Metrics m = compute_metrics(s, 10.0, 501, 1e-3);
    ASSERT_TRUE(m.oscillation_p2p_rad_s.has_value());
    EXPECT_NEAR(*m.oscillation_p2p_rad_s, 0.0, 1e-12);  // the jump at 23 s is after [1, 21] s
}

TEST(Metrics, OscillationPeakToPeakIsNullWhenTheReferenceIsNeverReached) {
    const auto s = long_series([](double t) { return 0.3 * t; });  // at most 9 rad/s
    EXPECT_FALSE(compute_metrics(s, 10.0, 501, 1e-3).oscillation_p2p_rad_s.has_value());
}

TEST(Metrics, StreamingAccumulatorEqualsTheSeries) {
    const auto s = long_series([](double t) { return 10.0 + std::sin(t) * std::exp(-0.1 * t); });
    MetricAccumulator acc(s.dt_s, s.omega_b.size(), std::nullopt, 501, 1e-3);
    for (std::size_t i = 0; i < s.omega_b.size(); ++i) acc.add(s.omega_b[i], s.top_torque[i], s.omega_b_hat[i]);
    const Metrics a = acc.finish(), b = compute_metrics(s, std::nullopt, 501, 1e-3);
    EXPECT_EQ(a.itae, b.itae);
    EXPECT_EQ(a.reference_rad_s, b.reference_rad_s);
    EXPECT_EQ(a.settling_time_s, b.settling_time_s);
}

}  // namespace
}  // namespace stickslip
