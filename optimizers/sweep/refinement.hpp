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

// Runs the study's refinement levels (Study::refinement) after its grid: each level's points on
// `threads` threads, written in one transaction per level. `stop` (a signal) ends it after the
// cases in flight; one line per level goes to `log`.
RefinementSummary refine_study(const Study& study, Recorder& recorder, std::size_t threads,
                               const std::atomic<bool>* stop, std::ostream& log);

}  // namespace tandem::sweep
