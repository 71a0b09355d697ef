// The gain search (src/tune) through its public API, on short scenarios and small budgets so
// it runs in seconds: the same output for any thread count, the budget respected, and the
// objective's terms on hand-made metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tune/objective.hpp"
#include "tune/search.hpp"

namespace stickslip::tune {
namespace {

/// A 10 s closed-loop scenario at the paper's plant (short: a search here runs in seconds).
Scenario short_scenario(const char* name, double omega_ref, double W_ob) {
    Scenario s;
    s.name = name;
    s.duration_s = 10.0;
    s.metrics_window_s = 5.0;
    s.drive.omega_ref = omega_ref;
    s.plant.W_ob = W_ob;
    return s;
}

std::vector<Scenario> two_scenarios() {
    return {short_scenario("nominal", 9.32, 97533.0), short_scenario("low-speed", 5.5, 97533.0)};
}

SearchOptions small(int budget, int threads) {
    SearchOptions o;
    o.budget = budget;
    o.threads = threads;
    return o;
}

void expect_same(const SearchResult& a, const SearchResult& b) {
    EXPECT_EQ(a.best_values, b.best_values);
    EXPECT_EQ(a.best.total(), b.best.total());  // bit for bit, not approximately
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.global_evaluations, b.global_evaluations);
    EXPECT_EQ(a.local_evaluations, b.local_evaluations);
    EXPECT_EQ(a.global_suppressed, b.global_suppressed);
    EXPECT_EQ(a.global_suppressed_all, b.global_suppressed_all);
}

TEST(Search, SameResultForAnyThreadCount) {
    const auto scenarios = two_scenarios();
    for (ControllerKind kind : {ControllerKind::Pid, ControllerKind::TfSmc}) {
        const SearchResult one = search_gains(kind, scenarios, small(24, 1));
        for (int threads : {2, 3, 7}) {
            SCOPED_TRACE(std::string(controller_name(kind)) + " threads " + std::to_string(threads));
            expect_same(one, search_gains(kind, scenarios, small(24, threads)));
        }
    }
}

TEST(Search, EvaluateAllGivesTheSameTermsForAnyThreadCount) {
    const auto scenarios = two_scenarios();
    std::vector<ControllerSpec> specs;
    for (double k : {100.0, 637.0, 3000.0, 20000.0, 50.0})
        specs.push_back(make_spec(ControllerKind::Pid, {k, 2 * k, 1.0}));
    const auto one = evaluate_all(specs, scenarios, 1);
    ASSERT_EQ(one.size(), specs.size());
    for (int threads : {2, 4, 16}) {
        const auto many = evaluate_all(specs, scenarios, threads);
        ASSERT_EQ(many.size(), specs.size());
        for (std::size_t i = 0; i < specs.size(); ++i) {
            EXPECT_EQ(many[i].total(), one[i].total()) << "spec " << i << ", threads " << threads;
            ASSERT_EQ(many[i].scenarios.size(), 2u);
            EXPECT_EQ(many[i].scenarios[0].scenario, "nominal");  // scenario order kept
            EXPECT_EQ(many[i].scenarios[1].scenario, "low-speed");
        }
    }
    // ...and the same as one gain set evaluated on its own.
    EXPECT_EQ(evaluate(specs[2], scenarios).total(), one[2].total());
}

TEST(Search, RespectsTheBudget) {
    const auto scenarios = std::vector<Scenario>{short_scenario("nominal", 9.32, 97533.0)};
    for (int budget : {10, 17, 40}) {
        int last_reported = 0, calls = 0;
        SearchOptions o = small(budget, 2);
        o.progress = [&](const Progress& p) {
            EXPECT_LE(p.evaluations, budget);
            EXPECT_GE(p.evaluations, last_reported);  // never counts backwards
            EXPECT_EQ(p.budget, budget);
            last_reported = p.evaluations;
            ++calls;
        };
        const SearchResult r = search_gains(ControllerKind::Smc, scenarios, o);
        SCOPED_TRACE("budget " + std::to_string(budget));
        EXPECT_GT(calls, 0);
        EXPECT_LE(r.evaluations, budget);
        EXPECT_EQ(r.evaluations, r.global_evaluations + r.local_evaluations);
        EXPECT_EQ(r.global_evaluations, static_cast<int>(std::lround(budget * o.global_share)));
        EXPECT_EQ(last_reported, r.evaluations);
        ASSERT_EQ(r.global_suppressed.size(), 1u);
        EXPECT_LE(r.global_suppressed[0], r.global_evaluations);
        // The winner is a point of the search space, snapped to 3 significant digits.
        const auto space = search_space(ControllerKind::Smc);
        ASSERT_EQ(r.best_values.size(), space.size());
        for (std::size_t i = 0; i < space.size(); ++i) {
            EXPECT_GE(r.best_values[i], space[i].low);
            EXPECT_LE(r.best_values[i], space[i].high);
            EXPECT_EQ(r.best_values[i], snap3(r.best_values[i]));
        }
        EXPECT_EQ(spec_values(r.best.spec), r.best_values);
    }
}

TEST(Search, SpecsAndCoordinates) {
    EXPECT_EQ(snap3(0.123456), 0.123);
    EXPECT_EQ(snap3(1234.5), 1230.0);
    EXPECT_EQ(snap3(0.0089149), 0.00891);
    EXPECT_EQ(radical_inverse(1, 2), 0.5);
    EXPECT_EQ(radical_inverse(3, 2), 0.75);
    EXPECT_DOUBLE_EQ(radical_inverse(1, 3), 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(radical_inverse(5, 3), 2.0 / 3.0 + 1.0 / 9.0);
    const ControllerSpec s = make_spec(ControllerKind::TfSmcPid, {0.8, 0.7, 0.3, 70, 1, 3700});
    EXPECT_EQ(s.kind, ControllerKind::TfSmcPid);
    EXPECT_EQ(s.gain("lambda"), 0.8);
    EXPECT_EQ(s.gain("K_d"), 3700.0);
    EXPECT_EQ(s.gain("boundary"), 1.0);  // not searched: the scenario default
    EXPECT_EQ(s.gain("N"), 20.0);
    EXPECT_EQ(spec_values(s), (std::vector<double>{0.8, 0.7, 0.3, 70, 1, 3700}));
    EXPECT_THROW(search_space(ControllerKind::OpenLoop), std::invalid_argument);
}

// ---- the objective's terms ------------------------------------------------------------

Metrics settled() {
    Metrics m;
    m.ssi = 0.01;
    m.suppressed = true;
    m.p2p_rad_s = 0.932;
    m.overshoot_pct = 50.0;
    m.settling_time_s = 10.0;
    m.itae = 932.0;
    m.torque_max_Nm = 20000.0;
    return m;
}

TEST(Objective, EachTermByItsFormula) {
    const Scenario s = short_scenario("nominal", 9.32, 97533.0);  // 10 s long
    const ObjectiveTerms t = score_metrics(settled(), s);
    EXPECT_DOUBLE_EQ(t.stick_slip, 10.0 * 0.01);         // suppressed: only the continuous part
    EXPECT_DOUBLE_EQ(t.settling, 10.0 / 20.0);           // per 20 s
    EXPECT_DOUBLE_EQ(t.overshoot, 50.0 / 100.0);         // per 100 %
    EXPECT_DOUBLE_EQ(t.p2p, 0.932 / 9.32);               // per omega_ref
    EXPECT_DOUBLE_EQ(t.itae, 932.0 / (9.32 * 200.0));    // per omega_ref x 200 s^2
    EXPECT_DOUBLE_EQ(t.torque, 0.0);                     // below 30 kN m
    EXPECT_DOUBLE_EQ(t.diverged, 0.0);
    EXPECT_DOUBLE_EQ(t.total(), 0.1 + 0.5 + 0.5 + 0.1 + 0.5);
}

TEST(Objective, StickSlipTorqueAndNeverSettling) {
    const Scenario s = short_scenario("nominal", 9.32, 97533.0);
    Metrics m = settled();
    m.ssi = 0.3;
    m.suppressed = false;
    EXPECT_DOUBLE_EQ(score_metrics(m, s).stick_slip, 10.0 + 10.0 * 0.3);
    m.ssi = 5.0;  // capped at 2
    EXPECT_DOUBLE_EQ(score_metrics(m, s).stick_slip, 10.0 + 10.0 * 2.0);
    m.ssi = std::nan("");  // a bit that never turns: the worst case, not a free pass
    EXPECT_DOUBLE_EQ(score_metrics(m, s).stick_slip, 10.0 + 10.0 * 2.0);

    m = settled();
    m.settling_time_s = std::nullopt;  // never: the run length
    EXPECT_DOUBLE_EQ(score_metrics(m, s).settling, 10.0 / 20.0);
    m.settling_time_s = 0.0;
    EXPECT_DOUBLE_EQ(score_metrics(m, s).settling, 0.0);

    m = settled();
    m.torque_max_Nm = 33000.0;  // 10 % over the 30 kN m knee: 20 x 0.1
    EXPECT_NEAR(score_metrics(m, s).torque, 2.0, 1e-12);
    m.torque_max_Nm = 30000.0;
    EXPECT_DOUBLE_EQ(score_metrics(m, s).torque, 0.0);

    const ObjectiveTerms d = score_diverged();
    EXPECT_DOUBLE_EQ(d.diverged, 1000.0);
    EXPECT_DOUBLE_EQ(d.total(), 1000.0);
}

TEST(Objective, WeightsScaleTheirTermsAndSumsAddUp) {
    const Scenario s = short_scenario("nominal", 9.32, 97533.0);
    ObjectiveWeights w;
    w.p2p = 3.0;
    w.overshoot_scale_pct = 50.0;
    const ObjectiveTerms t = score_metrics(settled(), s, w);
    EXPECT_DOUBLE_EQ(t.p2p, 3.0 * 0.1);
    EXPECT_DOUBLE_EQ(t.overshoot, 1.0);
    ObjectiveTerms sum;
    sum += t;
    sum += score_diverged();
    EXPECT_DOUBLE_EQ(sum.total(), t.total() + 1000.0);
    EXPECT_DOUBLE_EQ(sum.p2p, t.p2p);
}

TEST(Objective, EvaluationSumsTheScenariosInOrder) {
    const auto scenarios = two_scenarios();
    const Evaluation e = evaluate(make_spec(ControllerKind::Pid, {637, 1880, 1}), scenarios);
    ASSERT_EQ(e.scenarios.size(), 2u);
    ObjectiveTerms sum;
    for (const ScenarioScore& part : e.scenarios) {
        ASSERT_TRUE(part.metrics);
        EXPECT_TRUE(part.error.empty());
        // Each part is exactly score_metrics of its own metrics.
        const Scenario& sc = part.scenario == "nominal" ? scenarios[0] : scenarios[1];
        EXPECT_EQ(part.terms.total(), score_metrics(*part.metrics, sc).total());
        sum += part.terms;
    }
    EXPECT_EQ(e.total(), sum.total());
}

}  // namespace
}  // namespace stickslip::tune
