#include "engine.hpp"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/converge_assembly.hpp"
#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "core/summary.hpp"
#include "core/text.hpp"
#include "disciplines/all.hpp"

namespace tandem::python {

const Registry& registry() {
  static const Registry instance = make_registry();
  return instance;
}

ConfigText config_text(const py::handle& config) {
  if (py::isinstance<py::dict>(config)) {
    const py::object dumps = py::module_::import("json").attr("dumps");
    return {std::nullopt, dumps(config).cast<std::string>()};
  }
  if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
    const py::object fspath = py::module_::import("os").attr("fspath");
    return {fspath(config).cast<std::string>(), {}};
  }
  throw py::type_error("a config is a path (str or os.PathLike) or a dict, got " +
                       py::str(py::type::handle_of(config)).cast<std::string>());
}

std::shared_ptr<ConfigDocument> load_config(const ConfigText& config) {
  if (config.path) return ConfigDocument::load(*config.path);
  return ConfigDocument::parse(config.text, "<dict>");
}

TempDirectory::TempDirectory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "tandem-python-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary directory in " +
                             std::filesystem::temp_directory_path().string());
  }
  path_ = pattern;
}

TempDirectory::~TempDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDirectory::file(const std::string& name) const {
  return (std::filesystem::path(path_) / name).string();
}

ConfigFile::ConfigFile(const ConfigText& config, const std::string& stem) {
  if (config.path) {
    path_ = *config.path;
    return;
  }
  directory_.emplace();
  path_ = directory_->file(stem + ".json");
  std::ofstream(path_) << config.text << "\n";
}

std::shared_ptr<const Problem> assemble_converge(std::shared_ptr<ConfigDocument> document,
                                                 const nlohmann::json* warm_outputs) {
  return std::make_shared<const Problem>(
      app::assemble_for_converge(registry(), document, warm_outputs));
}

namespace {

// "name[3]" -> ("name", 3); no index -> ("name", nullopt).
std::pair<std::string, std::optional<std::size_t>> split_index(const std::string& text) {
  if (text.empty() || text.back() != ']') return {text, std::nullopt};
  const auto open = text.rfind('[');
  if (open == std::string::npos || open + 2 > text.size() - 1) return {text, std::nullopt};
  const std::string digits = text.substr(open + 1, text.size() - open - 2);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) {
    return {text, std::nullopt};
  }
  return {text.substr(0, open), static_cast<std::size_t>(std::stoul(digits))};
}

std::vector<std::string> names_of(const Model& model, bool parameters_only) {
  std::vector<std::string> names;
  for (const auto& info : model.variables()) {
    if (!parameters_only || !info.producer) names.push_back(info.spec.name);
  }
  return names;
}

std::size_t element_index(const Model& model, std::size_t variable,
                          const std::optional<std::size_t>& element, const std::string& given) {
  const VariableInfo& info = model.variables()[variable];
  if (!element) {
    if (info.spec.size != 1) {
      throw InputError("", info.spec.name + " is a vector of " + std::to_string(info.spec.size) +
                               " numbers: name an element as " + info.spec.name + "[i]");
    }
    return info.start;
  }
  if (*element >= info.spec.size) {
    throw InputError("", "\"" + given + "\": " + info.spec.name + " has " +
                             std::to_string(info.spec.size) + " element(s)");
  }
  return info.start + *element;
}

}  // namespace

Slot output_slot(const Problem& problem, const std::string& name) {
  const Model& model = *problem.model;
  const auto [base, element] = split_index(name);
  const auto v = model.find(base);
  if (!v) {
    throw InputError(
        "", "unknown variable \"" + name + "\"" + did_you_mean(base, names_of(model, false)));
  }
  return {name, element_index(model, *v, element, name), *v};
}

std::size_t parameter_variable(const Problem& problem, const std::string& given) {
  const Model& model = *problem.model;
  const std::string name =
      given.starts_with("/") ? parameter_name_at(model, given, SectionLayout::nested) : given;
  if (name.empty()) {
    throw InputError(given, "no input of the model has this config pointer");
  }
  const auto v = model.find(name);
  if (!v) {
    throw InputError("",
                     "unknown input \"" + name + "\"" + did_you_mean(name, names_of(model, true)));
  }
  if (model.variables()[*v].producer) {
    throw InputError("", "\"" + name + "\" is not an input of the model: " +
                             model.components()[*model.variables()[*v].producer]->name() +
                             " computes it");
  }
  return *v;
}

Slot input_slot(const Problem& problem, const std::string& name) {
  const auto [base, element] = split_index(name);
  const std::size_t v = parameter_variable(problem, element ? base : name);
  return {name, element_index(*problem.model, v, element, name), v};
}

void set_input(const Problem& problem, std::vector<double>& values, const Slot& slot,
               double value) {
  const VariableInfo& info = problem.model->variables()[slot.variable];
  if (!std::isfinite(value) || !info.spec.bounds.contains(value)) {
    std::string pointer = parameter_pointer(*problem.model, slot.variable, SectionLayout::nested);
    if (info.spec.size > 1) pointer += "/" + std::to_string(slot.index - info.start);
    // The config reader's own check and message; non-finite values by their spelling.
    const nlohmann::json given =
        std::isnan(value) ? nlohmann::json("NaN")
                          : (std::isinf(value) ? nlohmann::json(value > 0 ? "inf" : "-inf")
                                               : nlohmann::json(value));
    check_number(pointer, given, info.spec.unit, info.spec.bounds);
  }
  values[slot.index] = value;
}

