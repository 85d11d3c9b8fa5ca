#pragma once

#include <span>
#include <string>
#include <string_view>

namespace tandem {

// Shortest round-trippable-looking form for messages: 2.5, 1e-06, nan, inf.
[[nodiscard]] std::string format_number(double value);

// The numbers in format_number's form, comma separated: "1, 2.5, nan".
[[nodiscard]] std::string format_numbers(std::span<const double> values);

// Levenshtein distance between two keys.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `key`, or "" when none is close enough to be a likely typo.
[[nodiscard]] std::string closest_match(std::string_view key,
                                        std::span<const std::string> candidates);

}  // namespace tandem
