// libFuzzer target: `tandem eval DISCIPLINE INPUT.json`, as app/commands.cpp's eval_command runs
// it: assemble_single, one run of the component and its constraints; the result JSON is
// serialised as eval prints it.
//
// Input format: the first line names the discipline, the rest is the JSON input. The discipline
// is the longest registered name that starts the first line, so a seed's first line may be the
// name of the file it came from ("aileron_given_edge" runs aileron); a first line that starts
// with no discipline name ends the input.
//
// One bound on the work of an input: cruise_control's gain tuner may run up to 10^5 closed-loop
// simulations per loop, each of up to 10^5 steps, which is valid input and takes hours under the
// sanitizers. The target caps each loop's tuning_max_evaluations at kMaxTuningEvaluations, so
// that the tuner still runs and every input stays well inside libFuzzer's timeout.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/problem.hpp"
#include "core/result.hpp"
#include "fuzz/fuzz_common.hpp"

namespace {

constexpr long kMaxTuningEvaluations = 3;

// cruise_control's input with each loop's tuner budget capped (see the file comment).
std::shared_ptr<tandem::ConfigDocument> with_capped_tuning(
    const std::shared_ptr<tandem::ConfigDocument>& document) {
  nlohmann::json json = document->json();
  if (!json.is_object()) return document;
  for (const char* loop : {"pitch", "heading"}) {
    if (!json.contains(loop)) json[loop] = nlohmann::json::object();
    nlohmann::json& node = json[loop];
    if (!node.is_object()) continue;
    nlohmann::json& budget = node["tuning_max_evaluations"];
    if (budget.is_null() ||
        (budget.is_number_integer() && budget.get<long>() > kMaxTuningEvaluations))
      budget = kMaxTuningEvaluations;
  }
  return tandem::ConfigDocument::from_json(std::move(json), document->source());
}

const tandem::DisciplineEntry* discipline_of(std::string_view line) {
  const tandem::DisciplineEntry* found = nullptr;
  for (const auto& entry : tandem::fuzz::registry().entries()) {
    if (line.starts_with(entry.name) &&
        (found == nullptr || entry.name.size() > found->name.size()))
      found = &entry;
  }
  return found;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tandem;
  const std::string_view text = fuzz::as_text(data, size);
  const std::size_t end_of_line = text.find('\n');
  if (end_of_line == std::string_view::npos) return 0;
  const DisciplineEntry* entry = discipline_of(text.substr(0, end_of_line));
  if (entry == nullptr) return 0;
  static const std::string source =
      std::string(TANDEM_SOURCE_DIR) + "/configs/eval/fuzz_input.json";
  return fuzz::run_expecting_refusals([&] {
    auto document = ConfigDocument::parse(text.substr(end_of_line + 1), source);
    if (entry->name == "cruise_control") document = with_capped_tuning(document);
    const Problem problem = assemble_single(*entry, document);
    std::vector<double> values = problem.start;
    problem.model->run(values);
    const auto constraints = problem.model->evaluate_constraints(values);
    const nlohmann::json result = {{"outputs", outputs_json(*problem.model, values)},
                                   {"constraints", constraints_json(constraints)}};
    (void)result.dump(2);
  });
}
