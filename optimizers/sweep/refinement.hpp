#pragma once

// Refinement of a grid study near the boundaries of its requirements (issue 25, the design-space
// map): between two neighbouring cases, one where a requirement holds and one where it does not,
// the midpoint is run too, and so on for `levels` halvings, so that a boundary is located to
// 1/2^levels of the grid spacing without a finer grid. Neighbours are consecutive cases along one
// input with every other input equal. The refined cases are recorded like any others, after the
// grid's, level by level: level l's cases follow level l-1's in index order, and each level is
// computed from the cases of the levels before it only, so a resumed run refines exactly as an
// uninterrupted one.
#include <atomic>
#include <cstddef>
#include <functional>
#include <ostream>
#include <span>
#include <vector>

#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/study.hpp"

namespace tandem::sweep {

// The midpoints (one value per study input, in study order) of every neighbouring pair of
// `cases` (consecutive along one input, the others equal, at most one grid spacing apart) that
// both converged (or evaluated) and disagree on whether one of the refined constraints holds, in
// lexicographic order, without repeats. `cases` holds the grid's cases (index below the study's
// case count) and any refined ones.
[[nodiscard]] std::vector<std::vector<double>> refinement_points(const Study& study,
                                                                 std::span<const CaseResult> cases);

struct RefinementSummary {
  std::size_t run = 0;      // refined cases run now
  std::size_t skipped = 0;  // refined cases recorded before
  std::size_t failed = 0;   // of those run now, not converged
  bool interrupted = false;
};

// One refinement level to run: case first_index + k has the values points[k]; `to_run` holds
// the k not recorded before, in order. A level runner runs them (or, on a stop, some of them),
// filling results[k] and setting ran[k] for each, and may call `save` at any time to record
// what has run so far.
struct RefinementLevel {
  std::size_t first_index = 0;
  const std::vector<std::vector<double>>& points;
  std::vector<std::size_t> to_run;
};
using LevelRunner =
    std::function<void(const RefinementLevel& level, std::vector<CaseResult>& results,
                       std::vector<char>& ran, const std::function<void()>& save)>;

// The refinement levels (Study::refinement) after the grid, whoever runs the cases (threads here,
// MPI workers in mpi_runner): each level's points from the cases before it, the recorded ones
// skipped, what ran written (at least once per level), a line per level to `log`. A case neither
// run nor recorded (a stop) ends it, interrupted.
RefinementSummary refine_levels(const Study& study, Recorder& recorder,
                                const LevelRunner& run_level, std::ostream& log);

// The refinement levels on `threads` threads, one transaction per level. `stop` (a signal) ends
// it after the cases in flight.
RefinementSummary refine_study(const Study& study, Recorder& recorder, std::size_t threads,
                               const std::atomic<bool>* stop, std::ostream& log);

}  // namespace tandem::sweep
