#include "disciplines/hover/hover_component.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/text.hpp"
#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/hover_model.hpp"

namespace tandem::hover {

namespace {

constexpr double kStandardGravity_m_s2 = 9.80665;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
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

// The worst (smallest) ACAI of a set of failure cases and where it occurs.
// An ACAI's rounding is that of the weight and the generators it is computed from, not of its own
// value (near 0, or below it when the weight is outside the set, a relative test would split
// mirror-image rotors on the last bits): a tie is within this fraction of the weight.
constexpr double kTieFractionOfWeight = 1e-10;

struct WorstCase {
  double acai = std::numeric_limits<double>::infinity();
  RotorMask rotors = 0;
  double cg_x_m = 0.0;

  // Ties within rounding (mirror-image rotors) keep the case found first.
  void update(double value, RotorMask failed, double cg, double weight_n) {
    if (rotors == 0 || value < acai - kTieFractionOfWeight * weight_n) *this = {value, failed, cg};
  }
};

int lowest_rotor(RotorMask mask) { return std::countr_zero(mask); }
int highest_rotor(RotorMask mask) { return 31 - std::countl_zero(mask); }

// Columns of Eq 81 at CG (cg_x_m, 0) for rotors of 1 N maximum thrust.
void unit_columns(std::span<const RotorPlacement> placed, double torque_coefficient_m,
                  double cg_x_m, std::span<Column> columns) {
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const Rotor rotor{.x_m = placed[i].x_m,
                      .y_m = placed[i].y_m,
                      .max_thrust_n = 1.0,
                      .spin = placed[i].spin,
                      .torque_coefficient_m = torque_coefficient_m,
                      .efficiency = 1.0};
    columns[i] = effectiveness_column(rotor, cg_x_m, 0.0);
  }
}

// The facets at one CG: a table and the frame of that CG.
struct CgFacets {
  const FacetTable* table;
  const FacetFrame* frame;
};

// Facet tables kept per thread between evaluations, so that neither a sweep of the CG nor a
// fixed-point pass that moves it searches the facets again. A table is built at a reference CG x
// on a grid of kReferenceStep_m and kept with its columns there, which depend on the rotor geometry
// only: the validity check is that the columns of this evaluation at that reference are the same
// numbers. Every CG within half a step of its reference is then a shear of the table
// (shear_facets: sigma_max(S)^4 <= 2.7), and when shear_facets refuses, the facets are searched
// at the CG itself. The reference depends on the geometry and the CG only, never on what the thread
// evaluated before, so a result does not depend on the order of the cases or on the thread.
class FacetCache {
 public:
  // The facets of `placed` (1 N per rotor) at CG (cg_x_m, 0); `extreme` (0 or 1, one per CG
  // extreme of an evaluation) owns the frame, and the table stays valid until the next call
  // for the same extreme.
  CgFacets at(std::span<const RotorPlacement> placed, double torque_coefficient_m, double cg_x_m,
              std::size_t extreme) {
    const double reference_x_m = kReferenceStep_m * std::round(cg_x_m / kReferenceStep_m);
    std::array<Column, kMaxRotors> storage;
    const std::span<Column> columns(storage.data(), placed.size());
    unit_columns(placed, torque_coefficient_m, reference_x_m, columns);
    Reference& reference = find_or_build(columns);
    if (shear_facets(reference.table, cg_x_m - reference_x_m, 0.0, frames_[extreme])) {
      return {&reference.table, &frames_[extreme]};
    }
    unit_columns(placed, torque_coefficient_m, cg_x_m, columns);
    build_facets(columns, unit_thrust(columns.size()), direct_[extreme]);
    return {&direct_[extreme], &direct_[extreme].frame};
  }

 private:
  static constexpr double kReferenceStep_m = 1.0;

  struct Reference {
    std::size_t rotor_count = 0;
    std::array<Column, kMaxRotors> columns{};
    FacetTable table;
  };

