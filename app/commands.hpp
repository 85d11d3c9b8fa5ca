#pragma once

#include <optional>
#include <string>

namespace tandem::app {

// Exit codes of `tandem` (architecture guide).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNotConverged = 3;
inline constexpr int kExitConstraintViolated = 4;

struct ConvergeOptions {
  std::string config_path;
  std::optional<std::string> output_path;
  std::optional<std::string> warm_start_path;
  // --all: the summary lists every constraint and every output, not one screen.
  bool all = false;
};

// Each returns the process exit code; InputError propagates to main (exit 2).
[[nodiscard]] int converge_command(const ConvergeOptions& options);
[[nodiscard]] int eval_command(const std::string& discipline, const std::string& input_path);
[[nodiscard]] int list_command(const std::optional<std::string>& config_path);

}  // namespace tandem::app
