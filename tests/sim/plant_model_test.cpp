// The set of plants is open: a plant defined outside src/ (here, in the test) runs through
// simulate() and the co-simulation with nothing else changed, as the developer guide's
// "Adding a plant" says. It steps the two-mass model under another name, so its runs must be
// the two-mass plant's, sample for sample.
#include <gtest/gtest.h>

#include "plants/two_mass/two_mass_plant.hpp"
#include "sim/co_simulation.hpp"
#include "sim/co_simulation_engine.hpp"
#include "sim/run_loop.hpp"
#include "sim/trace.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

class CountingPlant final : public PlantModel {
public:
    std::string name() const override { return "counting"; }
    std::string description() const override { return "the two-mass model, counted"; }
    std::string summary(const Scenario&) const override { return "counting plant"; }
    bool distributed() const override { return false; }
    TorsionalChain chain(const Scenario& s) const override { return two_mass_plant()->chain(s); }
    PlantTable parameters(const Scenario&) const override { return {"Counting", "none", {}}; }
    void run(const RunSetup& setup, RunResult& result) const override {
        ++runs;
        run_loop(setup, Dynamics(setup.scenario, setup.controller, setup.observer_gains), result);
    }
    std::unique_ptr<CoSimulationEngine> co_simulation(const Scenario& s, long period_steps) const override {
        ++engines;
        return std::make_unique<CoSimulationEngineOf<Dynamics>>(s, period_steps);
    }
    mutable int runs = 0, engines = 0;
};

TEST(PlantModel, APlantOfItsOwnRunsThroughSimulate) {
    const Scenario two_mass = testing::closed_loop_scenario();
    Scenario own = two_mass;
    const auto plant = std::make_shared<CountingPlant>();
    own.model = plant;
    for (const ControllerSpec& spec : two_mass.controllers) {
        const RunResult a = simulate(two_mass, spec), b = simulate(own, spec);
        for (const TraceColumn& c : kTraceColumns) EXPECT_EQ(a.trace.*c.values, b.trace.*c.values) << c.name;
        EXPECT_EQ(a.metrics.ssi, b.metrics.ssi);
    }
    EXPECT_EQ(plant->runs, static_cast<int>(two_mass.controllers.size()));
}

TEST(PlantModel, APlantOfItsOwnIsCoSimulated) {
    Scenario own = testing::open_loop_scenario();
    const auto plant = std::make_shared<CountingPlant>();
    own.model = plant;
    CoSimulation a(testing::open_loop_scenario(), 100.0), b(own, 100.0);
    for (int i = 0; i < 50; ++i) EXPECT_EQ(a.step(5000.0).omega_r, b.step(5000.0).omega_r);
    EXPECT_EQ(plant->engines, 1);
}

TEST(PlantModel, TheDefaultPlantIsTheTwoMassOne) {
    const Scenario s;
    ASSERT_TRUE(s.model);
    EXPECT_EQ(s.model->name(), "two-mass");
    EXPECT_FALSE(s.model->distributed());
    EXPECT_EQ(s.model->chain(s).elements(), 1);
}

}  // namespace
}  // namespace stickslip
