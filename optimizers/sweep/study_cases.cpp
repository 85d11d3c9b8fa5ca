#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/errors.hpp"
#include "core/text.hpp"
#include "optimizers/sweep/study_reading.hpp"

namespace tandem::sweep {

namespace {

// Sets one value of input i in a scratch vector; an out-of-range value names the input.
void check_value(const Study& study, std::size_t i, double value, std::vector<double>& scratch) {
  for (std::size_t k = 0; k < study.inputs[i].names.size(); ++k) {
    try {
      set_parameter(*study.problem, scratch, study.inputs[i].names[k],
                    model_value(study, i, k, value));
    } catch (const InputError& error) {
      throw InputError(study.inputs[i].pointer, error.what());
    }
  }
}

[[noreturn]] void throw_repeated(const std::string& pointer) {
  throw InputError(pointer, "the design lists a case twice (repeated values)");
}

}  // namespace

namespace detail {

// The levels of one grid input: "values" (a list) or "linspace" {from, to, count}.
std::vector<double> grid_levels(const ConfigNode& input) {
  if (input.has("values") == input.has("linspace")) {
    throw InputError(input.pointer(),
                     "a grid input needs exactly one of \"values\" (a list) or \"linspace\" "
                     "({\"from\", \"to\", \"count\"})");
  }
  if (input.has("values")) {
    std::vector<double> values;
    for (const auto& element : input.array("values", 1)) {
      if (!element.json().is_number()) {
        throw InputError(element.pointer(),
                         "expected a number, got " + describe_json_type(element.json()));
      }
      element.mark_read();
      values.push_back(element.json().get<double>());
    }
    return values;
  }
  const ConfigNode range = input.object("linspace");
  const double from = range.number("from", "", any_value());
  const double to = range.number("to", "", any_value());
  const long count = range.integer("count", 1, kMaxLongCases);
  if (count > 1 && !(from != to)) {
    throw InputError(range.pointer(), "empty range: from = to = " + format_number(from) +
                                          " with count " + std::to_string(count));
  }
  return linspace(from, to, static_cast<std::size_t>(count));
}

// A grid: counted with overflow checks before anything is generated; every level checked once
// (a case is valid when each of its values is); a case repeats exactly when a level does.
void check_grid(Study& study, const std::vector<std::vector<double>>& levels,
                const std::string& pointer) {
  std::string product;
  for (const auto& level : levels) {
    product += (product.empty() ? "" : " x ") + std::to_string(level.size());
  }
  auto grid = std::make_shared<const FullFactorial>(levels);
  if (grid->overflows() || grid->count() > kMaxCases) {
    throw InputError(pointer, "the grid has " +
                                  (grid->overflows() ? "more than " + std::to_string(grid->count())
                                                     : std::to_string(grid->count())) +
                                  " cases (" + product + " levels); at most " +
                                  std::to_string(kMaxCases) + " are supported");
  }
  std::vector<double> scratch = study.start;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    std::set<std::uint64_t> seen;
    for (const double value : levels[i]) {
      check_value(study, i, value, scratch);
      if (!seen.insert(bits_of(value)).second) throw_repeated(pointer);
    }
  }
  study.case_count = grid->count();
  study.grid = std::move(grid);
}

// A sampled design: one pass over the cases (none kept) checks each input's smallest and largest
// value against its range, which covers every value in between. Cases can repeat only where the
// scaling rounds two distinct unit-cube points to one double. Along the first input, scaled values
// are non-decreasing in the unit coordinate, so it is enough that no two neighbours in that
// order are equal: Sobol's first n points are 2^-ceil(log2 n) apart there (checked by the width
// of the range against the rounding), a Latin hypercube's lie one per stratum (checked by
// comparing neighbouring strata). Only if that fails are all case hashes compared.
void check_samples(const Study& study, const std::string& pointer) {
  const std::size_t dimensions = study.inputs.size();
  std::vector<double> lowest(dimensions, std::numeric_limits<double>::infinity());
  std::vector<double> highest(dimensions, -std::numeric_limits<double>::infinity());
  bool maybe_repeated = false;
  std::vector<double> by_stratum;  // the first input's value in each stratum (Latin hypercube)
  if (study.hash_by_index) {
    // Every draw is its own case: nothing to check for repeats.
  } else if (study.design == Design::sobol) {
    unsigned m = 0;
    while (m < 64 && (std::uint64_t{1} << m) < study.case_count) ++m;
    const double width = study.upper[0] - study.lower[0];
    const double magnitude =
        std::max({std::abs(study.lower[0]), std::abs(study.upper[0]), std::abs(width)});
    maybe_repeated = !(std::ldexp(width, -static_cast<int>(m)) >
                       4.0 * magnitude * std::numeric_limits<double>::epsilon());
  } else {
    by_stratum.resize(study.case_count);
  }
  CaseCursor cursor(study);
  std::uint64_t index = 0;
  std::vector<double> values;
  while (cursor.next(index, values)) {
    for (std::size_t d = 0; d < dimensions; ++d) {
      lowest[d] = std::min(lowest[d], values[d]);
      highest[d] = std::max(highest[d], values[d]);
    }
    if (!by_stratum.empty()) by_stratum[study.latin_start->stratum(0, index)] = values[0];
  }
  for (std::size_t k = 1; k < by_stratum.size(); ++k) {
    if (by_stratum[k] == by_stratum[k - 1]) maybe_repeated = true;
  }
  by_stratum = {};
  std::vector<double> scratch = study.start;
  for (std::size_t d = 0; d < dimensions; ++d) {
    check_value(study, d, lowest[d], scratch);
    check_value(study, d, highest[d], scratch);
  }
  if (!maybe_repeated) return;
  std::set<std::string> hashes;
  CaseCursor again(study);
  while (again.next(index, values)) {
    if (!hashes.insert(case_hash(study, index, values)).second) throw_repeated(pointer);
  }
}

}  // namespace detail

