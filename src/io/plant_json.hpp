#pragma once
// A scenario's "plant": the two-mass model of docs/model.md §1 ("model": "two-mass", the default)
// or a drill string of pipe sections (docs/model.md §8, "model": "string"). Reader and writer.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "sim/scenario.hpp"

namespace stickslip {

/// Limits a string plant must respect (beyond the physical ranges of each field).
namespace string_limits {
inline constexpr std::size_t max_sections = 100;
inline constexpr int max_elements = 400;
inline constexpr double max_length_m = 20000.0;   ///< the whole string
inline constexpr double max_diameter_m = 1.0;     ///< OD of a section or the BHA
inline constexpr double max_G_Pa = 1e12;          ///< shear modulus
inline constexpr double max_rho_kg_m3 = 1e5;      ///< density
inline constexpr double max_bha_J = 1e6;          ///< BHA inertia, kg m²
inline constexpr double max_c_string = 1e6;       ///< N m s/rad
inline constexpr double max_c_mud_per_m = 1e4;    ///< N m s/rad per m
}  // namespace string_limits

/// Limits of the keys both plant models have.
namespace plant_limits {
inline constexpr double max_W_ob_N = 1e7;
inline constexpr double max_bit_diameter_m = 2.0;
}  // namespace plant_limits

/// The plant models' names ("model"), the default first.
const std::vector<std::string>& plant_model_names();

/// Reads root's "plant" into s.plant and, for a string, s.string (then s.plant is the
/// equivalent two-mass design model). Absent: Table 1's two-mass plant. InputError with
/// the JSON path of the first problem.
void read_plant(json::Object& root, Scenario& s);

/// The "plant" object of s; read_plant gives the same plant back. Two-mass: the Table 1
/// keys; string: the geometry, with the BHA as its inertia and the element count.
nlohmann::ordered_json plant_to_json(const Scenario& s);

}  // namespace stickslip
