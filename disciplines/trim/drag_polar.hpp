#pragma once

#include "disciplines/aero/profile_drag.hpp"

// The cruise drag of the whole aircraft on S = S_fwd + S_rear and the free-stream q, in one of
// two forms (reference section 5.4): a parabolic polar per wing (paper Eq 8's
// C_D0 + C_L^2 / (pi A e)), or the design code's tandem polar of the pair. Both add the parasite
// drag of everything that is not wing (fuselage, tail, upsweep) as one C_D0 on S.
namespace tandem::trim {

// Lift of the pair: each wing's C_L on its own area, the rear one at (V_r/V)^2 q.
struct PairLift {
  double front_area_share;  // s_f = S_f / S
  double rear_area_share;   // s_r = S_r / S
  double rear_dynamic_pressure_ratio;
  double front_lift_coefficient;
  double rear_lift_coefficient;
  // Aircraft C_L on S and q: s_f C_L,f + (V_r/V)^2 s_r C_L,r.
  [[nodiscard]] double aircraft_lift_coefficient() const {
    return front_area_share * front_lift_coefficient +
           rear_dynamic_pressure_ratio * rear_area_share * rear_lift_coefficient;
  }
};

// Per wing: C_D = C_D0,other + s_f C_D,f + (V_r/V)^2 s_r C_D,r, C_D,i = C_D0,i + C_L,i^2/(pi A_i
// e_i).
struct WingPolar {
  double zero_lift_drag_coefficient;
  double aspect_ratio;
  double oswald_factor;
};

// Tandem: C_D = C_D0,other + IF_w sum_i s_i c_d(C_L / cos^2 Lambda_LE,i) + C_L^2 / (pi A_eff e_t)
// on the aircraft C_L (reference section 5.4), with A_eff and e_t of aero/tandem_polar.hpp.
struct TandemPolar {
  double effective_aspect_ratio;  // A_eff
  double span_efficiency;         // e_t
  double profile_interference;    // IF_w
  double front_leading_edge_sweep_rad;
  double rear_leading_edge_sweep_rad;
  const aero::ProfileDragTable* profile = nullptr;
};

struct DragPolar {
  enum class Form { per_wing, tandem };
  Form form = Form::per_wing;
  double other_zero_lift_drag_coefficient = 0.0;  // C_D0 of the rest of the aircraft, on S
  WingPolar front{};
  WingPolar rear{};
  TandemPolar tandem{};
};

// Each wing's own polar (used for its drag arm in Eq 1 in both forms).
[[nodiscard]] double wing_drag_coefficient(const WingPolar& polar, double lift_coefficient);

// Total C_D of the aircraft on S. Throws std::domain_error when a section C_L of the tandem form
// leaves the profile drag table.
[[nodiscard]] double aircraft_drag_coefficient(const DragPolar& polar, const PairLift& lift);

}  // namespace tandem::trim
