// docs/config.md against the code: the solver table against kSolverOptions, the optimization
// table against kBackendOptions, and every config key that the Wigeon model (configs/wigeon.json)
// and each discipline's built-in example declare against its section's table (the key is named;
// its default and range match the declaration).
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/fixed_point.hpp"
#include "core/problem.hpp"
#include "core/text.hpp"
#include "optimizers/config_reader.hpp"
#include "tests/support/config_doc_tables.hpp"
#include "tests/support/study_fixtures.hpp"
#include "tests/support/wigeon.hpp"

using namespace tandem;
using namespace tandem::testing;

namespace {

// The row of one generated from kSolverOptions, for the message of a mismatch.
std::string solver_row(const SolverOption& option) {
  const double value = option.default_value();
  const std::string default_text =
      option.is_boolean() ? (value != 0.0 ? "true" : "false") : format_number(value);
  const std::string range = option.is_boolean() ? "true or false" : option.bounds.describe();
  return "| `" + std::string(option.name) + "` | " + std::string(option.unit) + " | " +
         std::string(option.description) + " | " + default_text + " | " + range + " |";
}

// What differs between one solver option and its row of docs/config.md.
std::vector<std::string> solver_differences(const SolverOption& option, const DocRow* row) {
  const std::string name(option.name);
  if (row == nullptr) return {name + ": no row"};
  std::vector<std::string> found;
  const auto expect = [&](bool same, const std::string& what) {
    if (!same) found.push_back(name + " (line " + std::to_string(row->line) + "): " + what);
  };
  expect(row->keys.size() == 1, "the row names more than this option");
  expect(cell(*row, {"unit"}) == option.unit, "unit");
  expect(cell(*row, {"meaning", "description"}) == option.description, "description");
  const std::string default_cell = cell(*row, {"default"});
  const std::string range_cell = cell(*row, {"allowed", "range"});
  if (option.is_boolean()) {
    expect(default_cell == (option.default_value() != 0.0 ? "true" : "false"), "default");
    expect(range_cell == "true or false", "range");
  } else {
    const auto documented_default = leading_number(default_cell);
    expect(documented_default && same_number(*documented_default, option.default_value()),
           "default");
    const auto range = documented_range(range_cell);
    expect(range && same_bounds(*range, option.bounds), "range");
  }
  return found;
}

}  // namespace

TEST_CASE("docs/config.md's solver table is kSolverOptions", "[docs]") {
  std::map<std::string, std::string> prose;
  const auto& rows = doc_sections(prose)["solver"];
  std::vector<std::string> found;
  std::set<std::string> declared;
  std::string expected;
  for (const auto& option : kSolverOptions) {
    declared.emplace(option.name);
    expected += solver_row(option) + "\n";
    for (auto& difference : solver_differences(option, find_row(rows, std::string(option.name)))) {
      found.push_back(std::move(difference));
    }
  }
  for (const auto& row : rows) {
    for (const auto& key : row.keys) {
      if (!declared.contains(key) && key != "initial_values") {
        found.push_back(key + " (line " + std::to_string(row.line) + "): no such option");
      }
    }
  }
  std::string text;
  for (const auto& difference : found) text += "  " + difference + "\n";
  INFO("differences:\n" << text << "the rows kSolverOptions gives:\n" << expected);
  CHECK(found.empty());
}

