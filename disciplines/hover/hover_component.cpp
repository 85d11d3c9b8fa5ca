#include "disciplines/hover/hover_component.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/text.hpp"
#include "disciplines/hover/acai.hpp"
#include "disciplines/hover/facet_cache.hpp"
#include "disciplines/hover/hover_model.hpp"
#include "disciplines/hover/rotor_layout.hpp"

namespace tandem::hover {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "hover_controllability",
    .description = "hover ACAI with rotor failures, thrust-to-weight sizing (paper IV)",
    .variable_prefix = "hover.",
    .run_position = 40};

constexpr double kStandardGravity_m_s2 = 9.80665;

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

// The layout outputs: the five vectors, and the five scalars of each rotor (same order).
struct StationOutputs {
  std::array<OutputId, 5> all;
  std::vector<std::array<OutputId, 5>> each;
};

class HoverComponent final : public Component {
 public:
  explicit HoverComponent(const ConfigNode& section)
      : Component(kDiscipline),
        layout_(section,
                [this](VariableSpec spec) {
                  return spec.config_key.empty() ? add_input(std::move(spec))
                                                 : parameter(std::move(spec));
                }),
        rotor_count_(layout_.rotor_count()) {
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
  void declare_inputs() {
    mtom_ = coupled("mass.mtom_kg", "kg", "hover mass (MTOM)", positive());
    // The CG envelope with the hover positions (rotors up): a tilt wing's hover CG lies aft of
    // its cruise CG.
    cg_fwd_ = coupled("cg.hover_x_fwd_m", "m", "forward end of the CG envelope in hover");
    cg_aft_ = coupled("cg.hover_x_aft_m", "m", "aft end of the CG envelope in hover");
    gravity_ = coupled("flight.gravity_m_s2", "m/s2", "gravitational acceleration", positive(),
                       kStandardGravity_m_s2);
    ixx_ = coupled("mass.ixx_kg_m2", "kg m2", "roll inertia (hover model, Eq 79)", positive());
    iyy_ = coupled("mass.iyy_kg_m2", "kg m2", "pitch inertia (hover model, Eq 79)", positive());
    izz_ = coupled("mass.izz_kg_m2", "kg m2", "yaw inertia (hover model, Eq 79)", positive());
    torque_coefficient_ = parameter(
        "torque_coefficient_m", "m",
        "k_mu: rotor reaction torque per newton of thrust (paper Table 6)", non_negative());
    threshold_ = parameter("acai_threshold", "N", "smallest acceptable ACAI after a rotor failure",
                           positive());
    min_tw_ = parameter("min_thrust_to_weight", "-",
                        "thrust-to-weight floor (other requirements); sizing raises it until the "
                        "failures are controllable",
                        non_negative(), 0.0);
    max_tw_ = parameter("max_thrust_to_weight", "-", "thrust-to-weight ceiling of the sizing",
                        positive(), 4.0);
    reference_mass_ =
        parameter("rotor_group_reference_mass_kg", "kg",
                  "mass of one rotor + nacelle group at the reference thrust", non_negative());
    reference_thrust_ = parameter("rotor_group_reference_thrust_n", "N",
                                  "maximum thrust of the reference rotor group", positive());
    mass_exponent_ = parameter("rotor_group_mass_exponent", "-",
                               "rotor group mass ~ (max thrust)^exponent", non_negative(), 1.0);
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
    const std::string full_rank = std::to_string(kControllableRank);
    rank_ = output("hover.controllability_rank", "-",
                   "rank of C(A, B), Eq 82 (" + full_rank + ": controllable)");
    controllable_ = output(
        "hover.controllable", "-",
        "1 when rank = " + full_rank + " and the nominal ACAI > 0 at both CG extremes, else 0");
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
      const std::string base = "hover.rotor." + layout_.rotor_label(i) + ".";
      const std::string of = " of rotor " + layout_.rotor_label(i);
      station_outputs_.each.push_back({output(base + "x_m", "m", "hover x" + of),
                                       output(base + "y_m", "m", "y" + of),
                                       output(base + "z_m", "m", "hover z" + of),
                                       output(base + "cruise_x_m", "m", "cruise x" + of),
                                       output(base + "cruise_z_m", "m", "cruise z" + of)});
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

  void do_compute(const Inputs& in, Outputs& out) const override {
    std::array<RotorPlacement, kMaxRotors> storage;
    const std::span<RotorPlacement> placed(storage.data(), rotor_count_);
    layout_.place_rotors(in, placed, name());
    std::array<RotorStation, kMaxRotors> station_storage;
    const std::span<RotorStation> stations(station_storage.data(), rotor_count_);
    layout_.place_stations(in, placed, stations);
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
    for (std::size_t c = 0; c < cg_count && required_n < ceiling_n; ++c) {
      const FacetTable& table = *facets[c].table;
      const FacetFrame& frame = *facets[c].frame;
      required_n = std::max(required_n, worst_single_failure_required_thrust_scale(
                                            table, frame, weight_n, in[threshold_],
                                            *facets[c].sizing_facet, ceiling_n));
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
    std::array<double, kMaxRotors> by_failure;
    const std::span<double> singles(by_failure.data(), rotor_count_);
    auto by_rotor = out.vector(single_by_rotor_);
    std::fill(by_rotor.begin(), by_rotor.end(), std::numeric_limits<double>::infinity());
    for (std::size_t c = 0; c < cg_count; ++c) {
      const FacetTable& table = *facets[c].table;
      const FacetFrame& frame = *facets[c].frame;
      nominal = std::min(nominal, single_failure_acai(table, frame, weight_n, thrust_n, singles));
      for (std::size_t k = 0; k < rotor_count_; ++k) {
        by_rotor[k] = std::min(by_rotor[k], singles[k]);
        single.update(singles[k], RotorMask{1} << k, cg_x[c], weight_n);
      }
      for_each_pair([&](RotorMask failed) {
        pair.update(acai(table, frame, weight_n, thrust_n, failed), failed, cg_x[c], weight_n);
      });
    }
    const int rank = hover_controllability_rank(in[mtom_], in[ixx_], in[iyy_], in[izz_]);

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
    out[controllable_] = rank == kControllableRank && nominal > 0.0 ? 1.0 : 0.0;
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

  RotorLayout layout_;
  std::size_t rotor_count_ = 0;
  bool pairs_ = false;

  StationOutputs station_outputs_;

  InputId mtom_, cg_fwd_, cg_aft_, gravity_, ixx_, iyy_, izz_, torque_coefficient_, threshold_;
  InputId min_tw_, max_tw_, reference_mass_, reference_thrust_, mass_exponent_;
  OutputId tw_, required_tw_, max_thrust_, acai_nominal_, worst_single_, worst_rotor_, worst_cg_;
  OutputId single_by_rotor_, worst_pair_, worst_pair_rotors_, rank_, controllable_,
      front_rotor_mass_, rear_rotor_mass_;
};

nlohmann::json example_section() {
  return {{"layout", "tandem_wing"},
          {"front_rotors_per_half_wing", 3},
          {"rear_rotors_per_half_wing", 3},
          {"spin", "inboard"},
          {"inner_y_m", 1.0},
          {"tip_inset_m", 0.0046485},
          {"rotor_forward_offset_m", 0.0},
          {"rotor_up_offset_m", 0.0},
          {"tilt_deg", 90.0},
          {"torque_coefficient_m", 0.1},
          {"acai_threshold", 1.0},
          {"rotor_group_reference_mass_kg", 41.883},
          {"rotor_group_reference_thrust_n", 3745.0}};
}

}  // namespace

DisciplineEntry discipline() {
  return declared_discipline<HoverComponent>(kDiscipline, example_section());
}

}  // namespace tandem::hover
