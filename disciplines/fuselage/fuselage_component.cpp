#include "disciplines/fuselage/fuselage_component.hpp"

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/component.hpp"
#include "core/config.hpp"
#include "disciplines/weights/fuselage_mass.hpp"

namespace tandem::fuselage {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "fuselage",
    .description =
        "fuselage geometry (the one owner of its dimensions) and class-II mass at the MTOM of the "
        "iterate (reference section 5.2)",
    .variable_prefix = "fuselage.",
    .run_position = 20};

class FuselageComponent final : public Component {
 public:
  explicit FuselageComponent(const ConfigNode& section) : Component(kDiscipline) {
    length_ = geometry("length_m", "fuselage length l_f (nose to tail end)");
    width_ = geometry("width_m", "fuselage maximum width");
    height_ = geometry("height_m", "fuselage height (the tail root sits on top)");
    bottom_ = parameter("bottom_z_m", "m", "z of the fuselage bottom (the reference of every z)",
                        any_value(), 0.0);
    cg_fraction_ = parameter("cg_length_fraction", "-",
                             "x of the fuselage mass centre over l_f (the Wigeon's design "
                             "code: 0.4)",
                             unit_interval());
    given_mass_ =
        section.choice("mass_law", {"roskam_cessna", "given"}, "roskam_cessna") == "given";
    if (given_mass_) {
      mass_ = parameter({.name = "fuselage.given_mass_kg",
                         .unit = "kg",
                         .description = "given fuselage mass (mass_law given)",
                         .bounds = non_negative(),
                         .config_key = "mass_kg"});
    } else {
      occupants_ =
          parameter("occupants", "-", "N_pax of the mass law, the pilot included", positive());
      if (section.has("max_perimeter_m")) {
        perimeter_ = parameter("max_perimeter_m", "m",
                               "p_max of the mass law, given (the design code's "
                               "17 m is the top-view perimeter)",
                               positive());
      }
      mtom_ = add_input({.name = "mass.mtom_kg",
                         .unit = "kg",
                         .description = "take-off mass of the current iterate (mass law)",
                         .bounds = positive()});
    }
    mass_out_ = output("fuselage.mass_kg", "kg", "fuselage mass (by the mass law)", true);
    x_cg_ = output("fuselage.x_cg_m", "m", "x of the fuselage mass centre");
    z_cg_ = output("fuselage.z_cg_m", "m", "z of the fuselage mass centre: half way up");
    perimeter_out_ = output("fuselage.cross_section_perimeter_m", "m",
                            "perimeter of the elliptic cross-section of width x height");
  }

 private:
  InputId geometry(const std::string& key, const std::string& description) {
    return parameter(key, "m", description, positive());
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    const double cross_section_m = weights::elliptic_perimeter_m(in[width_], in[height_]);
    out[perimeter_out_] = cross_section_m;
    out[mass_out_] = given_mass_
                         ? in[mass_]
                         : weights::roskam_cessna_fuselage_mass_kg(
                               {.take_off_mass_kg = in[mtom_],
                                .length_m = in[length_],
                                .max_perimeter_m = perimeter_ ? in[*perimeter_] : cross_section_m,
                                .occupants = in[occupants_]});
    out[x_cg_] = in[cg_fraction_] * in[length_];
    out[z_cg_] = in[bottom_] + 0.5 * in[height_];
  }

  bool given_mass_ = false;
  InputId length_, width_, height_, bottom_, cg_fraction_, mass_, occupants_, mtom_;
  std::optional<InputId> perimeter_;
  OutputId mass_out_, x_cg_, z_cg_, perimeter_out_;
};

nlohmann::json example_section() {
  return {{"length_m", 7.348879},
          {"width_m", 1.38},
          {"height_m", 1.705},
          {"cg_length_fraction", 0.4},
          {"occupants", 5}};
}

}  // namespace

DisciplineEntry discipline() {
  return declared_discipline<FuselageComponent>(kDiscipline, example_section());
}

}  // namespace tandem::fuselage
