// The scalar side of the lanes (sim/batch/lanes.hpp): which runs may share a batch, each lane's
// scenario objects (observer design, controller, Dynamics, HybridStepper, MetricAccumulator,
// exactly as `simulate` builds them), and the batches themselves.
#include "sim/batch/lanes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/batch/lane_host.hpp"
#include "sim/batch/lane_kernel.hpp"
#include "sim/controller.hpp"
#include "sim/controllers/parts.hpp"
#include "sim/metrics.hpp"
#include "sim/model_access.hpp"
#include "sim/stepper.hpp"

namespace stickslip::batch {

namespace {

long step_count(const Scenario& s) { return std::lround(s.duration_s * s.steps_per_second); }

bool paper_law(const ControllerKind& kind) {
    return kind == ControllerKind::Pid || kind == ControllerKind::Smc || kind == ControllerKind::TfSmc ||
           kind == ControllerKind::TfSmcPid;
}

/// Whether the sliding mode has its model inverse: always in smc, by tf-smc's and tf-smc-pid's
/// "form"; pid has no sliding mode.
bool model_inverse(const ControllerSpec& c) {
    if (c.kind == ControllerKind::Pid) return false;
    return c.kind == ControllerKind::Smc || c.choice("form") == "paper";
}

/// simulate's check of the trace rate (it throws InputError otherwise: left to simulate).
bool rate_fits(const Scenario& s) {
    const double per_sample = s.steps_per_second / s.output_rate_hz;
    const long steps_per_sample = std::lround(per_sample);
    return steps_per_sample >= 1 && std::abs(per_sample - steps_per_sample) <= 1e-9 * per_sample;
}

}  // namespace

/// One lane's scenario objects, built as `simulate` and run_loop build them.
struct LaneScalar {
    LaneScalar(const Scenario& s, const ControllerSpec& spec)
        : scenario(s),
          design(s.design ? *s.design : s),
          observer(design_observer(design.plant, design.observer)),
          controller(spec, design),
          dynamics(s, controller, observer.gains),
          stepper(dynamics),
          wob(s.W_ob_schedule),
          stribeck(s.plant),
          metrics(1.0 / s.steps_per_second, static_cast<std::size_t>(step_count(s)) + 1, s.drive.omega_ref,
                  static_cast<std::size_t>(std::lround(s.metrics_window_s * s.steps_per_second)) + 1, s.plant.D_v) {}

