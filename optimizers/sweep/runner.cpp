#include "optimizers/sweep/runner.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>

#include "core/errors.hpp"

namespace tandem::sweep {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void record_outputs(const Study& study, std::span<const double> values, CaseResult& result) {
  for (std::size_t i = 0; i < study.outputs.size(); ++i) {
    result.outputs[i] = values[study.outputs[i].slot];
  }
}

void record_constraints(const std::vector<ConstraintResult>& constraints, CaseResult& result) {
  for (std::size_t i = 0; i < constraints.size() && i < result.margins.size(); ++i) {
    result.margins[i] = constraints[i].margin;
    result.holds[i] = constraints[i].holds ? 1 : 0;
  }
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  }
  return buffer;
}

}  // namespace

bool succeeded(std::string_view status) { return status == "converged" || status == "evaluated"; }

Progress progress_of(const Study& study, const RunSummary& summary, std::size_t skipped,
                     double elapsed_s, bool finished) {
  Progress p;
  p.total = study.case_count;
  p.skipped = skipped;
  p.done = skipped + summary.run;
  p.failed = summary.failed;
  p.elapsed_s = elapsed_s;
  p.rate_per_s = elapsed_s > 0 ? static_cast<double>(summary.run) / elapsed_s : 0.0;
  p.finished = finished;
  return p;
}

void hand_to_sink(std::vector<CaseResult>& batch, const RunOptions& options, RunSummary& summary) {
  std::sort(batch.begin(), batch.end(),
            [](const CaseResult& a, const CaseResult& b) { return a.index < b.index; });
  if (options.sink) options.sink(batch);
  for (const auto& c : batch) {
    ++summary.run;
    if (!succeeded(c.status)) ++summary.failed;
  }
  batch.clear();
}

CaseResult run_case(const Study& study, std::size_t index, const std::vector<double>& inputs,
                    std::vector<double>& values) {
  const Problem& problem = *study.problem;
  const auto start = Clock::now();
  CaseResult result;
  result.index = index;
  result.hash = case_hash(study, index, inputs);
  for (std::size_t i = 0; i < study.inputs.size(); ++i) {
    for (std::size_t k = 0; k < study.inputs[i].names.size(); ++k)
      result.inputs.push_back(model_value(study, i, k, inputs[i]));
  }
  result.outputs.assign(study.outputs.size(), std::numeric_limits<double>::quiet_NaN());
  result.margins.assign(study.constraints.size(), std::numeric_limits<double>::quiet_NaN());
  result.holds.assign(study.constraints.size(), 0);

  values.assign(study.start.begin(), study.start.end());
  // The study checked every case's values against the inputs' ranges; write them directly.
  for (std::size_t i = 0; i < study.inputs.size(); ++i) {
    for (std::size_t k = 0; k < study.inputs[i].slots.size(); ++k) {
      values[study.inputs[i].slots[k]] = model_value(study, i, k, inputs[i]);
    }
  }
  if (study.mode == RunMode::converge) {
    const RunResult run = converge(problem, values);
    result.status = to_string(run.solve.status);
    result.iterations = run.solve.iterations;
    if (!run.solve.failed_component.empty()) {
      result.message = run.solve.failed_component + ": " + run.solve.message;
    } else if (!run.solve.converged()) {
      result.message = run.solve.message;
    }
    record_outputs(study, run.values, result);
    if (run.solve.status != SolveStatus::analysis_failed) {
      record_constraints(run.constraints, result);
    }
  } else if (study.mode == RunMode::optimize) {
    // From the config's initial design, every point starting from the case's values; the
    // outputs and margins at the returned design (NaN when it did not converge).
    const OptimizationResult optimum =
        study.optimizer->optimize(problem, study.optimization->spec, values);
    result.status = optimum.success ? "converged" : "optimization_failed";
    result.iterations = optimum.evaluations.size();
    if (!optimum.success) result.message = optimum.termination;
    if (optimum.optimum_converged()) {
      record_outputs(study, optimum.run.values, result);
      record_constraints(optimum.run.constraints, result);
    }
  } else {
    try {
      problem.model->run(values);
      result.status = "evaluated";
      result.iterations = 1;
      record_outputs(study, values, result);
      record_constraints(problem.model->evaluate_constraints(values), result);
    } catch (const AnalysisError& error) {
      result.status = "analysis_failed";
      result.message = error.what();
    }
  }
  result.seconds = seconds_since(start);
  return result;
}

