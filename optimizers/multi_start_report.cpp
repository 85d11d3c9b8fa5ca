#include <cstdio>

#include "core/result.hpp"
#include "core/text.hpp"
#include "optimizers/report.hpp"

namespace tandem {

nlohmann::json multi_start_json(const MultiStartOptions& options, const MultiStartResult& result) {
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t k = 0; k < result.runs.size(); ++k) {
    const OptimizationResult& run = result.runs[k];
    runs.push_back({{"start", numbers_json(result.starts[k])},
                    {"design", numbers_json(run.design)},
                    {"objective", number_json(run.objective)},
                    {"success", run.success},
                    {"termination", run.termination},
                    {"evaluation_count", run.evaluations.size()}});
  }
  nlohmann::json optima = nlohmann::json::array();
  for (const DistinctOptimum& optimum : result.optima) {
    optima.push_back({{"design", numbers_json(optimum.design)},
                      {"objective", number_json(optimum.objective)},
                      {"success", optimum.success},
                      {"runs", optimum.runs}});
  }
  return {{"starts", options.starts},
          {"start_seed", options.seed},
          {"distinct_tolerance", kDistinctOptimumTolerance},
          {"reported_run", result.best},
          {"runs", runs},
          {"optima", optima}};
}

std::string multi_start_text(const MultiStartOptions& options, const MultiStartResult& result) {
  std::size_t evaluations = 0;
  for (const auto& run : result.runs) evaluations += run.evaluations.size();
  std::string text = "multi-start: " + std::to_string(result.runs.size()) +
                     " Latin-hypercube starts (seed " + std::to_string(options.seed) + "), " +
                     std::to_string(evaluations) + " design convergences, " +
                     std::to_string(result.optima.size()) + " distinct optim" +
                     (result.optima.size() == 1 ? "um" : "a") + "\n";
  for (std::size_t j = 0; j < result.optima.size(); ++j) {
    const DistinctOptimum& optimum = result.optima[j];
    char line[160];
    std::snprintf(line, sizeof line, "  %s %-3zu objective %-14s found by %zu run%s%s\n",
                  j == 0 ? "best" : "    ", j + 1, format_number(optimum.objective).c_str(),
                  optimum.runs.size(), optimum.runs.size() == 1 ? "" : "s",
                  optimum.success ? "" : " (no success)");
    text += line;
    text += "      at (" + format_numbers(optimum.design) + ")\n";
  }
  text += "the reported optimum is run " + std::to_string(result.best + 1) + "'s:\n\n";
  return text;
}

}  // namespace tandem
