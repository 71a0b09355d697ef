#include "sim/observer.hpp"

#include "sim/observer_design.hpp"

#include <algorithm>

namespace stickslip {

Eigen::Matrix4d observer_model(const PlantParams& p) {
    Eigen::Matrix4d a;
    a << -(p.c + p.c_r) / p.J_r, p.c / p.J_r, -p.k / p.J_r, 0.0,
         p.c / p.J_b, -(p.c + p.c_b) / p.J_b, p.k / p.J_b, -1.0 / p.J_b,
         1.0, -1.0, 0.0, 0.0,
         0.0, 0.0, 0.0, 0.0;
    return a;
}

std::array<double, 4> characteristic_polynomial(const Eigen::Matrix4d& m) {
    // Faddeev-LeVerrier: exact in exact arithmetic, no root finding.
    std::array<double, 5> c{};
    c[4] = 1.0;
    Eigen::Matrix4d mk = Eigen::Matrix4d::Zero();
    for (int k = 1; k <= 4; ++k) {
        mk = m * mk + c[5 - k] * Eigen::Matrix4d::Identity();
        c[4 - k] = -(m * mk).trace() / k;
    }
    return {c[0], c[1], c[2], c[3]};
}

std::array<double, 4> damping_optimum_polynomial(const ObserverParams& o) {
    const double te = o.T_e;
    const double a4 = o.D_4 * o.D_3 * o.D_3 * o.D_2 * o.D_2 * o.D_2 * te * te * te * te;
    const double a3 = o.D_3 * o.D_2 * o.D_2 * te * te * te;
    const double a2 = o.D_2 * te * te;
    const double a1 = te;
    return {1.0 / a4, a1 / a4, a2 / a4, a3 / a4};
}

ObserverDesign design_observer(const PlantParams& plant, const ObserverParams& observer) {
    const Eigen::Matrix4d a = observer_model(plant);
    // The coefficients of det(sI - (A - K C)) are affine in K: probe with K = 0 and K = e_i.
    auto closed = [&](const Eigen::Vector4d& k) {
        Eigen::Matrix4d m = a;
        m.col(0) -= k;
        return characteristic_polynomial(m);
    };
    const auto base = closed(Eigen::Vector4d::Zero());
    Eigen::Matrix4d sensitivity;
    for (int i = 0; i < 4; ++i) {
        const auto probe = closed(Eigen::Vector4d::Unit(i));
        for (int j = 0; j < 4; ++j) sensitivity(j, i) = probe[j] - base[j];
    }
    const auto target = damping_optimum_polynomial(observer);
    Eigen::Vector4d rhs;
    for (int j = 0; j < 4; ++j) rhs(j) = target[j] - base[j];
    const Eigen::Vector4d k = sensitivity.fullPivLu().solve(rhs);

    ObserverDesign design;
    for (int i = 0; i < 4; ++i) design.gains[i] = k(i);
    Eigen::Matrix4d closed_loop = a;
    closed_loop.col(0) -= k;
    const Eigen::EigenSolver<Eigen::Matrix4d> eig(closed_loop, false);
    for (int i = 0; i < 4; ++i) design.poles.push_back(eig.eigenvalues()(i));
    std::sort(design.poles.begin(), design.poles.end(), [](auto x, auto y) {
        return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
    });
    return design;
}

}  // namespace stickslip
