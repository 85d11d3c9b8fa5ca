// tandem._tandem: the engine as a Python extension (issue 18, docs/python.md). The public API is
// the package tandem (python/tandem/__init__.py), which re-exports what is here.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "app/optimum_check.hpp"
#include "app/sweep_command.hpp"
#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "core/result.hpp"
#include "core/summary.hpp"
#include "core/version.hpp"
#include "engine.hpp"
#include "results.hpp"

namespace tandem::python {

void bind_commands(py::module_& module);

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A previous result's "outputs": from a Result, a result dict, or a result file (as
// tandem converge --warm-start reads it).
nlohmann::json warm_outputs(const py::object& warm) {
  if (py::isinstance<Run>(warm)) {
    const Run& run = warm.cast<const Run&>();
    return outputs_json(*run.problem->model, run.run.values);
  }
  nlohmann::json json;
  std::string where = "warm_start";
  if (py::isinstance<py::dict>(warm)) {
    json =
        nlohmann::json::parse(py::module_::import("json").attr("dumps")(warm).cast<std::string>());
  } else {
    const std::string path = py::module_::import("os").attr("fspath")(warm).cast<std::string>();
    py::gil_scoped_release release;
    json = ConfigDocument::load(path, "warm-start file", "warm_start")->json();
    where = path;
  }
  if (!json.contains("outputs") || !json["outputs"].is_object()) {
    throw InputError("warm_start: /outputs",
                     where + " is not a tandem result (it has no \"outputs\" object)");
  }
  return json["outputs"];
}

// An assembled config, reused for every call.
struct PyProblem {
  std::shared_ptr<const Problem> problem;
  std::vector<std::string> constraints;  // names, in RunResult::constraints order
};

PyProblem make_problem(const py::object& config, const py::object& warm_start,
                       const std::vector<std::string>& without) {
  const ConfigText text = config_text(config);
  std::optional<nlohmann::json> warm;
  if (!warm_start.is_none()) warm = warm_outputs(warm_start);
  PyProblem p;
  py::gil_scoped_release release;
  auto document = load_config(text);
  if (!without.empty()) {
    for (const auto& section : without) {
      if (!document->json().contains(section)) {
        throw InputError("without", "the config has no \"" + section + "\" section to leave out");
      }
    }
    // As tandem optimize leaves out the disciplines checked at the optimum (app/optimum_check).
    document = app::without_sections(*document, without);
  }
  p.problem = assemble_converge(document, warm ? &*warm : nullptr);
  p.constraints = constraint_names(*p.problem);
  return p;
}

// Applies {name: value} (a number, or a sequence for a vector input) to `values`.
void apply_inputs(const Problem& problem, std::vector<double>& values, const py::dict& inputs) {
  for (const auto& [key, value] : inputs) {
    const std::string name = py::cast<std::string>(key);
    if (PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr())) {
      set_input(problem, values, input_slot(problem, name), value.cast<double>());
      continue;
    }
    const std::size_t v = parameter_variable(problem, name);
    const VariableInfo& info = problem.model->variables()[v];
    const auto array =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!array) {
      throw InputError("", "\"" + name + "\": expected a number or a sequence of numbers");
    }
    if (info.spec.size == 1 && array.size() == 1 && array.ndim() == 0) {
      set_input(problem, values, input_slot(problem, name), *array.data());
      continue;
    }
    if (array.ndim() != 1 || static_cast<std::size_t>(array.size()) != info.spec.size) {
      throw InputError("", "\"" + name + "\": expected " + std::to_string(info.spec.size) +
                               " number(s), got an array of shape " +
                               py::str(array.attr("shape")).cast<std::string>());
    }
    for (std::size_t k = 0; k < info.spec.size; ++k) {
      set_input(problem, values, Slot{name, info.start + k, v}, array.data()[k]);
    }
  }
}

