#pragma once
// A drilling schedule: a quantity (weight on bit, speed reference) as a piecewise-linear
// function of time, given as points (t_i, v_i) with t_0 = 0 and strictly increasing times,
// linear in between and constant after the last point.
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

private:
    std::vector<SchedulePoint> points_;
};

}  // namespace stickslip
