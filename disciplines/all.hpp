#pragma once

#include "core/registry.hpp"

namespace tandem {

// Every discipline of the engine, in the order the Model runs them (paper section VII): each
// declares itself (name, description, run position, factory) beside its component, and this is
// the one list that names them.
[[nodiscard]] Registry make_registry();

}  // namespace tandem
