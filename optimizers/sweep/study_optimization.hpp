#pragma once

// A study of optimisations ("run": "optimize"): every case runs the base config's
// "optimization" section from the case's inputs (a requirement, a fixed input), so a study
// traces how the optimum moves with them: the trade curve a report needs.
#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "optimizers/sweep/study.hpp"

namespace tandem::sweep {

// Assembles the base config (its "without" sections left out) with its optimization section,
// which it reads and checks; the study's own "optimization" object, if any, is merged over it
// first (RFC 7386 merge patch: a key replaces the base's, null removes it). Disciplines the section
// checks at the optimum must be left out (InputError at the study's "run" otherwise): a study
// records the optimisation alone.
void assemble_optimization_run(const ConfigNode& root, const Registry& registry,
                               nlohmann::json& base, Study& study);

// A study input may not be a design variable of the optimisation (InputError naming the input).
void check_inputs_are_not_design_variables(const Study& study);

}  // namespace tandem::sweep
