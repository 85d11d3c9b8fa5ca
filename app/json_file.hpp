#pragma once

#include <nlohmann/json.hpp>

#include "core/output_file.hpp"

namespace tandem::app {

// Writes `json` (indented) to `output` whole (a temporary file renamed into place, or standard
// output); InputError naming the option when the file cannot be written.
void write_json_file(const nlohmann::json& json, const OutputFile& output);

}  // namespace tandem::app