  static std::span<const double> unit_thrust(std::size_t count) {
    static const std::array<double, kMaxRotors> ones = [] {
      std::array<double, kMaxRotors> a{};
      a.fill(1.0);
      return a;
    }();
    return std::span<const double>(ones.data(), count);
  }

  // The table kept for these reference columns, or a new one in place of the table used least
  // recently (never the one the other CG extreme of this evaluation holds).
  Reference& find_or_build(std::span<const Column> columns) {
    for (std::size_t r = 0; r < references_.size(); ++r) {
      Reference& reference = references_[r];
      if (reference.rotor_count == columns.size() &&
          std::equal(columns.begin(), columns.end(), reference.columns.begin())) {
        last_used_ = r;
        return reference;
      }
    }
    last_used_ = 1 - last_used_;
    Reference& reference = references_[last_used_];
    reference.rotor_count = columns.size();
    std::copy(columns.begin(), columns.end(), reference.columns.begin());
    build_facets(columns, unit_thrust(columns.size()), reference.table);
    return reference;
  }

  std::array<Reference, 2> references_;
  std::size_t last_used_ = 0;
  std::array<FacetFrame, 2> frames_;
  std::array<FacetTable, 2> direct_;
};

enum class Layout { tandem_wing, explicit_list };

// One rotor's hub in hover and in cruise (y is the same in both).
struct RotorStation {
  double hover_x_m;
  double y_m;
  double hover_z_m;
  double cruise_x_m;
  double cruise_z_m;
};
// The layout outputs: the five vectors, and the five scalars of each rotor (same order).
struct StationOutputs {
  std::array<OutputId, 5> all;
  std::vector<std::array<OutputId, 5>> each;
};

class HoverComponent final : public Component {
 public:
  explicit HoverComponent(const ConfigNode& section)
      : Component("hover_controllability",
                  "hover controllability: ACAI with rotor failures, thrust-to-weight sizing "
                  "(paper IV, Du et al. 2015)",
                  "hover_controllability") {
    layout_ = section.choice("layout", {"tandem_wing", "explicit"}) == "tandem_wing"
                  ? Layout::tandem_wing
                  : Layout::explicit_list;
    if (layout_ == Layout::tandem_wing) {
      read_tandem_layout(section);
    } else {
      read_explicit_layout(section);
    }
    pairs_ =
        section.choice("failures", {"single", "single_and_pairs"}, "single") == "single_and_pairs";
    declare_inputs();
    declare_outputs();
    add_constraint({.name = "hover.single_failure_controllability",
                    .variable = "hover.worst_single_failure_acai",
                    .description = "worst single-rotor-failure ACAI at both CG extremes at least "
                                   "the threshold (paper VII: any one engine may fail)",
                    .lower = limit("hover.acai_threshold")});
  }

