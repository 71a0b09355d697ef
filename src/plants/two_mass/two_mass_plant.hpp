#pragma once
// The two-mass torsional pendulum of docs/model.md §1 as a scenario's plant (the default, or
// "plant": {"model": "two-mass", ...}): top drive and bit joined by one spring, which is also
// the design model of the observer and the controllers. Its stepper model, sim/dynamics.hpp,
// is the core the other plants build on (top drive, bit contact, observer).
#include "sim/plant_model.hpp"

namespace stickslip {

class TwoMassPlant final : public PlantModel {
public:
    std::string name() const override { return "two-mass"; }
    std::string description() const override { return "two-mass torsional pendulum"; }
    std::string summary(const Scenario& s) const override;
    bool distributed() const override { return false; }
    TorsionalChain chain(const Scenario& s) const override;
    PlantTable parameters(const Scenario& s) const override;
    void run(const RunSetup& setup, RunResult& result) const override;
    std::unique_ptr<CoSimulationEngine> co_simulation(const Scenario& s, long period_steps) const override;
};

}  // namespace stickslip
