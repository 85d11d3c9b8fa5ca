// libFuzzer target: the config reader, as `tandem converge CONFIG` runs it up to the solve:
// ConfigDocument::parse (strict JSON, "extends" chains, "overrides"), then assemble_problem with
// every discipline of the engine.
//
// The input is read as a file in configs/ (it is never written there), so that "extends":
// "wigeon.json" resolves against the shipped base configs as it does for configs/*.json.
#include <string>

#include "core/config.hpp"
#include "core/problem.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  static const std::string source = std::string(TANDEM_SOURCE_DIR) + "/configs/fuzz_input.json";
  return fuzz::run_expecting_refusals([&] {
    const auto document = ConfigDocument::parse(fuzz::as_text(data, size), source);
    // The optimisation section belongs to tandem optimize, as in converge_command.
    const Problem problem = assemble_problem(fuzz::registry(), document, nullptr, {"optimization"});
    (void)problem;
  });
}