 private:
  void read_tandem_layout(const ConfigNode& section) {
    front_per_half_wing_ = static_cast<std::size_t>(
        section.integer("front_rotors_per_half_wing", 1, kMaxRotorsPerHalfWing));
    rear_per_half_wing_ = static_cast<std::size_t>(
        section.integer("rear_rotors_per_half_wing", 1, kMaxRotorsPerHalfWing));
    spin_ = section.choice("spin", {"inboard", "outboard"}, "inboard") == "inboard"
                ? SpinDirection::inboard
                : SpinDirection::outboard;
    rotor_count_ = 2 * (front_per_half_wing_ + rear_per_half_wing_);
    front_x_ = add_input({.name = "wing.front_x_ac_m",
                          .unit = "m",
                          .description = "x of the front wing's rotors (its aerodynamic centre, "
                                         "paper IV)"});
    rear_x_ = add_input({.name = "wing.rear_x_ac_m",
                         .unit = "m",
                         .description = "x of the rear wing's rotors (its aerodynamic centre, "
                                        "paper IV)"});
    front_span_ = add_input({.name = "wing.front_span_m",
                             .unit = "m",
                             .description = "front wing span; the outermost rotor follows it",
                             .bounds = positive()});
    rear_span_ = add_input({.name = "wing.rear_span_m",
                            .unit = "m",
                            .description = "rear wing span; the outermost rotor follows it",
                            .bounds = positive()});
    inner_y_ = add_input({.name = "hover.inner_y_m",
                          .unit = "m",
                          .description = "|y| of the innermost rotor on each half wing",
                          .bounds = non_negative(),
                          .config_key = "inner_y_m"});
    tip_inset_ = add_input({.name = "hover.tip_inset_m",
                            .unit = "m",
                            .description = "distance from the wing tip in to the outermost rotor",
                            .bounds = non_negative(),
                            .config_key = "tip_inset_m"});
    // The heights place the layout's z only (the ACAI does not depend on them): 0 when a
    // stand-alone evaluation leaves them out.
    const auto wing_input = [&](std::string name, std::string unit, std::string description) {
      return add_input({.name = std::move(name),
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
    forward_offset_ = add_input({.name = "hover.rotor_forward_offset_m",
                                 .unit = "m",
                                 .description = "cruise: rotor hub ahead of the wing's pivot (its "
                                                "aerodynamic centre) along the chord line",
                                 .config_key = "rotor_forward_offset_m",
                                 .default_value = 0.0});
    up_offset_ = add_input({.name = "hover.rotor_up_offset_m",
                            .unit = "m",
                            .description = "cruise: rotor hub above the wing's chord line",
                            .config_key = "rotor_up_offset_m",
                            .default_value = 0.0});
    tilt_ = add_input({.name = "hover.tilt_deg",
                       .unit = "deg",
                       .description = "nose-up rotation of the wings and rotors from cruise to "
                                      "hover about the pivot (90: tilt wing; 0: fixed rotors)",
                       .bounds = closed(0.0, 90.0),
                       .config_key = "tilt_deg",
                       .default_value = 90.0});
  }

  void read_explicit_layout(const ConfigNode& section) {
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
        return add_input({.name = base + quantity,
                          .unit = "m",
                          .description = what + " of rotor " + std::to_string(i),
                          .config_key = key + quantity});
      };
      rotor_z_.push_back(optional_position("z_m", "hover z"));
      rotor_cruise_x_.push_back(optional_position("cruise_x_m", "cruise x (default: hover x)"));
      rotor_cruise_z_.push_back(optional_position("cruise_z_m", "cruise z (default: hover z)"));
      rotor_x_.push_back(add_input({.name = base + "x_m",
                                    .unit = "m",
                                    .description = "hover x of rotor " + std::to_string(i),
                                    .config_key = key + "x_m"}));
      rotor_y_.push_back(add_input({.name = base + "y_m",
                                    .unit = "m",
                                    .description = "y of rotor " + std::to_string(i),
                                    .config_key = key + "y_m"}));
    }
  }

  void declare_inputs() {
    mtom_ = add_input({.name = "mass.mtom_kg",
                       .unit = "kg",
                       .description = "hover mass (MTOM)",
                       .bounds = positive()});
    // The CG envelope with the hover positions (rotors up): a tilt wing's hover CG lies aft of
    // its cruise CG.
    cg_fwd_ = add_input({.name = "cg.hover_x_fwd_m",
                         .unit = "m",
                         .description = "forward end of the CG envelope in hover"});
    cg_aft_ = add_input({.name = "cg.hover_x_aft_m",
                         .unit = "m",
                         .description = "aft end of the CG envelope in hover"});
    gravity_ = add_input({.name = "flight.gravity_m_s2",
                          .unit = "m/s2",
                          .description = "gravitational acceleration",
                          .bounds = positive(),
                          .default_value = kStandardGravity_m_s2});
    ixx_ = add_input({.name = "mass.ixx_kg_m2",
                      .unit = "kg m2",
                      .description = "roll inertia (hover model, Eq 79)",
                      .bounds = positive()});
    iyy_ = add_input({.name = "mass.iyy_kg_m2",
                      .unit = "kg m2",
                      .description = "pitch inertia (hover model, Eq 79)",
                      .bounds = positive()});
    izz_ = add_input({.name = "mass.izz_kg_m2",
                      .unit = "kg m2",
                      .description = "yaw inertia (hover model, Eq 79)",
                      .bounds = positive()});
    torque_coefficient_ = add_input({.name = "hover.torque_coefficient_m",
                                     .unit = "m",
                                     .description = "k_mu: rotor reaction torque per newton of "
                                                    "thrust (paper Table 6)",
                                     .bounds = non_negative(),
                                     .config_key = "torque_coefficient_m"});
    threshold_ = add_input({.name = "hover.acai_threshold",
                            .unit = "N",
                            .description = "smallest acceptable ACAI after a rotor failure",
                            .bounds = positive(),
                            .config_key = "acai_threshold"});
    min_tw_ = add_input({.name = "hover.min_thrust_to_weight",
                         .unit = "-",
                         .description = "thrust-to-weight floor (other requirements); sizing "
                                        "raises it until the failures are controllable",
                         .bounds = non_negative(),
                         .config_key = "min_thrust_to_weight",
                         .default_value = 0.0});
    max_tw_ = add_input({.name = "hover.max_thrust_to_weight",
                         .unit = "-",
                         .description = "thrust-to-weight ceiling of the sizing",
                         .bounds = positive(),
                         .config_key = "max_thrust_to_weight",
                         .default_value = 4.0});
    reference_mass_ = add_input({.name = "hover.rotor_group_reference_mass_kg",
                                 .unit = "kg",
                                 .description = "mass of one rotor + nacelle group at the "
                                                "reference thrust",
                                 .bounds = non_negative(),
                                 .config_key = "rotor_group_reference_mass_kg"});
    reference_thrust_ = add_input({.name = "hover.rotor_group_reference_thrust_n",
                                   .unit = "N",
                                   .description = "maximum thrust of the reference rotor group",
                                   .bounds = positive(),
                                   .config_key = "rotor_group_reference_thrust_n"});
    mass_exponent_ = add_input({.name = "hover.rotor_group_mass_exponent",
                                .unit = "-",
                                .description = "rotor group mass ~ (max thrust)^exponent",
                                .bounds = non_negative(),
                                .config_key = "rotor_group_mass_exponent",
                                .default_value = 1.0});
  }

  void declare_outputs() {
    tw_ = output("hover.thrust_to_weight", "-", "sized thrust-to-weight ratio (all rotors)", true);
    required_tw_ = output("hover.required_thrust_to_weight", "-",
                          "thrust-to-weight the failure cases need (capped at the ceiling)", true);
    max_thrust_ =
        output("hover.max_thrust_per_rotor_n", "N", "sized maximum thrust of each rotor", true);
    acai_nominal_ = output("hover.acai_nominal", "N",
                           "ACAI with all rotors working, worse of the two CG extremes", true);
    worst_single_ =
        output("hover.worst_single_failure_acai", "N",
               "smallest ACAI over every single rotor failure at both CG extremes", true);
    worst_rotor_ = output("hover.worst_failure_rotor", "-",
                          "index (from 0, layout order) of the rotor whose failure is worst", true);
    worst_cg_ = output("hover.worst_failure_cg_x_m", "m", "CG x at which the worst failure occurs");
    single_by_rotor_ = output("hover.single_failure_acai", "N",
                              "ACAI with rotor i failed (layout order), worse of the two CG "
                              "extremes (paper Fig 26)",
                              false, rotor_count_);
    if (pairs_) {
      worst_pair_ =
          output("hover.worst_pair_failure_acai", "N",
                 "smallest ACAI over every pair of rotor failures at both CG extremes", true);
      worst_pair_rotors_ = output("hover.worst_pair_failure_rotors", "-",
                                  "indices of the worst failed pair", false, 2);
    }
    rank_ = output("hover.controllability_rank", "-", "rank of C(A, B), Eq 82 (8: controllable)");
    controllable_ = output("hover.controllable", "-",
                           "1 when rank = 8 and the nominal ACAI > 0 at both CG extremes, else 0");
    front_rotor_mass_ = output("hover.front_rotor_mass_kg", "kg",
                               "mass of one rotor + nacelle group on the front wing");
    rear_rotor_mass_ = output("hover.rear_rotor_mass_kg", "kg",
                              "mass of one rotor + nacelle group on the rear wing");
    // The rotor layout: this discipline owns every rotor's position, in hover (rotors up) and in
    // cruise (rotors forward); the mass items, the gear and the engine-out case read it.
    const auto layout = [&](const std::string& quantity, const std::string& what) {
      return output("hover.rotor_" + quantity, "m", what + " of each rotor (layout order)", false,
                    rotor_count_);
    };
    station_outputs_.all = {layout("x_m", "hover x"), layout("y_m", "y"), layout("z_m", "hover z"),
                            layout("cruise_x_m", "cruise x"), layout("cruise_z_m", "cruise z")};
    for (std::size_t i = 0; i < rotor_count_; ++i) {
      const std::string base = "hover.rotor." + rotor_label(i) + ".";
      const std::string of = " of rotor " + rotor_label(i);
      station_outputs_.each.push_back({output(base + "x_m", "m", "hover x" + of),
                                       output(base + "y_m", "m", "y" + of),
                                       output(base + "z_m", "m", "hover z" + of),
                                       output(base + "cruise_x_m", "m", "cruise x" + of),
                                       output(base + "cruise_z_m", "m", "cruise z" + of)});
    }
  }

  // tandem_wing: front_port_1 ... front_port_n (1 innermost), front_starboard_1 ..., then rear;
  // explicit: the rotor's "name", or rotor_<i>.
  std::string rotor_label(std::size_t i) const {
    if (layout_ == Layout::explicit_list) return labels_[i];
    const std::size_t front_count = 2 * front_per_half_wing_;
    const bool front = i < front_count;
    const std::size_t n = front ? front_per_half_wing_ : rear_per_half_wing_;
    const std::size_t j = front ? i : i - front_count;
    const bool port = j < n;
    const std::size_t from_inboard = port ? n - j : j - n + 1;
    return std::string(front ? "front_" : "rear_") + (port ? "port_" : "starboard_") +
           std::to_string(from_inboard);
  }

  // Hover and cruise positions of every rotor: the tilt-wing stations of the tandem layout, or
  // the explicit list.
  void place_stations(const Inputs& in, std::span<const RotorPlacement> placed,
                      std::span<RotorStation> stations) const {
    if (layout_ == Layout::explicit_list) {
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
    for (std::size_t i = 0; i < rotor_count_; ++i) {
      const bool front = i < front_count;
      const double dihedral_rad = in[front ? front_dihedral_ : rear_dihedral_] * kRadPerDeg;
      // The pivot of the wing's aerodynamic centre, at the rotor's station on the dihedral line.
      const double pivot_z_m =
          in[front ? front_z_ : rear_z_] + std::abs(placed[i].y_m) * std::tan(dihedral_rad);
      const TiltedRotorStation t = tilted_rotor_station(
          placed[i].x_m, pivot_z_m, in[forward_offset_], in[up_offset_], in[tilt_] * kRadPerDeg);
      stations[i] = {.hover_x_m = t.hover_x_m,
                     .y_m = placed[i].y_m,
                     .hover_z_m = t.hover_z_m,
                     .cruise_x_m = t.cruise_x_m,
                     .cruise_z_m = t.cruise_z_m};
    }
  }

  void write_layout(std::span<const RotorStation> stations, Outputs& out) const {
    for (std::size_t i = 0; i < rotor_count_; ++i) {
      const RotorStation& r = stations[i];
      const std::array<double, 5> values = {r.hover_x_m, r.y_m, r.hover_z_m, r.cruise_x_m,
                                            r.cruise_z_m};
      for (std::size_t q = 0; q < values.size(); ++q) {
        out.vector(station_outputs_.all[q])[i] = values[q];
        out[station_outputs_.each[i][q]] = values[q];
      }
    }
  }

  // The rotor positions and spins of this evaluation (no thrust yet).
  void place_rotors(const Inputs& in, std::span<RotorPlacement> placed) const {
    if (layout_ == Layout::explicit_list) {
      for (std::size_t i = 0; i < rotor_count_; ++i) {
        placed[i] = {.x_m = in[rotor_x_[i]], .y_m = in[rotor_y_[i]], .spin = spins_[i]};
      }
      return;
    }
    const std::size_t front_count = 2 * front_per_half_wing_;
    const auto wing = [&](const char* which, InputId x, InputId span,
                          std::span<RotorPlacement> out) {
      const double outer_y_m = outer_rotor_y_m(in[span], in[tip_inset_]);
      if (outer_y_m < in[inner_y_]) {
        fail(std::string("the ") + which + " wing's outermost rotor (half span " +
             format_number(0.5 * in[span]) + " m less tip inset " + format_number(in[tip_inset_]) +
             " m) would lie inboard of inner_y_m = " + format_number(in[inner_y_]) + " m");
      }
      place_wing_rotors(in[x], in[inner_y_], outer_y_m, spin_, out);
    };
    wing("front", front_x_, front_span_, placed.first(front_count));
    wing("rear", rear_x_, rear_span_, placed.subspan(front_count, 2 * rear_per_half_wing_));
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    std::array<RotorPlacement, kMaxRotors> storage;
    const std::span<RotorPlacement> placed(storage.data(), rotor_count_);
    place_rotors(in, placed);
    std::array<RotorStation, kMaxRotors> station_storage;
    const std::span<RotorStation> stations(station_storage.data(), rotor_count_);
    place_stations(in, placed, stations);
    // The ACAI sees the rotors where they are in hover.
    for (std::size_t i = 0; i < rotor_count_; ++i) placed[i].x_m = stations[i].hover_x_m;
    write_layout(stations, out);
    const double weight_n = in[mtom_] * in[gravity_];
    if (in[min_tw_] > in[max_tw_]) {
      fail("min_thrust_to_weight " + format_number(in[min_tw_]) +
           " is above max_thrust_to_weight " + format_number(in[max_tw_]));
    }

    // The facets at each CG extreme, at 1 N per rotor: the thrust scale is then the maximum
    // thrust per rotor in newtons.
    const std::array<double, 2> cg_x = {in[cg_fwd_], in[cg_aft_]};
    const std::size_t cg_count = cg_x[0] == cg_x[1] ? 1 : 2;
    thread_local FacetCache cache;
    std::array<CgFacets, 2> facets{};
    for (std::size_t c = 0; c < cg_count; ++c) {
      facets[c] = cache.at(placed, in[torque_coefficient_], cg_x[c], c);
    }

    // Sizing (paper VII): the smallest thrust for which every failure case keeps ACAI >= the
    // threshold at both CG extremes, closed form per facet; then the floor and the ceiling.
    // A required thrust at or above the ceiling's is reported as the ceiling, so the search stops
    // there: kCeilingMargin makes thrust_to_weight of anything above ceiling_n at least max_tw.
    constexpr double kCeilingMargin = 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
    const double ceiling_n =
        kCeilingMargin * in[max_tw_] * weight_n / static_cast<double>(rotor_count_);
    double required_n = 0.0;
    std::array<double, kMaxRotors> by_failure;
    const std::span<double> singles(by_failure.data(), rotor_count_);
    for (std::size_t c = 0; c < cg_count && required_n < ceiling_n; ++c) {
      const FacetTable& table = *facets[c].table;
      const FacetFrame& frame = *facets[c].frame;
      single_failure_required_thrust_scale(table, frame, weight_n, in[threshold_], singles,
                                           ceiling_n);
      required_n = std::max(required_n, *std::max_element(singles.begin(), singles.end()));
      for_each_pair([&](RotorMask failed) {
        if (required_n >= ceiling_n) return;
        required_n = std::max(
            required_n, required_thrust_scale(table, frame, weight_n, in[threshold_], failed));
      });
    }
    const std::size_t n = rotor_count_;
    const double required_tw = std::min(thrust_to_weight(required_n, n, weight_n), in[max_tw_]);
    const double sized_tw = std::clamp(required_tw, in[min_tw_], in[max_tw_]);
    const double thrust_n = sized_tw * weight_n / static_cast<double>(n);

    double nominal = std::numeric_limits<double>::infinity();
    WorstCase single, pair;
    auto by_rotor = out.vector(single_by_rotor_);
    std::fill(by_rotor.begin(), by_rotor.end(), std::numeric_limits<double>::infinity());
    for (std::size_t c = 0; c < cg_count; ++c) {
      const FacetTable& table = *facets[c].table;
      const FacetFrame& frame = *facets[c].frame;
      nominal = std::min(nominal, acai(table, frame, weight_n, thrust_n));
      single_failure_acai(table, frame, weight_n, thrust_n, singles);
      for (std::size_t k = 0; k < rotor_count_; ++k) {
        by_rotor[k] = std::min(by_rotor[k], singles[k]);
        single.update(singles[k], RotorMask{1} << k, cg_x[c], weight_n);
      }
      for_each_pair([&](RotorMask failed) {
        pair.update(acai(table, frame, weight_n, thrust_n, failed), failed, cg_x[c], weight_n);
      });
    }
    const int rank =
        controllability_rank(hover_state_space(in[mtom_], in[ixx_], in[iyy_], in[izz_]));

    out[tw_] = sized_tw;
    out[required_tw_] = required_tw;
    out[max_thrust_] = thrust_n;
    out[acai_nominal_] = nominal;
    out[worst_single_] = single.acai;
    out[worst_rotor_] = lowest_rotor(single.rotors);
    out[worst_cg_] = single.cg_x_m;
    if (pairs_) {
      out[worst_pair_] = pair.acai;
      out.vector(worst_pair_rotors_)[0] = lowest_rotor(pair.rotors);
      out.vector(worst_pair_rotors_)[1] = highest_rotor(pair.rotors);
    }
    out[rank_] = rank;
    out[controllable_] = rank == 8 && nominal > 0.0 ? 1.0 : 0.0;
    const double group_kg = rotor_group_mass_kg(thrust_n, in[reference_mass_],
                                                in[reference_thrust_], in[mass_exponent_]);
    out[front_rotor_mass_] = group_kg;
    out[rear_rotor_mass_] = group_kg;
  }

  // Calls visit(mask) for every pair of failed rotors when pair failures are enabled.
  template <typename Visit>
  void for_each_pair(Visit&& visit) const {
    if (!pairs_) return;
    for (std::size_t i = 0; i < rotor_count_; ++i) {
      for (std::size_t j = i + 1; j < rotor_count_; ++j)
        visit((RotorMask{1} << i) | (RotorMask{1} << j));
    }
  }

  Layout layout_ = Layout::tandem_wing;
  bool pairs_ = false;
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

  StationOutputs station_outputs_;

  InputId mtom_, cg_fwd_, cg_aft_, gravity_, ixx_, iyy_, izz_, torque_coefficient_, threshold_;
  InputId min_tw_, max_tw_, reference_mass_, reference_thrust_, mass_exponent_;
  OutputId tw_, required_tw_, max_thrust_, acai_nominal_, worst_single_, worst_rotor_, worst_cg_;
  OutputId single_by_rotor_, worst_pair_, worst_pair_rotors_, rank_, controllable_,
      front_rotor_mass_, rear_rotor_mass_;
};

}  // namespace

std::unique_ptr<Component> make_hover_component(const ConfigNode& section) {
  return std::make_unique<HoverComponent>(section);
}

nlohmann::json evaluate_hover(const ConfigNode& input) {
  const double mass_kg = input.number("mass_kg", "kg", positive());
  const double gravity_m_s2 =
      input.number("gravity_m_s2", "m/s2", positive(), kStandardGravity_m_s2);
  const double cg_x_m = input.number("cg_x_m", "m", any_value());
  const double cg_y_m = input.number("cg_y_m", "m", any_value());
  // The rank (Eq 82) only needs non-zero inertias; 1 kg m2 stands in when none are given.
  const double ixx = input.number("ixx_kg_m2", "kg m2", positive(), 1.0);
  const double iyy = input.number("iyy_kg_m2", "kg m2", positive(), 1.0);
  const double izz = input.number("izz_kg_m2", "kg m2", positive(), 1.0);
  const bool pairs = input.boolean("pair_failures", false);
  const auto nodes = read_rotor_list(input);

  const std::size_t n = nodes.size();
  std::vector<Column> columns(n);
  std::vector<double> max_thrust_n(n);
  double installed_n = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const ConfigNode& node = nodes[i];
    const Rotor rotor{
        .x_m = node.number("x_m", "m", any_value()),
        .y_m = node.number("y_m", "m", any_value()),
        .max_thrust_n = node.number("max_thrust_n", "N", non_negative()),
        .spin = read_spin(node),
        .torque_coefficient_m = node.number("torque_coefficient_m", "m", non_negative()),
        .efficiency = node.number("efficiency", "-", unit_interval(), 1.0)};
    columns[i] = effectiveness_column(rotor, cg_x_m, cg_y_m);
    max_thrust_n[i] = rotor.max_thrust_n;
    installed_n += rotor.efficiency * rotor.max_thrust_n;
  }
  FacetTable table;
  build_facets(columns, max_thrust_n, table);
  const double weight_n = mass_kg * gravity_m_s2;

