#include "disciplines/fuselage/fuselage_component.hpp"

#include <optional>
#include <string>

#include "disciplines/weights/fuselage_mass.hpp"

namespace tandem::fuselage {

namespace {

class FuselageComponent final : public Component {
 public:
  explicit FuselageComponent(const ConfigNode& section)
      : Component("fuselage",
                  "fuselage geometry and mass: Roskam's class-II law at the MTOM of the iterate "
                  "(shared/reference/wigeon.md section 5.2)",
                  "fuselage") {
    length_ = geometry("length_m", "fuselage length l_f (nose to tail end)");
    width_ = geometry("width_m", "fuselage maximum width");
    height_ = geometry("height_m", "fuselage height (the tail root sits on top)");
    bottom_ = add_input({.name = "fuselage.bottom_z_m",
                         .unit = "m",
                         .description = "z of the fuselage bottom (the reference of every z)",
                         .config_key = "bottom_z_m",
                         .default_value = 0.0});
    cg_fraction_ = add_input({.name = "fuselage.cg_length_fraction",
                              .unit = "-",
                              .description = "x of the fuselage mass centre over l_f (the design "
                                             "code's 0.4)",
                              .bounds = unit_interval(),
                              .config_key = "cg_length_fraction",
                              .default_value = 0.4});
    given_mass_ =
        section.choice("mass_law", {"roskam_cessna", "given"}, "roskam_cessna") == "given";
    if (given_mass_) {
      mass_ = add_input({.name = "fuselage.given_mass_kg",
                         .unit = "kg",
                         .description = "given fuselage mass (mass_law given)",
                         .bounds = non_negative(),
                         .config_key = "mass_kg"});
    } else {
      occupants_ = add_input({.name = "fuselage.occupants",
                              .unit = "-",
                              .description = "N_pax of the mass law, the pilot included",
                              .bounds = positive(),
                              .config_key = "occupants"});
      if (section.has("max_perimeter_m")) {
        perimeter_ = add_input({.name = "fuselage.max_perimeter_m",
                                .unit = "m",
                                .description = "p_max of the mass law, given (the design code's "
                                               "17 m is the top-view perimeter)",
                                .bounds = positive(),
                                .config_key = "max_perimeter_m"});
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
    return add_input({.name = "fuselage." + key,
                      .unit = "m",
                      .description = description,
                      .bounds = positive(),
                      .config_key = key});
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

}  // namespace

std::unique_ptr<Component> make_fuselage_component(const ConfigNode& section) {
  return std::make_unique<FuselageComponent>(section);
}

nlohmann::json example_section() {
  return {{"length_m", 7.348879}, {"width_m", 1.38}, {"height_m", 1.705}, {"occupants", 5}};
}

}  // namespace tandem::fuselage