std::vector<std::string> constraint_names(const Problem& problem) {
  std::vector<std::string> names;
  for (const auto& c : problem.model->evaluate_constraints(problem.start)) names.push_back(c.name);
  return names;
}

namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(50);

std::mutex g_background_mutex;
std::vector<std::thread> g_background;

// A completion flag the polling thread waits on.
struct Completion {
  std::mutex mutex;
  std::condition_variable changed;
  bool done = false;
  std::exception_ptr error;

  void finish(std::exception_ptr e) {
    std::lock_guard lock(mutex);
    done = true;
    error = std::move(e);
    changed.notify_all();
  }
  // Waits up to one poll interval; true when done.
  bool wait() {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, kPollInterval, [&] { return done; });
  }
};

// With the GIL released: true when a signal handler raised (the error is set).
bool signal_raised() {
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}

}  // namespace

void run_parallel(std::size_t threads,
                  const std::function<void(std::size_t, const std::atomic<bool>&)>& work) {
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> running{threads};
  Completion completion;
  std::mutex error_mutex;
  std::exception_ptr first_error;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (std::size_t t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        try {
          work(t, stop);
        } catch (...) {
          std::lock_guard lock(error_mutex);
          if (!first_error) first_error = std::current_exception();
          stop.store(true);
        }
        if (running.fetch_sub(1) == 1) completion.finish(nullptr);
      });
    }
    while (!completion.wait()) {
      if (signal_raised()) {
        interrupted = true;
        stop.store(true);
        break;
      }
    }
    for (auto& thread : pool) thread.join();
  }
  if (interrupted) throw py::error_already_set();
  if (first_error) std::rethrow_exception(first_error);
}

void run_abandonable(std::function<void()> work) {
  auto completion = std::make_shared<Completion>();
  std::thread thread([completion, work = std::move(work)] {
    try {
      work();
      completion->finish(nullptr);
    } catch (...) {
      completion->finish(std::current_exception());
    }
  });
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    while (!completion->wait()) {
      if (signal_raised()) {
        interrupted = true;
        break;
      }
    }
    if (!interrupted) thread.join();
  }
  if (interrupted) {
    std::lock_guard lock(g_background_mutex);
    g_background.push_back(std::move(thread));
    throw py::error_already_set();
  }
  if (completion->error) std::rethrow_exception(completion->error);
}

void join_background() {
  std::vector<std::thread> threads;
  {
    std::lock_guard lock(g_background_mutex);
    threads.swap(g_background);
  }
  if (threads.empty()) return;
  // At exit: a second Ctrl-C while an abandoned optimisation finishes ends the process at once
  // (the engine cannot be torn down under a running thread).
  py::gil_scoped_release release;
  for (auto& thread : threads) {
    auto completion = std::make_shared<Completion>();
    std::thread waiter([&thread, completion] {
      thread.join();
      completion->finish(nullptr);
    });
    while (!completion->wait()) {
      if (signal_raised()) {
        std::fflush(nullptr);
        std::_Exit(130);
      }
    }
    waiter.join();
  }
}

std::string capture_stdout(const std::function<void()>& command) {
  static std::mutex stdout_mutex;
  std::lock_guard lock(stdout_mutex);
  std::ostringstream text;
  std::streambuf* const original = std::cout.rdbuf(text.rdbuf());
  try {
    command();
  } catch (...) {
    std::cout.rdbuf(original);
    throw;
  }
  std::cout.rdbuf(original);
  return text.str();
}

py::object to_python(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(json.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(json.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(json.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(json.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list(json.size());
      for (std::size_t i = 0; i < json.size(); ++i) list[i] = to_python(json[i]);
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : json.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    default:
      return py::none();
  }
}

namespace {

// tandem._errors, held for the life of the process (never released after the interpreter).
py::object& errors_module() {
  static auto* module = new py::object();
  return *module;
}

}  // namespace

void raise_analysis_error(const std::string& message, const std::string& status,
                          const std::string& component, std::size_t iterations) {
  const py::object error = errors_module().attr("AnalysisError")(
      message, py::arg("status") = status, py::arg("component") = component,
      py::arg("iterations") = iterations);
  PyErr_SetObject(error.get_type().ptr(), error.ptr());
  throw py::error_already_set();
}

void register_exceptions(py::module_& module) {
  errors_module() = py::module_::import("tandem._errors");
  module.attr("InputError") = errors_module().attr("InputError");
  module.attr("AnalysisError") = errors_module().attr("AnalysisError");
  module.attr("TandemError") = errors_module().attr("TandemError");
  py::register_exception_translator([](std::exception_ptr pointer) {
    if (!pointer) return;
    try {
      std::rethrow_exception(pointer);
    } catch (const InputError& error) {
      const std::string text = error.what();
      const std::string& path = error.path();
      const std::string message =
          path.empty() ? text : text.substr(std::min(text.size(), path.size() + 2));
      const py::object exception =
          errors_module().attr("InputError")(message, py::arg("pointer") = path);
      PyErr_SetObject(exception.get_type().ptr(), exception.ptr());
    } catch (const AnalysisError& error) {
      const py::object exception = errors_module().attr("AnalysisError")(
          std::string(error.what()), py::arg("status") = "analysis_failed",
          py::arg("component") = error.component(), py::arg("iterations") = 0);
      PyErr_SetObject(exception.get_type().ptr(), exception.ptr());
    }
  });
}

}  // namespace tandem::python
