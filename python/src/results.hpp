#pragma once

// tandem.Result: one converge run, kept as the engine's RunResult and converted to Python objects
// only when a property is read (a loop that reads one output pays for that one).
#include <pybind11/pybind11.h>

#include <memory>

#include "core/problem.hpp"

namespace tandem::python {

namespace py = pybind11;

struct Run {
  std::shared_ptr<const Problem> problem;
  RunResult run;
};

// The value of a slot range as Python: a float, or a numpy array for a vector.
[[nodiscard]] py::object variable_value(const Problem& problem, std::span<const double> values,
                                        std::size_t variable);
// A variable by name (or name[i]) in `values`.
[[nodiscard]] py::object value_by_name(const Problem& problem, std::span<const double> values,
                                       const std::string& name);

void bind_results(py::module_& module);

}  // namespace tandem::python
