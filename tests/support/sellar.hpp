#pragma once

// The two disciplines of the Sellar MDA (Sellar, Batill, Renaud 1996, AIAA 96-0714; OpenMDAO's
// reference problem): y1 = z1^2 + z2 + x1 - 0.2 y2, y2 = sqrt(y1) + z1 + z2.
#include <cmath>

#include "core/component.hpp"

namespace tandem::testing {

class SellarDiscipline1 final : public Component {
 public:
  SellarDiscipline1() : Component("d1", "y1 = z1^2 + z2 + x1 - 0.2 y2", "d1") {
    z1_ = add_input({.name = "z1", .unit = "-"});
    z2_ = add_input({.name = "z2", .unit = "-"});
    x1_ = add_input({.name = "x1", .unit = "-", .bounds = non_negative()});
    y2_ = add_input({.name = "y2", .unit = "-"});
    y1_ = add_output({.name = "y1", .unit = "-", .default_value = 1.0});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    out[y1_] = in[z1_] * in[z1_] + in[z2_] + in[x1_] - 0.2 * in[y2_];
  }
  InputId z1_, z2_, x1_, y2_;
  OutputId y1_;
};

class SellarDiscipline2 final : public Component {
 public:
  SellarDiscipline2() : Component("d2", "y2 = sqrt(y1) + z1 + z2", "d2") {
    y1_ = add_input({.name = "y1", .unit = "-", .bounds = non_negative()});
    z1_ = add_input({.name = "z1", .unit = "-"});
    z2_ = add_input({.name = "z2", .unit = "-"});
    y2_ = add_output({.name = "y2", .unit = "-", .default_value = 1.0});
  }

 private:
  void do_compute(const Inputs& in, Outputs& out) const override {
    out[y2_] = std::sqrt(in[y1_]) + in[z1_] + in[z2_];
  }
  InputId y1_, z1_, z2_;
  OutputId y2_;
};

}  // namespace tandem::testing
