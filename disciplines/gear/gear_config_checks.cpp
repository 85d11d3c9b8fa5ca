#include "disciplines/gear/gear_config_checks.hpp"

#include <string>

#include "core/config_checks.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem::gear {

std::string metres(double value) { return format_number(value) + " m"; }

void check_given_relations(const ConfigNode& section) {
  const nlohmann::json& json = section.json();
  const auto nose = given_number(json, "nose_wheel_x_m");
  const auto main_x = given_number(json, "main_wheel_x_m");
  const auto tail = given_number(json, "fuselage_length_m");
  if (nose && main_x && !(*nose < *main_x)) {
    throw InputError(
        section.pointer_of("nose_wheel_x_m"),
        "nose_wheel_x_m = " + metres(*nose) +
            ": the nose wheels must stand ahead of the main wheels (main_wheel_x_m = " +
            metres(*main_x) + "), allowed (-inf, " + metres(*main_x) + ")");
  }
  if (main_x && tail && !(*tail > *main_x)) {
    throw InputError(section.pointer_of("fuselage_length_m"),
                     "fuselage_length_m = " + metres(*tail) +
                         ": the fuselage must end behind the main wheels (main_wheel_x_m = " +
                         metres(*main_x) + "), allowed (" + metres(*main_x) + ", inf)");
  }
  if (!json.contains("coupled")) return;
  const nlohmann::json& coupled = json["coupled"];
  const std::string coupled_pointer = section.pointer_of("coupled");
  const auto fwd = given_number(coupled, "cg.x_fwd_m");
  const auto aft = given_number(coupled, "cg.x_aft_m");
  if (fwd && aft && *fwd > *aft) {
    throw InputError(coupled_pointer + "/cg.x_fwd_m",
                     "cg.x_fwd_m = " + metres(*fwd) +
                         " lies behind the aft end of the CG envelope (cg.x_aft_m = " +
                         metres(*aft) + "), allowed (-inf, " + metres(*aft) + "]");
  }
  const std::string wheelbase =
      nose && main_x ? "(" + metres(*nose) + ", " + metres(*main_x) + ")" : std::string();
  if (nose && main_x && fwd && !(*fwd > *nose && *fwd < *main_x)) {
    throw InputError(coupled_pointer + "/cg.x_fwd_m",
                     "cg.x_fwd_m = " + metres(*fwd) +
                         " lies outside the wheelbase: the CG envelope must lie between the nose "
                         "and main wheels, allowed " +
                         wheelbase);
  }
  if (nose && main_x && aft && !(*aft > *nose && *aft < *main_x)) {
    throw InputError(coupled_pointer + "/cg.x_aft_m",
                     "cg.x_aft_m = " + metres(*aft) +
                         " lies outside the wheelbase: the CG envelope must lie between the nose "
                         "and main wheels, allowed " +
                         wheelbase);
  }
}

}  // namespace tandem::gear