std::shared_ptr<Run> converge_with(const PyProblem& p, const py::object& inputs) {
  std::vector<double> values = p.problem->start;
  if (!inputs.is_none()) apply_inputs(*p.problem, values, inputs.cast<py::dict>());
  auto run = std::make_shared<Run>();
  run->problem = p.problem;
  {
    py::gil_scoped_release release;
    run->run = converge(*p.problem, std::move(values));
  }
  return run;
}

std::vector<std::size_t> constraint_indices(const PyProblem& p, const py::object& names) {
  std::vector<std::size_t> indices;
  if (names.is_none()) {
    for (std::size_t i = 0; i < p.constraints.size(); ++i) indices.push_back(i);
    return indices;
  }
  for (const auto& item : names) {
    const std::string name = py::cast<std::string>(item);
    const auto it = std::find(p.constraints.begin(), p.constraints.end(), name);
    if (it == p.constraints.end()) {
      throw InputError("",
                       "unknown constraint \"" + name + "\"" + did_you_mean(name, p.constraints));
    }
    indices.push_back(static_cast<std::size_t>(it - p.constraints.begin()));
  }
  return indices;
}

std::vector<Slot> slots(const Problem& problem, const py::object& names, bool inputs) {
  std::vector<Slot> result;
  if (names.is_none()) return result;
  if (py::isinstance<py::str>(names)) {
    throw py::type_error("expected a list of names, got a str");
  }
  for (const auto& item : names) {
    const std::string name = py::cast<std::string>(item);
    result.push_back(inputs ? input_slot(problem, name) : output_slot(problem, name));
  }
  return result;
}

std::size_t thread_count(const py::object& jobs) {
  if (jobs.is_none()) return std::max(1U, std::thread::hardware_concurrency());
  const long long n = jobs.cast<long long>();
  if (n < 1 || n > app::kMaxThreads) {
    throw InputError("jobs", "the thread count must be in [1, " + std::to_string(app::kMaxThreads) +
                                 "], got " + std::to_string(n));
  }
  return static_cast<std::size_t>(n);
}

// One design converged, its requested values written to `out` (outputs then margins).
struct Columns {
  std::vector<Slot> inputs;
  std::vector<Slot> outputs;
  std::vector<std::size_t> constraints;
};

void record(const RunResult& run, const Columns& columns, double* outputs, double* margins,
            bool* holds) {
  for (std::size_t j = 0; j < columns.outputs.size(); ++j) {
    outputs[j] = run.values[columns.outputs[j].index];
  }
  for (std::size_t j = 0; j < columns.constraints.size(); ++j) {
    if (run.constraints_evaluated()) {
      const ConstraintResult& c = run.constraints[columns.constraints[j]];
      margins[j] = c.margin;
      holds[j] = c.holds;
    } else {
      margins[j] = kNaN;
      holds[j] = false;
    }
  }
}

// The rows of `x` (n x k, one column per input) checked against the inputs' ranges.
std::vector<double> checked_rows(const Problem& problem, const Columns& columns,
                                 const py::object& x_object, std::size_t& rows) {
  const auto x = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x_object);
  if (!x) throw py::type_error("expected an array of numbers");
  const std::size_t k = columns.inputs.size();
  if (k == 0) throw InputError("inputs", "name at least one input (one per column)");
  if (x.ndim() == 1 && k == 1) {
    rows = static_cast<std::size_t>(x.shape(0));
  } else if (x.ndim() == 2 && static_cast<std::size_t>(x.shape(1)) == k) {
    rows = static_cast<std::size_t>(x.shape(0));
  } else {
    throw InputError("inputs", "expected an array of shape (n, " + std::to_string(k) +
                                   "), one column per input, got shape " +
                                   py::str(x.attr("shape")).cast<std::string>());
  }
  std::vector<double> data(x.data(), x.data() + rows * k);
  std::vector<double> scratch = problem.start;
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      try {
        set_input(problem, scratch, columns.inputs[j], data[i * k + j]);
      } catch (const InputError& error) {
        const std::string text = error.what();
        const std::string message =
            error.path().empty() ? text
                                 : text.substr(std::min(text.size(), error.path().size() + 2));
        throw InputError(error.path(), "row " + std::to_string(i) + ", " + columns.inputs[j].name +
                                           ": " + message);
      }
    }
  }
  return data;
}

