#pragma once
// Fixed-step RK4 that resolves the Karnopp stick/slip switching inside a step: the step is
// cut at the located switching instant, the mode changes there, and the rest is integrated
// in the new mode. A bit that decelerates into the Karnopp band therefore sticks (or
// reverses, if |T_eb| >= T_sb) at the right time instead of chattering around zero.
#include "sim/dynamics.hpp"

namespace stickslip {

class HybridStepper {
public:
    explicit HybridStepper(const Dynamics& dynamics) : dyn_(dynamics) {}

    /// Puts a state on a consistent branch at t (used once at the start of a run).
    BitMode initial_mode(double t, State& x) const;

    /// Advances x from t by h, switching the mode where needed. Returns stick entries.
    int step(double t, double h, State& x, BitMode& mode) const;

private:
    State rk4(double t, double h, const State& x, const BitMode& mode) const;
    bool switches(const State& x, const BitMode& mode) const;
    /// Applies the switch at x: returns 1 if the bit entered stick.
    int switch_mode(double t, State& x, BitMode& mode) const;

    const Dynamics& dyn_;
};

}  // namespace stickslip
