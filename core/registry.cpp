#include "core/registry.hpp"

namespace tandem {

void Registry::add(DisciplineEntry entry) { entries_.push_back(std::move(entry)); }

const DisciplineEntry* Registry::find(const std::string& name) const {
  for (const auto& entry : entries_) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> result;
  for (const auto& entry : entries_) result.push_back(entry.name);
  return result;
}

}  // namespace tandem
