#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/text.hpp"
#include "optimizers/sweep/statistics.hpp"

namespace tandem::sweep {

namespace {

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", 100.0 * fraction);
  return buffer;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

const std::vector<std::string> kReportTables = {"statistics", "quantiles", "probabilities",
                                                "rank_correlations", "sobol_indices"};

std::vector<Recorder::Cell> cells(const Estimate& e) { return {e.value, e.lower, e.upper}; }

void append(std::vector<Recorder::Cell>& row, const Estimate& e) {
  const auto more = cells(e);
  row.insert(row.end(), more.begin(), more.end());
}

}  // namespace

void drop_report(Recorder& recorder) {
  for (const auto& table : kReportTables) recorder.drop_table(table);
}

void write_report(Recorder& recorder, const UncertaintyReport& report) {
  using Row = std::vector<Recorder::Cell>;
  auto count = [](std::size_t n) { return static_cast<std::int64_t>(n); };
  std::vector<Row> statistics, quantiles, probabilities, correlations, sobol;
  for (const auto& q : report.quantities) {
    Row row{q.name, count(q.count), count(q.missing)};
    append(row, q.mean);
    append(row, q.sd);
    statistics.push_back(std::move(row));
    for (std::size_t i = 0; i < q.quantiles.size(); ++i) {
      Row level{q.name, report.quantile_levels[i]};
      append(level, q.quantiles[i]);
      quantiles.push_back(std::move(level));
    }
  }
  for (const auto& p : report.probabilities) {
    Row row{p.constraint, count(p.holds.successes), count(p.holds.trials), count(p.failed)};
    append(row, p.holds.probability);
    row.emplace_back(report.confidence);
    probabilities.push_back(std::move(row));
  }
  std::int64_t rank = 0;  // of an input within its constraint, from 1
  for (std::size_t i = 0; i < report.correlations.size(); ++i) {
    const auto& r = report.correlations[i];
    const bool first = i == 0 || report.correlations[i - 1].constraint != r.constraint;
    rank = first ? 1 : rank + 1;
    Row row{r.constraint, r.input, rank, count(r.count)};
    append(row, r.rho);
    correlations.push_back(std::move(row));
  }
  for (std::size_t i = 0; i < report.sobol.size(); ++i) {
    const auto& s = report.sobol[i];
    const bool first = i == 0 || report.sobol[i - 1].constraint != s.constraint;
    rank = first ? 1 : rank + 1;
    Row row{s.constraint, s.input, rank, count(s.rows), count(s.dropped_rows)};
    append(row, s.first_order);
    append(row, s.total);
    sobol.push_back(std::move(row));
  }
  recorder.write_table("statistics",
                       {"quantity", "count", "missing", "mean", "mean_lower", "mean_upper", "sd",
                        "sd_lower", "sd_upper"},
                       statistics);
  recorder.write_table("quantiles", {"quantity", "level", "value", "lower", "upper"}, quantiles);
  recorder.write_table("probabilities",
                       {"constraint", "successes", "trials", "failed", "probability", "lower",
                        "upper", "confidence"},
                       probabilities);
  recorder.write_table("rank_correlations",
                       {"constraint", "input", "rank", "count", "rho", "lower", "upper"},
                       correlations);
  if (!sobol.empty()) {
    recorder.write_table("sobol_indices",
                         {"constraint", "input", "rank", "rows", "dropped_rows", "first_order",
                          "first_lower", "first_upper", "total", "total_lower", "total_upper"},
                         sobol);
  }
  recorder.set_metadata("statistics_cases", std::to_string(report.cases));
  recorder.set_metadata("statistics_failed", std::to_string(report.failed));
  recorder.set_metadata("statistics_confidence", format_number(report.confidence));
}

std::string summary_text(const UncertaintyReport& report) {
  const std::string level = percent(report.confidence);
  std::string text = "uncertainty: " + std::to_string(report.cases) + " samples, " +
                     std::to_string(report.failed) + " failed (" +
                     percent(report.failed_share.probability.value) + "); a failed case counts " +
                     "as a requirement not shown to hold\n";
  text += "probability that each requirement holds, " + level + " Wilson interval; " +
          "inputs by |Spearman rho| of its margin:\n";
  std::size_t width = 12;
  for (const auto& p : report.probabilities) width = std::max(width, p.constraint.size());
  for (const auto& p : report.probabilities) {
    const auto& e = p.holds.probability;
    std::string line = "  " + p.constraint + std::string(width - p.constraint.size(), ' ') + "  " +
                       number(e.value) + " [" + number(e.lower) + ", " + number(e.upper) + "]";
    int shown = 0;
    for (const auto& r : report.correlations) {
      if (r.constraint != p.constraint || !std::isfinite(r.rho.value) || shown == 3) continue;
      line += (shown++ == 0 ? "   " : ", ") + r.input + " " + number(r.rho.value);
    }
    text += line + "\n";
  }
  if (!report.sobol.empty()) {
    text += "Sobol indices of each margin (first-order S, total ST), inputs by ST:\n";
    std::string current;
    int shown = 0;
    for (const auto& s : report.sobol) {
      if (s.constraint != current) {
        current = s.constraint;
        shown = 0;
        text += "  " + current + " (" + std::to_string(s.rows) + " rows, " +
                std::to_string(s.dropped_rows) + " left out):";
      }
      if (!std::isfinite(s.total.value)) {
        if (shown++ == 0) text += " the margin does not vary";
      } else if (shown++ < 3) {
        text +=
            " " + s.input + " S " + number(s.first_order.value) + " ST " + number(s.total.value);
      }
      if (&s == &report.sobol.back() || (&s + 1)->constraint != current) text += "\n";
    }
  }
  text += "outputs and margins over the converged cases: mean, sd, quantiles\n";
  for (const auto& q : report.quantities) {
    text += "  " + q.name + ": mean " + number(q.mean.value) + ", sd " + number(q.sd.value);
    for (const auto& e : q.quantiles) text += ", " + number(e.value);
    if (q.missing > 0) text += " (" + std::to_string(q.missing) + " without a value)";
    text += "\n";
  }
  return text;
}

}  // namespace tandem::sweep
