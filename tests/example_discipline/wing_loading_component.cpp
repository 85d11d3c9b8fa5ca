#include "tests/example_discipline/wing_loading_component.hpp"

#include "tests/example_discipline/wing_loading.hpp"

namespace tandem::example {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "wing_loading",
    .description =
        "wing loading W/S at MTOM against a limit (the example of docs/adding_a_discipline.md)",
    .variable_prefix = "loading.",
    .run_position = 115};

class WingLoadingComponent final : public Component {
 public:
  explicit WingLoadingComponent(const ConfigNode& /*section*/) : Component(kDiscipline) {
    // Read by name: the mass build-up, the flight condition and the wing placement own these.
    mtom_ = coupled("mass.mtom_kg", "kg", "maximum take-off mass", positive());
    gravity_ = coupled("flight.gravity_m_s2", "m/s2", "gravitational acceleration", positive());
    front_area_ = coupled("wing.front_area_m2", "m2", "front wing area", positive());
    rear_area_ = coupled("wing.rear_area_m2", "m2", "rear wing area", positive());
    // The section's one number: docs/config.md would document it.
    parameter("max_wing_loading_n_m2", "N/m2", "largest wing loading W/S allowed", positive(),
              1500.0);
    loading_ = output("loading.wing_loading_n_m2", "N/m2", "wing loading W/S at MTOM", true);
    add_constraint({.name = "loading.wing_loading_limit",
                    .variable = "loading.wing_loading_n_m2",
                    .description = "the wing loading at most the limit",
                    .upper = limit("loading.max_wing_loading_n_m2")});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    out[loading_] = wing_loading_n_m2(in[mtom_], in[gravity_], in[front_area_] + in[rear_area_]);
  }

  InputId mtom_, gravity_, front_area_, rear_area_;
  OutputId loading_;
};

}  // namespace

DisciplineEntry wing_loading_discipline() {
  return declared_discipline<WingLoadingComponent>(kDiscipline,
                                                   {{"max_wing_loading_n_m2", 1500.0}});
}

}  // namespace tandem::example