py::dict evaluate_many(const PyProblem& p, const py::object& x, const py::object& inputs,
                       const py::object& outputs, const py::object& constraints,
                       const py::object& jobs) {
  const Problem& problem = *p.problem;
  Columns columns{slots(problem, inputs, true), slots(problem, outputs, false),
                  constraint_indices(p, constraints)};
  std::size_t rows = 0;
  const std::vector<double> data = checked_rows(problem, columns, x, rows);
  const std::size_t threads = std::min(thread_count(jobs), std::max<std::size_t>(rows, 1));
  const std::size_t k = columns.inputs.size(), m = columns.outputs.size(),
                    c = columns.constraints.size();
  std::vector<double> out(rows * m), margins(rows * c);
  std::unique_ptr<bool[]> holds(new bool[rows * c]);
  std::vector<std::int64_t> iterations(rows);
  std::vector<SolveStatus> status(rows, SolveStatus::max_iterations);
  std::atomic<std::size_t> next{0};
  run_parallel(threads, [&](std::size_t, const std::atomic<bool>& stop) {
    std::vector<double> values;
    for (std::size_t i = next.fetch_add(1); i < rows && !stop.load(); i = next.fetch_add(1)) {
      values = problem.start;
      for (std::size_t j = 0; j < k; ++j) values[columns.inputs[j].index] = data[i * k + j];
      const RunResult run = converge(problem, values);
      record(run, columns, out.data() + i * m, margins.data() + i * c, holds.get() + i * c);
      iterations[i] = static_cast<std::int64_t>(run.solve.iterations);
      status[i] = run.solve.status;
    }
  });
  const auto shaped = [&](const std::vector<double>& v, std::size_t columns_count) {
    py::array_t<double> a(
        {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns_count)});
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  py::array_t<bool> holds_array({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(c)});
  std::copy_n(holds.get(), rows * c, holds_array.mutable_data());
  py::array_t<std::int64_t> iterations_array(static_cast<py::ssize_t>(rows));
  std::copy(iterations.begin(), iterations.end(), iterations_array.mutable_data());
  py::list status_list;
  for (const SolveStatus s : status) status_list.append(to_string(s));
  py::list input_names, output_names, constraint_list;
  for (const auto& s : columns.inputs) input_names.append(s.name);
  for (const auto& s : columns.outputs) output_names.append(s.name);
  for (const std::size_t i : columns.constraints) constraint_list.append(p.constraints[i]);
  py::dict result;
  result["inputs"] = py::array_t<double>(
      {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(k)}, data.data());
  result["outputs"] = shaped(out, m);
  result["margins"] = shaped(margins, c);
  result["holds"] = holds_array;
  result["iterations"] = iterations_array;
  result["status"] = status_list;
  result["input_names"] = input_names;
  result["output_names"] = output_names;
  result["constraint_names"] = constraint_list;
  return result;
}

// A plain callable for other frameworks: design vector in, outputs and margins out.
struct VectorFunction {
  PyProblem p;
  Columns columns;
  bool raise_on_failure = true;

