#include "disciplines/trim/drag_polar.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/text.hpp"
#include "disciplines/aero/drag.hpp"

namespace tandem::trim {

namespace {

// IF_w c_d(C_L / cos^2 Lambda_LE) of one wing's section (reference section 5.4).
double section_profile_drag(const TandemPolar& polar, double lift_coefficient,
                            double leading_edge_sweep_rad) {
  const double cos_sweep = std::cos(leading_edge_sweep_rad);
  const double section_cl = lift_coefficient / (cos_sweep * cos_sweep);
  if (!polar.profile->covers(section_cl)) {
    throw std::domain_error("the section lift coefficient " + format_number(section_cl) +
                            " lies outside the profile drag table's [" +
                            format_number(polar.profile->min_lift_coefficient()) + ", " +
                            format_number(polar.profile->max_lift_coefficient()) + "]");
  }
  return polar.profile_interference * polar.profile->drag_coefficient(section_cl);
}

}  // namespace

double wing_drag_coefficient(const WingPolar& polar, double lift_coefficient) {
  return aero::wing_drag_coefficient(polar.zero_lift_drag_coefficient, lift_coefficient,
                                     polar.aspect_ratio, polar.oswald_factor);
}

double aircraft_drag_coefficient(const DragPolar& polar, const PairLift& lift) {
  if (polar.form == DragPolar::Form::per_wing) {
    return polar.other_zero_lift_drag_coefficient +
           lift.front_area_share * wing_drag_coefficient(polar.front, lift.front_lift_coefficient) +
           lift.rear_dynamic_pressure_ratio * lift.rear_area_share *
               wing_drag_coefficient(polar.rear, lift.rear_lift_coefficient);
  }
  const TandemPolar& t = polar.tandem;
  const double cl = lift.aircraft_lift_coefficient();
  const double profile =
      lift.front_area_share * section_profile_drag(t, cl, t.front_leading_edge_sweep_rad) +
      lift.rear_area_share * section_profile_drag(t, cl, t.rear_leading_edge_sweep_rad);
  return polar.other_zero_lift_drag_coefficient + profile +
         aero::induced_drag_coefficient(cl, t.effective_aspect_ratio, t.span_efficiency);
}

}  // namespace tandem::trim
