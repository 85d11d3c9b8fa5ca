#include "app/commands.hpp"

#include <spdlog/spdlog.h>

#include <iostream>

#include "app/converge_assembly.hpp"
#include "app/json_file.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/problem.hpp"
#include "core/result.hpp"
#include "core/summary.hpp"
#include "core/text.hpp"
#include "disciplines/all.hpp"

namespace tandem::app {

namespace {

nlohmann::json read_warm_start(const std::string& path) {
  const auto document = ConfigDocument::load(path, "warm-start file", "--warm-start");
  const auto& json = document->json();
  if (!json.contains("outputs") || !json["outputs"].is_object()) {
    throw InputError("--warm-start: /outputs",
                     path + " is not a tandem result (it has no \"outputs\" object)");
  }
  return json;
}

// A warm start from another config is allowed (it is only a starting point), but said: the
// result records the hash of the config it came from.
void warn_if_other_config(const nlohmann::json& warm, const std::string& path,
                          const Problem& problem) {
  const std::string here = config_hash(problem);
  const auto hash = warm.find("config_hash");
  if (hash == warm.end() || !hash->is_string()) {
    spdlog::warn(
        "--warm-start {} records no config_hash (an older result): it may come from "
        "another design than this config ({})",
        path, here);
  } else if (hash->get<std::string>() != here) {
    const std::string name =
        warm.contains("name") && warm["name"].is_string() ? warm["name"].get<std::string>() : "?";
    spdlog::warn(
        "--warm-start {} comes from another config (config_hash {}, \"{}\") than this "
        "one (config_hash {}, \"{}\"); its outputs are only starting values here",
        path, hash->get<std::string>(), name, here, problem.name);
  }
}

int exit_code(const RunResult& run) {
  if (!run.solve.converged()) return kExitNotConverged;
  return run.all_constraints_hold() ? kExitOk : kExitConstraintViolated;
}

}  // namespace

int converge_command(const ConvergeOptions& options) {
  const Registry registry = make_registry();
  const auto document = ConfigDocument::load(options.config_path);
  // The output is checked before the run, against every file the run reads.
  std::vector<RunInput> inputs = config_chain_inputs(document->files(), "the config");
  if (options.warm_start_path) inputs.push_back({"the warm-start file", *options.warm_start_path});
  std::optional<OutputFile> output;
  if (options.output_path) {
    output.emplace("-o/--output", *options.output_path, inputs, StandardOutput::allowed);
  }
  // With -o - the result JSON alone goes to standard output; the summary to standard error.
  std::ostream& report = output && output->is_standard_output() ? std::cerr : std::cout;
  std::optional<nlohmann::json> warm;
  if (options.warm_start_path) warm = read_warm_start(*options.warm_start_path);
  const Problem problem =
      assemble_for_converge(registry, document, warm ? &(*warm)["outputs"] : nullptr);
  if (warm) warn_if_other_config(*warm, *options.warm_start_path, problem);
  spdlog::debug("assembled {} components, {} variables, {} parameters, {} coupling variables",
                problem.model->components().size(), problem.model->variables().size(),
                problem.model->parameters().size(), problem.model->coupling().size());
  const RunResult run = converge(problem, problem.start);
  for (std::size_t i = 0; i < run.solve.residual_history.size(); ++i) {
    spdlog::debug("iteration {}: change {}", i + 1, run.solve.residual_history[i]);
  }
  if (output) {
    write_json_file(result_json(problem, run), *output);
    if (!output->is_standard_output()) spdlog::info("result written to {}", output->describe());
  }
  // The summary's status lines name the violated constraints.
  report << summary_text(problem, run, options.all ? SummaryDetail::full : SummaryDetail::brief,
                         optimization_design_variables(problem));
  return exit_code(run);
}

int eval_command(const std::string& discipline, const std::string& input_path) {
  const Registry registry = make_registry();
  const DisciplineEntry* entry = registry.find(discipline);
  if (entry == nullptr) {
    throw InputError("", "unknown discipline \"" + discipline + "\"" +
                             did_you_mean(discipline, registry.names()) +
                             " (tandem list shows them all)");
  }
  const auto document = ConfigDocument::load(input_path);
  const Problem problem = assemble_single(*entry, document);
  std::vector<double> values = problem.start;
  try {
    problem.model->run(values);
  } catch (const AnalysisError& error) {
    nlohmann::json failure = {
        {"discipline", discipline}, {"status", "analysis_failed"}, {"message", error.what()}};
    std::cout << failure.dump(2) << "\n";
    return kExitNotConverged;
  }
  const auto constraints = problem.model->evaluate_constraints(values);
  const nlohmann::json result = {{"discipline", discipline},
                                 {"status", "evaluated"},
                                 {"outputs", outputs_json(*problem.model, values)},
                                 {"constraints", constraints_json(constraints)}};
  std::cout << result.dump(2) << "\n";
  for (const auto& c : constraints) {
    if (!c.holds) return kExitConstraintViolated;
  }
  return kExitOk;
}

namespace {

// Where an input without a config key comes from: in an assembled model the component that
// produces it (or whose section gives it), else "another discipline".
std::string source_of(const Model* model, const std::string& name) {
  if (model == nullptr) return "another discipline";
  const auto v = model->find(name);
  if (!v) return "another discipline";
  const VariableInfo& info = model->variables()[*v];
  if (info.producer) return model->components()[*info.producer]->name();
  if (info.first_consumer && !info.spec.config_key.empty()) {
    return "the " + model->components()[*info.first_consumer]->config_section() + " section";
  }
  return "the section's \"coupled\" object";
}

void print_variables(const char* title, std::span<const VariableSpec> specs, bool inputs,
                     const Model* model) {
  std::cout << "  " << title << "\n";
  for (const auto& spec : specs) {
    std::string line = "    " + spec.name;
    if (spec.size > 1) line += "[" + std::to_string(spec.size) + "]";
    line += " [" + spec.unit + "] " + spec.description;
    if (inputs) {
      line += spec.config_key.empty()
                  ? " (from " + source_of(model, spec.name) + ")"
                  : " (config " + spec.config_key + ", " + spec.bounds.describe() + ")";
    }
    std::cout << line << "\n";
  }
}

}  // namespace

int list_command(const std::optional<std::string>& config_path) {
  const Registry registry = make_registry();
  std::shared_ptr<ConfigDocument> config;
  if (config_path) config = ConfigDocument::load(*config_path);
  std::cout << "Disciplines, in the order a converge run executes them";
  std::cout << (config ? " (structure from " + *config_path + ")"
                       : " (structure from built-in examples)")
            << "\n";
  // With a config, the assembled model: every input names its producer, and a config that does
  // not assemble is refused (exit 2) as converge would refuse it.
  std::optional<Problem> problem;
  std::vector<NotAssessed> not_assessed;
  if (config) {
    problem = assemble_problem(registry, config, nullptr, {"optimization", kNotAssessedSection});
    not_assessed = read_not_assessed(registry, ConfigNode::root(config));
  }
  const auto reason_not_assessed = [&](const std::string& name) -> std::string {
    for (const auto& entry : not_assessed) {
      if (entry.discipline == name) return entry.reason;
    }
    return {};
  };
  for (const auto& entry : registry.entries()) {
    std::unique_ptr<Component> example_component;
    const Component* component = nullptr;
    if (problem) {
      for (const auto& c : problem->model->components()) {
        if (c->name() == entry.name) component = c.get();
      }
    }
    if (component == nullptr) {
      const auto example = ConfigDocument::from_json({{entry.name, entry.example}}, "example");
      example_component = entry.make(ConfigNode::root(example).object(entry.name));
      component = example_component.get();
    }
    const bool in_model = problem && component != example_component.get();
    const std::string reason = reason_not_assessed(entry.name);
    std::cout << "\n"
              << entry.name << ": " << entry.description
              << (!reason.empty()        ? " (not assessed in this config: " + reason + ")"
                  : problem && !in_model ? " (not in this config: its built-in example)"
                                         : "")
              << "\n";
    print_variables("inputs", component->inputs(), true, in_model ? problem->model.get() : nullptr);
    print_variables("outputs", component->outputs(), false, nullptr);
    if (!component->constraints().empty()) {
      std::cout << "  constraints\n";
      for (const auto& c : component->constraints()) {
        std::cout << "    " << c.name << " on " << c.variable << ": " << c.description << "\n";
      }
    }
  }
  return kExitOk;
}

}  // namespace tandem::app
