#include "optimizers/sweep/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "core/text.hpp"
#include "optimizers/sweep/sampling.hpp"

namespace tandem::sweep {

namespace {

constexpr long kMaxLongCases = static_cast<long>(kMaxCases);

// The study without free text, for the hash: editing a note or the description does not make
// the recorded cases stale.
nlohmann::json without_notes(const nlohmann::json& json) {
  if (json.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : json.items()) {
      if (is_note_key(key) || key == "description") continue;
      out[key] = without_notes(value);
    }
    return out;
  }
  if (json.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& value : json) out.push_back(without_notes(value));
    return out;
  }
  return json;
}

std::vector<std::string> parameter_names(const Model& model) {
  std::vector<std::string> names;
  for (const std::size_t v : model.parameters()) names.push_back(model.variables()[v].spec.name);
  return names;
}

// An input of the study by name or JSON pointer: its model name and value-vector slot.
struct ResolvedInput {
  std::string name;
  std::size_t slot;
};

ResolvedInput resolve_input(const Problem& problem, SectionLayout layout, const std::string& name,
                            const std::string& pointer) {
  const Model& model = *problem.model;
  std::string resolved = name;
  if (name.starts_with("/")) {
    resolved = parameter_name_at(model, name, layout);
    if (resolved.empty()) {
      throw InputError(pointer, "no numeric config input at the JSON pointer \"" + name +
                                    "\" of the base config (tandem list CONFIG shows the inputs)");
    }
  }
  const auto v = model.find(resolved);
  if (!v || model.variables()[*v].producer) {
    const auto names = parameter_names(model);
    const std::string suggestion = closest_match(resolved, names);
    std::string message = "unknown input \"" + resolved + "\"";
    if (v) message = "\"" + resolved + "\" is computed by the model, not an input";
    if (!suggestion.empty()) message += "; did you mean \"" + suggestion + "\"?";
    throw InputError(pointer, message + " (tandem list CONFIG shows the inputs)");
  }
  if (model.variables()[*v].spec.size != 1) {
    throw InputError(pointer, "\"" + resolved + "\" is a vector; only scalar inputs can be swept");
  }
  return {resolved, model.variables()[*v].start};
}

std::vector<std::string> input_names(const ConfigNode& input) {
  const nlohmann::json& name =
      input.json().contains("name") ? input.json()["name"] : nlohmann::json();
  std::vector<std::string> names;
  if (name.is_string()) {
    names.push_back(name.get<std::string>());
  } else if (name.is_array() && !name.empty()) {
    for (const auto& n : name) {
      if (!n.is_string()) break;
      names.push_back(n.get<std::string>());
    }
    if (names.size() != name.size()) names.clear();
  }
  if (names.empty()) {
    throw InputError(input.pointer_of("name"),
                     name.is_null() ? "missing: the input's name (or JSON pointer), or a list of "
                                      "names tied to one value"
                                    : "expected a name or a non-empty list of names, got " +
                                          describe_json_type(name));
  }
  input.document()->mark_read(input.pointer_of("name"));
  return names;
}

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

void check_interval(const ConfigNode& input, double lower, double upper) {
  if (!(lower < upper)) {
    throw InputError(input.pointer_of("upper"),
                     "empty range: lower = " + format_number(lower) +
                         " must be below upper = " + format_number(upper));
  }
}

