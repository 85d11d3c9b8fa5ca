#pragma once

#include <string>

#include "core/config.hpp"
#include "core/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace tandem {

struct OptimizationConfig {
  std::string backend = "nlopt";
  OptimizationSpec spec;
};

// Reads the "optimization" section of a config. Keys are strict (an unknown key is an InputError
// naming its JSON pointer and the closest known key); every name is checked against the assembled
// problem (an unknown one gets the closest variable name), bounds against the variable's range.
// A design variable is named like any variable ("wing.area_ratio") or by the JSON pointer of its
// config value ("/wing_placement/area_ratio"); its initial value defaults to the config's value.
[[nodiscard]] OptimizationConfig read_optimization_config(const ConfigNode& section,
                                                          const Problem& problem);

}  // namespace tandem