  std::vector<double> values_of(const py::object& x_object) const {
    const auto x = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x_object);
    if (!x || x.ndim() > 1 || static_cast<std::size_t>(x.size()) != columns.inputs.size()) {
      throw InputError("x", "expected " + std::to_string(columns.inputs.size()) +
                                " number(s), one per input (" + names(columns.inputs) + ")");
    }
    std::vector<double> values = p.problem->start;
    for (std::size_t j = 0; j < columns.inputs.size(); ++j) {
      set_input(*p.problem, values, columns.inputs[j], x.data()[j]);
    }
    return values;
  }

  static std::string names(const std::vector<Slot>& slots) {
    std::string text;
    for (const auto& s : slots) text += (text.empty() ? "" : ", ") + s.name;
    return text;
  }

  py::array_t<double> call(const py::object& x) const {
    std::vector<double> values = values_of(x);
    RunResult run;
    {
      py::gil_scoped_release release;
      run = converge(*p.problem, std::move(values));
    }
    const std::size_t m = columns.outputs.size(), c = columns.constraints.size();
    py::array_t<double> y(static_cast<py::ssize_t>(m + c));
    double* data = y.mutable_data();
    if (!run.solve.converged()) {
      if (raise_on_failure) {
        const auto& s = run.solve;
        std::string message = p.problem->name + ": the design did not converge (" +
                              to_string(s.status) + " after " + std::to_string(s.iterations) +
                              " iteration(s))";
        if (!s.message.empty()) message += ": " + s.message;
        raise_analysis_error(message, to_string(s.status), s.failed_component, s.iterations);
      }
      std::fill(data, data + m + c, kNaN);
      return y;
    }
    std::unique_ptr<bool[]> holds(new bool[std::max<std::size_t>(c, 1)]);
    record(run, columns, data, data + m, holds.get());
    return y;
  }
};

py::array_t<double> bounds_array(const VectorFunction& f, bool upper) {
  py::array_t<double> a(static_cast<py::ssize_t>(f.columns.inputs.size()));
  for (std::size_t j = 0; j < f.columns.inputs.size(); ++j) {
    const Bounds& b = f.p.problem->model->variables()[f.columns.inputs[j].variable].spec.bounds;
    a.mutable_data()[j] = upper ? b.upper : b.lower;
  }
  return a;
}

py::dict variable_info(const PyProblem& p, const std::string& name) {
  const Slot slot = output_slot(*p.problem, name);
  const Model& model = *p.problem->model;
  const VariableInfo& info = model.variables()[slot.variable];
  py::dict d;
  d["name"] = info.spec.name;
  d["unit"] = info.spec.unit;
  d["size"] = info.spec.size;
  d["description"] = info.spec.description;
  d["bounds"] = py::make_tuple(info.spec.bounds.lower, info.spec.bounds.upper);
  d["bounds_text"] = info.spec.bounds.describe();
  const bool parameter = !info.producer;
  d["input"] = parameter;
  d["producer"] = info.producer ? py::object(py::str(model.components()[*info.producer]->name()))
                                : py::object(py::none());
  d["pointer"] =
      parameter && info.first_consumer
          ? py::object(py::str(parameter_pointer(model, slot.variable, SectionLayout::nested)))
          : py::object(py::none());
  d["start"] = variable_value(*p.problem, p.problem->start, slot.variable);
  return d;
}

py::list specs(std::span<const VariableSpec> list, bool inputs) {
  py::list result;
  for (const auto& spec : list) {
    py::dict d;
    d["name"] = spec.name;
    d["unit"] = spec.unit;
    d["size"] = spec.size;
    d["description"] = spec.description;
    if (inputs) {
      d["config_key"] = spec.config_key;
      d["bounds"] = py::make_tuple(spec.bounds.lower, spec.bounds.upper);
      d["default"] =
          spec.default_value ? py::object(py::float_(*spec.default_value)) : py::object(py::none());
    }
    result.append(d);
  }
  return result;
}

// The structure `tandem list [CONFIG]` prints, as data.
py::list structure(const py::object& config) {
  std::shared_ptr<const Problem> problem;
  std::vector<NotAssessed> not_assessed;
  if (!config.is_none()) {
    const ConfigText text = config_text(config);
    py::gil_scoped_release release;
    auto document = load_config(text);
    problem = assemble_converge(document, nullptr);
    not_assessed = not_assessed_of(*document);
  }
  py::list result;
  for (const auto& entry : registry().entries()) {
    std::unique_ptr<Component> example;
    const Component* component = nullptr;
    if (problem) {
      for (const auto& c : problem->model->components()) {
        if (c->name() == entry.name) component = c.get();
      }
    }
    const bool in_config = component != nullptr;
    if (component == nullptr) {
      const auto document = ConfigDocument::from_json({{entry.name, entry.example}}, "example");
      example = entry.make(ConfigNode::root(document).object(entry.name));
      component = example.get();
    }
    py::dict d;
    d["name"] = entry.name;
    d["description"] = entry.description;
    d["post_convergence"] = entry.post_convergence;
    d["in_config"] = in_config;
    d["not_assessed"] = py::none();
    for (const auto& n : not_assessed) {
      if (n.discipline == entry.name) d["not_assessed"] = n.reason;
    }
    d["inputs"] = specs(component->inputs(), true);
    d["outputs"] = specs(component->outputs(), false);
    py::list constraints;
    for (const auto& c : component->constraints()) {
      py::dict cd;
      cd["name"] = c.name;
      cd["variable"] = c.variable;
      cd["description"] = c.description;
      constraints.append(cd);
    }
    d["constraints"] = constraints;
    result.append(d);
  }
  return result;
}

}  // namespace

}  // namespace tandem::python

