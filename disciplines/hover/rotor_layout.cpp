#include "disciplines/hover/rotor_layout.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/text.hpp"
#include "core/units.hpp"
#include "disciplines/hover/acai.hpp"

namespace tandem::hover {

namespace {

constexpr long kMaxRotorsPerHalfWing = static_cast<long>(kMaxRotors / 4);

// Spin of a rotor in a config: +1 or -1 (see Rotor).
int read_spin(const ConfigNode& rotor) {
  const long spin = rotor.integer("spin", -1, 1);
  if (spin == 0) {
    throw InputError(rotor.pointer_of("spin"),
                     "spin 0 is not a direction: give +1 (counter-clockwise seen from above) or "
                     "-1 (clockwise)");
  }
  return static_cast<int>(spin);
}

std::vector<ConfigNode> read_rotor_list(const ConfigNode& node) {
  auto rotors = node.array("rotors", 4);
  if (rotors.size() > kMaxRotors) {
    throw InputError(node.pointer_of("rotors"), std::to_string(rotors.size()) +
                                                    " rotors given; at most " +
                                                    std::to_string(kMaxRotors) + " are supported");
  }
  return rotors;
}

}  // namespace

RotorLayout::RotorLayout(const ConfigNode& section, const Declare& declare) {
  kind_ = section.choice("layout", {"tandem_wing", "explicit"}) == "tandem_wing"
              ? Kind::tandem_wing
              : Kind::explicit_list;
  if (kind_ == Kind::tandem_wing) {
    read_tandem_layout(section, declare);
  } else {
    read_explicit_layout(section, declare);
  }
}

void RotorLayout::read_tandem_layout(const ConfigNode& section, const Declare& declare) {
  front_per_half_wing_ = static_cast<std::size_t>(
      section.integer("front_rotors_per_half_wing", 1, kMaxRotorsPerHalfWing));
  rear_per_half_wing_ = static_cast<std::size_t>(
      section.integer("rear_rotors_per_half_wing", 1, kMaxRotorsPerHalfWing));
  spin_ = section.choice("spin", {"inboard", "outboard"}) == "inboard" ? SpinDirection::inboard
                                                                       : SpinDirection::outboard;
  rotor_count_ = 2 * (front_per_half_wing_ + rear_per_half_wing_);
  front_x_ = declare({.name = "wing.front_x_ac_m",
                      .unit = "m",
                      .description = "x of the front wing's rotors (its aerodynamic centre, "
                                     "paper IV)"});
  rear_x_ = declare({.name = "wing.rear_x_ac_m",
                     .unit = "m",
                     .description = "x of the rear wing's rotors (its aerodynamic centre, "
                                    "paper IV)"});
  front_span_ = declare({.name = "wing.front_span_m",
                         .unit = "m",
                         .description = "front wing span; the outermost rotor follows it",
                         .bounds = positive()});
  rear_span_ = declare({.name = "wing.rear_span_m",
                        .unit = "m",
                        .description = "rear wing span; the outermost rotor follows it",
                        .bounds = positive()});
  inner_y_ = declare({.name = "hover.inner_y_m",
                      .unit = "m",
                      .description = "|y| of the innermost rotor on each half wing",
                      .bounds = non_negative(),
                      .config_key = "inner_y_m"});
  tip_inset_ = declare({.name = "hover.tip_inset_m",
                        .unit = "m",
                        .description = "distance from the wing tip in to the outermost rotor",
                        .bounds = non_negative(),
                        .config_key = "tip_inset_m"});
  // The heights place the layout's z only (the ACAI does not depend on them): 0 when a
  // stand-alone evaluation leaves them out.
  const auto wing_input = [&](std::string name, std::string unit, std::string description) {
    return declare({.name = std::move(name),
                    .unit = std::move(unit),
                    .description = std::move(description),
                    .default_value = 0.0});
  };
  front_z_ = wing_input("wing.front_z_m", "m", "z of the front wing: its rotors' pivot height");
  rear_z_ = wing_input("wing.rear_z_m", "m", "z of the rear wing: its rotors' pivot height");
  front_dihedral_ = wing_input("wing.front_dihedral_deg", "deg",
                               "front wing dihedral: the pivot line rises |y| tan(Gamma)");
  rear_dihedral_ = wing_input("wing.rear_dihedral_deg", "deg",
                              "rear wing dihedral: the pivot line rises |y| tan(Gamma)");
  forward_offset_ = declare({.name = "hover.rotor_forward_offset_m",
                             .unit = "m",
                             .description = "cruise: rotor hub ahead of the wing's pivot (its "
                                            "aerodynamic centre) along the chord line",
                             .config_key = "rotor_forward_offset_m"});
  up_offset_ = declare({.name = "hover.rotor_up_offset_m",
                        .unit = "m",
                        .description = "cruise: rotor hub above the wing's chord line",
                        .config_key = "rotor_up_offset_m"});
  tilt_ = declare({.name = "hover.tilt_deg",
                   .unit = "deg",
                   .description = "nose-up rotation of the wings and rotors from cruise to "
                                  "hover about the pivot (90: tilt wing; 0: fixed rotors)",
                   .bounds = closed(0.0, 90.0),
                   .config_key = "tilt_deg"});
}

void RotorLayout::read_explicit_layout(const ConfigNode& section, const Declare& declare) {
  const auto rotors = read_rotor_list(section);
  rotor_count_ = rotors.size();
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    const std::string base = "hover.rotors." + std::to_string(i) + ".";
    const std::string key = "rotors/" + std::to_string(i) + "/";
    spins_.push_back(read_spin(rotors[i]));
    labels_.push_back(rotors[i].string("name", "rotor_" + std::to_string(i)));
    const auto optional_position = [&](const std::string& quantity,
                                       const std::string& what) -> std::optional<InputId> {
      if (!rotors[i].has(quantity)) return std::nullopt;
      return declare({.name = base + quantity,
                      .unit = "m",
                      .description = what + " of rotor " + std::to_string(i),
                      .config_key = key + quantity});
    };
    rotor_z_.push_back(optional_position("z_m", "hover z"));
    rotor_cruise_x_.push_back(optional_position("cruise_x_m", "cruise x (default: hover x)"));
    rotor_cruise_z_.push_back(optional_position("cruise_z_m", "cruise z (default: hover z)"));
    rotor_x_.push_back(declare({.name = base + "x_m",
                                .unit = "m",
                                .description = "hover x of rotor " + std::to_string(i),
                                .config_key = key + "x_m"}));
    rotor_y_.push_back(declare({.name = base + "y_m",
                                .unit = "m",
                                .description = "y of rotor " + std::to_string(i),
                                .config_key = key + "y_m"}));
  }
}