  const double nominal = acai(table, weight_n);
  std::vector<double> singles(n);
  single_failure_acai(table, weight_n, 1.0, singles);
  const auto worst = std::min_element(singles.begin(), singles.end());
  nlohmann::json single_list = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) single_list.push_back({{"rotor", i}, {"acai", singles[i]}});
  const int rank = controllability_rank(hover_state_space(mass_kg, ixx, iyy, izz));

  nlohmann::json result = {{"discipline", "hover_controllability"},
                           {"acai", nominal},
                           {"controllable", rank == 8 && nominal > 0.0},
                           {"controllability_rank", rank},
                           {"thrust_to_weight", installed_n / weight_n},
                           {"single_failures", single_list},
                           {"worst_single_failure_acai", *worst},
                           {"worst_single_failure_rotor", worst - singles.begin()}};
  if (pairs) {
    nlohmann::json pair_list = nlohmann::json::array();
    WorstCase worst_pair;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const RotorMask failed = (RotorMask{1} << i) | (RotorMask{1} << j);
        const double value = acai(table, weight_n, 1.0, failed);
        worst_pair.update(value, failed, cg_x_m, weight_n);
        pair_list.push_back({{"rotors", {i, j}}, {"acai", value}});
      }
    }
    result["pair_failures"] = pair_list;
    result["worst_pair_failure_acai"] = worst_pair.acai;
    result["worst_pair_failure_rotors"] = {lowest_rotor(worst_pair.rotors),
                                           highest_rotor(worst_pair.rotors)};
  }
  return result;
}

nlohmann::json example_section() {
  return {{"layout", "tandem_wing"},
          {"front_rotors_per_half_wing", 3},
          {"rear_rotors_per_half_wing", 3},
          {"spin", "inboard"},
          {"inner_y_m", 1.0},
          {"tip_inset_m", 0.0046485},
          {"torque_coefficient_m", 0.1},
          {"acai_threshold", 1.0},
          {"rotor_group_reference_mass_kg", 41.883},
          {"rotor_group_reference_thrust_n", 3745.0}};
}

}  // namespace tandem::hover