std::vector<StudyOutput> resolve_outputs(const ConfigNode& root, const Model& model,
                                         const std::set<std::string>& input_columns) {
  std::vector<StudyOutput> outputs;
  auto add = [&](const std::string& column, std::size_t slot) {
    if (input_columns.contains(column)) return;
    for (const auto& o : outputs) {
      if (o.column == column) return;
    }
    outputs.push_back({column, slot});
  };
  if (!root.has("outputs")) {
    for (const auto& info : model.variables()) {
      if (info.producer && info.spec.size == 1) add(info.spec.name, info.start);
    }
    return outputs;
  }
  std::vector<std::string> all;
  for (const auto& info : model.variables()) all.push_back(info.spec.name);
  for (const auto& element : root.array("outputs", 1)) {
    if (!element.json().is_string()) {
      throw InputError(element.pointer(),
                       "expected a variable name, got " + describe_json_type(element.json()));
    }
    element.mark_read();
    std::string name = element.json().get<std::string>();
    std::size_t offset = 0;
    bool indexed = false;
    if (const auto open = name.find('['); open != std::string::npos && name.ends_with("]")) {
      try {
        offset = std::stoul(name.substr(open + 1, name.size() - open - 2));
      } catch (const std::exception&) {
        throw InputError(element.pointer(), "bad element index in \"" + name + "\"");
      }
      name = name.substr(0, open);
      indexed = true;
    }
    const auto v = model.find(name);
    if (!v) {
      const std::string suggestion = closest_match(name, all);
      throw InputError(element.pointer(),
                       "unknown variable \"" + name + "\"" +
                           (suggestion.empty() ? "" : "; did you mean \"" + suggestion + "\"?"));
    }
    const VariableInfo& info = model.variables()[*v];
    if (indexed && offset >= info.spec.size) {
      throw InputError(element.pointer(), name + " has " + std::to_string(info.spec.size) +
                                              " elements; index " + std::to_string(offset) +
                                              " is out of range");
    }
    if (!indexed && info.spec.size > 1) {
      for (std::size_t i = 0; i < info.spec.size; ++i) {
        add(name + "[" + std::to_string(i) + "]", info.start + i);
      }
    } else {
      add(indexed ? name + "[" + std::to_string(offset) + "]" : name, info.start + offset);
    }
  }
  return outputs;
}

}  // namespace

const char* to_string(RunMode mode) {
  return mode == RunMode::converge ? "converge" : "discipline";
}

const char* to_string(Design design) {
  switch (design) {
    case Design::grid:
      return "grid";
    case Design::latin_hypercube:
      return "latin_hypercube";
    case Design::sobol:
      return "sobol";
    case Design::monte_carlo:
      return "monte_carlo";
  }
  return "grid";
}

std::string hash_text(std::string_view text) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

std::string case_hash(const Study& study, std::uint64_t index, const std::vector<double>& values) {
  std::string text = study.hash_by_index ? "case=" + std::to_string(index) + ";" : "";
  for (std::size_t i = 0; i < study.inputs.size(); ++i) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &values[i], sizeof bits);
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(bits));
    for (const auto& name : study.inputs[i].names) text += name + "=" + buffer + ";";
  }
  return hash_text(text);
}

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

