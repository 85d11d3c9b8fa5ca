#include "optimizers/sweep/study.hpp"

#include <algorithm>
#include <array>
#include <set>

#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "core/summary.hpp"
#include "core/text.hpp"
#include "optimizers/sweep/study_optimization.hpp"
#include "optimizers/sweep/study_reading.hpp"

namespace tandem::sweep {

using detail::check_grid;
using detail::check_samples;
using detail::grid_levels;
using detail::input_names;
using detail::kMaxLongCases;
using detail::resolve_input;
using detail::resolve_outputs;
using detail::ResolvedInput;

namespace {

// Design's names, in its order: design/type and the database's metadata.
const std::vector<std::string> kDesignNames = {"grid", "latin_hypercube", "sobol", "monte_carlo"};

void check_interval(const ConfigNode& input, double lower, double upper) {
  if (!(lower < upper)) {
    throw InputError(input.pointer_of("upper"),
                     "empty range: lower = " + format_number(lower) +
                         " must be below upper = " + format_number(upper));
  }
}

// The study's "without": discipline sections of the base config left out of every case (e.g.
// the controller tuning, which a design sweep may not need).
// A discipline the base config does not have (left out, or not assessed) is out already: so a
// study may leave out a costly discipline on any base.
void leave_out_sections(const ConfigNode& root, const Registry& registry, nlohmann::json& base) {
  for (const auto& element : root.array("without", 1)) {
    if (!element.json().is_string()) {
      throw InputError(element.pointer(),
                       "expected a discipline name, got " + describe_json_type(element.json()));
    }
    element.mark_read();
    const std::string name = element.json().get<std::string>();
    if (registry.find(name) == nullptr) {
      throw InputError(element.pointer(), "unknown discipline \"" + name + "\"" +
                                              did_you_mean(name, registry.names()));
    }
    base.erase(name);
  }
}

// The "statistics" of an uncertainty study.
void read_statistics_options(const ConfigNode& node, Study& study) {
  if (!study.uncertainty) {
    throw InputError(node.pointer(),
                     "statistics are computed for an uncertainty study, one with \"uncertain\" "
                     "inputs");
  }
  StatisticsOptions& options = study.statistics;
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
      throw InputError(entry.pointer(), "\"" + name + "\" is no constraint of the base config" +
                                            did_you_mean(name, study.constraints));
    }
    study.refinement.constraints.push_back(
        static_cast<std::size_t>(found - study.constraints.begin()));
  }
}

}  // namespace

const char* to_string(RunMode mode) {
  // In the order of the enumerators.
  static constexpr std::array<const char*, 3> kNames = {"converge", "discipline", "optimize"};
  return kNames.at(static_cast<std::size_t>(mode));
}

const char* to_string(Design design) {
  return kDesignNames.at(static_cast<std::size_t>(design)).c_str();
}

Study read_study(const Registry& registry, const std::filesystem::path& path,
                 const StudyOptions& options) {
  return make_study(registry, read_json_file(path, "study file"), path, options);
}

