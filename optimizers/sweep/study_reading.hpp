#pragma once

// What the parts of the study reader share (study.cpp reads the file, study_names.cpp resolves
// its names against the model, study_cases.cpp generates and checks its cases, study_hash.cpp
// keys them); not for use outside optimizers/sweep/study*.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/parameters.hpp"
#include "optimizers/sweep/study.hpp"

namespace tandem::sweep::detail {

inline constexpr long kMaxLongCases = static_cast<long>(kMaxCases);

// An input of the study by name or JSON pointer: its model name and value-vector slot.
struct ResolvedInput {
  std::string name;
  std::size_t slot;
};

// Resolves a name (or a JSON pointer into the base config, laid out as `layout`) to a scalar
// input of the model; InputError at `pointer` otherwise, with the closest input name.
[[nodiscard]] ResolvedInput resolve_input(const Problem& problem, SectionLayout layout,
                                          const std::string& name, const std::string& pointer);
// The "name" of an input entry: one name, or a list of names tied to one value.
[[nodiscard]] std::vector<std::string> input_names(const ConfigNode& input);
// The recorded columns: the study's "outputs" (name or name[i]; a vector is every element), or
// every scalar output; none of `input_columns`, none twice.
[[nodiscard]] std::vector<StudyOutput> resolve_outputs(const ConfigNode& root, const Model& model,
                                                       const std::set<std::string>& input_columns);

// The levels of one grid input: "values" (a list) or "linspace" {from, to, count}.
[[nodiscard]] std::vector<double> grid_levels(const ConfigNode& input);
// Checks the grid of `levels` and sets study.grid and study.case_count (the InputError names
// `pointer`).
void check_grid(Study& study, const std::vector<std::vector<double>>& levels,
                const std::string& pointer);
// Checks every value of a sampled design against its input's range, and for repeated cases.
void check_samples(const Study& study, const std::string& pointer);

// Every bit of a double, for hashes and repeat checks.
[[nodiscard]] std::uint64_t bits_of(double value);
// The hash of everything that defines a study's cases and their results: the study file without
// free text, its database and its statistics, and the base config it runs.
[[nodiscard]] std::string study_hash(const nlohmann::json& study, const nlohmann::json& base);

}  // namespace tandem::sweep::detail
