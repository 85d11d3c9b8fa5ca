#include "disciplines/gear/gear_config_checks.hpp"

#include <optional>
#include <string>
#include <vector>

#include "core/config_checks.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem::gear {

namespace {

// The keys that only one gear type reads.
const std::vector<std::string> kWheelOnlyKeys = {"nose_wheel_x_m",         "main_wheel_x_m",
                                                 "nose_track_ratio",       "min_nose_load_fraction",
                                                 "min_main_load_fraction", "nose_mass_fraction"};
const std::vector<std::string> kSkidOnlyKeys = {"skid_front_x_m", "skid_rear_x_m",
                                                "min_tip_forward_angle_deg"};

// How the messages name the two stations of a gear type.
struct Stations {
  const char* front_key;
  const char* rear_key;
  const char* front_ahead;  // "...: <front_ahead> (<rear_key> = ...)"
  const char* rear_what;    // "the fuselage must end behind <rear_what>"
  const char* span;         // "lies outside <span>"
  const char* between;      // "the CG envelope must lie between <between>"
};

constexpr Stations kWheelStations{
    .front_key = "nose_wheel_x_m",
    .rear_key = "main_wheel_x_m",
    .front_ahead = "the nose wheels must stand ahead of the main wheels",
    .rear_what = "the main wheels",
    .span = "the wheelbase",
    .between = "the nose and main wheels"};
constexpr Stations kSkidStations{
    .front_key = "skid_front_x_m",
    .rear_key = "skid_rear_x_m",
    .front_ahead = "the front end of the skid contact must lie ahead of its rear end",
    .rear_what = "the rear end of the skids",
    .span = "the skid contact",
    .between = "the front and rear ends of the skid contact"};

}  // namespace

std::string metres(double value) { return format_number(value) + " m"; }

GearType read_gear_type(const ConfigNode& section) {
  const GearType type = section.choice("type", {"wheels", "skids"}, "wheels") == "skids"
                            ? GearType::skids
                            : GearType::wheels;
  const bool skids = type == GearType::skids;
  for (const std::string& key : skids ? kWheelOnlyKeys : kSkidOnlyKeys) {
    if (!section.has(key)) continue;
    throw InputError(section.pointer_of(key),
                     skids ? key +
                                 " describes wheels, but type is \"skids\": not applicable to "
                                 "skids (their contact runs from skid_front_x_m to "
                                 "skid_rear_x_m; no wheel loads, one track); remove it"
                           : key +
                                 " applies to \"type\": \"skids\" only, but type is \"wheels\" "
                                 "(the default); remove it or set \"type\": \"skids\"");
  }
  return type;
}

void check_given_relations(const ConfigNode& section, GearType type) {
  const Stations& keys = type == GearType::skids ? kSkidStations : kWheelStations;
  const std::string front_key = keys.front_key;
  const std::string rear_key = keys.rear_key;
  const nlohmann::json& json = section.json();
  const auto nose = given_number(json, front_key);
  const auto main_x = given_number(json, rear_key);
  const auto tail = given_number(json, "fuselage_length_m");
  if (nose && main_x && !(*nose < *main_x)) {
    throw InputError(section.pointer_of(front_key),
                     front_key + " = " + metres(*nose) + ": " + keys.front_ahead + " (" + rear_key +
                         " = " + metres(*main_x) + "), allowed (-inf, " + metres(*main_x) + ")");
  }
  if (main_x && tail && !(*tail > *main_x)) {
    throw InputError(section.pointer_of("fuselage_length_m"),
                     "fuselage_length_m = " + metres(*tail) + ": the fuselage must end behind " +
                         keys.rear_what + " (" + rear_key + " = " + metres(*main_x) +
                         "), allowed (" + metres(*main_x) + ", inf)");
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
  const std::string span =
      nose && main_x ? "(" + metres(*nose) + ", " + metres(*main_x) + ")" : std::string();
  const auto check_inside = [&](const std::optional<double>& x, const std::string& name) {
    if (!nose || !main_x || !x || (*x > *nose && *x < *main_x)) return;
    throw InputError(coupled_pointer + "/" + name, name + " = " + metres(*x) + " lies outside " +
                                                       keys.span +
                                                       ": the CG envelope must lie between " +
                                                       keys.between + ", allowed " + span);
  };
  check_inside(fwd, "cg.x_fwd_m");
  check_inside(aft, "cg.x_aft_m");
}

}  // namespace tandem::gear
