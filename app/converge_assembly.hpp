#pragma once

// How `tandem converge` assembles a config, shared with the Python module (python/src), so that
// both run the one evaluation path: the driver sections left to their drivers, the disciplines
// not assessed read, every other key checked.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"

namespace tandem::app {

// The config assembled as converge does; `warm_outputs` is a previous result's "outputs".
[[nodiscard]] Problem assemble_for_converge(const Registry& registry,
                                            const std::shared_ptr<ConfigDocument>& document,
                                            const nlohmann::json* warm_outputs);

// The parameters that the config's optimization section names as design variables (by name or
// by the JSON pointer of their config value), for the summary. tandem optimize validates the
// section; a converge run leaves it alone and skips what it does not recognise.
[[nodiscard]] std::vector<std::string> optimization_design_variables(const Problem& problem);

}  // namespace tandem::app
