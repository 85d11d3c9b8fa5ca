#pragma once

#include <vector>

// Section (aerofoil) profile drag against section lift, from a measured or computed polar
// (reference section 5.4: the design code reads XFOIL's NACA 44017 polar at Re 4.5e6).
namespace tandem::aero {

// A section polar: lift coefficients in increasing order and the drag at each.
class ProfileDragTable {
 public:
  // Throws std::invalid_argument unless there are at least two points, the lift coefficients
  // increase strictly and every drag coefficient is positive.
  ProfileDragTable(std::vector<double> lift_coefficients, std::vector<double> drag_coefficients);

  // c_d at c_l by linear interpolation within the table (the caller checks `covers` first).
  [[nodiscard]] double drag_coefficient(double lift_coefficient) const;
  [[nodiscard]] bool covers(double lift_coefficient) const;
  [[nodiscard]] double min_lift_coefficient() const { return lift_.front(); }
  [[nodiscard]] double max_lift_coefficient() const { return lift_.back(); }

 private:
  std::vector<double> lift_;
  std::vector<double> drag_;
};

}  // namespace tandem::aero