namespace {

// The study's "without": discipline sections of the base config left out of every case (e.g.
// the controller tuning, which a design sweep may not need).
void leave_out_sections(const ConfigNode& root, const Registry& registry, nlohmann::json& base) {
  for (const auto& element : root.array("without", 1)) {
    if (!element.json().is_string()) {
      throw InputError(element.pointer(),
                       "expected a discipline name, got " + describe_json_type(element.json()));
    }
    element.mark_read();
    const std::string name = element.json().get<std::string>();
    if (registry.find(name) == nullptr) {
      const std::string suggestion = closest_match(name, registry.names());
      throw InputError(element.pointer(),
                       "unknown discipline \"" + name + "\"" +
                           (suggestion.empty() ? "" : "; did you mean \"" + suggestion + "\"?"));
    }
    if (!base.contains(name)) {
      throw InputError(element.pointer(),
                       "the base config has no section \"" + name + "\" to leave out");
    }
    base.erase(name);
  }
}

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

std::uint64_t bits_of(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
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

}  // namespace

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

namespace {

void read_statistics_options(const ConfigNode& node, StatisticsOptions& options) {
  options.confidence = node.number("confidence", "", open_unit_interval(), options.confidence);
  if (node.has("quantiles")) {
    options.quantiles.clear();
    for (const auto& element : node.array("quantiles", 1)) {
      check_number(element.pointer(), element.json(), "", open_unit_interval());
      element.mark_read();
      options.quantiles.push_back(element.json().get<double>());
    }
  }
  options.bootstrap_samples = static_cast<std::size_t>(node.integer(
      "bootstrap_samples", 100, 1'000'000, static_cast<long>(options.bootstrap_samples)));
}

}  // namespace

Study read_study(const Registry& registry, const std::filesystem::path& path) {
  return make_study(registry, read_json_file(path, "study file"), path);
}

namespace {

// design/refine of a grid study: the number of halvings and the constraints they follow.
void read_refinement(const ConfigNode& refine, Study& study) {
  if (study.design != Design::grid) {
    throw InputError(refine.pointer(),
                     "refinement bisects between neighbouring grid cases: it "
                     "needs \"type\": \"grid\"");
  }
  study.refinement.levels = static_cast<int>(refine.integer("levels", 1, 10));
  if (!refine.has("constraints")) return;
  for (const auto& entry : refine.array("constraints", 1)) {
    const std::string name = entry.json().is_string() ? entry.json().get<std::string>() : "";
    const auto found = std::find(study.constraints.begin(), study.constraints.end(), name);
    if (found == study.constraints.end()) {
      const std::string hint = closest_match(name, study.constraints);
      throw InputError(entry.pointer(),
                       "\"" + name + "\" is no constraint of the base config" +
                           (hint.empty() ? "" : "; did you mean \"" + hint + "\"?"));
    }
    study.refinement.constraints.push_back(
        static_cast<std::size_t>(found - study.constraints.begin()));
  }
}

}  // namespace

Study make_study(const Registry& registry, const nlohmann::json& json,
                 const std::filesystem::path& path) {
  const auto document = ConfigDocument::from_json(json, path.string());
  const ConfigNode root = ConfigNode::root(document);
  Study study;
  study.study_path = path;
  study.study_json = json;
  if (root.has("description")) (void)root.string("description");
  if (root.has("database")) study.database = root.string("database");

  // What runs at each point.
  const auto directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  study.base_path = directory / root.string("base_config");
  // Resolved through its "extends" chain, so the study hash covers every file of the chain (and
  // no output of the run may be one of them).
  const auto base_document =
      ConfigDocument::load(study.base_path, "base config", root.pointer_of("base_config"));
  for (const auto& file : base_document->files()) study.base_files.emplace_back(file);
  nlohmann::json base = base_document->json();
  SectionLayout layout = SectionLayout::nested;
  if (root.has("run") && root.json()["run"].is_object()) {
    const ConfigNode run = root.object("run");
    study.mode = RunMode::discipline;
    study.discipline = run.string("discipline");
    if (root.has("without")) {
      throw InputError(root.pointer_of("without"),
                       "\"without\" leaves disciplines out of a converge run; this study runs "
                       "one discipline on its own");
    }
    const DisciplineEntry* entry = registry.find(study.discipline);
    if (entry == nullptr) {
      const std::string suggestion = closest_match(study.discipline, registry.names());
      throw InputError(run.pointer_of("discipline"),
                       "unknown discipline \"" + study.discipline + "\"" +
                           (suggestion.empty() ? "" : "; did you mean \"" + suggestion + "\"?"));
    }
    // A full config gives its section; otherwise the file is the section itself (configs/eval).
    nlohmann::json section = base.contains(study.discipline) && base[study.discipline].is_object()
                                 ? base[study.discipline]
                                 : base;
    if (const auto coupled = run.optional_object("coupled")) {
      coupled->mark_read();
      for (const auto& [key, value] : coupled->json().items()) section["coupled"][key] = value;
    }
    study.base_json = section;
    layout = SectionLayout::root;
    try {
      study.problem = std::make_shared<const Problem>(assemble_single(
          *entry,
          ConfigDocument::from_json(section, study.base_path.string() + "#/" + study.discipline)));
    } catch (const InputError& error) {
      // A coupled value the study gave in run.coupled is reported where the study gave it.
      const std::string& at = error.path();
      const auto coupled = run.optional_object("coupled");
      const std::size_t end = at.find('/', std::string("/coupled/").size());
      const std::string key = at.starts_with("/coupled/")
                                  ? at.substr(9, end == std::string::npos ? end : end - 9)
                                  : std::string();
      bool given = false;
      if (coupled) {
        for (const auto& [name, value] : coupled->json().items())
          given |= pointer_token(name) == key;
      }
      if (!given) throw;
      const std::string text = error.what();
      throw InputError(run.pointer_of("coupled") + at.substr(std::string("/coupled").size()),
                       text.substr(std::min(text.size(), at.size() + 2)));
    }
  } else {
    (void)root.choice("run", {"converge"}, "converge");  // the only string form of "run"
    if (root.has("without")) leave_out_sections(root, registry, base);
    study.base_json = base;
    study.problem = std::make_shared<const Problem>(
        assemble_problem(registry, ConfigDocument::from_json(base, study.base_path.string())));
  }
  const Problem& problem = *study.problem;

  // Values held fixed for the whole study (base-config inputs changed without editing it).
  study.start = problem.start;
  if (const auto fixed = root.optional_object("fixed")) {
    for (const auto& [key, value] : fixed->json().items()) {
      if (is_note_key(key)) continue;
      const std::string pointer = fixed->pointer_of(key);
      if (!value.is_number()) {
        throw InputError(pointer, "expected a number, got " + describe_json_type(value));
      }
      const ResolvedInput input = resolve_input(problem, layout, key, pointer);
      try {
        set_parameter(problem, study.start, input.name, value.get<double>());
      } catch (const InputError& error) {
        throw InputError(pointer, error.what());
      }
    }
    fixed->mark_read();
  }

  // The design.
  const ConfigNode design = root.object("design");
  const std::string type =
      design.choice("type", {"grid", "latin_hypercube", "sobol", "monte_carlo"});
  study.design = type == "grid"              ? Design::grid
                 : type == "latin_hypercube" ? Design::latin_hypercube
                 : type == "sobol"           ? Design::sobol
                                             : Design::monte_carlo;
  study.uncertainty = root.has("uncertain");
  study.hash_by_index = study.uncertainty || study.design == Design::monte_carlo;
  if (study.uncertainty && (study.design == Design::grid || study.design == Design::sobol)) {
    throw InputError(design.pointer_of("type"),
                     "an uncertainty study samples its distributions with \"monte_carlo\" or "
                     "\"latin_hypercube\", got \"" +
                         type +
                         "\" (a Sobol sequence would need randomised replicates for its "
                         "intervals, which this engine does not make)");
  }
  std::uint64_t samples = 0;
  if (study.design != Design::grid) {
    samples = static_cast<std::uint64_t>(design.integer("samples", 1, kMaxLongCases));
    study.seed =
        static_cast<std::uint64_t>(design.integer("seed", 0, std::numeric_limits<long>::max(), 0));
    study.saltelli = design.boolean("sobol_indices", false);
    if (study.saltelli && !study.uncertainty) {
      throw InputError(design.pointer_of("sobol_indices"),
                       "the Sobol indices are computed for an uncertainty study, one with "
                       "\"uncertain\" inputs");
    }
  }

  const auto inputs = root.has("inputs") || !study.uncertainty ? root.array("inputs", 1)
                                                               : std::vector<ConfigNode>{};
  const auto uncertain = study.uncertainty ? root.array("uncertain", 1) : std::vector<ConfigNode>{};
  const std::size_t dimensions = inputs.size() + uncertain.size();
  if (study.design == Design::sobol && dimensions > kSobolMaxDimensions) {
    throw InputError(root.pointer_of("inputs"),
                     std::to_string(dimensions) + " inputs: the Sobol table has " +
                         std::to_string(kSobolMaxDimensions) + " dimensions");
  }
  std::vector<std::vector<double>> levels;
  std::vector<double> lower, upper;
  std::set<std::string> columns;
  auto resolve_names = [&](const ConfigNode& input) {
    StudyInput item{.names = input_names(input), .slots = {}, .pointer = input.pointer()};
    for (auto& name : item.names) {
      const ResolvedInput resolved = resolve_input(problem, layout, name, input.pointer_of("name"));
      // A JSON pointer is replaced by the input name it points at (columns and hashes use names).
      name = resolved.name;
      item.slots.push_back(resolved.slot);
      if (!columns.insert(name).second) {
        throw InputError(input.pointer_of("name"),
                         "\"" + name + "\" is varied twice in this study");
      }
    }
    return item;
  };
  for (const auto& input : inputs) {
    StudyInput item = resolve_names(input);
    if (study.design == Design::grid) {
      levels.push_back(grid_levels(input));
    } else {
      const double lo = input.number("lower", "", any_value());
      const double hi = input.number("upper", "", any_value());
      check_interval(input, lo, hi);
      lower.push_back(lo);
      upper.push_back(hi);
    }
    study.inputs.push_back(std::move(item));
  }
  for (const auto& entry : uncertain) {
    StudyInput item = resolve_names(entry);
    item.relative = entry.boolean("relative", false);
    item.distribution = read_distribution(entry);
    // The distribution maps the unit coordinate; the interval is unused.
    lower.push_back(0.0);
    upper.push_back(1.0);
    study.inputs.push_back(std::move(item));
  }
  if (study.design == Design::grid) {
    check_grid(study, levels, root.pointer_of("inputs"));
  } else {
    const std::uint64_t per_row = study.saltelli ? dimensions + 2 : 1;
    if (samples > kMaxCases / per_row) {
      throw InputError(design.pointer_of("samples"),
                       std::to_string(samples) + " samples in Saltelli's design make N (k + 2) = " +
                           std::to_string(samples) + " x " + std::to_string(per_row) +
                           " cases; at most " + std::to_string(kMaxCases) + " are supported");
    }
    study.samples = samples;
    study.case_count = samples * per_row;
    study.lower = lower;
    study.upper = upper;
    const std::size_t base_dimensions = dimensions * (study.saltelli ? 2 : 1);
    if (study.design == Design::latin_hypercube) {
      study.latin_start =
          std::make_shared<const LatinHypercubeCursor>(samples, base_dimensions, study.seed);
    } else if (study.design == Design::sobol) {
      study.sobol = std::make_shared<const SobolSequence>(dimensions, study.seed);
    }
    check_samples(study, root.pointer_of(study.uncertainty ? "uncertain" : "inputs"));
  }
  if (const auto statistics = root.optional_object("statistics")) {
    if (!study.uncertainty) {
      throw InputError(statistics->pointer(),
                       "statistics are computed for an uncertainty study, one with \"uncertain\" "
                       "inputs");
    }
    read_statistics_options(*statistics, study.statistics);
  }

  study.outputs = resolve_outputs(root, *problem.model, columns);
  for (const auto& component : problem.model->components()) {
    for (const auto& constraint : component->constraints()) {
      study.constraints.push_back(constraint.name);
    }
  }
  if (const auto refine = design.optional_object("refine")) read_refinement(*refine, study);
  document->check_unknown_keys();

  nlohmann::json defining = without_notes(json);
  defining.erase("database");
  defining.erase("statistics");  // how the cases are summarised, not which cases
  study.study_hash = hash_text(
      nlohmann::json{{"study", defining}, {"base", without_notes(study.base_json)}}.dump());
  return study;
}

}  // namespace tandem::sweep
