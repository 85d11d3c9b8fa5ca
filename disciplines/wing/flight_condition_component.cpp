#include "disciplines/wing/flight_condition_component.hpp"

#include <memory>
#include <nlohmann/json.hpp>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/config_checks.hpp"
#include "disciplines/aero/atmosphere.hpp"
#include "disciplines/wing/flight_condition.hpp"

namespace tandem::wing {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "flight_condition",
    .description =
        "ISA cruise air, Mach, dynamic pressure and minimum control speed V_MC (paper Table 1-2)",
    .variable_prefix = "flight.",
    .run_position = 10};

class FlightConditionComponent final : public Component {
 public:
  explicit FlightConditionComponent(const ConfigNode& section) : Component(kDiscipline) {
    require_increasing(section, "stall_speed_m_s", "cruise_speed_m_s", "m/s",
                       "the aircraft cruises above its stall speed");
    altitude_ = parameter("altitude_m", "m", "cruise altitude (ISA troposphere)",
                          closed(aero::kIsaMinAltitudeM, aero::kIsaTropopauseM));
    cruise_speed_ = parameter("cruise_speed_m_s", "m/s", "true airspeed in cruise, V0", positive());
    stall_speed_ = parameter("stall_speed_m_s", "m/s", "stall speed", positive());
    // g is not needed here: declared so that its config key lives in this section; the
    // disciplines that need it read flight.gravity_m_s2 by name.
    parameter("gravity_m_s2", "m/s2", "gravitational acceleration", positive(),
              aero::kIsaGravityM_S2);
    ratio_ = parameter("min_control_speed_ratio", "-",
                       "minimum control speed over stall speed, V_MC/V_stall "
                       "(paper Table 2)",
                       at_least(1.0), 1.2);
    density_ = add_output({.name = "flight.density_kg_m3",
                           .unit = "kg/m3",
                           .description = "ISA air density at the cruise altitude",
                           .key = true});
    temperature_ = add_output({.name = "flight.temperature_k",
                               .unit = "K",
                               .description = "ISA temperature at the cruise altitude"});
    pressure_ = add_output({.name = "flight.pressure_pa",
                            .unit = "Pa",
                            .description = "ISA static pressure at the cruise altitude"});
    sound_ = add_output({.name = "flight.speed_of_sound_m_s",
                         .unit = "m/s",
                         .description = "speed of sound at the cruise altitude"});
    mach_ = add_output(
        {.name = "flight.mach", .unit = "-", .description = "cruise Mach number", .key = true});
    dynamic_pressure_ = add_output({.name = "flight.cruise_dynamic_pressure_pa",
                                    .unit = "Pa",
                                    .description = "cruise dynamic pressure, rho V0^2 / 2"});
    min_control_speed_ = add_output({.name = "flight.min_control_speed_m_s",
                                     .unit = "m/s",
                                     .description = "minimum control speed V_MC",
                                     .key = true});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    if (!(in[stall_speed_] < in[cruise_speed_])) {
      fail(
          "the stall speed flight.stall_speed_m_s is not below the cruise speed "
          "flight.cruise_speed_m_s");
    }
    const FlightCondition c = flight_condition({.altitude_m = in[altitude_],
                                                .cruise_speed_m_s = in[cruise_speed_],
                                                .stall_speed_m_s = in[stall_speed_],
                                                .min_control_speed_ratio = in[ratio_]});
    out[density_] = c.air.density_kg_m3;
    out[temperature_] = c.air.temperature_k;
    out[pressure_] = c.air.pressure_pa;
    out[sound_] = c.air.speed_of_sound_m_s;
    out[mach_] = c.mach;
    out[dynamic_pressure_] = c.cruise_dynamic_pressure_pa;
    out[min_control_speed_] = c.min_control_speed_m_s;
  }

  InputId altitude_, cruise_speed_, stall_speed_, ratio_;
  OutputId density_, temperature_, pressure_, sound_, mach_, dynamic_pressure_, min_control_speed_;
};

nlohmann::json flight_condition_example() {
  return {{"altitude_m", 1000.0}, {"cruise_speed_m_s", 72.18676}, {"stall_speed_m_s", 40.0}};
}

}  // namespace

DisciplineEntry flight_condition_discipline() {
  return declared_discipline<FlightConditionComponent>(kDiscipline, flight_condition_example());
}

}  // namespace tandem::wing
