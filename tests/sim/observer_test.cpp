// Observer: gains from the damping-optimum polynomial; poles are its roots.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <complex>

#include "sim/observer_design.hpp"

namespace stickslip {
namespace {

std::vector<std::complex<double>> roots(const std::array<double, 4>& c) {
    Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
    companion.block<3, 3>(1, 0) = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 4; ++i) companion(i, 3) = -c[i];
    const Eigen::EigenSolver<Eigen::Matrix4d> eig(companion, false);
    std::vector<std::complex<double>> r;
    for (int i = 0; i < 4; ++i) r.push_back(eig.eigenvalues()(i));
    std::sort(r.begin(), r.end(), [](auto a, auto b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
    return r;
}

TEST(Observer, DefaultTargetIsSpecPolynomial) {
    const auto c = damping_optimum_polynomial(ObserverParams{});
    EXPECT_NEAR(c[3], 40.0, 1e-9);
    EXPECT_NEAR(c[2], 800.0, 1e-9);
    EXPECT_NEAR(c[1], 8000.0, 1e-8);
    EXPECT_NEAR(c[0], 40000.0, 1e-7);
}

TEST(Observer, GainsPlaceTheCharacteristicPolynomial) {
    const PlantParams p;
    for (const ObserverParams o : {ObserverParams{}, ObserverParams{0.4, 0.6, 0.5, 0.3}}) {
        const ObserverDesign d = design_observer(p, o);
        Eigen::Matrix4d closed = observer_model(p);
        for (int i = 0; i < 4; ++i) closed(i, 0) -= d.gains[i];
        const auto actual = characteristic_polynomial(closed);
        const auto target = damping_optimum_polynomial(o);
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i] / target[i], 1.0, 1e-10) << "coefficient " << i;
    }
}

TEST(Observer, PolesAreTheDampingOptimumRoots) {
    const PlantParams p;
    // Default: (s² + 20 s + 200)², a double pair at -10 ± 10j (double roots: ~sqrt(eps) accuracy).
    const ObserverDesign d = design_observer(p, ObserverParams{});
    ASSERT_EQ(d.poles.size(), 4u);
    for (const auto& pole : d.poles) {
        EXPECT_NEAR(pole.real(), -10.0, 1e-3);
        EXPECT_NEAR(std::abs(pole.imag()), 10.0, 1e-3);
    }
    // Distinct roots: agree to near machine precision.
    const ObserverParams o{0.4, 0.6, 0.5, 0.3};
    const auto expected = roots(damping_optimum_polynomial(o));
    const auto poles = design_observer(p, o).poles;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(std::abs(poles[i] - expected[i]), 0.0, 1e-8) << i;
}

TEST(Observer, EstimateConvergesToTheTruthWhileSlipping) {
    const PlantParams p;
    const ObserverDesign d = design_observer(p, ObserverParams{});
    // Truth: a steady slip. Observer starts at zero and must reach it (error poles at |14| 1/s).
    const double w = 9.0, friction = kinetic_friction(p, w), twist = (p.c_b * w + friction) / p.k;
    const double torque = p.c_r * w + p.k * twist;
    ObserverEstimate x;
    const double h = 1e-3;
    for (int i = 0; i < 5000; ++i) {
        const ObserverEstimate r = observer_rates(p, d.gains, x, w, torque);
        x.omega_r += h * r.omega_r; x.omega_b += h * r.omega_b; x.twist += h * r.twist; x.friction += h * r.friction;
    }
    EXPECT_NEAR(x.omega_b, w, 1e-6);
    EXPECT_NEAR(x.friction, friction, 1e-3);
}

}  // namespace
}  // namespace stickslip
