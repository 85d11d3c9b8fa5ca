#include "app/optimize_command.hpp"

#include <spdlog/spdlog.h>

#include <iostream>

#include "app/commands.hpp"
#include "app/json_file.hpp"
#include "app/optimum_check.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "core/summary.hpp"
#include "core/text.hpp"
#include "disciplines/all.hpp"
#include "optimizers/config_reader.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/report.hpp"

namespace tandem::app {

namespace {

constexpr const char* kSection = "optimization";

int exit_code(const OptimizationResult& result) {
  if (!result.optimum_converged()) return kExitNotConverged;
  if (!result.optimum_feasible()) return kExitConstraintViolated;
  return result.backend_converged ? kExitOk : kExitNotConverged;
}

}  // namespace

int optimize_command(const std::string& config_path,
                     const std::optional<std::string>& output_path) {
  const Registry registry = make_registry();
  const auto document = ConfigDocument::load(config_path);
  // The output is checked before the run, against every file the run reads.
  const std::vector<RunInput> inputs = config_chain_inputs(document->files(), "the config");
  std::optional<OutputFile> output;
  if (output_path) output.emplace("-o/--output", *output_path, inputs, StandardOutput::allowed);
  // With -o - the result JSON alone goes to standard output; the summary to standard error.
  std::ostream& report = output && output->is_standard_output() ? std::cerr : std::cout;
  // Disciplines checked at the optimum stay out of the optimised model (optimum_check.hpp).
  const std::vector<std::string> checked =
      read_checked_at_optimum(registry, ConfigNode::root(document));
  const auto optimised = checked.empty() ? document : without_sections(*document, checked);
  const Problem problem =
      assemble_problem(registry, optimised, nullptr, {kSection, kNotAssessedSection});
  (void)read_not_assessed(registry, ConfigNode::root(optimised));
  optimised->check_unknown_keys({kSection});  // the optimisation section is checked below
  const ConfigNode root = ConfigNode::root(optimised);
  if (!root.has(kSection)) {
    throw InputError("/" + std::string(kSection),
                     "tandem optimize needs an \"optimization\" section with at least "
                     "\"objective\" and \"design_variables\"");
  }
  const OptimizationConfig config = read_optimization_config(root.object(kSection), problem);
  const auto optimizer = make_optimizer(config.backend);
  spdlog::info("optimising {} design variable(s) with {}{}, objective {} ({})",
               config.spec.design_variables.size(), config.backend,
               config.backend == "nlopt" ? " (" + config.spec.options.algorithm + ")" : "",
               config.spec.objective, to_string(config.spec.sense));

  // The full model is assembled before the run, so that its sections' errors come first.
  std::optional<Problem> full;
  if (!checked.empty()) {
    full.emplace(assemble_problem(registry, document, nullptr, {kSection, kNotAssessedSection}));
  }

  // One run from the config's initial design, or one per Latin-hypercube start; the best is
  // the result (multi_start.hpp).
  std::optional<MultiStartResult> multi;
  if (config.multi_start.starts > 1) {
    spdlog::info("{} starts", config.multi_start.starts);
    multi = optimize_from_starts(*optimizer, problem, config.spec, config.multi_start);
  }
  const OptimizationResult result =
      multi ? multi->runs[multi->best] : optimizer->optimize(problem, config.spec);
  std::optional<OptimumCheck> check;
  if (full && result.optimum_converged()) {
    check = check_at_optimum(*full, config.spec, result, checked);
  }
  for (std::size_t k = 0; k < result.evaluations.size(); ++k) {
    const Evaluation& e = result.evaluations[k];
    spdlog::debug("evaluation {} ({}): design {}, {}, objective {}{}", k, to_string(e.kind),
                  "[" + format_numbers(e.design) + "]", to_string(e.status),
                  format_number(e.objective), e.message.empty() ? "" : ": " + e.message);
  }
  if (output) {
    nlohmann::json json = optimization_json(problem, config.spec, result);
    if (check) json[kCheckedAtOptimumKey] = optimum_check_json(*check);
    if (multi) json["multi_start"] = multi_start_json(config.multi_start, *multi);
    write_json_file(json, *output);
    if (!output->is_standard_output()) spdlog::info("result written to {}", output->describe());
  }
  if (multi) report << multi_start_text(config.multi_start, *multi);
  report << optimization_summary(problem, config.spec, result);
  if (check) report << optimum_check_text(*check);
  const int code = exit_code(result);
  if (code == kExitOk && check && !check->holds()) {
    report << "\nviolated at the optimum, outside the optimisation\n";
    return kExitConstraintViolated;
  }
  if (code == kExitConstraintViolated) {
    std::string names;
    for (const auto& c : result.constraints) {
      if (!c.holds) names += (names.empty() ? "" : ", ") + c.name;
    }
    report << "\nviolated: " << names << "\n";
  } else if (code == kExitNotConverged) {
    report << "\nnot converged: " << result.termination << "\n";
  }
  return code;
}

}  // namespace tandem::app
