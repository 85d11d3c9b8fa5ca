#pragma once

#include <span>
#include <string>

#include "core/config.hpp"
#include "core/model.hpp"

namespace tandem {

// Where a component's config keys are found: under "/<section>/" of a full config (converge), or
// at the root of a document that is the section itself (`tandem eval`).
enum class SectionLayout { nested, root };

// The JSON pointer of a parameter (an input nobody produces). An input without a config key is
// given by name under the section's "coupled" object: "/wing_placement/coupled/cg.x_aft_m".
[[nodiscard]] std::string parameter_pointer(const Model& model, std::size_t variable,
                                            SectionLayout layout);

// Reads every parameter of the model from the config into `values`, checking type, size,
// finiteness and range; a missing key falls back to the input's default or is an InputError.
void bind_parameters(const Model& model, const ConfigNode& root, SectionLayout layout,
                     std::span<double> values);

// Every parameter pointer of the model, for sweeps that name an input by its JSON pointer.
[[nodiscard]] std::string parameter_name_at(const Model& model, const std::string& pointer,
                                            SectionLayout layout);

}  // namespace tandem
