#pragma once

// The English units of the class-II mass laws (Roskam, Raymer, AFDD), which are published in
// pounds, feet and pounds per square foot. The laws convert at their boundary; SI inside.
namespace tandem::weights {

inline constexpr double kPoundsPerKilogram = 2.20462;
inline constexpr double kFeetPerMetre = 3.28084;
inline constexpr double kSquareFeetPerSquareMetre = kFeetPerMetre * kFeetPerMetre;
// 1 Pa = 0.0208854 lbf/ft2.
inline constexpr double kPoundsPerSquareFootPerPascal = 0.0208854;

}  // namespace tandem::weights
