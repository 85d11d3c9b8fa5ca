#pragma once

// The wing quantities that the disciplines after the wing placement (the elevon, the cruise
// trim) read from it by name: one declaration for every reader, so that each reads the same
// names with the same units and ranges.
#include <string>
#include <utility>

#include "core/bounds.hpp"
#include "core/variable.hpp"

namespace tandem::wing {

// One wing's ("front" or "rear") planform, position and aerodynamic coefficients.
struct WingInputIds {
  InputId area, span, mac, x_ac, z, lift_slope, cm_ac, cd0, aspect_ratio, oswald;
};

// Declares them through the reading component's `coupled(name, unit, description, bounds)`.
template <class Coupled>
WingInputIds declare_wing_inputs(const std::string& side, Coupled&& coupled) {
  const std::string p = "wing." + side + "_";
  const std::string of = " of the " + side + " wing";
  WingInputIds w{};
  w.area = coupled(p + "area_m2", "m2", "area" + of, positive());
  w.span = coupled(p + "span_m", "m", "span" + of, positive());
  w.mac = coupled(p + "mac_m", "m", "mean aerodynamic chord" + of, positive());
  w.x_ac = coupled(p + "x_ac_m", "m", "x of the aerodynamic centre" + of, any_value());
  w.z = coupled(p + "z_m", "m", "z of the aerodynamic centre" + of, any_value());
  w.lift_slope = coupled(p + "cl_alpha_per_rad", "1/rad", "lift slope (Eq 10)" + of, positive());
  w.cm_ac = coupled(p + "cm_ac", "-", "moment coefficient about the aerodynamic centre" + of,
                    any_value());
  w.cd0 = coupled(p + "cd0", "-", "zero-lift drag coefficient" + of, non_negative());
  w.aspect_ratio = coupled(p + "aspect_ratio", "-", "aspect ratio" + of, positive());
  w.oswald = coupled(p + "oswald_factor", "-", "Oswald factor" + of,
                     Bounds{.lower = 0.0, .upper = 1.0, .lower_open = true});
  return w;
}

}  // namespace tandem::wing
