// Natural frequencies of the linearised chain against textbook results, and the RK4 step
// limit against the eigenvalues of the full first-order system.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "plants/string/drill_string.hpp"
#include "sim/modes.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

using testing::five_inch;

TEST(Modes, FixedFreePipeMatchesTheWaveEquation) {
    // f_n = (2n - 1) c / (4 L): 0.2649, 0.7946, 1.3243 Hz for 3000 m (docs/model.md §8).
    const double L = 3000.0, c = wave_speed(PipeMaterial{});
    const double expected[] = {0.2649, 0.7946, 1.3243};
    for (int n = 1; n <= 3; ++n) EXPECT_NEAR((2 * n - 1) * c / (4 * L), expected[n - 1], 5e-5);
    // The lumped chain's error is about x²/6 with x = (2n-1)π/(4N), growing with n:
    // mode 3 is 0.641 % low at N = 20 and 0.103 % at N = 50.
    struct Case { int elements; double tolerance[3]; };
    for (const Case& k : {Case{20, {0.006, 0.006, 0.0065}}, Case{50, {0.001, 0.001, 0.00105}}}) {
        SCOPED_TRACE(k.elements);
        const auto omega = natural_frequencies(build_chain(five_inch(L, k.elements, 0.0), PlantParams{}), TopEnd::Clamped);
        ASSERT_EQ(omega.size(), static_cast<std::size_t>(k.elements));
        for (int n = 1; n <= 3; ++n) {
            const double exact = (2 * n - 1) * c / (4 * L), f = omega[static_cast<std::size_t>(n - 1)] / (2 * std::numbers::pi);
            EXPECT_LT(std::abs(f / exact - 1.0), k.tolerance[n - 1]) << "mode " << n << ": " << f << " Hz";
            EXPECT_LT(f, exact);  // a lumped mass chain is softer than the pipe
        }
    }
}

TEST(Modes, FixedFreeChainMatchesItsClosedForm) {
    // N equal masses m (half at the free end) on springs k, clamped at one end:
    // ω_n = 2 √(k/m) sin((2n-1)π/(4N)) exactly.
    const int N = 20;
    const TorsionalChain chain = build_chain(five_inch(3000.0, N, 0.0), PlantParams{});
    const double k = chain.stiffness[0], m = chain.inertia[1];
    const auto omega = natural_frequencies(chain, TopEnd::Clamped);
    for (int n = 1; n <= N; ++n)
        EXPECT_NEAR(omega[static_cast<std::size_t>(n - 1)] / (2 * std::sqrt(k / m) * std::sin((2 * n - 1) * std::numbers::pi / (4 * N))),
                    1.0, 1e-12)
            << "mode " << n;
}

TEST(Modes, TwoMassPlantHasOneElasticMode) {
    const PlantParams p;  // Table 1
    const TorsionalChain chain = two_mass_chain(p);
    const auto clamped = natural_frequencies(chain, TopEnd::Clamped);
    const auto free = natural_frequencies(chain, TopEnd::Free);
    ASSERT_EQ(clamped.size(), 1u);
    ASSERT_EQ(free.size(), 1u);
    EXPECT_NEAR(clamped[0], std::sqrt(p.k / p.J_b), 1e-12);
    EXPECT_NEAR(free[0], std::sqrt(p.k * (1.0 / p.J_r + 1.0 / p.J_b)), 1e-12);
}

TEST(Modes, PaperEquivalentStringLowestModeIsTheTwoMassModes) {
    // 1991.5 m of 5" pipe with a 312.1 kg m² BHA: k = 473 N m/rad, J_b = 374 kg m² (docs/model.md §8).
    const PlantParams table1;
    const StringParams s = five_inch(1991.5, 20, 312.1);
    const PlantParams equivalent = equivalent_two_mass(s, table1);
    EXPECT_NEAR(equivalent.k, 473.0, 0.5);
    EXPECT_NEAR(equivalent.J_b, 374.0, 0.5);
    const double two_mass = natural_frequencies(two_mass_chain(table1), TopEnd::Free)[0];
    const auto string = natural_frequencies(build_chain(s, table1), TopEnd::Free);
    EXPECT_LT(std::abs(string[0] / two_mass - 1.0), 0.01) << string[0] << " vs " << two_mass << " rad/s";
    // The next one is what the two-mass model leaves out: more than four times higher.
    EXPECT_GT(string[1], 4.0 * two_mass);
}