namespace {

// run.discipline: one discipline on its own, on its section of the base config (or on the base
// config itself, when it is a section as configs/eval holds them), with run.coupled given.
// The base config converged once (run.coupled_from = "converged"): the values a one-discipline
// study takes its coupled inputs and its "fixed" {"converged": NAME} values from.
struct ConvergedBase {
  std::shared_ptr<const Problem> problem;
  std::vector<double> values;
};

// The base config's reason for leaving `discipline` out (its not_assessed section), if it does.
std::optional<std::string> not_assessed_reason(const nlohmann::json& base,
                                               const std::string& discipline) {
  const auto section = base.find(kNotAssessedSection);
  if (section == base.end() || !section->is_object()) return std::nullopt;
  const auto entry = section->find(discipline);
  if (entry == section->end() || !entry->is_string()) return std::nullopt;
  return entry->get<std::string>();
}

// The discipline names among the base config's not_assessed keys, for messages ("" if none).
std::string not_assessed_list(const nlohmann::json& base) {
  std::string list;
  const auto section = base.find(kNotAssessedSection);
  if (section == base.end() || !section->is_object()) return list;
  for (const auto& [key, value] : section->items()) {
    if (!is_note_key(key)) list += (list.empty() ? "" : ", ") + key;
  }
  return list;
}

// A whole config (not one discipline's section): it has a section of a registered discipline
// other than `discipline`, or a not_assessed section.
bool is_whole_config(const Registry& registry, const nlohmann::json& base,
                     const std::string& discipline) {
  if (base.contains(kNotAssessedSection)) return true;
  for (const auto& name : registry.names()) {
    if (name != discipline && base.contains(name) && base[name].is_object()) return true;
  }
  return false;
}

// Converges the whole base config once; an InputError at `pointer` when it does not converge,
// since its coupled values are then not a design.
ConvergedBase converge_base(const Registry& registry, const nlohmann::json& base,
                            const Study& study, const std::string& pointer) {
  const auto resolved = ConfigDocument::from_json(base, study.base_path.string());
  (void)read_not_assessed(registry, ConfigNode::root(resolved));
  auto problem = std::make_shared<const Problem>(assemble_problem(registry, resolved));
  RunResult result = converge(*problem, problem->start);
  if (!result.solve.converged()) {
    throw InputError(pointer, "the base config " + study.base_path.string() +
                                  " does not converge (" + to_string(result.solve.status) +
                                  "), so it gives no coupled values: " + result.solve.message);
  }
  return {std::move(problem), std::move(result.values)};
}

// The value of a converged variable, a number or (a vector) an array.
nlohmann::json converged_value(const ConvergedBase& converged, const VariableInfo& info) {
  if (info.spec.size == 1) return converged.values[info.start];
  nlohmann::json values = nlohmann::json::array();
  for (std::size_t i = 0; i < info.spec.size; ++i) {
    values.push_back(converged.values[info.start + i]);
  }
  return values;
}

// Writes into `section` what `discipline` reads from other disciplines, at the converged whole
// model's values: each coupled input (no config key: an output of another discipline, or another
// section's parameter) into "coupled", and each key that restates a quantity another discipline
// owns and sizes (elevon.front_delta_cl in wing_placement) at its key.
void take_converged_values(const ConvergedBase& converged, const std::string& discipline,
                           nlohmann::json& section) {
  const Model& model = *converged.problem->model;
  for (const auto& component : model.components()) {
    if (component->config_section() != discipline) continue;
    for (const auto& input : component->inputs()) {
      if (input.config_key.empty()) {
        if (const auto v = model.find(input.name)) {
          section["coupled"][input.name] = converged_value(converged, model.variables()[*v]);
        }
        continue;
      }
      // A key whose quantity another discipline produces in the whole model (under its own name
      // or its owner's) is left out of a whole config: the one discipline takes the produced value.
      for (const std::string& name : {input.name, input.owner}) {
        const auto v = name.empty() ? std::nullopt : model.find(name);
        if (!v || !model.variables()[*v].producer) continue;
        section[nlohmann::json::json_pointer("/" + input.config_key)] =
            converged_value(converged, model.variables()[*v]);
        break;
      }
    }
  }
}

void assemble_discipline_run(const ConfigNode& root, const Registry& registry,
                             const nlohmann::json& base, Study& study,
                             std::optional<ConvergedBase>& converged) {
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
    throw InputError(run.pointer_of("discipline"),
                     "unknown discipline \"" + study.discipline + "\"" +
                         did_you_mean(study.discipline, registry.names()));
  }
  // A full config gives its section; otherwise the file is the section itself (configs/eval).
  const bool whole = is_whole_config(registry, base, study.discipline);
  if (const auto reason = not_assessed_reason(base, study.discipline)) {
    throw InputError(run.pointer_of("discipline"),
                     "the base config " + study.base_path.string() + " does not assess \"" +
                         study.discipline +
                         "\", which this study runs (its not_assessed: " + *reason + ")");
  }
  if (whole && !(base.contains(study.discipline) && base[study.discipline].is_object())) {
    throw InputError(run.pointer_of("discipline"), "the base config " + study.base_path.string() +
                                                       " has no \"" + study.discipline +
                                                       "\" section, which this study runs");
  }
  nlohmann::json section = whole ? base[study.discipline] : base;
  if (run.has("coupled_from")) {
    (void)run.choice("coupled_from", {"converged"});
    if (!whole) {
      throw InputError(run.pointer_of("coupled_from"),
                       "\"converged\" takes the coupled values from a converged run of the base "
                       "config, which must be a whole config; " +
                           study.base_path.string() + " is a discipline section");
    }
    converged = converge_base(registry, base, study, run.pointer_of("coupled_from"));
    take_converged_values(*converged, study.discipline, section);
  }
  if (const auto coupled = run.optional_object("coupled")) {
    coupled->mark_read();
    for (const auto& [key, value] : coupled->json().items()) section["coupled"][key] = value;
  }
  study.base_json = section;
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
      for (const auto& [name, value] : coupled->json().items()) given |= pointer_token(name) == key;
    }
    if (!given) throw;
    const std::string text = error.what();
    throw InputError(run.pointer_of("coupled") + at.substr(std::string("/coupled").size()),
                     text.substr(std::min(text.size(), at.size() + 2)));
  }
}

