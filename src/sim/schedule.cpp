#include "sim/schedule.hpp"

#include <algorithm>
#include <limits>

namespace stickslip {
std::size_t Schedule::segment(double t) const {
    const auto after = std::upper_bound(points_.begin(), points_.end(), t,
                                        [](double v, const SchedulePoint& q) { return v < q.t_s; });
    return after == points_.begin() ? 0 : static_cast<std::size_t>(after - points_.begin()) - 1;
}

double Schedule::at(double t) const { return value_in(segment(t), t); }

double Schedule::slope(double t) const { return slope_in(segment(t)); }

double Schedule::value_in(std::size_t i, double t) const {
    if (i + 1 >= points_.size()) return points_[i].value;
    const SchedulePoint &a = points_[i], &b = points_[i + 1];
    // The ramp_s shorthand's arithmetic, (v1 - v0) * (t - t0) / (t1 - t0) + v0, bit for bit.
    return a.value + (b.value - a.value) * (t - a.t_s) / (b.t_s - a.t_s);
}

double Schedule::slope_in(std::size_t i) const {
    if (i + 1 >= points_.size()) return 0.0;
    return (points_[i + 1].value - points_[i].value) / (points_[i + 1].t_s - points_[i].t_s);
}

void ScheduleReader::enter(double t) const {
    const std::vector<SchedulePoint>& p = schedule_.points();
    const std::size_t i = schedule_.segment(t);
    from_ = p[i].t_s;
    v0_ = p[i].value;
    if (i + 1 < p.size()) {
        to_ = p[i + 1].t_s;
        rise_ = p[i + 1].value - p[i].value;
    } else {
        to_ = std::numeric_limits<double>::infinity();
        rise_ = 0.0;
    }
}

Schedule Schedule::scaled(double factor) const {
    std::vector<SchedulePoint> p = points_;
    for (SchedulePoint& q : p) q.value *= factor;
    return Schedule(std::move(p));
}

double Schedule::first_rise_from_zero() const {
    for (std::size_t i = 0; i + 1 < points_.size(); ++i)
        if (points_[i].value == 0.0 && points_[i + 1].value > 0.0) return points_[i].t_s;
    return -1.0;
}

}  // namespace stickslip
