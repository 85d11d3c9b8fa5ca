#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"

// The example discipline of docs/adding_a_discipline.md: a test fixture, not a shipped
// discipline. It reads the converged MTOM and wing areas by name and checks the wing loading
// W/S against a limit its "wing_loading" section gives.
namespace tandem::example {

// The "wing_loading" discipline: its name, description, run position (115: after the aileron,
// before the post-convergence analyses) and factory.
[[nodiscard]] DisciplineEntry wing_loading_discipline();

}  // namespace tandem::example
