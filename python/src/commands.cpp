// The CLI's commands, called as the CLI calls them (app/commands.cpp, optimize_command.cpp,
// sweep_command.cpp are compiled into the module): their JSON and their databases are the CLI's
// by construction. What they print to standard output is captured and returned.
#include "app/commands.hpp"

#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/optimize_command.hpp"
#include "app/sweep_command.hpp"
#include "core/errors.hpp"
#include "engine.hpp"

namespace tandem::python {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// tandem optimize CONFIG -o <temporary file>: (exit code, the JSON file's text, the summary).
py::tuple optimize(const py::object& config) {
  const ConfigText text = config_text(config);
  struct State {
    int code = 0;
    std::string json;
    std::string summary;
  };
  auto state = std::make_shared<State>();
  // The work owns its state: on Ctrl-C it is left to finish in the background.
  run_abandonable([state, text] {
    const ConfigFile file(text, "config");
    const TempDirectory directory;
    const std::string output = directory.file("optimum.json");
    state->summary =
        capture_stdout([&] { state->code = app::optimize_command(file.path(), output); });
    state->json = read_text(output);
  });
  return py::make_tuple(state->code, state->json, state->summary);
}

app::ProgressStyle progress_style(const std::string& name) {
  if (name == "none") return app::ProgressStyle::none;
  if (name == "lines") return app::ProgressStyle::lines;
  if (name == "bar") return app::ProgressStyle::bar;
  if (name == "auto") return app::ProgressStyle::automatic;
  throw InputError("progress",
                   "expected \"none\", \"lines\", \"bar\" or \"auto\", got \"" + name + "\"");
}

// tandem sweep STUDY [--base-config] [-j] [--restart] [--db] [--csv] [--progress]: (exit code,
// the report). The command installs its own SIGINT handler while it runs: Ctrl-C stops the study
// cleanly (cases in flight are finished and recorded) and it returns 130.
py::tuple sweep(const py::object& study, const py::object& base_config, const py::object& jobs,
                bool restart, const py::object& database, const py::object& csv,
                const std::string& progress) {
  const py::object fspath = py::module_::import("os").attr("fspath");
  app::SweepCommandOptions options;
  options.study_path = fspath(study).cast<std::string>();
  if (!base_config.is_none()) options.base_config = fspath(base_config).cast<std::string>();
  if (!jobs.is_none()) options.threads = jobs.cast<long long>();
  options.restart = restart;
  if (!database.is_none()) options.database_path = fspath(database).cast<std::string>();
  if (!csv.is_none()) options.csv_path = fspath(csv).cast<std::string>();
  options.progress = progress_style(progress);
  int code = 0;
  std::string report;
  {
    py::gil_scoped_release release;
    report = capture_stdout([&] { code = app::sweep_command(options); });
  }
  return py::make_tuple(code, report);
}

// tandem eval DISCIPLINE INPUT: (exit code, the JSON it prints).
py::tuple evaluate(const std::string& discipline, const py::object& inputs) {
  const ConfigText text = config_text(inputs);
  int code = 0;
  std::string printed;
  {
    py::gil_scoped_release release;
    const ConfigFile file(text, discipline);
    printed = capture_stdout([&] { code = app::eval_command(discipline, file.path()); });
  }
  return py::make_tuple(code, printed);
}

// tandem list [CONFIG]: what it prints.
std::string list(const py::object& config) {
  std::optional<ConfigText> text;
  if (!config.is_none()) text = config_text(config);
  py::gil_scoped_release release;
  std::optional<ConfigFile> file;
  std::optional<std::string> path;
  if (text) {
    file.emplace(*text, "config");
    path = file->path();
  }
  return capture_stdout([&] { (void)app::list_command(path); });
}

}  // namespace

void bind_commands(py::module_& module) {
  module.def("_optimize", &optimize, py::arg("config"));
  module.def("_sweep", &sweep, py::arg("study"), py::arg("base_config"), py::arg("jobs"),
             py::arg("restart"), py::arg("db"), py::arg("csv"), py::arg("progress"));
  module.def("_evaluate", &evaluate, py::arg("discipline"), py::arg("inputs"));
  module.def("_list", &list, py::arg("config"));
  module.def("_join_background", &join_background);
}

}  // namespace tandem::python
