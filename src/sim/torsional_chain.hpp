#pragma once
// The linearised torsional chain of a plant (docs/model.md §8): what its modes, its RK4 step
// limit and the drawn string's node depths are computed from. A string plant builds it from
// pipe geometry; the two-mass plant is its one-element case.
#include <vector>

namespace stickslip {

/// A lumped chain: node 0 is the top drive, node N the bit (with the BHA); element i
/// (1..N, stored at [i-1]) joins nodes i-1 and i.
struct TorsionalChain {
    std::vector<double> inertia;    ///< J_i of the N+1 nodes (top drive and BHA included), kg m²
    std::vector<double> stiffness;  ///< k_i of the N elements, N m/rad
    std::vector<double> damping;    ///< d_i of the N elements (internal damping), N m s/rad
    std::vector<double> drag;       ///< viscous drag of each node to ground: c_r at node 0, mud, c_b at node N, N m s/rad
    std::vector<double> depth_m;    ///< depth of each node below the top drive, m
    std::vector<double> impedance;  ///< ζ of the pipe in each element, N m s/rad
    int elements() const { return static_cast<int>(stiffness.size()); }
};

}  // namespace stickslip
