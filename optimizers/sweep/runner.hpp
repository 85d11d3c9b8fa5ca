#pragma once

// Runs a study's cases on N threads. Each thread owns its value vector; the model is shared and
// pure. Results go to a sink in batches (the SQLite recorder, or a vector in tests and
// benchmarks), so the recorded values do not depend on the thread count.
#include <atomic>
#include <chrono>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/study.hpp"

namespace tandem::sweep {

// Runs one case (thread-safe): case `index`, whose values (one per input, from a CaseCursor) are
// `inputs`. `values` is scratch space, reused across calls by one thread. A failing case
// (AnalysisError, a non-converged solve) is a status, never an exception.
[[nodiscard]] CaseResult run_case(const Study& study, std::size_t index,
                                  const std::vector<double>& inputs, std::vector<double>& values);

struct Progress {
  std::size_t done = 0;     // cases finished, this run and recorded before
  std::size_t total = 0;    // cases of the study
  std::size_t skipped = 0;  // recorded before this run
  std::size_t failed = 0;   // this run's cases that did not converge / evaluate
  double elapsed_s = 0.0;   // of this run
  double rate_per_s = 0.0;  // this run's cases per second
  bool finished = false;
};

struct RunOptions {
  std::size_t threads = 1;
  // Set (for example by a SIGINT handler) to stop: no new case starts; cases in flight finish
  // and are written.
  const std::atomic<bool>* stop = nullptr;
  // Results are handed to the sink at least this often (one transaction each).
  std::chrono::milliseconds flush_interval{250};
  std::function<void(std::span<const CaseResult>)> sink;
  std::function<void(const Progress&)> progress;
  std::chrono::milliseconds progress_interval{200};
};

struct RunSummary {
  std::size_t run = 0;      // cases run now
  std::size_t skipped = 0;  // already recorded
  std::size_t failed = 0;
  bool interrupted = false;
  double elapsed_s = 0.0;
};

// A recorded status that counts as a result: converged (a coupled run, or an optimisation that
// succeeded) or evaluated (one discipline).
[[nodiscard]] bool succeeded(std::string_view status);

// The progress of a run so far (`summary` of this run, `skipped` recorded before).
[[nodiscard]] Progress progress_of(const Study& study, const RunSummary& summary,
                                   std::size_t skipped, double elapsed_s, bool finished);

// Hands `batch` to the sink in case order (one transaction), counts it into `summary` and
// clears it: the threaded and the MPI runner record the same way.
void hand_to_sink(std::vector<CaseResult>& batch, const RunOptions& options, RunSummary& summary);

// Runs every case whose hash is not in `recorded`. The cases are generated as the threads take
// them, a few at a time, so memory does not grow with the study.
RunSummary run_study(const Study& study, const std::unordered_set<std::string>& recorded,
                     const RunOptions& options);

// One line of progress: "[#####-----] 120/400 (30%) 850 cases/s, 0:03 left, 2 failed" when
// `bar`, else "sweep: 120/400 cases (30%), 850 cases/s, 3 s left, 2 failed".
[[nodiscard]] std::string progress_text(const Progress& progress, bool bar);

}  // namespace tandem::sweep
