#pragma once
// Fixed-step RK4 that resolves the Karnopp stick/slip switching inside a step: the step is
// cut at the located switching instant, the mode changes there, and the rest is integrated
// in the new mode. A bit that decelerates into the Karnopp band therefore sticks (or
// reverses, if |T_eb| >= T_sb) at the right time instead of chattering around zero.
//
// The plant is a template parameter (odeint's way: the state type is the model's own), so
// the two-mass model keeps its fixed-size array and the N-element string a runtime-sized
// vector, both without virtual calls in the inner loop. A model provides:
//   State (an array or vector of doubles), rates(t, x, mode, dx), resisted(x) (the torque
//   on the bit besides friction, T_eb), bit_speed(x), stop_bit(x) (zeroes the bit speed,
//   booking its kinetic energy as lost), breakaway(t) (it follows a weight-on-bit schedule)
//   and stick_band().
#include "sim/dynamics.hpp"
#include "sim/string_dynamics.hpp"

namespace stickslip {

template <class Model>
class BasicHybridStepper {
public:
    using State = typename Model::State;
    explicit BasicHybridStepper(const Model& model) : dyn_(model) {}

    /// Puts a state on a consistent branch at t (used once at the start of a run).
    BitMode initial_mode(double t, State& x) const;

    /// Advances x from t by h, switching the mode where needed. Returns stick entries.
    int step(double t, double h, State& x, BitMode& mode) const;

private:
    void rk4(double t, double h, const State& x, const BitMode& mode, State& out) const;
    bool switches(double t, const State& x, const BitMode& mode) const;
    /// Applies the switch at (t, x): returns 1 if the bit entered stick.
    int switch_mode(double t, State& x, BitMode& mode) const;

    const Model& dyn_;
    // Scratch for rk4 and the bisection, kept so a vector state allocates once per run.
    mutable State k1_, k2_, k3_, k4_, y_, end_, probe_;
};

using HybridStepper = BasicHybridStepper<Dynamics>;
using StringStepper = BasicHybridStepper<StringDynamics>;

extern template class BasicHybridStepper<Dynamics>;
extern template class BasicHybridStepper<StringDynamics>;

}  // namespace stickslip
