#pragma once
// A drilling schedule: a quantity (weight on bit, speed reference) as a piecewise-linear
// function of time, given as points (t_i, v_i) with t_0 = 0 and strictly increasing times,
// linear in between and constant after the last point.
#include <cstddef>
#include <vector>

namespace stickslip {

struct SchedulePoint {
    double t_s = 0.0;    ///< s
    double value = 0.0;  ///< in the quantity's unit
    bool operator==(const SchedulePoint&) const = default;
};

class Schedule {
public:
    Schedule() = default;  ///< empty: the quantity is not scheduled
    /// The points must be valid (the loader checks them: first at 0, strictly increasing, finite).
    explicit Schedule(std::vector<SchedulePoint> points) : points_(std::move(points)) {}

    bool empty() const { return points_.empty(); }
    const std::vector<SchedulePoint>& points() const { return points_; }
    /// The value at t (t >= 0).
    double at(double t) const;
    /// The slope at t: of the segment t lies in, 0 after the last point (per s).
    double slope(double t) const;
    double final_value() const { return points_.back().value; }
    /// Every value times `factor` (a map sweeping the schedule's final value).
    Schedule scaled(double factor) const;
    /// The first time the value rises from 0 to above 0 (tag bottom for a weight on bit), or
    /// -1 when it never does.
    double first_rise_from_zero() const;

    bool operator==(const Schedule&) const = default;

    /// The last point at or before t (0 before the first), found by bisection.
    std::size_t segment(double t) const;

private:
    double value_in(std::size_t segment, double t) const;
    double slope_in(std::size_t segment) const;
    std::vector<SchedulePoint> points_;
};

/// Reads a schedule at the times an integrator asks for: several reads at one time (the
/// friction, the break-away torque and the measurements of one RK4 stage), then a later time.
/// It keeps the last time's value and the segment it lies in, with the segment's ends
/// subtracted out, so a read costs a comparison or two and no bisection: a long schedule
/// stays nearly as cheap as a constant. One per run, never shared between threads. Gives
/// Schedule::at's values bit for bit (the same operations on the same operands).
class ScheduleReader {
public:
    explicit ScheduleReader(Schedule schedule) : schedule_(std::move(schedule)) {}
    bool empty() const { return schedule_.empty(); }
    double at(double t) const {
        if (t == last_t_) return last_value_;
        if (!(t >= from_ && t < to_)) enter(t);
        last_t_ = t;
        last_value_ = rise_ == 0.0 ? v0_ : v0_ + rise_ * (t - from_) / (to_ - from_);
        return last_value_;
    }
    double slope(double t) const {
        if (!(t >= from_ && t < to_)) enter(t);
        return rise_ == 0.0 ? 0.0 : rise_ / (to_ - from_);
    }

private:
    void enter(double t) const;  // finds t's segment
    Schedule schedule_;
    // The segment of the last read: [from_, to_), value v0_ at from_, rising by rise_ to to_
    // (to_ = +inf past the last point); [0, 0) until the first read.
    mutable double from_ = 0.0, to_ = 0.0, v0_ = 0.0, rise_ = 0.0;
    mutable double last_t_ = -1.0, last_value_ = 0.0;  // no run reads before t = 0
};

}  // namespace stickslip
