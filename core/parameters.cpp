#include "core/parameters.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

std::string parameter_pointer(const Model& model, std::size_t variable, SectionLayout layout) {
  const VariableInfo& info = model.variables()[variable];
  const Component& consumer = *model.components()[*info.first_consumer];
  const std::string prefix = layout == SectionLayout::nested ? "/" + consumer.config_section() : "";
  const std::string key =
      info.spec.config_key.empty() ? "coupled/" + info.spec.name : info.spec.config_key;
  return prefix + "/" + key;
}

namespace {

std::string describe(const VariableSpec& spec) {
  return spec.name + " [" + spec.unit + "]: " + spec.description + "; allowed " +
         spec.bounds.describe();
}

}  // namespace

void bind_parameters(const Model& model, const ConfigNode& root, SectionLayout layout,
                     std::span<double> values) {
  for (const std::size_t v : model.parameters()) {
    const VariableInfo& info = model.variables()[v];
    const std::string pointer = parameter_pointer(model, v, layout);
    const auto slash = pointer.rfind('/');
    const std::string parent = pointer.substr(0, slash);
    const std::string key = pointer.substr(slash + 1);
    // Walk to the parent object, so that the key counts as known there.
    const nlohmann::json* node = &root.json();
    for (std::size_t start = 1; start <= parent.size();) {
      const std::size_t end = std::min(parent.find('/', start), parent.size());
      const std::string token = parent.substr(start, end - start);
      if (node->is_object() && node->contains(token)) {
        node = &(*node)[token];
      } else if (node->is_array() && !token.empty() &&
                 token.find_first_not_of("0123456789") == std::string::npos &&
                 std::stoul(token) < node->size()) {
        node = &(*node)[std::stoul(token)];
      } else {
        node = nullptr;
        break;
      }
      start = end + 1;
    }
    const nlohmann::json* value = nullptr;
    if (node != nullptr) {
      ConfigNode located(root.document(), node, parent);
      if (located.has(key)) value = &located.json()[key];
    }
    if (value == nullptr) {
      if (!info.spec.default_value) {
        throw InputError(pointer,
                         "missing required key \"" + key + "\" (" + describe(info.spec) + ")");
      }
      for (std::size_t k = 0; k < info.spec.size; ++k)
        values[info.start + k] = *info.spec.default_value;
      continue;
    }
    if (info.spec.size == 1) {
      check_number(pointer, *value, info.spec.unit, info.spec.bounds);
      values[info.start] = value->get<double>();
    } else {
      if (!value->is_array() || value->size() != info.spec.size) {
        throw InputError(pointer, "expected an array of " + std::to_string(info.spec.size) +
                                      " numbers (" + describe(info.spec) + "), got " +
                                      describe_json_type(*value));
      }
      for (std::size_t k = 0; k < info.spec.size; ++k) {
        check_number(pointer + "/" + std::to_string(k), (*value)[k], info.spec.unit,
                     info.spec.bounds);
        values[info.start + k] = (*value)[k].get<double>();
      }
    }
    root.document()->mark_read(pointer);
  }
}

std::string parameter_name_at(const Model& model, const std::string& pointer,
                              SectionLayout layout) {
  for (const std::size_t v : model.parameters()) {
    if (parameter_pointer(model, v, layout) == pointer) return model.variables()[v].spec.name;
  }
  return {};
}

}  // namespace tandem