namespace {

// The tokens of a config key that are no array index, last first ("items/3/mass_kg": `mass_kg`,
// then `items`).
std::vector<std::string> key_names(const std::string& config_key) {
  std::vector<std::string> names;
  std::istringstream tokens(config_key);
  for (std::string token; std::getline(tokens, token, '/');) {
    if (token.find_first_not_of("0123456789") != std::string::npos)
      names.insert(names.begin(), token);
  }
  return names;
}

// Whether the section's text names `key` in backticks (a key of a list in prose, such as the
// derivatives of cruise_dynamics, or a shape's dimensions).
bool prose_names(const std::string& prose, const std::string& key) {
  for (const auto& quoted : backticked(prose)) {
    std::istringstream words(quoted);
    for (std::string word; words >> word;) {
      if (word == key) return true;
    }
  }
  return false;
}

// The row that documents a config key: the row of its path or its own name, else of the array
// it is in (`front_rotors` for "front_rotors/0/y_m"). "Every `front_*` key has a `rear_*` twin":
// a rear wing's key is documented by the front wing's row.
const DocRow* documenting_row(const std::vector<DocRow>& rows, const std::string& prose,
                              const std::string& config_key) {
  const bool twins = prose.find("Every `front_*` key has a `rear_*` twin") != std::string::npos;
  // A nested key may be documented by its path ("pitch/kp").
  if (const DocRow* row = find_row(rows, config_key)) return row;
  for (const auto& name : key_names(config_key)) {
    if (const DocRow* row = find_row(rows, name)) return row;
    if (twins && name.starts_with("rear_")) {
      if (const DocRow* row = find_row(rows, "front_" + name.substr(5))) return row;
    }
  }
  return nullptr;
}

// The default a row gives `key`: its default cell, or of a row of several keys with as many
// defaults ("`front_x`, `rear_x` | ... | -0.5, -4"), the one in the key's place.
std::string default_of(const DocRow& row, const std::string& key, const std::string& path) {
  const std::string documented = cell(row, {"default"});
  std::vector<std::string> parts;
  std::istringstream list(documented);
  for (std::string part; std::getline(list, part, ',');) parts.push_back(trim(part));
  if (row.keys.size() < 2 || parts.size() != row.keys.size()) return documented;
  auto place = std::find(row.keys.begin(), row.keys.end(), key);
  if (place == row.keys.end()) place = std::find(row.keys.begin(), row.keys.end(), path);
  return place == row.keys.end() ? documented
                                 : parts[static_cast<std::size_t>(place - row.keys.begin())];
}

// What differs between one declared config input and its documented row.
std::vector<std::string> differences(const VariableSpec& spec, const std::vector<DocRow>& rows,
                                     const std::string& prose) {
  const std::string key = key_names(spec.config_key).front();
  const DocRow* row = documenting_row(rows, prose, spec.config_key);
  const std::string what = "`" + key + "` (input " + spec.name + ", config key " + spec.config_key;
  if (row == nullptr) {
    if (prose_names(prose, key)) return {};  // named in the text: no default or range to compare
    return {what + "): neither a row nor the section's text names it"};
  }
  const std::string at = what + ", docs/config.md line " + std::to_string(row->line) + "): ";
  std::vector<std::string> found;
  if (row->cells.contains("default")) {
    const std::string documented = default_of(*row, key, spec.config_key);
    const auto number = leading_number(documented);
    if (spec.default_value && number && !same_number(*number, *spec.default_value)) {
      found.push_back(at + "default " + documented + ", declared " +
                      format_number(*spec.default_value));
    } else if (spec.default_value && documented.starts_with("required")) {
      found.push_back(at + "documented as required, declared with default " +
                      format_number(*spec.default_value));
    } else if (!spec.default_value && number) {
      found.push_back(at + "default " + documented + ", declared without one (required)");
    }
  }
  const std::string range_cell = cell(*row, {"allowed", "range"});
  const auto range = documented_range(range_cell);
  if (range && !same_bounds(*range, spec.bounds)) {
    found.push_back(at + "range " + range_cell + ", declared " + spec.bounds.describe());
  }
  return found;
}

// The Wigeon model (configs/wigeon.json) and each discipline's component built from its example.
struct DocumentedModels {
  Problem wigeon;
  std::vector<std::unique_ptr<Component>> examples;

  [[nodiscard]] std::vector<const Component*> components() const {
    std::vector<const Component*> all;
    for (const auto& component : wigeon.model->components()) all.push_back(component.get());
    for (const auto& component : examples) all.push_back(component.get());
    return all;
  }
};

DocumentedModels documented_models() {
  const Registry& registry = tandem::testing::shared_registry();
  DocumentedModels models{
      .wigeon =
          assemble_problem(registry, ConfigDocument::load(tandem::testing::wigeon::config_path())),
      .examples = {}};
  for (const auto& entry : registry.entries()) {
    const auto example = ConfigDocument::from_json({{entry.name, entry.example}}, "example");
    models.examples.push_back(entry.make(ConfigNode::root(example).object(entry.name)));
  }
  return models;
}

}  // namespace

TEST_CASE("docs/config.md documents every declared config key with its default and range",
          "[docs]") {
  std::map<std::string, std::string> prose;
  DocSections& sections = doc_sections(prose);
  std::map<std::string, std::set<std::string>> found;  // by section
  std::size_t checked = 0;
  const DocumentedModels models = documented_models();
  for (const Component* component : models.components()) {
    {
      const std::string& section = component->config_section();
      for (const auto& spec : component->inputs()) {
        if (spec.config_key.empty()) continue;
        ++checked;
        for (auto& difference : differences(spec, sections[section], prose[section])) {
          found[section].insert(std::move(difference));
        }
      }
    }
  }
  CHECK(checked > 100);
  for (const auto& [section, list] : found) {
    std::string text;
    for (const auto& difference : list) text += "  " + difference + "\n";
    INFO("section " << section << ":\n" << text);
    CHECK(list.empty());
  }
}

TEST_CASE("docs/config.md's optimization table gives kBackendOptions' defaults and ranges",
          "[docs]") {
  std::map<std::string, std::string> prose;
  const auto& rows = doc_sections(prose)["optimization"];
  std::vector<std::string> found;
  for (const auto& option : kBackendOptions) {
    const std::string name(option.name);
    const DocRow* row = find_row(rows, name);
    if (row == nullptr) {
      found.push_back(name + ": no row");
      continue;
    }
    const auto documented_default = leading_number(cell(*row, {"default"}));
    if (!documented_default || !same_number(*documented_default, option.default_value())) {
      found.push_back(name + ": default " + cell(*row, {"default"}) + ", declared " +
                      format_number(option.default_value()));
    }
    const std::string range_cell = cell(*row, {"allowed range", "allowed", "range"});
    const auto range = documented_range(range_cell);
    if (!range || !same_bounds(*range, option.bounds)) {
      found.push_back(name + ": range " + range_cell + ", declared " + option.bounds.describe());
    }
  }
  std::string text;
  for (const auto& difference : found) text += "  " + difference + "\n";
  INFO("differences:\n" << text);
  CHECK(found.empty());
}
