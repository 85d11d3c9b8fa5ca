#include "disciplines/mass/mass_items.hpp"

#include <algorithm>
#include <set>

#include "core/errors.hpp"

namespace tandem::mass {

const std::vector<std::string>& category_names() {
  static const std::vector<std::string> names = {"empty", "battery", "luggage", "pilot",
                                                 "passenger"};
  return names;
}

namespace {

bool is_identifier(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace

std::vector<ItemKind> read_item_kinds(const std::vector<ConfigNode>& items) {
  std::vector<ItemKind> kinds;
  std::set<std::string> names;
  for (const ConfigNode& node : items) {
    ItemKind kind;
    kind.name = node.string("name");
    if (!is_identifier(kind.name)) {
      throw InputError(node.pointer_of("name"),
                       "item name \"" + kind.name + "\" must use only a-z, 0-9 and _");
    }
    if (!names.insert(kind.name).second) {
      throw InputError(node.pointer_of("name"), "item name \"" + kind.name + "\" is used twice");
    }
    const auto& categories = category_names();
    const std::string category = node.choice("category", categories);
    kind.category = static_cast<Category>(
        std::find(categories.begin(), categories.end(), category) - categories.begin());
    if (kind.category == Category::passenger) kind.row = node.integer("row", 1, 100);
    kinds.push_back(kind);
  }
  return kinds;
}

}  // namespace tandem::mass
