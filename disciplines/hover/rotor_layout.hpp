#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/component.hpp"
#include "core/config.hpp"
#include "disciplines/hover/hover_model.hpp"

// The rotor layout of hover_controllability (paper IV): where every rotor is in hover and in
// cruise, from the tandem wing's geometry or from an explicit list. x positive aft from the nose,
// y positive starboard, z positive up; SI units.
namespace tandem::hover {

// One rotor's hub in hover and in cruise (y is the same in both).
struct RotorStation {
  double hover_x_m;
  double y_m;
  double hover_z_m;
  double cruise_x_m;
  double cruise_z_m;
};

// The structure of a layout (read from the section once) and the inputs it declares.
class RotorLayout {
 public:
  // Declares one input of the component (a parameter when spec.config_key is set).
  using Declare = std::function<InputId(VariableSpec)>;

  // Reads "layout" and its keys from the hover_controllability section: tandem_wing (rotors per
  // half wing, spin, from the wing geometry) or explicit ("rotors": [{x_m, y_m, spin, ...}]).
  RotorLayout(const ConfigNode& section, const Declare& declare);

  [[nodiscard]] std::size_t rotor_count() const { return rotor_count_; }
  // tandem_wing: front_port_1 ... front_port_n (1 innermost), front_starboard_1 ..., then rear;
  // explicit: the rotor's "name", or rotor_<i>.
  [[nodiscard]] std::string rotor_label(std::size_t i) const;
  // The rotor positions and spins of this evaluation (no thrust yet). Throws AnalysisError
  // (of `component`) when a wing's outermost rotor would lie inboard of its innermost.
  void place_rotors(const Inputs& in, std::span<RotorPlacement> placed,
                    const std::string& component) const;
  // Hover and cruise positions of every rotor: the tilt-wing stations of the tandem layout, or
  // the explicit list.
  void place_stations(const Inputs& in, std::span<const RotorPlacement> placed,
                      std::span<RotorStation> stations) const;

 private:
  enum class Kind { tandem_wing, explicit_list };

  void read_tandem_layout(const ConfigNode& section, const Declare& declare);
  void read_explicit_layout(const ConfigNode& section, const Declare& declare);

  Kind kind_ = Kind::tandem_wing;
  std::size_t rotor_count_ = 0;
  // tandem_wing layout
  std::size_t front_per_half_wing_ = 0, rear_per_half_wing_ = 0;
  SpinDirection spin_ = SpinDirection::inboard;
  InputId front_x_, rear_x_, front_span_, rear_span_, inner_y_, tip_inset_;
  InputId front_z_, rear_z_, front_dihedral_, rear_dihedral_, forward_offset_, up_offset_, tilt_;
  // explicit layout
  std::vector<int> spins_;
  std::vector<std::string> labels_;
  std::vector<InputId> rotor_x_, rotor_y_;
  std::vector<std::optional<InputId>> rotor_z_, rotor_cruise_x_, rotor_cruise_z_;
};

}  // namespace tandem::hover
