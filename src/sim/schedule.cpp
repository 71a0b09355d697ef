#include "sim/schedule.hpp"

#include <algorithm>

namespace stickslip {
namespace {
/// The last point at or before t.
std::size_t segment(const std::vector<SchedulePoint>& p, double t) {
    const auto after = std::upper_bound(p.begin(), p.end(), t, [](double v, const SchedulePoint& q) { return v < q.t_s; });
    return after == p.begin() ? 0 : static_cast<std::size_t>(after - p.begin()) - 1;
}
}  // namespace

double Schedule::at(double t) const {
    const std::size_t i = segment(points_, t);
    if (i + 1 >= points_.size()) return points_[i].value;
    const SchedulePoint &a = points_[i], &b = points_[i + 1];
    // The ramp_s shorthand's arithmetic, (v1 - v0) * (t - t0) / (t1 - t0) + v0, bit for bit.
    return a.value + (b.value - a.value) * (t - a.t_s) / (b.t_s - a.t_s);
}

double Schedule::slope(double t) const {
    const std::size_t i = segment(points_, t);
    if (i + 1 >= points_.size()) return 0.0;
    return (points_[i + 1].value - points_[i].value) / (points_[i + 1].t_s - points_[i].t_s);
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
