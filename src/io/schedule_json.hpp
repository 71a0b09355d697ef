#pragma once
// A value a scenario file may give as a number or as a schedule: [[t_s, value], ...], the
// first time 0, times strictly increasing, linear in between, constant after the last point
// (plant.W_ob, drive.omega_ref, drive.rpm).
#include <optional>
#include <string_view>

#include "io/json_reader.hpp"
#include "io/schema_builder.hpp"
#include "sim/schedule.hpp"

namespace stickslip {

namespace schedule_limits {
inline constexpr std::size_t max_points = 10'000;
}

/// A number or a schedule; `factor` converts the file's unit to SI (rpm -> rad/s).
struct ScheduledValue {
    double final_value = 0.0;  ///< the number, or the schedule's last value (SI)
    Schedule schedule;         ///< empty for a number
};

/// Reads `key` of `obj` as a number or a schedule whose every value is in `range` (the file's
/// unit). InputError at the point's JSON path: an empty list, a point that is not [t, v], a
/// first time other than 0, times not strictly increasing, a value out of range, more than
/// schedule_limits::max_points points.
ScheduledValue read_scheduled(json::Object& obj, std::string_view key, const json::Range& range, double factor = 1.0);

/// The schedule as the file writes it: [[t_s, value / factor], ...].
json::Json schedule_to_json(const Schedule& schedule, double factor = 1.0);

/// The JSON Schema of such a value: a number in `single`, or a schedule whose values are in `range`.
schema::Json scheduled_schema(std::string_view what, const json::Range& range, const json::Range& single);

}  // namespace stickslip
