#pragma once

// A study file: the base config, what to run at each point (the coupled convergence, one
// discipline, or the optimisation), the inputs to vary and how (grid, Latin hypercube, Sobol), the
// outputs to record. Reading it checks everything against the assembled model, so a bad study stops
// before any database is touched.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "core/registry.hpp"
#include "optimizers/config_reader.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/sweep/distributions.hpp"
#include "optimizers/sweep/sampling.hpp"

namespace tandem::sweep {

enum class RunMode { converge, discipline, optimize };
enum class Design { grid, latin_hypercube, sobol, monte_carlo };

// One varied quantity. Several model inputs may be tied to one value (e.g. cg.x_fwd_m and
// cg.x_aft_m both set to the swept x_cg); each gets its own column.
struct StudyInput {
  std::vector<std::string> names;
  std::vector<std::size_t> slots;  // value-vector index of each name
  std::string pointer;             // its place in the study file, for messages
  // An uncertain input (the study's "uncertain" list): its value is the distribution's quantile
  // of the unit-cube coordinate; without one, the coordinate is scaled onto [lower, upper].
  std::optional<Distribution> distribution = {};
  // The sampled value is a factor on each name's base-config value (a +-25 % scatter is one
  // line), not the value itself.
  bool relative = false;
};

// What an uncertainty study reports (docs/config.md, "statistics"); not part of the study hash,
// since it changes no case.
struct StatisticsOptions {
  double confidence = 0.95;  // of every interval
  std::vector<double> quantiles = {0.05, 0.95};
  std::size_t bootstrap_samples = 1000;  // for the Sobol indices' intervals
};

// A recorded quantity: an output (or any model variable) by name, a vector element as name[i].
struct StudyOutput {
  std::string column;
  std::size_t slot;
};

struct Study {
  std::filesystem::path study_path;
  std::filesystem::path base_path;
  // The base config and every file of its "extends" chain (base_path first).
  std::vector<std::string> base_files;
  nlohmann::json study_json;  // the study file as read
  nlohmann::json base_json;   // the base config (or the discipline section) as assembled
  std::string study_hash;     // of everything that defines the cases and their results
  RunMode mode = RunMode::converge;
  std::string discipline;  // for RunMode::discipline
  // For RunMode::optimize: the base config's optimization section and its backend.
  std::shared_ptr<const OptimizationConfig> optimization;
  std::shared_ptr<const Optimizer> optimizer;
  Design design = Design::grid;
  std::vector<StudyInput> inputs;
  std::vector<StudyOutput> outputs;
  std::vector<std::string> constraints;
  // The cases, generated on demand by a CaseCursor (never held as a list): `case_count` of them,
  // each one value per input, in study order.
  std::uint64_t case_count = 0;
  std::shared_ptr<const FullFactorial> grid;                // Design::grid
  std::shared_ptr<const LatinHypercubeCursor> latin_start;  // Design::latin_hypercube, at case 0
  std::shared_ptr<const SobolSequence> sobol;               // Design::sobol
  std::vector<double> lower, upper;                         // of the sampled designs
  std::uint64_t seed = 0;                                   // of the sampled designs
  // An uncertainty study: it has "uncertain" inputs, and its statistics are computed when every
  // case is recorded.
  bool uncertainty = false;
  // Cases are keyed by index and values (uncertainty studies and Monte Carlo): repeated points
  // are separate draws, so the study is not checked for them.
  bool hash_by_index = false;
  StatisticsOptions statistics;
  // Saltelli's design for the Sobol indices (design/sobol_indices): `samples` rows of a base
  // design in 2k dimensions, each giving k + 2 consecutive cases: A, B, then A with input i
  // taken from B (Saltelli et al. 2010, section 4), k = inputs.size().
  bool saltelli = false;
  std::uint64_t samples = 0;  // rows of the base design (= case_count without Saltelli)
  // The values every case starts from: the assembled base config with the study's "fixed"
  // values applied.
  std::vector<double> start;
  // Refinement of a grid near the boundaries of its requirements (design/refine; refinement.hpp):
  // `levels` halvings, of the constraints at these indices into `constraints` (empty: all).
  struct Refinement {
    int levels = 0;
    std::vector<std::size_t> constraints;
  };
  Refinement refinement;
  std::optional<std::string> database;  // the study's "database" key
  std::shared_ptr<const Problem> problem;
};

// What the command line changes in a study without editing it.
struct StudyOptions {
  // `tandem sweep --base-config FILE`: the config the study runs on, instead of its
  // "base_config" (which may then be left out). A path from the working directory, not from the
  // study's folder. The study's recorded JSON (and so its hash) names this base.
  std::optional<std::filesystem::path> base_config = std::nullopt;
};

// The key that InputErrors about a --base-config name.
inline constexpr const char* kBaseConfigOption = "--base-config";

// Reads and checks a study; assembles the base config once. Throws InputError naming the key
// (a JSON pointer into the study file) for every mistake: unknown input names (with the closest
// match), empty ranges, zero samples, values outside an input's range, duplicate cases.
[[nodiscard]] Study read_study(const Registry& registry, const std::filesystem::path& path,
                               const StudyOptions& options = {});
[[nodiscard]] Study make_study(const Registry& registry, const nlohmann::json& study,
                               const std::filesystem::path& path, const StudyOptions& options = {});

// The largest study that may run (docs/config.md).
inline constexpr std::uint64_t kMaxCases = 100'000'000;

// Walks a study's cases in order, generating each when it is asked for; copies are independent.
class CaseCursor {
 public:
  explicit CaseCursor(const Study& study);
  // Writes the next case's index and values (one per input); false after the last case.
  bool next(std::uint64_t& index, std::vector<double>& values);

 private:
  const Study* study_;
  std::optional<LatinHypercubeCursor> latin_;
  std::vector<double> row_;  // the current row of the base design (2k wide under Saltelli)
  std::vector<double> unit_;
  std::uint64_t index_ = 0;
};

// Every case as a list: for tests and small studies only (the runner never builds it).
[[nodiscard]] std::vector<std::vector<double>> all_cases(const Study& study);

// FNV-1a 64-bit of a byte string, as 16 hex digits.
[[nodiscard]] std::string hash_text(std::string_view text);
// The key of a case: the hash of its input names and values (every bit of each double); for an
// uncertainty study also its index, since random samples may repeat a point (a discrete input,
// or Saltelli's A and AB_i where B_i equals A_i) and each draw counts.
[[nodiscard]] std::string case_hash(const Study& study, std::uint64_t index,
                                    const std::vector<double>& values);

// The value that name `k` of input `i` takes for a sampled value: the value itself, or for a
// relative input the factor times the base-config value.
[[nodiscard]] double model_value(const Study& study, std::size_t i, std::size_t k, double sampled);

// Monte Carlo coordinate d of row j: a counter-based draw (SplitMix64 of seed, j and d), so any
// row is reproducible on its own and on any thread.
[[nodiscard]] double monte_carlo_unit(std::uint64_t seed, std::uint64_t row, std::size_t dimension,
                                      std::size_t dimensions);

[[nodiscard]] const char* to_string(RunMode mode);
[[nodiscard]] const char* to_string(Design design);

}  // namespace tandem::sweep
