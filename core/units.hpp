#pragma once

#include <numbers>

namespace tandem {

// The one degree conversion of the engine: configs may give angles in degrees where the key says
// so (`dihedral_deg`); the physics works in radians (architecture: names, units and results).
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

[[nodiscard]] constexpr double radians(double degrees) { return degrees * kRadPerDeg; }
[[nodiscard]] constexpr double degrees(double radians) { return radians / kRadPerDeg; }

}  // namespace tandem
