#include "results.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "app/converge_assembly.hpp"
#include "core/result.hpp"
#include "core/summary.hpp"
#include "core/text.hpp"
#include "engine.hpp"

namespace tandem::python {

namespace {

// Every output by name, read on access (a Mapping: [], in, len, iteration, keys, items).
struct Outputs {
  std::shared_ptr<const Run> run;
};

double number_or(const nlohmann::json& value, double otherwise) {
  return value.is_number() ? value.get<double>() : otherwise;
}

ConstraintResult constraint_from_dict(const py::dict& d) {
  const nlohmann::json json =
      nlohmann::json::parse(py::module_::import("json").attr("dumps")(d).cast<std::string>());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ConstraintResult c;
  c.name = json.value("name", "");
  c.variable = json.value("variable", "");
  c.unit = json.value("unit", "");
  c.description = json.value("description", "");
  c.value = number_or(json.value("value", nlohmann::json()), nan);
  c.lower = number_or(json.value("lower", nlohmann::json()), -inf);
  c.upper = number_or(json.value("upper", nlohmann::json()), inf);
  c.margin = number_or(json.value("margin", nlohmann::json()), nan);
  c.holds = json.value("holds", false);
  c.active_by_sizing = json.value("active_by_sizing", false);
  return c;
}

}  // namespace

py::object variable_value(const Problem& problem, std::span<const double> values,
                          std::size_t variable) {
  const VariableInfo& info = problem.model->variables()[variable];
  if (info.spec.size == 1) return py::float_(values[info.start]);
  py::array_t<double> array(static_cast<py::ssize_t>(info.spec.size));
  std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(info.start), info.spec.size,
              array.mutable_data());
  return array;
}

py::object value_by_name(const Problem& problem, std::span<const double> values,
                         const std::string& name) {
  const auto v = problem.model->find(name);
  if (v) return variable_value(problem, values, *v);
  return py::float_(values[output_slot(problem, name).index]);
}