PYBIND11_MODULE(_tandem, m) {
  using namespace tandem;
  using namespace tandem::python;
  m.doc() = "the tandem engine (the package tandem re-exports this)";
  m.attr("__version__") = std::string(kVersion);
  register_exceptions(m);
  // The engine logs through spdlog (the optimiser's and the sweep's progress lines): to standard
  // error, warnings and errors only unless tandem.set_log_level says otherwise.
  if (!spdlog::get("tandem")) {
    auto logger = spdlog::stderr_color_mt("tandem");
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("%^%l%$: %v");
    spdlog::set_level(spdlog::level::warn);
  }
  m.def(
      "set_log_level",
      [](const std::string& level) {
        const auto value = spdlog::level::from_str(level);
        if (value == spdlog::level::off && level != "off") {
          throw InputError("level",
                           "expected debug, info, warning, error or off, got \"" + level + "\"");
        }
        spdlog::set_level(value);
      },
      py::arg("level"), "the engine's log level: debug, info, warning (the default), error, off");

  bind_results(m);
  bind_commands(m);

  m.def(
      "disciplines",
      [] {
        py::list list;
        for (const auto& entry : registry().entries()) {
          py::dict d;
          d["name"] = entry.name;
          d["description"] = entry.description;
          d["run_position"] = entry.run_position;
          d["post_convergence"] = entry.post_convergence;
          list.append(d);
        }
        return list;
      },
      "every registered discipline, in the order a converge run executes them");
  m.def("_structure", &structure, py::arg("config") = py::none());

  py::class_<PyProblem>(m, "Problem",
                        "A config assembled once (as tandem converge assembles it); converge and "
                        "evaluate_many change inputs by name without re-parsing or re-assembling.")
      .def(py::init(&make_problem), py::arg("config"), py::arg("warm_start") = py::none(),
           py::arg("without") = std::vector<std::string>())
      .def_property_readonly("name", [](const PyProblem& p) { return p.problem->name; })
      .def_property_readonly("config_hash",
                             [](const PyProblem& p) { return config_hash(*p.problem); })
      .def_property_readonly(
          "inputs",
          [](const PyProblem& p) {
            py::list names;
            for (const std::size_t v : p.problem->model->parameters())
              names.append(p.problem->model->variables()[v].spec.name);
            return names;
          },
          "the names of the model's inputs (the parameters a config gives)")
      .def_property_readonly(
          "variables",
          [](const PyProblem& p) {
            py::list names;
            for (const auto& info : p.problem->model->variables()) names.append(info.spec.name);
            return names;
          },
          "every variable of the model")
      .def_property_readonly("constraint_names", [](const PyProblem& p) { return p.constraints; })
      .def_property_readonly(
          "config", [](const PyProblem& p) { return to_python(p.problem->document->json()); },
          "the assembled config (its extends chain resolved)")
      .def("info", &variable_info, py::arg("name"),
           "a variable's unit, size, description, range, producer, config pointer and start value")
      .def("converge", &converge_with, py::arg("inputs") = py::none(),
           "converges the config with these inputs changed ({name or config pointer: value}); "
           "releases the GIL")
      .def("_evaluate_many", &evaluate_many, py::arg("x"), py::arg("inputs"),
           py::arg("outputs") = py::none(), py::arg("constraints") = py::none(),
           py::arg("jobs") = 1)
      .def(
          "function",
          [](const PyProblem& p, const py::object& inputs, const py::object& outputs,
             const py::object& constraints, const std::string& on_failure) {
            if (on_failure != "raise" && on_failure != "nan") {
              throw InputError("on_failure",
                               "expected \"raise\" or \"nan\", got \"" + on_failure + "\"");
            }
            VectorFunction f{p,
                             {slots(*p.problem, inputs, true), slots(*p.problem, outputs, false),
                              constraint_indices(p, constraints)},
                             on_failure == "raise"};
            if (f.columns.inputs.empty()) throw InputError("inputs", "name at least one input");
            return f;
          },
          py::arg("inputs"), py::arg("outputs") = py::list(), py::arg("constraints") = py::none(),
          py::arg("on_failure") = "raise",
          "a plain callable f(x) -> [outputs..., margins...] for scipy, pymoo, OpenMDAO")
      .def("_time_converge",
           [](const PyProblem& p, std::size_t count) {
             // The C++ loop the overhead benchmark compares Problem.converge with.
             py::gil_scoped_release release;
             const auto start = std::chrono::steady_clock::now();
             for (std::size_t i = 0; i < count; ++i) {
               const RunResult run = converge(*p.problem, p.problem->start);
               if (run.values.empty()) std::abort();
             }
             return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
           })
      .def("__repr__", [](const PyProblem& p) {
        return "<tandem.Problem " + p.problem->name + ": " +
               std::to_string(p.problem->model->components().size()) + " disciplines, " +
               std::to_string(p.problem->model->parameters().size()) + " inputs, " +
               std::to_string(p.constraints.size()) + " constraints>";
      });

  py::class_<VectorFunction>(m, "VectorFunction",
                             "f(x): a numpy vector of design inputs in, a numpy vector of the "
                             "outputs then the constraint margins out.")
      .def("__call__", &VectorFunction::call, py::arg("x"))
      .def(
          "result",
          [](const VectorFunction& f, const py::object& x) {
            std::vector<double> values = f.values_of(x);
            auto run = std::make_shared<Run>();
            run->problem = f.p.problem;
            py::gil_scoped_release release;
            run->run = converge(*f.p.problem, std::move(values));
            return run;
          },
          py::arg("x"), "the full Result at x")
      .def_property_readonly("input_names",
                             [](const VectorFunction& f) {
                               std::vector<std::string> n;
                               for (const auto& s : f.columns.inputs) n.push_back(s.name);
                               return n;
                             })
      .def_property_readonly("output_names",
                             [](const VectorFunction& f) {
                               std::vector<std::string> n;
                               for (const auto& s : f.columns.outputs) n.push_back(s.name);
                               return n;
                             })
      .def_property_readonly("margin_names",
                             [](const VectorFunction& f) {
                               std::vector<std::string> n;
                               for (const auto i : f.columns.constraints)
                                 n.push_back(f.p.constraints[i]);
                               return n;
                             })
      .def_property_readonly(
          "lower", [](const VectorFunction& f) { return bounds_array(f, false); },
          "each input's lower limit (its allowed range; -inf when none)")
      .def_property_readonly("upper", [](const VectorFunction& f) { return bounds_array(f, true); })
      .def_property_readonly(
          "x0",
          [](const VectorFunction& f) {
            py::array_t<double> a(static_cast<py::ssize_t>(f.columns.inputs.size()));
            for (std::size_t j = 0; j < f.columns.inputs.size(); ++j)
              a.mutable_data()[j] = f.p.problem->start[f.columns.inputs[j].index];
            return a;
          },
          "the config's values of the inputs")
      .def_property_readonly("size_in",
                             [](const VectorFunction& f) { return f.columns.inputs.size(); })
      .def_property_readonly("size_out", [](const VectorFunction& f) {
        return f.columns.outputs.size() + f.columns.constraints.size();
      });
}
