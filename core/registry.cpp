#include "core/registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace tandem {

void Registry::add(DisciplineEntry entry) {
  for (const auto& e : entries_) {
    if (e.name == entry.name) throw std::logic_error("discipline " + entry.name + " added twice");
  }
  const auto after = std::find_if(entries_.begin(), entries_.end(), [&](const DisciplineEntry& e) {
    return e.run_position > entry.run_position;
  });
  entries_.insert(after, std::move(entry));
}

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
