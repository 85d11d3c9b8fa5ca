#pragma once

#include <array>
#include <string>
#include <string_view>
#include <variant>

#include "core/config.hpp"
#include "core/problem.hpp"
#include "optimizers/multi_start.hpp"
#include "optimizers/optimizer.hpp"

namespace tandem {

// The section's key naming the disciplines checked at the optimum instead of inside the
// optimisation; the optimize command reads it (app/optimum_check.hpp), this reader accepts it.
inline constexpr const char* kCheckedAtOptimumKey = "checked_at_optimum";

struct OptimizationConfig {
  std::string backend = "nlopt";
  OptimizationSpec spec;
  MultiStartOptions multi_start;  // "starts" and "start_seed"
};

// The largest number of starts a section may ask for (each is a whole optimisation).
inline constexpr long kMaxStarts = 10000;

// A numeric option of the "optimization" section, declared once: its config key, its range and
// the member of BackendOptions it sets (its default is the member's value in BackendOptions{}).
// The reader and the key check follow from kBackendOptions, and a test compares docs/config.md.
struct BackendOption {
  using Member = std::variant<std::size_t BackendOptions::*, double BackendOptions::*>;
  std::string_view name;
  Bounds bounds;  // a whole-number option's in whole numbers
  Member member;

  [[nodiscard]] double default_value() const {
    const BackendOptions defaults;
    return std::visit([&](auto field) { return static_cast<double>(defaults.*field); }, member);
  }
};

// In the order they are read (the first bad key of a section is the one reported).
inline constexpr std::array kBackendOptions = {
    BackendOption{
        "max_evaluations", {.lower = 1.0, .upper = 1e7}, &BackendOptions::max_evaluations},
    BackendOption{"x_relative_tolerance", {.lower = 0.0}, &BackendOptions::x_relative_tolerance},
    BackendOption{"f_relative_tolerance", {.lower = 0.0}, &BackendOptions::f_relative_tolerance},
    BackendOption{"optimality_tolerance",
                  {.lower = 0.0, .lower_open = true},
                  &BackendOptions::optimality_tolerance},
    BackendOption{"constraint_tolerance",
                  {.lower = 0.0, .lower_open = true},
                  &BackendOptions::constraint_tolerance},
    BackendOption{"finite_difference_step", kFiniteDifferenceStepRange,
                  &BackendOptions::finite_difference_step},
    BackendOption{"limited_memory_history",
                  {.lower = 1.0, .upper = 1000.0},
                  &BackendOptions::limited_memory_history},
    BackendOption{"initial_step",
                  {.lower = 0.0, .upper = 1.0, .lower_open = true},
                  &BackendOptions::initial_step},
    BackendOption{
        "penalty_weight", {.lower = 0.0, .lower_open = true}, &BackendOptions::penalty_weight},
};

// Reads the "optimization" section of a config. Keys are strict (an unknown key is an InputError
// naming its JSON pointer and the closest known key); every name is checked against the assembled
// problem (an unknown one gets the closest variable name), bounds against the variable's range.
// A design variable is named like any variable ("wing.area_ratio") or by the JSON pointer of its
// config value ("/wing_placement/area_ratio"); its initial value defaults to the config's value.
[[nodiscard]] OptimizationConfig read_optimization_config(const ConfigNode& section,
                                                          const Problem& problem);

}  // namespace tandem
