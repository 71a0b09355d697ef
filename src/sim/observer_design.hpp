#pragma once
// The observer's design in matrix form (docs/model.md §2): its model matrix and the
// characteristic polynomial design_observer() matches to the damping optimum.
#include <array>

#include <Eigen/Dense>

#include "sim/observer.hpp"

namespace stickslip {

/// Observer model A (4x4) of the extended state; C = [1 0 0 0], B = [1/J_r 0 0 0].
Eigen::Matrix4d observer_model(const PlantParams& p);

/// Coefficients c0..c3 of the monic characteristic polynomial s^4 + c3 s^3 + ... + c0 of m.
std::array<double, 4> characteristic_polynomial(const Eigen::Matrix4d& m);

}  // namespace stickslip
