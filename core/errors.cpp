#include "core/errors.hpp"

namespace tandem {

InputError::InputError(std::string path, const std::string& message)
    : std::runtime_error(path.empty() ? message : path + ": " + message), path_(std::move(path)) {}

AnalysisError::AnalysisError(std::string component, const std::string& message)
    : std::runtime_error(component + ": " + message), component_(std::move(component)) {}

}  // namespace tandem
