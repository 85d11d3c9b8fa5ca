#pragma once

#include <optional>

namespace tandem::tail {

// The sizings of III.C choose the smallest surface that meets a requirement that stays met as
// the surface grows (Eq 21 and 28 with the arm of the sized tail, C_m > 0 at stall, Eq 33).
// Given a design variable value `failing` that does not meet it and one, `meeting`, that does
// (either may be the larger), bisects to the resolution of doubles and returns the value closest
// to `failing` that meets the requirement: `failing` itself when it already does, nullopt when
// `meeting` does not. The returned value itself meets the requirement, so a constraint evaluated
// there holds exactly instead of missing by a rounding error.
template <class Meets>
[[nodiscard]] std::optional<double> closest_meeting(double failing, double meeting, Meets meets) {
  if (meets(failing)) return failing;
  if (!meets(meeting)) return std::nullopt;
  for (int i = 0; i < 200; ++i) {
    const double middle = failing + 0.5 * (meeting - failing);
    if (middle == failing || middle == meeting) break;
    (meets(middle) ? meeting : failing) = middle;
  }
  return meeting;
}

}  // namespace tandem::tail
