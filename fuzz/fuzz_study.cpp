// libFuzzer target: the study reader of `tandem sweep STUDY`. read_study is read_json_file
// (read_input_file, then parse_strict_json) followed by make_study; the target runs the same
// parse and make_study on the fuzzed text, leaving out only the file read.
//
// The study is read as a file in configs/studies/ (it is never written there), so that
// "base_config": "../wigeon.json" resolves against the shipped configs as it does for the
// shipped studies. make_study touches no database.
#include <string>

#include "core/config.hpp"
#include "fuzz/fuzz_common.hpp"
#include "optimizers/sweep/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  static const std::string path =
      std::string(TANDEM_SOURCE_DIR) + "/configs/studies/fuzz_input.json";
  return fuzz::run_expecting_refusals([&] {
    const nlohmann::json json = parse_strict_json(fuzz::as_text(data, size), path);
    const sweep::Study study = sweep::make_study(fuzz::registry(), json, path);
    (void)study;
  });
}
