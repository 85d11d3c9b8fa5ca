#pragma once

// Shared by the libFuzzer targets: the registry built once, and the rule that tells an expected
// refusal from a bug. InputError (bad input, exit 2) and AnalysisError (a point the model cannot
// evaluate, exit 3) are the engine's answers to hostile input; any other exception escapes the
// target, so libFuzzer reports it as a crash, as it does a signal, a sanitizer report, a leak or
// a timeout.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "disciplines/all.hpp"

namespace tandem::fuzz {

inline const Registry& registry() {
  static const Registry instance = make_registry();
  return instance;
}

// The fuzzed bytes as text (they may hold NULs and invalid UTF-8: the parser must refuse both).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `body`; the engine's two expected refusals end the input quietly.
template <typename Body>
int run_expecting_refusals(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const AnalysisError&) {
  }
  return 0;
}

}  // namespace tandem::fuzz
