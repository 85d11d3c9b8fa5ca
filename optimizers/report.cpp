#include "optimizers/report.hpp"

#include <cmath>
#include <cstdio>

#include "core/result.hpp"
#include "core/summary.hpp"
#include "core/text.hpp"
#include "optimizers/post_optimality.hpp"

namespace tandem {

namespace {

std::string unit_of(const Problem& problem, const std::string& name) {
  const std::string& unit = problem.model->variable(name).spec.unit;
  return unit == "-" ? std::string() : " " + unit;
}

// The stopping tolerances and the finite-difference step in use, and which of them followed from
// the model's noise (noise_tolerances.hpp) rather than from the config.
nlohmann::json tolerances_json(const BackendOptions& options) {
  return {{"model_noise", options.model_noise},
          {"derived_from_noise", options.derived_from_noise},
          {"x_relative_tolerance", options.x_relative_tolerance},
          {"f_relative_tolerance", options.f_relative_tolerance},
          {"optimality_tolerance", options.optimality_tolerance},
          {"finite_difference", to_string(options.finite_difference)},
          {"finite_difference_step", options.finite_difference_step},
          {"gradient_error_estimate", options.gradient_error_estimate}};
}

std::string tolerances_text(const BackendOptions& options) {
  if (options.derived_from_noise.empty()) return {};
  std::string names;
  for (const auto& name : options.derived_from_noise) {
    names += (names.empty() ? "" : ", ") + name;
  }
  return "  tolerances from the model's noise " + format_number(options.model_noise) +
         " (the solver's tolerance): " + names + "; finite-difference step " +
         format_number(options.finite_difference_step) + ", gradient error about " +
         format_number(options.gradient_error_estimate) + " relative\n";
}

// What binds at the optimum, with d objective / d bound for each (post_optimality.hpp).
nlohmann::json post_optimality_json(const PostOptimality& post) {
  nlohmann::json json = {{"computed", post.computed}};
  if (!post.computed) {
    json["reason"] = post.reason;
    return json;
  }
  json["method"] = post.method;
  json["stationarity_residual"] = number_json(post.stationarity_residual);
  json["convergences"] = post.convergences;
  nlohmann::json constraints = nlohmann::json::array();
  for (const ActiveConstraint& c : post.constraints) {
    constraints.push_back({{"name", c.name},
                           {"end", to_string(c.end)},
                           {"bound", number_json(c.bound)},
                           {"margin", number_json(c.margin)},
                           {"unit", c.unit},
                           {"multiplier", number_json(c.multiplier)},
                           {"multiplier_unit", multiplier_unit(post.objective_unit, c.unit)}});
  }
  json["active_constraints"] = constraints;
  nlohmann::json bounds = nlohmann::json::array();
  for (const ActiveBound& b : post.bounds) {
    bounds.push_back({{"variable", b.variable},
                      {"end", to_string(b.end)},
                      {"bound", number_json(b.bound)},
                      {"unit", b.unit},
                      {"multiplier", number_json(b.multiplier)},
                      {"multiplier_unit", multiplier_unit(post.objective_unit, b.unit)}});
  }
  json["active_bounds"] = bounds;
  json["active_by_sizing"] = post.active_by_sizing;
  json["on_bound_but_flat"] = post.on_bound_but_flat;
  return json;
}

std::string per_unit(const PostOptimality& post, const std::string& bound_unit) {
  const std::string unit = multiplier_unit(post.objective_unit, bound_unit);
  return unit == "-" ? std::string() : " " + unit;
}

std::string post_optimality_text(const PostOptimality& post) {
  if (!post.computed) return "  post-optimality: not computed (" + post.reason + ")\n";
  std::string text = "  what binds at the optimum (multiplier = d objective / d bound; " +
                     std::string(post.method == "ipopt" ? "Ipopt's multipliers"
                                                        : "least squares on the active set") +
                     ", stationarity residual " + format_number(post.stationarity_residual) + ")\n";
  if (post.constraints.empty() && post.bounds.empty()) text += "    nothing: an interior optimum\n";
  for (const ActiveConstraint& c : post.constraints) {
    text += "    constraint " + c.name + " " + to_string(c.end) + " bound " +
            format_number(c.bound) + (c.unit == "-" ? "" : " " + c.unit) + ": multiplier " +
            format_number(c.multiplier) + per_unit(post, c.unit) + "\n";
  }
  for (const ActiveBound& b : post.bounds) {
    text += "    bound " + b.variable + " " + to_string(b.end) + " " + format_number(b.bound) +
            (b.unit == "-" ? "" : " " + b.unit) + ": multiplier " + format_number(b.multiplier) +
            per_unit(post, b.unit) + "\n";
  }
  const auto list = [&](const char* label, const std::vector<std::string>& names) {
    if (names.empty()) return;
    std::string joined;
    for (const auto& name : names) joined += (joined.empty() ? "" : ", ") + name;
    text += std::string("    ") + label + ": " + joined + "\n";
  };
  list("met by sizing (no multiplier)", post.active_by_sizing);
  list("on their bound but flat in the design variables (no multiplier)", post.on_bound_but_flat);
  return text;
}

}  // namespace

nlohmann::json optimization_json(const Problem& problem, const OptimizationSpec& spec,
                                 const OptimizationResult& result) {
  nlohmann::json json;
  json["name"] = problem.name;
  json["backend"] = result.backend;
  json["algorithm"] = result.algorithm;
  json["success"] = result.success;
  json["backend_converged"] = result.backend_converged;
  json["termination"] = result.termination;
  json["objective"] = {{"name", spec.objective},
                       {"unit", problem.model->variable(spec.objective).spec.unit},
                       {"sense", to_string(spec.sense)},
                       {"value", number_json(result.objective)},
                       {"initial_value", number_json(result.initial_objective)}};
  nlohmann::json variables = nlohmann::json::array();
  for (std::size_t i = 0; i < spec.design_variables.size(); ++i) {
    const DesignVariable& dv = spec.design_variables[i];
    variables.push_back(
        {{"name", dv.name},
         {"unit", problem.model->variable(dv.name).spec.unit},
         {"value", number_json(i < result.design.size() ? result.design[i] : std::nan(""))},
         {"lower", dv.lower},
         {"upper", dv.upper},
         {"initial", dv.initial}});
  }
  json["design_variables"] = variables;
  json["optimum_converged"] = result.optimum_converged();
  json["optimum_feasible"] = result.optimum_feasible();
  json["constraint_tolerance"] = spec.options.constraint_tolerance;
  json["tolerances"] = tolerances_json(spec.options);
  json["constraints"] = constraints_json(result.constraints);
  json["constraint_names"] = result.constraint_names;
  json["post_optimality"] = post_optimality_json(result.post_optimality);
  json["restarts"] = result.restarts;
  json["evaluation_count"] = result.evaluations.size();
  json["rejected_evaluations"] = result.rejected_evaluations;
  nlohmann::json evaluations = nlohmann::json::array();
  for (std::size_t k = 0; k < result.evaluations.size(); ++k) {
    const Evaluation& e = result.evaluations[k];
    nlohmann::json entry = {{"index", k},
                            {"kind", to_string(e.kind)},
                            {"design", numbers_json(e.design)},
                            {"status", to_string(e.status)},
                            {"iterations", e.iterations},
                            {"accepted", e.accepted()},
                            {"objective", number_json(e.objective)},
                            {"constraint_margins", numbers_json(e.constraint_margins)},
                            {"feasible", e.feasible}};
    if (!e.message.empty()) entry["message"] = e.message;
    evaluations.push_back(std::move(entry));
  }
  json["evaluations"] = evaluations;
  json["result"] = result_json(problem, result.run);
  return json;
}

std::string optimization_summary(const Problem& problem, const OptimizationSpec& spec,
                                 const OptimizationResult& result) {
  std::string text = problem.name + ": optimisation with " + result.backend +
                     (result.algorithm != result.backend ? " (" + result.algorithm + ")" : "") +
                     ": " + (result.success ? "success" : "FAILED") + "\n";
  text += "  termination: " + result.termination + "\n";
  text += tolerances_text(spec.options);
  text += "  evaluations: " + std::to_string(result.evaluations.size()) + " design convergences";
  if (result.post_optimality.convergences > 0) {
    text += ", and " + std::to_string(result.post_optimality.convergences) +
            " for the gradients at the optimum";
  }
  if (result.rejected_evaluations > 0) {
    text += ", " + std::to_string(result.rejected_evaluations) + " rejected (not converged)";
  }
  text += "\n";
  const std::string unit = unit_of(problem, spec.objective);
  text += "  objective: " + std::string(to_string(spec.sense)) + " " + spec.objective + " = " +
          format_number(result.objective) + unit + " (initial " +
          format_number(result.initial_objective) + unit + ")\n";
  text += "  design variables\n";
  for (std::size_t i = 0; i < spec.design_variables.size(); ++i) {
    const DesignVariable& dv = spec.design_variables[i];
    char line[256];
    std::snprintf(line, sizeof line, "    %-34s %-14s in [%s, %s]%s, initial %s\n", dv.name.c_str(),
                  format_number(i < result.design.size() ? result.design[i] : std::nan("")).c_str(),
                  format_number(dv.lower).c_str(), format_number(dv.upper).c_str(),
                  unit_of(problem, dv.name).c_str(), format_number(dv.initial).c_str());
    text += line;
  }
  if (!result.optimum_converged()) {
    text += "  the returned design did not converge: it is not an optimum\n";
  } else if (!result.optimum_feasible()) {
    std::string names;
    for (const auto& c : result.constraints) {
      if (!c.holds) names += (names.empty() ? "" : ", ") + c.name;
    }
    text += "  violated at the returned design: " + names + "\n";
  }
  // The optimisation's own constraints follow the discipline ones in result.constraints.
  if (!result.constraints.empty() && !spec.constraints.empty()) {
    const std::size_t extra_begin = result.constraints.size() - spec.constraints.size();
    text += "  constraints imposed by the optimisation (margin > 0 holds)\n";
    for (std::size_t c = extra_begin; c < result.constraints.size(); ++c) {
      const ConstraintResult& r = result.constraints[c];
      text += "    " + std::string(r.holds ? "ok   " : "FAIL ") + r.name + ": value " +
              format_number(r.value) + ", margin " + format_number(r.margin) +
              (r.unit == "-" ? "" : " " + r.unit) + "\n";
    }
  }
  text += post_optimality_text(result.post_optimality);
  text += "\nConverged result at the returned design\n";
  std::vector<std::string> names;
  for (const DesignVariable& dv : spec.design_variables) names.push_back(dv.name);
  text += summary_text(problem, result.run, SummaryDetail::brief, names);
  return text;
}

}  // namespace tandem