void bind_results(py::module_& module) {
  py::class_<ConstraintResult>(module, "Constraint",
                               "A requirement at a converged design: value, bounds, margin "
                               "(> 0 holds with room, < 0 violated, in the variable's unit).")
      .def_readonly("name", &ConstraintResult::name)
      .def_readonly("variable", &ConstraintResult::variable)
      .def_readonly("unit", &ConstraintResult::unit)
      .def_readonly("description", &ConstraintResult::description)
      .def_readonly("value", &ConstraintResult::value)
      .def_readonly("lower", &ConstraintResult::lower)
      .def_readonly("upper", &ConstraintResult::upper)
      .def_readonly("margin", &ConstraintResult::margin)
      .def_readonly("holds", &ConstraintResult::holds)
      .def_readonly("active_by_sizing", &ConstraintResult::active_by_sizing)
      .def_property_readonly(
          "bounds", [](const ConstraintResult& c) { return py::make_tuple(c.lower, c.upper); },
          "(lower, upper); an end that is no limit is -inf or inf")
      .def_static("_from_dict", &constraint_from_dict)
      .def("__repr__", [](const ConstraintResult& c) {
        return "<Constraint " + c.name + " margin " + format_number(c.margin) +
               (c.unit == "-" || c.unit.empty() ? "" : " " + c.unit) +
               (c.holds ? " holds>" : " VIOLATED>");
      });

  py::class_<Outputs>(module, "Outputs",
                      "Every variable of a run by name (floats, numpy arrays for vectors), "
                      "converted when read.")
      .def("__getitem__",
           [](const Outputs& o, const std::string& name) {
             const auto v = o.run->problem->model->find(name);
             if (!v) throw py::key_error(name);
             return variable_value(*o.run->problem, o.run->run.values, *v);
           })
      .def("__contains__",
           [](const Outputs& o, const std::string& name) {
             return o.run->problem->model->find(name).has_value();
           })
      .def("__len__", [](const Outputs& o) { return o.run->problem->model->variables().size(); })
      .def("keys",
           [](const Outputs& o) {
             py::list names;
             for (const auto& info : o.run->problem->model->variables())
               names.append(info.spec.name);
             return names;
           })
      .def("__iter__",
           [](const Outputs& o) {
             py::list names;
             for (const auto& info : o.run->problem->model->variables())
               names.append(info.spec.name);
             return names.attr("__iter__")();
           })
      .def("items",
           [](const Outputs& o) {
             py::list items;
             const auto& variables = o.run->problem->model->variables();
             for (std::size_t v = 0; v < variables.size(); ++v) {
               items.append(py::make_tuple(variables[v].spec.name,
                                           variable_value(*o.run->problem, o.run->run.values, v)));
             }
             return items;
           })
      .def(
          "get",
          [](const Outputs& o, const std::string& name, py::object otherwise) -> py::object {
            const auto v = o.run->problem->model->find(name);
            if (!v) return otherwise;
            return variable_value(*o.run->problem, o.run->run.values, *v);
          },
          py::arg("name"), py::arg("default") = py::none())
      .def("to_dict",
           [](const Outputs& o) {
             py::dict d;
             const auto& variables = o.run->problem->model->variables();
             for (std::size_t v = 0; v < variables.size(); ++v) {
               d[py::str(variables[v].spec.name)] =
                   variable_value(*o.run->problem, o.run->run.values, v);
             }
             return d;
           })
      .def("__repr__", [](const Outputs& o) {
        return "<Outputs: " + std::to_string(o.run->problem->model->variables().size()) +
               " variables>";
      });

  py::class_<Run, std::shared_ptr<Run>>(
      module, "Result",
      "One converge run: status, iterations, outputs, constraints; json is the CLI's -o file.")
      .def_property_readonly("name", [](const Run& r) { return r.problem->name; })
      .def_property_readonly(
          "status", [](const Run& r) { return std::string(to_string(r.run.solve.status)); })
      .def_property_readonly("converged", [](const Run& r) { return r.run.solve.converged(); })
      .def_property_readonly("iterations", [](const Run& r) { return r.run.solve.iterations; })
      .def_property_readonly("residual_history",
                             [](const Run& r) {
                               const auto& h = r.run.solve.residual_history;
                               py::array_t<double> a(static_cast<py::ssize_t>(h.size()));
                               std::copy(h.begin(), h.end(), a.mutable_data());
                               return a;
                             })
      .def_property_readonly("slowest_variable",
                             [](const Run& r) { return r.run.solve.worst_variable; })
      .def_property_readonly("failed_component",
                             [](const Run& r) { return r.run.solve.failed_component; })
      .def_property_readonly("message", [](const Run& r) { return r.run.solve.message; })
      .def_property_readonly("config_hash", [](const Run& r) { return config_hash(*r.problem); })
      .def_property_readonly(
          "all_constraints_hold",
          [](const Run& r) -> py::object {
            if (!r.run.constraints_evaluated()) return py::none();
            return py::bool_(r.run.all_constraints_hold());
          },
          "True or False; None when the run failed before its constraints were evaluated")
      .def_property_readonly(
          "outputs", [](const std::shared_ptr<Run>& r) { return Outputs{r}; },
          "every variable by name: a float, or a numpy array for a vector")
      .def_property_readonly(
          "constraints",
          [](const Run& r) {
            py::list list;
            for (const auto& c : r.run.constraints) list.append(py::cast(c));
            return list;
          },
          "the requirements in model order (empty when the run failed before them)")
      .def_property_readonly(
          "margins",
          [](const Run& r) {
            py::array_t<double> a(static_cast<py::ssize_t>(r.run.constraints.size()));
            for (std::size_t i = 0; i < r.run.constraints.size(); ++i)
              a.mutable_data()[i] = r.run.constraints[i].margin;
            return a;
          },
          "every constraint's margin, in the order of constraints")
      .def(
          "constraint",
          [](const Run& r, const std::string& name) {
            for (const auto& c : r.run.constraints) {
              if (c.name == name) return c;
            }
            throw py::key_error(name);
          },
          py::arg("name"))
      .def(
          "value",
          [](const Run& r, const std::string& name) {
            return value_by_name(*r.problem, r.run.values, name);
          },
          py::arg("name"), "a variable by name, or one element of a vector as name[i]")
      .def_property_readonly(
          "json",
          [](const Run& r) {
            std::string text;
            {
              py::gil_scoped_release release;
              // As app/json_file.cpp writes it (tandem converge -o).
              text = result_json(*r.problem, r.run).dump(2) + "\n";
            }
            return text;
          },
          "the result document, exactly as tandem converge -o writes it")
      .def(
          "to_dict", [](const Run& r) { return to_python(result_json(*r.problem, r.run)); },
          "the result document as Python objects (json.loads of json)")
      .def(
          "summary",
          [](const Run& r, bool all) {
            return summary_text(*r.problem, r.run, all ? SummaryDetail::full : SummaryDetail::brief,
                                app::optimization_design_variables(*r.problem));
          },
          py::arg("all") = false, "the summary tandem converge prints (--all: every line)")
      .def(
          "raise_for_status",
          [](const std::shared_ptr<Run>& r) {
            if (r->run.solve.converged()) return r;
            const auto& s = r->run.solve;
            std::string message = r->problem->name + ": " + to_string(s.status) + " after " +
                                  std::to_string(s.iterations) + " iteration(s)";
            if (!s.message.empty())
              message += ": " + s.message;
            else if (!s.worst_variable.empty())
              message +=
                  " (slowest variable " + s.worst_variable + ", from " + s.worst_component + ")";
            raise_analysis_error(message, to_string(s.status), s.failed_component, s.iterations);
          },
          "returns the result when it converged, else raises tandem.AnalysisError")
      .def("__repr__", [](const Run& r) {
        std::string holds = !r.run.constraints_evaluated() ? "constraints not evaluated"
                            : r.run.all_constraints_hold() ? "every constraint holds"
                                                           : "a constraint is violated";
        return "<tandem.Result " + r.problem->name + ": " + to_string(r.run.solve.status) + " in " +
               std::to_string(r.run.solve.iterations) + " iterations, " + holds + ">";
      });
}

}  // namespace tandem::python
