#pragma once
// A scenario's "plant": which plant model it simulates ("model", two-mass by default) and
// that model's keys. The plant table, plant_formats(), has one entry per plant model: its
// keys, reader, writer and schema, which live in the plant's folder
// (src/plants/NAME/NAME_json.cpp). Here: the table, and the keys every plant shares.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "io/schema_builder.hpp"
#include "sim/scenario.hpp"

namespace stickslip {

/// Limits of the keys every plant model has.
namespace plant_limits {
inline constexpr double max_W_ob_N = 1e7;
inline constexpr double max_bit_diameter_m = 2.0;
}  // namespace plant_limits

/// One plant model's part of the scenario format.
struct PlantFormat {
    std::string name;               ///< "model": NAME
    std::string about;              ///< for messages: "pipe sections, docs/model.md section 8"
    std::vector<std::string> keys;  ///< every key of its "plant" object, "model" included
    /// The plant object's keys into s.model and s.plant (the design model). InputError with
    /// the JSON path of the first problem (allow_only_keys_of refuses other keys).
    void (*read)(json::Object& plant, Scenario& s);
    /// The plant object that `read` reads back into the same plant.
    nlohmann::ordered_json (*write)(const Scenario& s);
    /// The plant object's JSON Schema.
    schema::Json (*schema)();
};

/// The plant table, the default first.
const std::vector<PlantFormat>& plant_formats();
/// The plant models' names ("model"), the default first.
const std::vector<std::string>& plant_model_names();

/// Reads root's "plant" (absent: Table 1's two-mass plant). InputError with the JSON path
/// of the first problem.
void read_plant(json::Object& root, Scenario& s);
/// The "plant" object of s; read_plant gives the same plant back.
nlohmann::ordered_json plant_to_json(const Scenario& s);
/// The "plant" object's schema: each model's, chosen by "model".
schema::Json plant_schema();

// --- The keys every plant model has: top drive, bit damping and bit friction ---

double read_J_r(json::Object& plant, const PlantParams& p);
/// c_r, c_b, W_ob (a number or a schedule into wob), R_b or bit_diameter_m, mu_cb, mu_sb,
/// gamma_b, v_f, D_v.
void read_damping_and_friction(json::Object& plant, PlantParams& p, Schedule& wob);
/// What read_damping_and_friction reads, as it reads it, in that order.
void write_damping_and_friction(const Scenario& s, nlohmann::ordered_json& plant);
/// The schema of J_r and of what read_damping_and_friction reads.
void shared_keys_schema(schema::ObjectSchema& o);
/// The "model" key's schema for one model: its name as a constant.
schema::Json model_key_schema(const std::string& name);
/// R_b or bit_diameter_m, not both.
schema::Json one_bit_size_schema();
/// Refuses any key outside the model's: one of another model's naming that model, others as
/// unknown keys (with the nearest one).
void allow_only_keys_of(json::Object& plant, const std::string& model);

}  // namespace stickslip
