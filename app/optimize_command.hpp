#pragma once

#include <optional>
#include <string>

namespace tandem::app {

// `tandem optimize CONFIG [-o result.json]`: assembles the config (its "optimization" section is
// read by the optimizer layer, not as a discipline), runs the chosen backend, prints the summary
// and writes the result JSON (optimum, its full converged result, every evaluation).
// Exit codes: 0 the backend met its criterion at a converged design that holds every constraint;
// 3 the initial or the returned design did not converge, or the backend stopped without meeting
// its criterion (max_evaluations, a failure); 4 the returned design converged but violates a
// constraint (named on the last line). InputError propagates to main (exit 2).
[[nodiscard]] int optimize_command(const std::string& config_path,
                                   const std::optional<std::string>& output_path);

}  // namespace tandem::app
