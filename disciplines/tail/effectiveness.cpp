#include "disciplines/tail/effectiveness.hpp"

#include <cmath>

namespace tandem::tail {

double rudder_effectiveness(double chord_ratio) {
  return 1.129 * std::pow(chord_ratio, 0.4044) - 0.1772;
}

double area_ratio_effectiveness(double area_ratio) {
  const double x = area_ratio;
  return (((-6.624 * x + 12.07) * x - 8.292) * x + 3.295) * x + 0.004942;
}

}  // namespace tandem::tail
