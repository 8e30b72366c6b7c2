#pragma once
// --vehicle: a vehicle profile (plan/VehicleModel.hpp) from an INI or JSON file, or a
// built-in name. Keys (units in the names; keys left out keep the default quadcopter's):
//   name, cruise_speed_mps, accel_mps2, decel_mps2, climb_mps, descent_mps, hover_s,
//   takeoff_s, landing_s, turn_speed_mps
// INI: `key = value` lines, `#` or `;` comments, an optional `[vehicle]` section header.
// JSON: one object with those members (numbers; name a string).
#include <string>

#include "plan/VehicleModel.hpp"

namespace heatcover::pipeline {

// "quadcopter" (the bundled default, samples/vehicles/quadcopter.ini), "paper" (instant
// acceleration, no take-off or landing time: length / speed + hover), or a file path.
// Throws Error: Input (unreadable), Data (bad contents: unknown key, not a number, a value
// out of range), naming the file and the line or key.
plan::VehicleProfile read_vehicle_profile(const std::string& name_or_path);

// The parser behind it: text of either format (JSON when its first non-blank character is
// '{'); `path` only names the source in errors.
plan::VehicleProfile parse_vehicle_profile(const std::string& text, const std::string& path);

}  // namespace heatcover::pipeline