std::string RotorLayout::rotor_label(std::size_t i) const {
  if (kind_ == Kind::explicit_list) return labels_[i];
  const std::size_t front_count = 2 * front_per_half_wing_;
  const bool front = i < front_count;
  const std::size_t n = front ? front_per_half_wing_ : rear_per_half_wing_;
  const std::size_t j = front ? i : i - front_count;
  const bool port = j < n;
  const std::size_t from_inboard = port ? n - j : j - n + 1;
  return std::string(front ? "front_" : "rear_") + (port ? "port_" : "starboard_") +
         std::to_string(from_inboard);
}

void RotorLayout::place_stations(const Inputs& in, std::span<const RotorPlacement> placed,
                                 std::span<RotorStation> stations) const {
  if (kind_ == Kind::explicit_list) {
    for (std::size_t i = 0; i < rotor_count_; ++i) {
      const double z = rotor_z_[i] ? in[*rotor_z_[i]] : 0.0;
      stations[i] = {.hover_x_m = placed[i].x_m,
                     .y_m = placed[i].y_m,
                     .hover_z_m = z,
                     .cruise_x_m = rotor_cruise_x_[i] ? in[*rotor_cruise_x_[i]] : placed[i].x_m,
                     .cruise_z_m = rotor_cruise_z_[i] ? in[*rotor_cruise_z_[i]] : z};
    }
    return;
  }
  const std::size_t front_count = 2 * front_per_half_wing_;
  // Each wing's dihedral slope and the tilt, once for all its rotors.
  const double front_slope = std::tan(in[front_dihedral_] * kRadPerDeg);
  const double rear_slope = std::tan(in[rear_dihedral_] * kRadPerDeg);
  const WingTilt tilt(in[tilt_] * kRadPerDeg);
  for (std::size_t i = 0; i < rotor_count_; ++i) {
    const bool front = i < front_count;
    // The pivot of the wing's aerodynamic centre, at the rotor's station on the dihedral line.
    const double pivot_z_m = in[front ? front_z_ : rear_z_] +
                             std::abs(placed[i].y_m) * (front ? front_slope : rear_slope);
    const TiltedRotorStation t =
        tilted_rotor_station(placed[i].x_m, pivot_z_m, in[forward_offset_], in[up_offset_], tilt);
    stations[i] = {.hover_x_m = t.hover_x_m,
                   .y_m = placed[i].y_m,
                   .hover_z_m = t.hover_z_m,
                   .cruise_x_m = t.cruise_x_m,
                   .cruise_z_m = t.cruise_z_m};
  }
}

void RotorLayout::place_rotors(const Inputs& in, std::span<RotorPlacement> placed,
                               const std::string& component) const {
  if (kind_ == Kind::explicit_list) {
    for (std::size_t i = 0; i < rotor_count_; ++i) {
      placed[i] = {.x_m = in[rotor_x_[i]], .y_m = in[rotor_y_[i]], .spin = spins_[i]};
    }
    return;
  }
  const std::size_t front_count = 2 * front_per_half_wing_;
  const auto wing = [&](const char* which, InputId x, InputId span, std::span<RotorPlacement> out) {
    const double outer_y_m = outer_rotor_y_m(in[span], in[tip_inset_]);
    if (outer_y_m < in[inner_y_]) {
      throw AnalysisError(
          component,
          std::string("the ") + which + " wing's outermost rotor (half span " +
              format_number(0.5 * in[span]) + " m less tip inset " + format_number(in[tip_inset_]) +
              " m) would lie inboard of inner_y_m = " + format_number(in[inner_y_]) + " m");
    }
    place_wing_rotors(in[x], in[inner_y_], outer_y_m, spin_, out);
  };
  wing("front", front_x_, front_span_, placed.first(front_count));
  wing("rear", rear_x_, rear_span_, placed.subspan(front_count, 2 * rear_per_half_wing_));
}

}  // namespace tandem::hover
