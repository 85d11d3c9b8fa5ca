#pragma once

#include "core/registry.hpp"

namespace tandem {

// Every discipline of the engine, in the order the Model runs them (paper section VII).
[[nodiscard]] Registry make_registry();

}  // namespace tandem
