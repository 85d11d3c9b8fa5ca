#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/component.hpp"
#include "core/config.hpp"

namespace tandem {

// A discipline the engine can assemble, declared beside its component (`discipline()` in its
// folder): its name is also its config section, and its description is the component's own.
struct DisciplineEntry {
  std::string name;
  std::string description;
  // Where the Model runs it (paper section VII): disciplines run in increasing run_position.
  // The shipped ones are spaced by 10, so that a new one fits between two without renumbering.
  int run_position = 0;
  // Builds the component from its config section (structure is read here; numeric inputs are
  // bound later from the component's declared config keys).
  std::function<std::unique_ptr<Component>(const ConfigNode& section)> make;
  // Runs once on the converged design instead of in every pass (derivatives, dynamics, control);
  // such disciplines come after every iterated one.
  bool post_convergence = false;
  // A small valid config section, so `tandem list` can show the variables without a config.
  nlohmann::json example = nlohmann::json::object();
};

// The registry entry of the discipline `declaration` declares, whose component is built from its
// config section: DisciplineComponent(const ConfigNode& section).
template <class DisciplineComponent>
[[nodiscard]] DisciplineEntry declared_discipline(const DisciplineDeclaration& declaration,
                                                  nlohmann::json example) {
  return {.name = declaration.name,
          .description = declaration.description,
          .run_position = declaration.run_position,
          .make = [](const ConfigNode& section) -> std::unique_ptr<Component> {
            return std::make_unique<DisciplineComponent>(section);
          },
          .post_convergence = declaration.post_convergence,
          .example = std::move(example)};
}

// The disciplines in the order the Model runs them (paper section VII).
class Registry {
 public:
  // Places the entry by its run_position, after those of the same position; a second entry of
  // the same name is a programming error (std::logic_error).
  void add(DisciplineEntry entry);
  [[nodiscard]] const DisciplineEntry* find(const std::string& name) const;
  [[nodiscard]] const std::vector<DisciplineEntry>& entries() const { return entries_; }
  [[nodiscard]] std::vector<std::string> names() const;

 private:
  std::vector<DisciplineEntry> entries_;
};

}  // namespace tandem
