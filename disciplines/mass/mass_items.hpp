#pragma once

#include <string>
#include <vector>

#include "core/config.hpp"

// What a mass item is, as both the mass build-up and the CG excursion read it: its name, its
// category (what it counts towards: OEM, battery, payload) and, for a passenger, its seat row.
// The item list belongs to the "mass" section; the "cg_excursion" section reads the same list
// (or, for a stand-alone evaluation, carries its own items with these keys).
namespace tandem::mass {

enum class Category { empty, battery, luggage, pilot, passenger };

// The config spelling of each category, in the order of the enum.
[[nodiscard]] const std::vector<std::string>& category_names();

struct ItemKind {
  std::string name;
  Category category = Category::empty;
  // Seat row of a passenger (1, 2, ...); 0 for every other category.
  long row = 0;
};

// Reads name, category and row of each element of `items` (a config array). Throws InputError
// naming the pointer for a name that is not an identifier (a-z, 0-9, _) or is used twice, an
// unknown category, or a passenger without a row in 1..100.
[[nodiscard]] std::vector<ItemKind> read_item_kinds(const std::vector<ConfigNode>& items);

}  // namespace tandem::mass
