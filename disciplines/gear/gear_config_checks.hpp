#pragma once

#include <string>

#include "core/config.hpp"
#include "disciplines/gear/gear_placement.hpp"

namespace tandem::gear {

// The section's "type": "wheels" (default) or "skids". A key that belongs to the other type
// (nose_wheel_x_m with skids, skid_front_x_m with wheels, ...) is bad input naming that key and
// the type it belongs to.
[[nodiscard]] GearType read_gear_type(const ConfigNode& section);

// Relations between values that ranges cannot express, checked where the config gives both
// values, so that `tandem eval` and a config report them as bad input naming the key (exit 2).
// Values another discipline computes are checked in do_compute (or show as violated constraints).
// Wheels: nose wheels ahead of the main wheels; skids: the front end of the contact ahead of the
// rear end. Both: the fuselage ends behind the rear station, the CG envelope lies between the two
// stations.
void check_given_relations(const ConfigNode& section, GearType type = GearType::wheels);

// A length for a message: "2.5 m".
[[nodiscard]] std::string metres(double value);

}  // namespace tandem::gear
