#pragma once

#include <stdexcept>
#include <string>

namespace tandem {

// Bad user input: a config value, a missing or unknown key, malformed JSON. `path` is a JSON
// pointer into the config ("/mass/items/3/mass_kg"); the message names the value, the unit and the
// allowed range. The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string path, const std::string& message);
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A discipline that cannot be evaluated at this point (a coupled input out of its range, a
// singular matrix, a non-finite result). Drivers record it as the status of the point.
class AnalysisError : public std::runtime_error {
 public:
  AnalysisError(std::string component, const std::string& message);
  [[nodiscard]] const std::string& component() const { return component_; }

 private:
  std::string component_;
};

}  // namespace tandem
