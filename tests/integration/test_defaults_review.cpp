// docs/defaults.md against the code (issue 16 item 3, "no aircraft in the code"): every default a
// discipline declares for a model input is a row of the review, with the same value and a class
// that is no aircraft's design value; and every row is a default that some discipline declares.
// The components are those of every shipped aircraft (configs/*.json), of every one-discipline
// eval config (configs/eval/*.json) and of each discipline's built-in example.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "core/summary.hpp"
#include "core/text.hpp"
#include "tests/support/config_doc_tables.hpp"
#include "tests/support/study_fixtures.hpp"

using namespace tandem;
using namespace tandem::testing;

namespace {

// Every problem the shipped configs assemble, and each discipline built from its example.
struct ReviewedModels {
  std::vector<Problem> problems;
  std::vector<std::unique_ptr<Component>> examples;

  [[nodiscard]] std::vector<const Component*> components() const {
    std::vector<const Component*> all;
    for (const auto& problem : problems) {
      for (const auto& component : problem.model->components()) all.push_back(component.get());
    }
    for (const auto& component : examples) all.push_back(component.get());
    return all;
  }
};

// The discipline of an eval config: the longest registry name that starts the file name.
const DisciplineEntry* eval_discipline(const Registry& registry, const std::string& stem) {
  const DisciplineEntry* found = nullptr;
  for (const auto& entry : registry.entries()) {
    if (stem.starts_with(entry.name) &&
        (found == nullptr || entry.name.size() > found->name.size()))
      found = &entry;
  }
  return found;
}

std::vector<std::filesystem::path> json_files(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& item : std::filesystem::directory_iterator(source_path(folder))) {
    if (item.path().extension() == ".json") files.push_back(item.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

ReviewedModels reviewed_models() {
  const Registry& registry = shared_registry();
  ReviewedModels models;
  for (const auto& file : json_files("configs")) {
    models.problems.push_back(assemble_problem(registry, ConfigDocument::load(file.string()),
                                               nullptr, {"optimization", kNotAssessedSection}));
  }
  for (const auto& file : json_files("configs/eval")) {
    const DisciplineEntry* entry = eval_discipline(registry, file.stem().string());
    REQUIRE(entry != nullptr);
    models.problems.push_back(assemble_single(*entry, ConfigDocument::load(file.string())));
  }
  for (const auto& entry : registry.entries()) {
    const auto example = ConfigDocument::from_json({{entry.name, entry.example}}, "example");
    models.examples.push_back(entry.make(ConfigNode::root(example).object(entry.name)));
  }
  return models;
}

// A key of the review matches `key` exactly, or with a trailing `*` as a prefix (`C*`: the
// derivatives of paper Table 5).
bool matches(const std::string& pattern, const std::string& key) {
  if (pattern.ends_with("*")) return key.starts_with(pattern.substr(0, pattern.size() - 1));
  return pattern == key;
}

struct Review {
  DocSections sections;
  std::map<std::string, std::string> prose;
};

const Review& review() {
  static const Review read = [] {
    Review r;
    r.sections = read_doc_sections(read_file(source_path("docs/defaults.md")), r.prose);
    return r;
  }();
  return read;
}

// The row of `key` in `section`'s table, and which of its keys matched.
const DocRow* review_row(const std::string& section, const std::string& key) {
  const auto found = review().sections.find(section);
  if (found == review().sections.end()) return nullptr;
  for (const auto& row : found->second) {
    for (const auto& pattern : row.keys) {
      if (matches(pattern, key)) return &row;
    }
  }
  return nullptr;
}

// The review's key of an input: its config key, or for a coupled input with a fallback, its name.
std::string review_key(const VariableSpec& spec) {
  return spec.config_key.empty() ? spec.name : spec.config_key;
}

}  // namespace

TEST_CASE("docs/defaults.md lists every declared default with its value and a class a or b",
          "[docs][defaults]") {
  const ReviewedModels models = reviewed_models();
  std::set<std::string> found;
  std::size_t checked = 0;
  for (const Component* component : models.components()) {
    const std::string& section = component->config_section();
    for (const auto& spec : component->inputs()) {
      if (!spec.default_value) continue;
      ++checked;
      const std::string key = review_key(spec);
      const std::string what = "`" + key + "` of `" + section + "` (input " + spec.name +
                               ", default " + format_number(*spec.default_value) + ")";
      const DocRow* row = review_row(section, key);
      if (row == nullptr) {
        found.insert(what +
                     ": no row in docs/defaults.md; an aircraft's design value has no "
                     "default (issue 16 item 3), a constant or method value needs a row");
        continue;
      }
      const std::string at = what + ", docs/defaults.md line " + std::to_string(row->line) + ": ";
      const auto documented = leading_number(cell(*row, {"default"}));
      if (!documented || !same_number(*documented, *spec.default_value)) {
        found.insert(at + "documented default " + cell(*row, {"default"}));
      }
      // An aircraft's design value (class c) has no default: the key is required.
      const std::string kind = cell(*row, {"class"});
      if (kind != "a" && kind != "b") {
        found.insert(at + "class " + kind +
                     ": only a constant (a) or a method value (b) may be "
                     "a default");
      }
      if (trim(cell(*row, {"reason", "source"})).empty()) found.insert(at + "no reason");
    }
  }
  CHECK(checked > 50);
  std::string text;
  for (const auto& difference : found) text += "  " + difference + "\n";
  INFO("differences:\n" << text);
  CHECK(found.empty());
}

TEST_CASE("every row of docs/defaults.md is a default a discipline declares", "[docs][defaults]") {
  const ReviewedModels models = reviewed_models();
  std::set<std::pair<std::string, const DocRow*>> declared;
  for (const Component* component : models.components()) {
    for (const auto& spec : component->inputs()) {
      if (!spec.default_value) continue;
      if (const DocRow* row = review_row(component->config_section(), review_key(spec))) {
        declared.emplace(component->config_section(), row);
      }
    }
  }
  std::vector<std::string> stale;
  std::size_t rows = 0;
  for (const auto& [section, list] : review().sections) {
    for (const auto& row : list) {
      ++rows;
      if (!declared.contains({section, &row})) {
        stale.push_back("`" + section + "` line " + std::to_string(row.line) + " (" +
                        cell(row, {"key"}) + "): no component declares this default");
      }
    }
  }
  CHECK(rows > 50);
  std::string text;
  for (const auto& line : stale) text += "  " + line + "\n";
  INFO("rows without a declared default (remove the row, or the key has become required):\n"
       << text);
  CHECK(stale.empty());
}
