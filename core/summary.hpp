#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/problem.hpp"

namespace tandem {

// A discipline that a config leaves out on purpose, and why (its top-level "not_assessed"
// section: {"vertical_tail": "the aircraft has winglets, no fin", ...}). A model that does not
// fit the aircraft is never applied silently (issue 16): the summary and the result say so.
struct NotAssessed {
  std::string discipline;
  std::string reason;
};

// The top-level section naming the disciplines not assessed. Drivers pass it to
// assemble_problem among their driver sections and read it with read_not_assessed.
inline constexpr const char* kNotAssessedSection = "not_assessed";

// Reads and checks the "not_assessed" section of `root` (none: empty), marking it read. Each key
// must name a discipline of `registry` whose section the config does not have, each value be a
// non-empty reason; otherwise throws InputError naming the key's pointer (with the closest
// discipline name for an unknown one). Keys `note`/`note_*` are free text.
[[nodiscard]] std::vector<NotAssessed> read_not_assessed(const Registry& registry,
                                                         const ConfigNode& root);

// The entries of a config's "not_assessed" section as read_not_assessed checked them, in key
// order (none when absent), for the summary and the result.
[[nodiscard]] std::vector<NotAssessed> not_assessed_of(const ConfigDocument& document);

// How much of a run the summary shows.
enum class SummaryDetail {
  brief,  // one screen: status, design variables, binding constraints, a few key outputs each
  full,   // every constraint and every output, at full precision with unit and description
};

// A brief summary lists the constraints whose scaled margin is below this, and counts the others.
inline constexpr double kBindingScaledMargin = 0.05;
// A brief summary shows on one line of at most this many columns the key outputs of a
// discipline that fit (at least one).
inline constexpr std::size_t kBriefWidth = 100;

// A constraint's margin over the magnitude of the bound it is measured against, so that margins
// in different units compare; the margin itself when that bound is 0. Negative when violated.
[[nodiscard]] double scaled_margin(const ConstraintResult& constraint);

// The constraints in the order the summary lists them: violated ones first, then by scaled
// margin, smallest first (binding ones, sized ones among them, lead); ties keep model order.
[[nodiscard]] std::vector<const ConstraintResult*> constraints_by_margin(
    std::span<const ConstraintResult> constraints);

// A screen for a person, its layout documented in README.md ("The summary"): the status (on
// failure the diagnosis with a hint), the design variables (the parameters a discipline flags
// `key`, and `design_variables` that the caller names, e.g. those of the config's optimization
// section), the disciplines the config does not assess (after the status lines: "not assessed:
// <discipline>: <reason>"), the constraint table ordered by constraints_by_margin, then the key
// outputs grouped by the component that produces them. SummaryDetail::full lists every constraint
// and output.
[[nodiscard]] std::string summary_text(const Problem& problem, const RunResult& run,
                                       SummaryDetail detail = SummaryDetail::brief,
                                       std::span<const std::string> design_variables = {});

}  // namespace tandem
