#include "disciplines/control/settings.hpp"

#include "core/errors.hpp"

namespace tandem::control {

namespace {

LoopStructure read_loop(const std::optional<ConfigNode>& node, LoopStructure s) {
  if (!node) return s;
  s.step.amplitude_rad = node->number("step_rad", "rad", above(0.0), s.step.amplitude_rad);
  s.step.dt_s = node->number("dt_s", "s", positive(), s.step.dt_s);
  s.step.duration_s = node->number("duration_s", "s", positive(), s.step.duration_s);
  if (s.step.duration_s / s.step.dt_s > 1e5) {
    throw InputError(node->pointer_of("duration_s"),
                     "duration_s / dt_s gives more than 10^5 simulation steps");
  }
  s.tuning.min_gain = node->number("tuning_min_gain", "-", positive(), s.tuning.min_gain);
  s.tuning.max_gain = node->number("tuning_max_gain", "-", positive(), s.tuning.max_gain);
  if (s.tuning.max_gain <= s.tuning.min_gain) {
    throw InputError(node->pointer_of("tuning_max_gain"),
                     "tuning_max_gain must be larger than tuning_min_gain");
  }
  s.tuning.max_evaluations = static_cast<int>(
      node->integer("tuning_max_evaluations", 1, 100000, s.tuning.max_evaluations));
  return s;
}

}  // namespace

Structure read_structure(const ConfigNode& section) {
  Structure s;
  s.tune = section.boolean("tune", true);
  s.pitch = read_loop(section.optional_object("pitch"), s.pitch);
  s.heading = read_loop(section.optional_object("heading"), s.heading);
  return s;
}

}  // namespace tandem::control
