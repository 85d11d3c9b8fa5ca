#pragma once

// A study file: the base config, what to run at each point (the coupled convergence or one
// discipline), the inputs to vary and how (grid, Latin hypercube, Sobol), the outputs to record.
// Reading it checks everything against the assembled model, so a bad study stops before any
// database is touched.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "core/registry.hpp"
#include "optimizers/sweep/sampling.hpp"

namespace tandem::sweep {

enum class RunMode { converge, discipline };
enum class Design { grid, latin_hypercube, sobol };

// One varied quantity. Several model inputs may be tied to one value (e.g. cg.x_fwd_m and
// cg.x_aft_m both set to the swept x_cg); each gets its own column.
struct StudyInput {
  std::vector<std::string> names;
  std::vector<std::size_t> slots;  // value-vector index of each name
  std::string pointer;             // its place in the study file, for messages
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
  // The values every case starts from: the assembled base config with the study's "fixed"
  // values applied.
  std::vector<double> start;
  std::optional<std::string> database;  // the study's "database" key
  std::shared_ptr<const Problem> problem;
};

// Reads and checks a study; assembles the base config once. Throws InputError naming the key
// (a JSON pointer into the study file) for every mistake: unknown input names (with the closest
// match), empty ranges, zero samples, values outside an input's range, duplicate cases.
[[nodiscard]] Study read_study(const Registry& registry, const std::filesystem::path& path);
[[nodiscard]] Study make_study(const Registry& registry, const nlohmann::json& study,
                               const std::filesystem::path& path);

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
  std::vector<double> unit_;
  std::uint64_t index_ = 0;
};

// Every case as a list: for tests and small studies only (the runner never builds it).
[[nodiscard]] std::vector<std::vector<double>> all_cases(const Study& study);

// FNV-1a 64-bit of a byte string, as 16 hex digits.
[[nodiscard]] std::string hash_text(std::string_view text);
// The key of a case: the hash of its input names and values (every bit of each double).
[[nodiscard]] std::string case_hash(const Study& study, const std::vector<double>& values);

[[nodiscard]] const char* to_string(RunMode mode);
[[nodiscard]] const char* to_string(Design design);

}  // namespace tandem::sweep