RunSummary run_study(const Study& study, const std::unordered_set<std::string>& recorded,
                     const RunOptions& options) {
  const auto start = Clock::now();
  RunSummary summary;

  // The cases not yet recorded, handed out a few at a time in case order.
  struct Pending {
    std::size_t index;
    std::vector<double> inputs;
  };
  std::mutex cursor_mutex;
  CaseCursor cursor(study);
  std::atomic<std::size_t> skipped{0};
  std::atomic<bool> abandon{false};  // the sink failed: take no more cases
  auto take = [&](std::vector<Pending>& out) {
    constexpr std::size_t kTake = 8;
    out.clear();
    const std::lock_guard lock(cursor_mutex);
    std::uint64_t index = 0;
    std::vector<double> inputs;
    while (out.size() < kTake && !abandon.load() && cursor.next(index, inputs)) {
      // A fresh database holds nothing to skip: no case is hashed twice then.
      if (!recorded.empty() && recorded.contains(case_hash(study, index, inputs))) {
        ++skipped;
        continue;
      }
      out.push_back({static_cast<std::size_t>(index), inputs});
    }
  };

  std::mutex mutex;
  std::condition_variable wake;
  std::condition_variable room;  // the backlog fell below kMaxBacklog
  constexpr std::size_t kMaxBacklog = 16384;
  std::size_t queued = 0;             // results in the main thread's batch (guarded by mutex)
  std::vector<CaseResult> completed;  // guarded by mutex
  std::size_t running = std::max<std::size_t>(options.threads, 1);
  const auto stopping = [&] { return options.stop != nullptr && options.stop->load(); };

  // Each worker hands its results over in small chunks (fewer lock round trips for cheap
  // one-discipline cases), at least every 50 ms.
  auto worker = [&] {
    constexpr std::size_t kChunk = 64;
    constexpr auto kChunkTime = std::chrono::milliseconds(50);
    std::vector<double> values;
    std::vector<CaseResult> local;
    auto handed = Clock::now();
    auto hand_over = [&] {
      std::unique_lock lock(mutex);
      // Back-pressure: when the sink falls behind (a large database writes more slowly), the
      // workers wait instead of piling results up in memory.
      room.wait(lock, [&] { return completed.size() + queued < kMaxBacklog || abandon.load(); });
      std::move(local.begin(), local.end(), std::back_inserter(completed));
      local.clear();
      handed = Clock::now();
    };
    std::vector<Pending> mine;
    for (bool more = true; more;) {
      take(mine);
      more = !mine.empty();
      for (const Pending& c : mine) {
        if (stopping() || abandon.load()) {
          more = false;
          break;
        }
        local.push_back(run_case(study, c.index, c.inputs, values));
        if (local.size() >= kChunk || Clock::now() - handed >= kChunkTime) hand_over();
      }
    }
    hand_over();
    const std::lock_guard lock(mutex);
    --running;
    wake.notify_all();
  };
  std::vector<std::thread> threads;
  const std::size_t thread_count = running;
  for (std::size_t t = 0; t < thread_count; ++t) threads.emplace_back(worker);

  // This thread hands results to the sink (in case order within each batch) and reports
  // progress; the workers never touch the database.
  std::vector<CaseResult> batch;
  auto last_flush = Clock::now();
  auto last_progress = Clock::now() - options.progress_interval;
  auto report = [&](bool finished) {
    if (!options.progress) return;
    summary.skipped = skipped.load();
    options.progress(progress_of(study, summary, summary.skipped, seconds_since(start), finished));
  };
  auto flush = [&] {
    hand_to_sink(batch, options, summary);
    last_flush = Clock::now();
  };
  bool all_done = false;
  try {
    while (!all_done) {
      {
        std::unique_lock lock(mutex);
        wake.wait_for(lock, std::chrono::milliseconds(20), [&] { return running == 0; });
        all_done = running == 0;
        std::move(completed.begin(), completed.end(), std::back_inserter(batch));
        completed.clear();
        queued = batch.size();
      }
      const bool full = batch.size() >= kMaxBacklog / 2;
      if (all_done || full || Clock::now() - last_flush >= options.flush_interval) {
        flush();
        const std::lock_guard lock(mutex);
        queued = 0;
      }
      room.notify_all();
      if (Clock::now() - last_progress >= options.progress_interval) {
        report(false);
        last_progress = Clock::now();
      }
    }
  } catch (...) {
    // The sink failed (disk full, database locked): stop the workers before unwinding.
    {
      const std::lock_guard lock(mutex);
      abandon.store(true);
    }
    room.notify_all();
    for (auto& thread : threads) thread.join();
    throw;
  }
  for (auto& thread : threads) thread.join();
  summary.skipped = skipped.load();
  summary.interrupted = summary.run + summary.skipped < study.case_count;
  summary.elapsed_s = seconds_since(start);
  report(true);
  return summary;
}

std::string progress_text(const Progress& p, bool bar) {
  const double fraction =
      p.total == 0 ? 1.0 : static_cast<double>(p.done) / static_cast<double>(p.total);
  const std::size_t remaining = p.total - p.done;
  const double left_s = p.rate_per_s > 0 ? static_cast<double>(remaining) / p.rate_per_s : 0.0;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.0f", p.rate_per_s);
  const std::string counts = std::to_string(p.done) + "/" + std::to_string(p.total);
  const std::string percent = std::to_string(static_cast<int>(fraction * 100.0)) + "%";
  const std::string failed = std::to_string(p.failed) + " failed";
  if (bar) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string text = "[" + std::string(filled, '#') + std::string(kWidth - filled, '-') + "] ";
    return text + counts + " (" + percent + ") " + rate + " cases/s, " +
           (p.finished         ? "done in " + clock_text(p.elapsed_s)
            : p.rate_per_s > 0 ? clock_text(left_s) + " left"
                               : "--:-- left") +
           ", " + failed;
  }
  return "sweep: " + counts + " cases (" + percent + "), " + rate + " cases/s, " +
         (p.finished         ? "done in " + std::to_string(std::lround(p.elapsed_s)) + " s"
          : p.rate_per_s > 0 ? std::to_string(std::lround(left_s)) + " s left"
                             : "time left unknown") +
         ", " + failed;
}

}  // namespace tandem::sweep
