#pragma once

// The message of the InputError an action throws, for tests that assert on bad-input messages.
#include <functional>
#include <string>

#include "core/errors.hpp"

namespace tandem::testing {

// The InputError's message, or "no error" when the action throws none.
inline std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace tandem::testing
