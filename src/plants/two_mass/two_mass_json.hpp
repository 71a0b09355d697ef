#pragma once
// The two-mass plant's keys in a scenario file: J_r, J_b, c, k and the keys every plant
// has (io/plant_json.hpp), Table 1 of the paper by default.
#include "io/plant_json.hpp"

namespace stickslip {

/// The plant table's entry (io/plant_json.cpp).
PlantFormat two_mass_format();

}  // namespace stickslip