// What runs at each point: the base config (resolved through its "extends" chain, so the study
// hash covers every file of the chain) assembled once, whole or as one discipline. Returns how
// the base config's JSON pointers map onto input names.
// The base is the study's base_config (relative to the study's folder), or --base-config.
SectionLayout assemble_base(const ConfigNode& root, const Registry& registry,
                            const std::filesystem::path& path, const StudyOptions& options,
                            Study& study, std::optional<ConvergedBase>& converged) {
  const auto directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string pointer = kBaseConfigOption;
  if (options.base_config) {
    if (root.has("base_config")) (void)root.string("base_config");  // replaced
    study.base_path = *options.base_config;
  } else if (!root.has("base_config")) {
    throw InputError(root.pointer_of("base_config"),
                     "missing: the config the study runs on (or give it on the command line: "
                     "tandem sweep STUDY --base-config FILE)");
  } else {
    study.base_path = directory / root.string("base_config");
    pointer = root.pointer_of("base_config");
  }
  const auto base_document = ConfigDocument::load(study.base_path, "base config", pointer);
  for (const auto& file : base_document->files()) study.base_files.emplace_back(file);
  nlohmann::json base = base_document->json();
  if (root.has("run") && root.json()["run"].is_object()) {
    assemble_discipline_run(root, registry, base, study, converged);
    return SectionLayout::root;
  }
  // The string forms of "run": the coupled convergence, or the optimisation per case.
  const std::string run = root.choice("run", {"converge", "optimize"}, "converge");
  if (root.has("without")) leave_out_sections(root, registry, base);
  if (run == "optimize") {
    assemble_optimization_run(root, registry, base, study);
    return SectionLayout::nested;
  }
  study.base_json = base;
  // A base config's not_assessed section is checked (and so read) before the assembly.
  const auto resolved = ConfigDocument::from_json(base, study.base_path.string());
  (void)read_not_assessed(registry, ConfigNode::root(resolved));
  study.problem = std::make_shared<const Problem>(assemble_problem(registry, resolved));
  return SectionLayout::nested;
}

// Values held fixed for the whole study (base-config inputs changed without editing it).
// A value is a number, or {"converged": NAME}: NAME's value in the converged base config (a
// study with run.coupled_from "converged"), e.g. the sized thrust held fixed.
void read_fixed(const ConfigNode& root, SectionLayout layout,
                const std::optional<ConvergedBase>& converged, Study& study) {
  const Problem& problem = *study.problem;
  study.start = problem.start;
  if (const auto fixed = root.optional_object("fixed")) {
    for (const auto& [key, value] : fixed->json().items()) {
      if (is_note_key(key)) continue;
      const std::string pointer = fixed->pointer_of(key);
      double number = 0.0;
      if (value.is_object() && value.size() == 1 && value.contains("converged")) {
        const nlohmann::json& name = value["converged"];
        if (!converged) {
          throw InputError(pointer + "/converged",
                           "a converged value needs a converged base config: "
                           "\"run\": {\"discipline\": ..., \"coupled_from\": \"converged\"}");
        }
        const Model& model = *converged->problem->model;
        const auto v = name.is_string() ? model.find(name.get<std::string>()) : std::nullopt;
        if (!v || model.variables()[*v].spec.size != 1) {
          std::vector<std::string> all;
          for (const auto& info : model.variables()) all.push_back(info.spec.name);
          const std::string text = name.is_string() ? name.get<std::string>() : name.dump();
          throw InputError(pointer + "/converged",
                           "no scalar variable \"" + text + "\" in the base config " +
                               study.base_path.string() + did_you_mean(text, all));
        }
        number = converged->values[model.variables()[*v].start];
      } else if (value.is_number()) {
        number = value.get<double>();
      } else {
        throw InputError(pointer, "expected a number or {\"converged\": NAME}, got " +
                                      describe_json_type(value));
      }
      const ResolvedInput input = resolve_input(problem, layout, key, pointer);
      try {
        set_parameter(problem, study.start, input.name, number);
      } catch (const InputError& error) {
        throw InputError(pointer, error.what());
      }
    }
    fixed->mark_read();
  }
}

