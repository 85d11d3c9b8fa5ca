#include "app/converge_assembly.hpp"

#include "core/parameters.hpp"
#include "core/summary.hpp"

namespace tandem::app {

Problem assemble_for_converge(const Registry& registry,
                              const std::shared_ptr<ConfigDocument>& document,
                              const nlohmann::json* warm_outputs) {
  // The optimisation section is tandem optimize's; a converge run leaves it alone. The
  // disciplines not assessed are read here, and then every key has been read.
  Problem problem =
      assemble_problem(registry, document, warm_outputs, {"optimization", kNotAssessedSection});
  (void)read_not_assessed(registry, ConfigNode::root(document));
  document->check_unknown_keys({"optimization"});
  return problem;
}

std::vector<std::string> optimization_design_variables(const Problem& problem) {
  const nlohmann::json& config = problem.document->json();
  const auto section = config.find("optimization");
  if (section == config.end() || !section->is_object()) return {};
  const auto list = section->find("design_variables");
  if (list == section->end() || !list->is_array()) return {};
  std::vector<std::string> names;
  for (const auto& element : *list) {
    const auto name = element.find("name");  // end() when the element is no object
    if (name == element.end() || !name->is_string()) continue;
    const std::string text = name->get<std::string>();
    names.push_back(text.starts_with("/")
                        ? parameter_name_at(*problem.model, text, SectionLayout::nested)
                        : text);
  }
  return names;
}

}  // namespace tandem::app
