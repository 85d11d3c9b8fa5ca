#include "core/errors.hpp"
#include "optimizers/sweep/study_reading.hpp"

namespace tandem::sweep::detail {

namespace {

std::vector<std::string> parameter_names(const Model& model) {
  std::vector<std::string> names;
  for (const std::size_t v : model.parameters()) names.push_back(model.variables()[v].spec.name);
  return names;
}

}  // namespace

ResolvedInput resolve_input(const Problem& problem, SectionLayout layout, const std::string& name,
                            const std::string& pointer) {
  const Model& model = *problem.model;
  std::string resolved = name;
  if (name.starts_with("/")) {
    resolved = parameter_name_at(model, name, layout);
    if (resolved.empty()) {
      throw InputError(pointer, "no numeric config input at the JSON pointer \"" + name +
                                    "\" of the base config (tandem list CONFIG shows the inputs)");
    }
  }
  const auto v = model.find(resolved);
  if (!v || model.variables()[*v].producer) {
    // The base config is named: with --base-config the same study runs on several.
    const std::string base =
        problem.document ? " of the base config " + problem.document->source() : "";
    const std::string message = v ? "\"" + resolved + "\" is computed by the model, not an input"
                                  : "unknown input \"" + resolved + "\"" + base;
    throw InputError(pointer, message + did_you_mean(resolved, parameter_names(model)) +
                                  " (tandem list CONFIG shows the inputs)");
  }
  if (model.variables()[*v].spec.size != 1) {
    throw InputError(pointer, "\"" + resolved + "\" is a vector; only scalar inputs can be swept");
  }
  return {resolved, model.variables()[*v].start};
}

std::vector<std::string> input_names(const ConfigNode& input) {
  const nlohmann::json& name =
      input.json().contains("name") ? input.json()["name"] : nlohmann::json();
  std::vector<std::string> names;
  if (name.is_string()) {
    names.push_back(name.get<std::string>());
  } else if (name.is_array() && !name.empty()) {
    for (const auto& n : name) {
      if (!n.is_string()) break;
      names.push_back(n.get<std::string>());
    }
    if (names.size() != name.size()) names.clear();
  }
  if (names.empty()) {
    throw InputError(input.pointer_of("name"),
                     name.is_null() ? "missing: the input's name (or JSON pointer), or a list of "
                                      "names tied to one value"
                                    : "expected a name or a non-empty list of names, got " +
                                          describe_json_type(name));
  }
  input.document()->mark_read(input.pointer_of("name"));
  return names;
}

std::vector<StudyOutput> resolve_outputs(const ConfigNode& root, const Model& model,
                                         const std::set<std::string>& input_columns) {
  std::vector<StudyOutput> outputs;
  auto add = [&](const std::string& column, std::size_t slot) {
    if (input_columns.contains(column)) return;
    for (const auto& o : outputs) {
      if (o.column == column) return;
    }
    outputs.push_back({column, slot});
  };
  if (!root.has("outputs")) {
    for (const auto& info : model.variables()) {
      if (info.producer && info.spec.size == 1) add(info.spec.name, info.start);
    }
    return outputs;
  }
  std::vector<std::string> all;
  for (const auto& info : model.variables()) all.push_back(info.spec.name);
  for (const auto& element : root.array("outputs", 1)) {
    if (!element.json().is_string()) {
      throw InputError(element.pointer(),
                       "expected a variable name, got " + describe_json_type(element.json()));
    }
    element.mark_read();
    std::string name = element.json().get<std::string>();
    std::size_t offset = 0;
    bool indexed = false;
    if (const auto open = name.find('['); open != std::string::npos && name.ends_with("]")) {
      try {
        offset = std::stoul(name.substr(open + 1, name.size() - open - 2));
      } catch (const std::exception&) {
        throw InputError(element.pointer(), "bad element index in \"" + name + "\"");
      }
      name = name.substr(0, open);
      indexed = true;
    }
    const auto v = model.find(name);
    if (!v) {
      throw InputError(element.pointer(),
                       "unknown variable \"" + name + "\"" + did_you_mean(name, all));
    }
    const VariableInfo& info = model.variables()[*v];
    if (indexed && offset >= info.spec.size) {
      throw InputError(element.pointer(), name + " has " + std::to_string(info.spec.size) +
                                              " elements; index " + std::to_string(offset) +
                                              " is out of range");
    }
    if (!indexed && info.spec.size > 1) {
      for (std::size_t i = 0; i < info.spec.size; ++i) {
        add(name + "[" + std::to_string(i) + "]", info.start + i);
      }
    } else {
      add(indexed ? name + "[" + std::to_string(offset) + "]" : name, info.start + offset);
    }
  }
  return outputs;
}

}  // namespace tandem::sweep::detail
