#pragma once

// The adapter between Python and the engine: configs from paths or dicts, the converge command's
// assembly, model slots by name, Ctrl-C while C++ works, and the CLI commands' standard output.
// Everything numerical is core's (assemble_problem, converge, result_json); nothing here
// evaluates a discipline.
#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/problem.hpp"
#include "core/registry.hpp"

namespace tandem::python {

namespace py = pybind11;

// The registry of every discipline (make_registry), built once.
[[nodiscard]] const Registry& registry();

// A config given as a path (str or os.PathLike) or as a dict. A dict is serialised with Python's
// json and parsed by the same strict reader as a file (source "<dict>", so that an "extends" in
// it is resolved from the working directory). Needs the GIL.
struct ConfigText {
  std::optional<std::string> path;  // a file
  std::string text;                 // else the dict's JSON text
};
[[nodiscard]] ConfigText config_text(const py::handle& config);
// Parses or loads it (no GIL needed).
[[nodiscard]] std::shared_ptr<ConfigDocument> load_config(const ConfigText& config);

// A new directory under the system's temporary directory, removed with what it holds.
class TempDirectory {
 public:
  TempDirectory();
  ~TempDirectory();
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const;

 private:
  std::string path_;
};

// The file's path, for commands that read a file; a dict is written to a temporary file, removed
// when the object is destroyed.
class ConfigFile {
 public:
  ConfigFile(const ConfigText& config, const std::string& stem);
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::optional<TempDirectory> directory_;
  std::string path_;
};

// Assembles a config as `tandem converge` does (app/converge_assembly.hpp), shared.
[[nodiscard]] std::shared_ptr<const Problem> assemble_converge(
    std::shared_ptr<ConfigDocument> document, const nlohmann::json* warm_outputs);

// A scalar slot of the value vector: a variable by name, an element as name[i], or a parameter
// by its config pointer ("/wing_placement/area_ratio").
struct Slot {
  std::string name;      // as given
  std::size_t index;     // into the value vector
  std::size_t variable;  // into model.variables()
};
// Any variable (an output, a parameter, a coupling variable). Throws InputError.
[[nodiscard]] Slot output_slot(const Problem& problem, const std::string& name);
// A parameter: an input no discipline produces (a vector parameter as name[i]). Throws
// InputError for an unknown name (with the closest match) or a computed variable.
[[nodiscard]] Slot input_slot(const Problem& problem, const std::string& name);
// Every element of a parameter, for a value given as a sequence.
[[nodiscard]] std::size_t parameter_variable(const Problem& problem, const std::string& name);
// Checks `value` against the parameter's range (the check the config reader makes, with its
// message and the parameter's config pointer) and writes it. Throws InputError.
void set_input(const Problem& problem, std::vector<double>& values, const Slot& slot, double value);

// The constraint names of the model, in the order RunResult::constraints lists them.
[[nodiscard]] std::vector<std::string> constraint_names(const Problem& problem);

// Runs `work(worker, stop)` on `threads` threads with the GIL released. The calling thread wakes
// every 50 ms and, with the GIL, checks for signals: on KeyboardInterrupt (or any exception a
// signal handler raises) `stop` is set, the workers are joined (each finishes its current case)
// and the Python exception propagates. A C++ exception of a worker is rethrown after the join.
void run_parallel(
    std::size_t threads,
    const std::function<void(std::size_t worker, const std::atomic<bool>& stop)>& work);

// Runs `work` on a thread of its own with the GIL released, polling for signals as above. Work
// that cannot be stopped (an optimisation) is left to finish in the background on Ctrl-C: the
// KeyboardInterrupt is raised at once, and the thread is joined at interpreter exit
// (join_background, registered with atexit).
void run_abandonable(std::function<void()> work);
void join_background();

// Runs `command` with std::cout captured (the CLI commands print their summaries and `eval` its
// JSON there): returns what it printed. One command at a time holds std::cout.
[[nodiscard]] std::string capture_stdout(const std::function<void()>& command);

// nlohmann::json to Python objects (dict, list, float, int, str, bool, None).
[[nodiscard]] py::object to_python(const nlohmann::json& json);

// The Python exception classes of tandem._errors.
[[noreturn]] void raise_analysis_error(const std::string& message, const std::string& status,
                                       const std::string& component, std::size_t iterations);
void register_exceptions(py::module_& module);

}  // namespace tandem::python
