#pragma once

#include <string>

#include "core/config.hpp"

namespace tandem::gear {

// Relations between values that ranges cannot express, checked where the config gives both
// values, so that `tandem eval` and a config report them as bad input naming the key (exit 2).
// Values another discipline computes are checked in do_compute (or show as violated constraints).
void check_given_relations(const ConfigNode& section);

// A length for a message: "2.5 m".
[[nodiscard]] std::string metres(double value);

}  // namespace tandem::gear