TEST(Modes, HighestModeIsAboutTwiceTheWaveSpeedOverTheElementLength) {
    StringParams s = five_inch(3000.0, 50, 300.0);
    s.c_string = 0.0;
    const StepLimit limit = rk4_step_limit(build_chain(s, PlantParams{}));
    const double l = 3000.0 / 50;
    EXPECT_NEAR(limit.omega_max_rad_s / (2 * wave_speed(s.material) / l), 1.0, 0.01);
}

TEST(Modes, StepLimitsHighestModeIsTheLastNaturalFrequency) {
    // Bisection (step limit) and the full QR sweep (natural frequencies) agree.
    for (int n : {1, 2, 20, 400}) {
        const TorsionalChain chain = build_chain(five_inch(3000.0, n, 312.1), PlantParams{});
        EXPECT_NEAR(rk4_step_limit(chain).omega_max_rad_s / natural_frequencies(chain, TopEnd::Free).back(), 1.0, 1e-9) << n;
    }
}

TEST(Modes, Rk4AmplificationIsOneOnTheStabilityBoundary) {
    EXPECT_DOUBLE_EQ(rk4_amplification(0.0, 0.0), 1.0);
    EXPECT_NEAR(rk4_amplification(0.0, 2.0 * std::sqrt(2.0)), 1.0, 1e-12);  // imaginary axis ends at 2√2
    EXPECT_LT(rk4_amplification(-2.78, 0.0), 1.0);                          // real axis ends at -2.7853
    EXPECT_GT(rk4_amplification(-2.79, 0.0), 1.0);
}

/// Eigenvalues of the first-order system x' = [0 I; -M⁻¹K -M⁻¹D] x of the chain.
Eigen::VectorXcd system_eigenvalues(const TorsionalChain& chain) {
    const int n = static_cast<int>(chain.inertia.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), D = Eigen::MatrixXd::Zero(n, n);
    for (int e = 0; e < n - 1; ++e)
        for (auto [m, v] : {std::pair{&K, chain.stiffness[e]}, std::pair{&D, chain.damping[e]}}) {
            (*m)(e, e) += v, (*m)(e + 1, e + 1) += v, (*m)(e, e + 1) -= v, (*m)(e + 1, e) -= v;
        }
    for (int i = 0; i < n; ++i) D(i, i) += chain.drag[i];
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    for (int i = 0; i < n; ++i) {
        A.bottomLeftCorner(n, n).row(i) = -K.row(i) / chain.inertia[i];
        A.bottomRightCorner(n, n).row(i) = -D.row(i) / chain.inertia[i];
    }
    return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
}

double worst_amplification(const Eigen::VectorXcd& lambda, double dt) {
    double worst = 0.0;
    for (const auto& l : lambda) worst = std::max(worst, rk4_amplification(l.real() * dt, l.imag() * dt));
    return worst;
}

TEST(Modes, StepLimitIsStableOnEveryEigenvalueAndNotFarFromTheTrueLimit) {
    struct Case { const char* what; double L; int n; double c_string, c_mud; };
    for (const Case& k : {Case{"paper-equivalent", 1991.5, 20, 23.2, 0.0}, Case{"3000 m, mud", 3000.0, 40, 23.2, 0.5},
                          Case{"undamped pipe", 3000.0, 30, 0.0, 0.0}, Case{"stiff damping", 1000.0, 100, 200.0, 0.0}}) {
        SCOPED_TRACE(k.what);
        StringParams s = five_inch(k.L, k.n, 312.1);
        s.c_string = k.c_string;
        s.c_mud_per_m = k.c_mud;
        const TorsionalChain chain = build_chain(s, PlantParams{});
        const StepLimit limit = rk4_step_limit(chain);
        const Eigen::VectorXcd lambda = system_eigenvalues(chain);
        EXPECT_LE(worst_amplification(lambda, limit.max_stable_dt_s), 1.0 + 1e-9);
        // The bound is sufficient, not necessary; it must not waste more than a quarter.
        EXPECT_GT(worst_amplification(lambda, 1.25 * limit.max_stable_dt_s), 1.0) << limit.max_stable_dt_s;
    }
}

}  // namespace
}  // namespace stickslip