// design/type, and for a sampled design its samples, seed and sobol_indices. Returns the
// number of samples (0 for a grid).
std::uint64_t read_design(const ConfigNode& root, const ConfigNode& design, Study& study) {
  const std::string type = design.choice("type", kDesignNames);
  study.design = static_cast<Design>(std::find(kDesignNames.begin(), kDesignNames.end(), type) -
                                     kDesignNames.begin());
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
  return samples;
}

// The sampled design's size and generator, once its inputs are known.
void size_sampled_design(const ConfigNode& root, const ConfigNode& design, std::uint64_t samples,
                         const std::vector<double>& lower, const std::vector<double>& upper,
                         Study& study) {
  const std::size_t dimensions = study.inputs.size();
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

// The varied inputs ("inputs", and for an uncertainty study "uncertain") with their levels,
// ranges or distributions; sets the cases. Returns the input columns.
std::set<std::string> read_inputs(const ConfigNode& root, const ConfigNode& design,
                                  SectionLayout layout, std::uint64_t samples, Study& study) {
  const Problem& problem = *study.problem;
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
    size_sampled_design(root, design, samples, lower, upper, study);
  }
  return columns;
}

}  // namespace

Study make_study(const Registry& registry, const nlohmann::json& json,
                 const std::filesystem::path& path, const StudyOptions& options) {
  const auto document = ConfigDocument::from_json(json, path.string());
  const ConfigNode root = ConfigNode::root(document);
  Study study;
  study.study_path = path;
  study.study_json = json;
  // The study as run names the base it runs on (the recorded study_json, and the hash).
  if (options.base_config) {
    study.study_json["base_config"] =
        std::filesystem::absolute(*options.base_config).lexically_normal().string();
  }
  if (root.has("description")) (void)root.string("description");
  if (root.has("database")) study.database = root.string("database");
  std::optional<ConvergedBase> converged;
  const SectionLayout layout = assemble_base(root, registry, path, options, study, converged);
  read_fixed(root, layout, converged, study);
  const ConfigNode design = root.object("design");
  const std::uint64_t samples = read_design(root, design, study);
  const std::set<std::string> columns = read_inputs(root, design, layout, samples, study);
  if (study.mode == RunMode::optimize) check_inputs_are_not_design_variables(study);
  if (const auto statistics = root.optional_object("statistics")) {
    read_statistics_options(*statistics, study);
  }
  try {
    study.outputs = resolve_outputs(root, *study.problem->model, columns);
  } catch (const InputError& error) {
    // A variable of a discipline the base leaves out is no typo: say which ones it leaves out.
    const std::string list = not_assessed_list(study.base_json);
    const std::string text = error.what();
    if (list.empty() || text.find("unknown variable") == std::string::npos) throw;
    throw InputError(error.path(), text.substr(std::min(text.size(), error.path().size() + 2)) +
                                       " (the base config " + study.base_path.string() +
                                       " does not assess " + list + ")");
  }
  for (const auto& component : study.problem->model->components()) {
    for (const auto& constraint : component->constraints()) {
      study.constraints.push_back(constraint.name);
    }
  }
  if (const auto refine = design.optional_object("refine")) read_refinement(*refine, study);
  document->check_unknown_keys();
  study.study_hash = detail::study_hash(study.study_json, study.base_json);
  return study;
}

}  // namespace tandem::sweep
