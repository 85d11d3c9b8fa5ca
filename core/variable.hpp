#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/bounds.hpp"

namespace tandem {

// One named quantity of the model: a scalar or a small fixed-size vector of doubles.
// Names follow `discipline.quantity_unit` (`cg.x_aft_m`); the unit is also given on its own for
// messages and listings ("m", "kg", "-", "1/rad").
struct VariableSpec {
  std::string name = {};
  std::string unit = {};
  std::string description = {};
  // For an input, kSizeOfProducer: the size of the output that produces it, set at assembly (a
  // rotor layout read by a discipline that does not know the rotor count).
  std::size_t size = 1;
  Bounds bounds = {};
  // For an input that a config may give: its JSON pointer relative to the component's config
  // section ("total_area_m2", "items/3/mass_kg"). Empty: the value must come from another
  // component (or, when none produces it, from the section's "coupled" object by name).
  std::string config_key = {};
  // Used when the config leaves the key out. Without a default the key is required.
  // For an output that is a coupling variable, the same field is its starting value.
  std::optional<double> default_value = std::nullopt;
  // For an input with a config key: the variable that owns this quantity in a full model (the
  // rotor positions: "hover.rotor_y_m"). When another component of the model produces it, the
  // key restates an owned quantity and assembly refuses it; a one-discipline eval may fix it.
  std::string owner = {};
  // Shown in the one-screen summary of a run.
  bool key = false;
};

inline constexpr std::size_t kSizeOfProducer = 0;

// Handles a component keeps for the variables it declared; indices into its own lists.
struct InputId {
  std::size_t index = 0;
};
struct OutputId {
  std::size_t index = 0;
};

}  // namespace tandem
