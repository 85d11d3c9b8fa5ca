#include "optimizers/sweep/refinement.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <unordered_map>

#include "optimizers/sweep/runner.hpp"

namespace tandem::sweep {

namespace {

bool finished(const CaseResult& c) { return succeeded(c.status); }

// The study's value of each input in a recorded case (the first of its tied names).
std::vector<double> sampled_values(const Study& study, const CaseResult& c) {
  std::vector<double> values;
  std::size_t column = 0;
  for (const auto& input : study.inputs) {
    values.push_back(c.inputs[column]);
    column += input.names.size();
  }
  return values;
}

bool disagree(const Study& study, const CaseResult& a, const CaseResult& b) {
  const auto differs = [&](std::size_t k) { return a.holds[k] != b.holds[k]; };
  if (study.refinement.constraints.empty()) {
    for (std::size_t k = 0; k < study.constraints.size(); ++k) {
      if (differs(k)) return true;
    }
    return false;
  }
  return std::any_of(study.refinement.constraints.begin(), study.refinement.constraints.end(),
                     differs);
}

// The largest spacing between consecutive grid levels of each input (the grid's own cases):
// neighbours farther apart than that are not neighbours of the grid (two refined cases that
// happen to share a coordinate far apart).
std::vector<double> grid_spacing(const Study& study, std::span<const CaseResult> cases,
                                 const std::vector<std::vector<double>>& values) {
  std::vector<double> spacing(study.inputs.size(), 0.0);
  for (std::size_t axis = 0; axis < study.inputs.size(); ++axis) {
    std::set<double> levels;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (cases[i].index < study.case_count) levels.insert(values[i][axis]);
    }
    for (auto it = levels.begin(); it != levels.end() && std::next(it) != levels.end(); ++it) {
      spacing[axis] = std::max(spacing[axis], *std::next(it) - *it);
    }
  }
  return spacing;
}

}  // namespace

std::vector<std::vector<double>> refinement_points(const Study& study,
                                                   std::span<const CaseResult> cases) {
  std::vector<std::vector<double>> values;
  values.reserve(cases.size());
  for (const auto& c : cases) values.push_back(sampled_values(study, c));
  const std::vector<double> spacing = grid_spacing(study, cases, values);
  std::set<std::vector<double>> points;
  for (std::size_t axis = 0; axis < study.inputs.size(); ++axis) {
    // The cases of each line along `axis`: every other input equal.
    std::map<std::vector<double>, std::vector<std::size_t>> lines;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      std::vector<double> key = values[i];
      key.erase(key.begin() + static_cast<long>(axis));
      lines[key].push_back(i);
    }
    for (auto& [key, members] : lines) {
      std::sort(members.begin(), members.end(),
                [&](std::size_t a, std::size_t b) { return values[a][axis] < values[b][axis]; });
      for (std::size_t m = 1; m < members.size(); ++m) {
        const CaseResult& a = cases[members[m - 1]];
        const CaseResult& b = cases[members[m]];
        const double lo = values[members[m - 1]][axis], hi = values[members[m]][axis];
        if (!(hi > lo) || hi - lo > spacing[axis] * (1.0 + 1e-9) || !finished(a) || !finished(b) ||
            !disagree(study, a, b)) {
          continue;
        }
        std::vector<double> mid = values[members[m - 1]];
        mid[axis] = lo + 0.5 * (hi - lo);
        if (mid[axis] > lo && mid[axis] < hi) points.insert(std::move(mid));
      }
    }
  }
  return {points.begin(), points.end()};
}

RefinementSummary refine_levels(const Study& study, Recorder& recorder,
                                const LevelRunner& run_level, std::ostream& log) {
  RefinementSummary summary;
  const std::vector<CaseResult> recorded = recorder.read_cases();
  std::unordered_map<std::string, const CaseResult*> by_hash;
  for (const auto& c : recorded) by_hash.emplace(c.hash, &c);
  // The cases each level is computed from: the grid's, then each level's as it completes.
  std::vector<CaseResult> known;
  for (const auto& c : recorded) {
    if (c.index < study.case_count) known.push_back(c);
  }
  std::size_t next_index = study.case_count;
  for (int level = 1; level <= study.refinement.levels; ++level) {
    const auto points = refinement_points(study, known);
    if (points.empty()) break;
    RefinementLevel cases{.first_index = next_index, .points = points, .to_run = {}};
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (!by_hash.contains(case_hash(study, next_index + k, points[k]))) cases.to_run.push_back(k);
    }
    std::vector<CaseResult> results(points.size());
    // One byte per case (not vector<bool>, whose bits threads would share).
    std::vector<char> ran(points.size(), 0), saved(points.size(), 0);
    std::size_t written = 0;
    const std::function<void()> save = [&] {
      std::vector<CaseResult> out;
      for (std::size_t k = 0; k < points.size(); ++k) {
        if (!ran[k] || saved[k]) continue;
        out.push_back(results[k]);
        saved[k] = 1;
        summary.failed += finished(results[k]) ? 0 : 1;
      }
      recorder.write(out);
      written += out.size();
    };
    run_level(cases, results, ran, save);
    save();
    summary.run += written;
    // The level's cases as recorded (this run's, or an earlier run's), in index order.
    std::size_t level_skipped = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (ran[k]) {
        known.push_back(results[k]);
        continue;
      }
      const auto before = by_hash.find(case_hash(study, next_index + k, points[k]));
      if (before == by_hash.end()) {
        summary.interrupted = true;  // stopped before this case
        continue;
      }
      known.push_back(*before->second);
      ++level_skipped;
    }
    summary.skipped += level_skipped;
    log << "refine level " << level << ": " << points.size() << " cases between neighbours that "
        << "disagree on a requirement (" << written << " run now, " << level_skipped
        << " recorded before)\n";
    if (summary.interrupted) break;
    next_index += points.size();
  }
  return summary;
}

RefinementSummary refine_study(const Study& study, Recorder& recorder, std::size_t threads,
                               const std::atomic<bool>* stop, std::ostream& log) {
  const LevelRunner on_threads = [&](const RefinementLevel& level, std::vector<CaseResult>& results,
                                     std::vector<char>& ran,
                                     const std::function<void()>& /*save*/) {
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      std::vector<double> scratch;
      for (std::size_t j = next++; j < level.to_run.size(); j = next++) {
        if (stop != nullptr && stop->load()) return;
        const std::size_t k = level.to_run[j];
        results[k] = run_case(study, level.first_index + k, level.points[k], scratch);
        ran[k] = 1;
      }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < std::min(threads, level.to_run.size()); ++t)
      pool.emplace_back(worker);
    worker();
    for (auto& thread : pool) thread.join();
  };
  return refine_levels(study, recorder, on_threads, log);
}

}  // namespace tandem::sweep
