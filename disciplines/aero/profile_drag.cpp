#include "disciplines/aero/profile_drag.hpp"

#include <algorithm>
#include <stdexcept>

namespace tandem::aero {

ProfileDragTable::ProfileDragTable(std::vector<double> lift_coefficients,
                                   std::vector<double> drag_coefficients)
    : lift_(std::move(lift_coefficients)), drag_(std::move(drag_coefficients)) {
  if (lift_.size() < 2 || lift_.size() != drag_.size()) {
    throw std::invalid_argument("a profile drag table needs two or more (c_l, c_d) pairs");
  }
  for (std::size_t i = 1; i < lift_.size(); ++i) {
    if (!(lift_[i] > lift_[i - 1])) {
      throw std::invalid_argument("the lift coefficients of a profile drag table must increase");
    }
  }
  if (!std::all_of(drag_.begin(), drag_.end(), [](double cd) { return cd > 0.0; })) {
    throw std::invalid_argument("every drag coefficient of a profile drag table must be positive");
  }
}

bool ProfileDragTable::covers(double lift_coefficient) const {
  return lift_coefficient >= lift_.front() && lift_coefficient <= lift_.back();
}

double ProfileDragTable::drag_coefficient(double lift_coefficient) const {
  const auto upper = std::upper_bound(lift_.begin() + 1, lift_.end() - 1, lift_coefficient);
  const auto i = static_cast<std::size_t>(upper - lift_.begin());
  const double t = (lift_coefficient - lift_[i - 1]) / (lift_[i] - lift_[i - 1]);
  return drag_[i - 1] + t * (drag_[i] - drag_[i - 1]);
}

}  // namespace tandem::aero