double model_value(const Study& study, std::size_t i, std::size_t k, double sampled) {
  const StudyInput& input = study.inputs[i];
  return input.relative ? sampled * study.start[input.slots[k]] : sampled;
}

double monte_carlo_unit(std::uint64_t seed, std::uint64_t row, std::size_t dimension,
                        std::size_t dimensions) {
  // Draw n = row * dimensions + dimension of SplitMix64 (Steele, Lea and Flood 2014, the
  // generator of java.util.SplittableRandom) started from the seed: its state after n + 1 steps
  // is seed + (n + 1) gamma, so any draw is computed on its own.
  constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = seed + (row * dimensions + dimension + 1) * kGamma;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

CaseCursor::CaseCursor(const Study& study)
    : study_(&study),
      row_(study.inputs.size() * (study.saltelli ? 2 : 1)),
      unit_(study.inputs.size()) {
  if (study.latin_start) latin_.emplace(*study.latin_start);
}

bool CaseCursor::next(std::uint64_t& index, std::vector<double>& values) {
  const Study& study = *study_;
  if (index_ >= study.case_count) return false;
  const std::size_t k = study.inputs.size();
  values.resize(k);
  if (study.grid) {
    study.grid->point(index_, values);
  } else {
    // Saltelli: row j gives cases j (k + 2) + b, b = 0 (A), 1 (B), 2 + i (A with B's input i).
    const std::uint64_t per_row = study.saltelli ? k + 2 : 1;
    const std::uint64_t row = index_ / per_row;
    const std::uint64_t block = index_ % per_row;
    if (block == 0) {
      if (latin_) {
        latin_->next(row_);
      } else if (study.sobol) {
        study.sobol->point(row, row_);
      } else {
        for (std::size_t d = 0; d < row_.size(); ++d) {
          row_[d] = monte_carlo_unit(study.seed, row, d, row_.size());
        }
      }
    }
    for (std::size_t d = 0; d < k; ++d) {
      const bool from_b = block == 1 || (block >= 2 && d == block - 2);
      unit_[d] = row_[from_b ? k + d : d];
    }
    for (std::size_t d = 0; d < k; ++d) {
      const auto& distribution = study.inputs[d].distribution;
      // As scale() does it, for a ranged input.
      values[d] = distribution ? quantile(*distribution, open_unit(unit_[d]))
                               : study.lower[d] + (study.upper[d] - study.lower[d]) * unit_[d];
    }
  }
  index = index_++;
  return true;
}

std::vector<std::vector<double>> all_cases(const Study& study) {
  std::vector<std::vector<double>> cases;
  CaseCursor cursor(study);
  std::uint64_t index = 0;
  std::vector<double> values;
  while (cursor.next(index, values)) cases.push_back(values);
  return cases;
}

}  // namespace tandem::sweep
