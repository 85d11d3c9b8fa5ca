#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tandem::app {

// Writes `json` (indented) to `path`; InputError when the file cannot be written.
void write_json_file(const nlohmann::json& json, const std::string& path);

}  // namespace tandem::app
