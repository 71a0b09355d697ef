#include "sim/co_simulation.hpp"

#include "sim/co_simulation_engine.hpp"
#include "sim/sampled.hpp"

namespace stickslip {

CoSimulation::CoSimulation(const Scenario& s, double rate) {
    const long steps = checked_control_period_steps(s.steps_per_second, rate, "co-simulation");
    engine_ = s.model->co_simulation(s, steps);
}

CoSimulation::~CoSimulation() = default;
stickslip_measurement CoSimulation::step(double torque) { return engine_->step(torque); }
stickslip_measurement CoSimulation::measurement() const { return engine_->measurement(); }
double CoSimulation::time_s() const { return engine_->time(); }
PlantState CoSimulation::state() const { return engine_->state(); }
const stickslip_design& CoSimulation::design() const { return engine_->design; }

}  // namespace stickslip