    const Scenario& scenario;
    const Scenario& design;
    ObserverDesign observer;
    Controller controller;
    Dynamics dynamics;
    HybridStepper stepper;
    ScheduleReader wob;      // W_ob(t), as BitContact reads it
    StribeckCurve stribeck;  // at the constant W_ob (its decay also the scheduled curve's)
    MetricAccumulator metrics;
    std::optional<LaneOutcome> diverged;
};

bool batchable(const Scenario& s, const ControllerSpec& c) {
    return s.model == two_mass_plant() && !s.bit_rock && !s.drive.open_loop && !c.sampled && paper_law(c.kind) &&
           rate_fits(s);
}

bool same_batch(const LaneRun& a, const LaneRun& b) {
    const Scenario &s = *a.scenario, &t = *b.scenario;
    return a.controller->kind == b.controller->kind && model_inverse(*a.controller) == model_inverse(*b.controller) &&
           s.steps_per_second == t.steps_per_second && step_count(s) == step_count(t);
}

LaneHost::LaneHost(std::span<const LaneRun> runs, std::size_t width) : runs_(runs.size()) {
    const ControllerSpec& spec0 = *runs[0].controller;
    law.pid = spec0.kind == ControllerKind::Pid || spec0.kind == ControllerKind::TfSmcPid;
    law.sliding = spec0.kind != ControllerKind::Pid;
    law.feedforward = spec0.kind == ControllerKind::TfSmc || spec0.kind == ControllerKind::TfSmcPid;
    law.model_inverse = law.sliding && model_inverse(spec0);
    steps = step_count(*runs[0].scenario);
    steps_per_second = runs[0].scenario->steps_per_second;

    for (const LaneRun& r : runs) lanes_.push_back(std::make_unique<LaneScalar>(*r.scenario, *r.controller));
    for (std::size_t lane = 0; lane < kMaxLanes; ++lane) {
        const std::size_t i = lane < runs_ ? lane : 0;  // padding lanes repeat the first run
        LaneScalar& l = *lanes_[i];
        const Scenario& s = l.scenario;
        const PlantParams &p = s.plant, &o = l.design.plant;
        const ControllerSpec& spec = *runs[i].controller;
        timed = timed || !s.W_ob_schedule.empty() || !s.drive.omega_ref_schedule.empty() || s.drive.ramp_s > 0.0;
        double* c[kConstantCount];
        for (int k = 0; k < kConstantCount; ++k) c[k] = &constants[k][lane];
        *c[kPlantC] = p.c, *c[kPlantK] = p.k, *c[kPlantCr] = p.c_r, *c[kPlantCb] = p.c_b;
        *c[kPlantInvJr] = 1.0 / p.J_r, *c[kPlantInvJb] = 1.0 / p.J_b;  // as Dynamics folds them
        *c[kCoulomb] = l.stribeck.coulomb, *c[kDrop] = l.stribeck.drop, *c[kDecay] = l.stribeck.decay;
        *c[kBreakaway] = breakaway_torque(p), *c[kStickBand] = p.D_v;
        *c[kObsC] = o.c, *c[kObsK] = o.k, *c[kObsCr] = o.c_r, *c[kObsCb] = o.c_b, *c[kObsJr] = o.J_r, *c[kObsJb] = o.J_b;
        *c[kGain1] = l.observer.gains[0], *c[kGain2] = l.observer.gains[1];
        *c[kGain3] = l.observer.gains[2], *c[kGain4] = l.observer.gains[3];
        *c[kLimit] = s.torque_limit_Nm.value_or(std::numeric_limits<double>::infinity());
        const Reference ref = l.dynamics.reference(0.0);  // a constant reference (timed: read per instant)
        *c[kRef] = ref.value, *c[kRefRate] = ref.rate;
        *c[kViscous] = o.c_r + o.c_b;  // TorqueFeedforward's, on the design plant
        *c[kSmcJr] = o.J_r, *c[kSmcC] = o.c, *c[kSmcK] = o.k, *c[kSmcCPlusCr] = o.c + o.c_r;
        const SmcGains smc = law.sliding ? smc_gains_of(spec) : SmcGains{};
        *c[kLambda] = smc.lambda, *c[kEpsilon] = smc.epsilon, *c[kEta] = smc.eta, *c[kBoundary] = smc.boundary;
        const PidGains pid = law.pid ? pid_gains_of(spec) : PidGains{};
        *c[kKp] = pid.K_p, *c[kKi] = pid.K_i, *c[kKd] = pid.K_d, *c[kN] = pid.N;

        // run_loop's start: the initial state on a consistent branch, the controller's memory.
        State x = initial_state_of(l.dynamics, s.initial);
        const BitMode mode = l.stepper.initial_mode(0.0, x);
        store_memory(l.controller.initial_memory(l.dynamics.control_input(0.0, x)), x, memory_index(l.dynamics),
                     memory_slots(l.dynamics));
        for (int k = 0; k < kStateSize; ++k) state[k][lane] = x[k];
        stuck[lane] = mode.stuck ? 1.0 : 0.0;
        direction[lane] = mode.direction;
        armed[lane] = mode.armed ? 1.0 : 0.0;
        live[lane] = lane < runs_ && lane < width ? 1.0 : 0.0;

        const MetricAccumulator::Sums& m = l.metrics.sums();
        const auto index = [](const std::optional<std::size_t>& i) { return i ? static_cast<double>(*i) : -1.0; };
        const double initial[kSumCount] = {
            static_cast<double>(l.metrics.window_first()), m.tracking.ref, m.tracking.band,
            static_cast<double>(m.tracking.span), m.window_low, m.window_high, m.window_sum,
            static_cast<double>(m.window_stuck), m.peak, m.was_stuck ? 1.0 : 0.0, static_cast<double>(m.stick_events),
            m.torque_sq, m.torque_peak, m.error_sq, static_cast<double>(m.limited), index(m.tracking.last_outside),
            index(m.tracking.reached), m.tracking.starts_below ? 1.0 : 0.0, m.tracking.itae, m.tracking.low,
            m.tracking.high};
        for (int k = 0; k < kSumCount; ++k) sums[k][lane] = initial[k];
    }
}

LaneHost::~LaneHost() = default;

void LaneHost::time_values(double t, TimeValues& out) const {
    for (std::size_t lane = 0; lane < kMaxLanes; ++lane) {
        const LaneScalar& l = *lanes_[lane < runs_ ? lane : 0];
        const Reference ref = l.dynamics.reference(t);
        out.ref[lane] = ref.value;
        out.ref_rate[lane] = ref.rate;
        if (l.wob.empty()) {
            out.coulomb[lane] = l.stribeck.coulomb;
            out.drop[lane] = l.stribeck.drop;
        } else {  // BitContact::kinetic_friction's curve at W_ob(t)
            const StribeckCurve curve(l.scenario.plant, l.wob.at(t), l.stribeck.decay);
            out.coulomb[lane] = curve.coulomb;
            out.drop[lane] = curve.drop;
        }
        out.breakaway[lane] = l.dynamics.breakaway(t);
    }
}

namespace {
State lane_state(const double (&state)[kStateSize][kMaxLanes], std::size_t lane) {
    State x;
    for (int k = 0; k < kStateSize; ++k) x[k] = state[k][lane];
    return x;
}
}  // namespace

void LaneHost::check(std::size_t lane, double t, double top) {
    LaneScalar& l = *lanes_[lane];
    const State x = lane_state(state, lane);
    try {
        check_state(x, x[0], l.dynamics.bit_speed(x), top, t, l.controller.kind());
    } catch (const SimulationError& e) {
        l.diverged = LaneOutcome{std::nullopt, e.time_s, e.what()};
        live[lane] = 0.0;
    }
}

void LaneHost::scalar_step(std::size_t lane, double t, double h) {
    State x = lane_state(state, lane);
    BitMode mode{stuck[lane] != 0.0, direction[lane], armed[lane] != 0.0};
    lanes_[lane]->stepper.step(t, h, x, mode);
    for (int k = 0; k < kStateSize; ++k) state[k][lane] = x[k];
    stuck[lane] = mode.stuck ? 1.0 : 0.0;
    direction[lane] = mode.direction;
    armed[lane] = mode.armed ? 1.0 : 0.0;
}

std::vector<LaneOutcome> LaneHost::outcomes() {
    std::vector<LaneOutcome> out;
    for (std::size_t lane = 0; lane < runs_; ++lane) {
        LaneScalar& l = *lanes_[lane];
        if (l.diverged) {
            out.push_back(*l.diverged);
            continue;
        }
        MetricAccumulator::Sums m = l.metrics.sums();
        const auto at = [&](Sum k) { return sums[k][lane]; };
        const auto index = [&](Sum k) {
            return at(k) < 0.0 ? std::nullopt : std::optional<std::size_t>(static_cast<std::size_t>(at(k)));
        };
        m.count = static_cast<std::size_t>(steps) + 1;
        m.window_low = at(kWindowLow), m.window_high = at(kWindowHigh), m.window_sum = at(kWindowSum);
        m.window_stuck = static_cast<std::size_t>(at(kWindowStuck));
        m.peak = at(kPeak);
        m.was_stuck = at(kWasStuck) != 0.0;
        m.stick_events = static_cast<int>(at(kStickEvents));
        m.torque_sq = at(kTorqueSq), m.torque_peak = at(kTorquePeak), m.error_sq = at(kErrorSq);
        m.limited = static_cast<std::size_t>(at(kLimited));
        m.tracking.last_outside = index(kLastOutside);
        m.tracking.reached = index(kReached);
        m.tracking.starts_below = at(kStartsBelow) != 0.0;
        m.tracking.itae = at(kItae), m.tracking.low = at(kTrackLow), m.tracking.high = at(kTrackHigh);
        l.metrics.resume(m);
        out.push_back(LaneOutcome{l.metrics.finish(), std::nullopt, {}});
    }
    return out;
}

std::vector<LaneOutcome> simulate_lanes(std::span<const LaneRun> runs) {
    for (const LaneRun& r : runs)
        if (!batchable(*r.scenario, *r.controller) || !same_batch(runs[0], r))
            throw std::invalid_argument("simulate_lanes: runs of different batches (same_batch)");
    std::vector<LaneOutcome> out;
    out.reserve(runs.size());
    const std::size_t width = lane_count();
    for (std::size_t first = 0; first < runs.size(); first += width) {
        LaneHost host(runs.subspan(first, std::min(width, runs.size() - first)), width);
        run_lanes(host);
        for (LaneOutcome& o : host.outcomes()) out.push_back(std::move(o));
    }
    return out;
}

}  // namespace stickslip::batch
