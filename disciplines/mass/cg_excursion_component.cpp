#include "disciplines/mass/cg_excursion_component.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "disciplines/mass/mass_component.hpp"
#include "disciplines/mass/mass_items.hpp"
#include "disciplines/mass/mass_properties.hpp"

namespace tandem::mass {

namespace {

constexpr DisciplineDeclaration kDiscipline{
    .name = "cg_excursion",
    .description =
        "CG excursion: loading diagram of each boarding order, CG envelope and its loading states, "
        "CG "
        "at OEM and MTOM, cruise and hover (paper II, Fig 2)",
    .variable_prefix = "cg.",
    .run_position = 60};

// Loading steps that name a category: every luggage item, every pilot item, every passenger row
// (one step per row, in the boarding order).
const std::vector<std::string> kCategorySteps = {"luggage", "pilot", "passengers"};
const std::vector<std::string> kBoardingOrders = {"front_to_back", "back_to_front"};
const std::array<std::string, 3> kAxes = {"x", "y", "z"};

bool is_base(Category category) {
  return category == Category::empty || category == Category::battery;
}

class CgExcursionComponent final : public Component {
 public:
  explicit CgExcursionComponent(const ConfigNode& section) : Component(kDiscipline) {
    const ConfigNode root = ConfigNode::root(section.document());
    const bool own_items = section.has("items");
    const bool in_model = !section.pointer().empty() && root.has("mass");
    if (own_items && in_model) {
      throw InputError(section.pointer_of("items"),
                       "the items belong to the mass section when there is one (the CG excursion "
                       "reads them from it); give items here only for a stand-alone evaluation");
    }
    if (own_items) {
      read_own_items(section);
    } else if (in_model) {
      read_mass_items(root.object("mass"));
    } else {
      throw InputError(section.pointer_of("items"),
                       "the CG excursion needs items: a mass section next to this one, or its "
                       "own items (name, category, mass_kg, x_m, y_m, z_m)");
    }
    if (std::none_of(kinds_.begin(), kinds_.end(),
                     [](const ItemKind& k) { return k.category == Category::empty; })) {
      throw InputError(own_items ? section.pointer_of("items") : "/mass/items",
                       "no item has category empty, so the OEM is undefined");
    }
    read_loading(section);
    margin_ = parameter({.name = "cg.margin_m",
                         .unit = "m",
                         .description = "widening of the CG envelope fore and aft",
                         .bounds = non_negative(),
                         .config_key = "cg_margin_m",
                         .default_value = 0.0});
    declare_outputs();
  }

 private:
  // Stand-alone: each item gives its mass and one position (used in cruise and in hover).
  void read_own_items(const ConfigNode& section) {
    const auto nodes = section.array("items", 1);
    kinds_ = read_item_kinds(nodes);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const std::string base = "cg_excursion.items." + kinds_[i].name + ".";
      const std::string key = "items/" + std::to_string(i) + "/";
      const std::string label = " of " + kinds_[i].name;
      OwnItem item;
      item.mass = parameter({.name = base + "mass_kg",
                             .unit = "kg",
                             .description = "mass" + label,
                             .bounds = non_negative(),
                             .config_key = key + "mass_kg"});
      for (std::size_t a = 0; a < 3; ++a) {
        item.position[a] = parameter({.name = base + kAxes[a] + "_m",
                                      .unit = "m",
                                      .description = kAxes[a] + " position" + label,
                                      .config_key = key + kAxes[a] + "_m"});
      }
      own_.push_back(item);
    }
  }

  // In a model: the item list of the mass section, values from the mass discipline's outputs.
  void read_mass_items(const ConfigNode& mass_section) {
    kinds_ = read_item_kinds(mass_section.array("items", 1));
    const std::size_t n = kinds_.size();
    const std::string order = " of each item, in the order of mass/items";
    // No sign bound: an item with baseline_mass_kg carries a change of mass, which may be < 0.
    masses_ = add_input(
        {.name = "mass.items.mass_kg", .unit = "kg", .description = "mass" + order, .size = n});
    for (std::size_t a = 0; a < 3; ++a) {
      hover_[a] = add_input({.name = "mass.items.hover_" + kAxes[a] + "_m",
                             .unit = "m",
                             .description = kAxes[a] + " in hover" + order,
                             .size = n});
    }
    for (std::size_t a = 0; a < 3; ++a) {
      cruise_[a] = add_input({.name = "mass.items.cruise_" + kAxes[a] + "_m",
                              .unit = "m",
                              .description = kAxes[a] + " in cruise" + order,
                              .size = n});
    }
  }

  std::vector<std::size_t> items_of(Category category, long row) const {
    std::vector<std::size_t> result;
    for (std::size_t i = 0; i < kinds_.size(); ++i) {
      if (kinds_[i].category == category &&
          (category != Category::passenger || kinds_[i].row == row)) {
        result.push_back(i);
      }
    }
    return result;
  }

  // One resolved step of the loading order: a category ("luggage", "pilot", "passengers") or one
  // item by its name.
  struct Step {
    std::string name;
    std::string pointer;
    std::optional<std::size_t> item;
  };

  std::vector<Step> read_steps(const ConfigNode& section) const {
    std::vector<Step> steps;
    if (!section.has("loading_order")) {
      // Default: luggage, pilot, passengers, each where the aircraft has such items.
      for (const auto& step : kCategorySteps) {
        const Category category = step == "luggage" ? Category::luggage
                                  : step == "pilot" ? Category::pilot
                                                    : Category::passenger;
        if (std::any_of(kinds_.begin(), kinds_.end(),
                        [&](const ItemKind& k) { return k.category == category; })) {
          steps.push_back({step, section.pointer_of("loading_order"), std::nullopt});
        }
      }
      return steps;
    }
    const auto nodes = section.array("loading_order");
    if (nodes.empty()) {
      throw InputError(section.pointer_of("loading_order"),
                       "the loading order is empty; give at least one step (luggage, pilot, "
                       "passengers or the name of a luggage, pilot or passenger item), or leave "
                       "the key out for luggage, pilot, passengers");
    }
    for (const auto& node : nodes) {
      const std::string name = node.json().is_string() ? node.json().get<std::string>() : "";
      Step step{name, node.pointer(), std::nullopt};
      const auto named = std::find_if(kinds_.begin(), kinds_.end(),
                                      [&](const ItemKind& k) { return k.name == name; });
      if (std::find(kCategorySteps.begin(), kCategorySteps.end(), name) != kCategorySteps.end()) {
        // a category
      } else if (named != kinds_.end()) {
        if (is_base(named->category)) {
          throw InputError(node.pointer(),
                           "item \"" + name + "\" is of category " +
                               category_names()[static_cast<std::size_t>(named->category)] +
                               ", part of the empty aircraft with battery that every loading "
                               "starts from, not a loading step");
        }
        step.item = static_cast<std::size_t>(named - kinds_.begin());
      } else {
        throw InputError(node.pointer(), "loading step " + node.json().dump() +
                                             " names no category and no item; expected "
                                             "luggage, pilot, passengers or the name of a "
                                             "luggage, pilot or passenger item");
      }
      steps.push_back(step);
    }
    return steps;
  }

  void read_loading(const ConfigNode& section) {
    const std::vector<Step> order = read_steps(section);
    std::vector<std::string> boarding = kBoardingOrders;
    if (section.has("boarding_orders")) {
      boarding.clear();
      for (const auto& node : section.array("boarding_orders", 1)) {
        const std::string name = node.json().is_string() ? node.json().get<std::string>() : "";
        if (std::find(kBoardingOrders.begin(), kBoardingOrders.end(), name) ==
            kBoardingOrders.end()) {
          throw InputError(node.pointer(), "boarding order " + node.json().dump() +
                                               " is not one of front_to_back, back_to_front");
        }
        if (std::find(boarding.begin(), boarding.end(), name) != boarding.end()) {
          throw InputError(node.pointer(), "boarding order \"" + name + "\" is given twice");
        }
        boarding.push_back(name);
      }
    }
    std::set<long> rows;
    for (const auto& kind : kinds_) {
      if (kind.category == Category::passenger) rows.insert(kind.row);
    }
    for (const auto& name : boarding) {
      std::vector<std::vector<std::size_t>> steps;
      std::map<std::size_t, std::string> loaded_by;  // item -> the step that loaded it
      const auto load = [&](const Step& step, const std::vector<std::size_t>& group) {
        for (const std::size_t i : group) {
          if (const auto it = loaded_by.find(i); it != loaded_by.end()) {
            throw InputError(step.pointer, "item \"" + kinds_[i].name +
                                               "\" is loaded twice in this order (by step \"" +
                                               it->second + "\" and by step \"" + step.name +
                                               "\")");
          }
          loaded_by[i] = step.name;
        }
        steps.push_back(group);
      };
      for (const auto& step : order) {
        if (step.item) {
          load(step, {*step.item});
        } else if (step.name == "passengers") {
          if (rows.empty()) {
            throw InputError(step.pointer,
                             "loading step \"passengers\" has no item of that "
                             "category");
          }
          std::vector<long> sequence(rows.begin(), rows.end());
          if (name == "back_to_front") std::reverse(sequence.begin(), sequence.end());
          for (const long row : sequence) load(step, items_of(Category::passenger, row));
        } else {
          const auto group =
              items_of(step.name == "luggage" ? Category::luggage : Category::pilot, 0);
          if (group.empty()) {
            throw InputError(step.pointer,
                             "loading step \"" + step.name + "\" has no item of that category");
          }
          load(step, group);
        }
      }
      boarding_.push_back({name, steps});
    }
  }

  void declare_outputs() {
    x_oem_ = output("cg.x_oem_m", "m", "x of the CG at OEM (cruise positions)", true);
    x_mtom_ = output("cg.x_mtom_m", "m", "x of the CG at MTOM (cruise positions)");
    z_mtom_ = output("cg.z_mtom_m", "m", "z of the CG at MTOM (cruise positions)");
    x_fwd_ = output("cg.x_fwd_m", "m",
                    "forward end of the CG envelope (all loading states, cruise positions)", true);
    x_aft_ = output("cg.x_aft_m", "m",
                    "aft end of the CG envelope (all loading states, cruise positions)", true);
    z_max_ = output("cg.z_m", "m", "highest z of the CG over all loading states (cruise)", true);
    mass_fwd_ = output("cg.mass_at_fwd_kg", "kg", "mass of the loading state at cg.x_fwd_m");
    mass_aft_ = output("cg.mass_at_aft_kg", "kg", "mass of the loading state at cg.x_aft_m");
    hover_x_mtom_ = output("cg.hover_x_mtom_m", "m", "x of the CG at MTOM, hover positions");
    hover_z_mtom_ = output("cg.hover_z_mtom_m", "m", "z of the CG at MTOM, hover positions");
    hover_x_fwd_ =
        output("cg.hover_x_fwd_m", "m", "forward end of the CG envelope with the hover positions");
    hover_x_aft_ =
        output("cg.hover_x_aft_m", "m", "aft end of the CG envelope with the hover positions");
    hover_z_max_ =
        output("cg.hover_z_m", "m", "highest z of the CG over all loading states, hover positions");
    for (const auto& order : boarding_) {
      const std::size_t n = order.steps.size() + 1;
      const std::string prefix = "cg.loading." + order.name + ".";
      diagrams_.push_back(
          {output(prefix + "mass_kg", "kg",
                  "mass after each loading step (index 0: OEM with battery)", false, n),
           output(prefix + "x_m", "m",
                  "x of the CG after each loading step (index 0: OEM with battery; cruise)", false,
                  n)});
    }
  }

  // The items as point masses, with their cruise (hover = false) or hover positions.
  std::vector<PointMass> points(const Inputs& in, bool hover) const {
    std::vector<PointMass> result(kinds_.size());
    if (!own_.empty()) {
      for (std::size_t i = 0; i < own_.size(); ++i) {
        result[i] = {.mass_kg = in[own_[i].mass],
                     .x_m = in[own_[i].position[0]],
                     .y_m = in[own_[i].position[1]],
                     .z_m = in[own_[i].position[2]]};
      }
      return result;
    }
    const auto& position = hover ? hover_ : cruise_;
    const auto masses = in.vector(*masses_);
    const auto x = in.vector(position[0]), y = in.vector(position[1]), z = in.vector(position[2]);
    for (std::size_t i = 0; i < result.size(); ++i) {
      result[i] = {.mass_kg = masses[i], .x_m = x[i], .y_m = y[i], .z_m = z[i]};
    }
    return result;
  }

  // The states after each loading step of every boarding order; writes the diagrams if asked.
  std::vector<MassState> loading_states(const std::vector<PointMass>& items, const MassState& base,
                                        Outputs* out) const {
    std::vector<MassState> all_states;
    for (std::size_t b = 0; b < boarding_.size(); ++b) {
      std::vector<std::vector<PointMass>> steps;
      for (const auto& step : boarding_[b].steps) {
        std::vector<PointMass> group;
        for (const std::size_t i : step) group.push_back(items[i]);
        steps.push_back(std::move(group));
      }
      const auto states = loading_sequence(base, steps);
      if (out != nullptr) {
        auto masses = out->vector(diagrams_[b].mass);
        auto xs = out->vector(diagrams_[b].x);
        masses[0] = base.mass_kg;
        xs[0] = base.x_m;
        for (std::size_t s = 0; s < states.size(); ++s) {
          masses[s + 1] = states[s].mass_kg;
          xs[s + 1] = states[s].x_m;
        }
      }
      all_states.insert(all_states.end(), states.begin(), states.end());
    }
    return all_states;
  }

  struct Summary {
    MassState oem, full;
    CgEnvelope range;
  };

  Summary analyse(const std::vector<PointMass>& items, const Inputs& in, Outputs* out) const {
    std::vector<PointMass> empty, base;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (kinds_[i].category == Category::empty) empty.push_back(items[i]);
      if (is_base(kinds_[i].category)) base.push_back(items[i]);
    }
    Summary summary{.oem = combine(empty), .full = combine(items), .range = {}};
    auto states = loading_states(items, combine(base), out);
    // With no loading steps at all, the only flight state is the aircraft as built.
    if (states.empty()) states.push_back(summary.full);
    summary.range = envelope(states, in[margin_]);
    return summary;
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    const Summary cruise = analyse(points(in, false), in, &out);
    out[x_oem_] = cruise.oem.x_m;
    out[x_mtom_] = cruise.full.x_m;
    out[z_mtom_] = cruise.full.z_m;
    out[x_fwd_] = cruise.range.x_fwd_m;
    out[x_aft_] = cruise.range.x_aft_m;
    out[z_max_] = cruise.range.z_max_m;
    out[mass_fwd_] = cruise.range.mass_at_fwd_kg;
    out[mass_aft_] = cruise.range.mass_at_aft_kg;
    const Summary hover = analyse(points(in, true), in, nullptr);
    out[hover_x_mtom_] = hover.full.x_m;
    out[hover_z_mtom_] = hover.full.z_m;
    out[hover_x_fwd_] = hover.range.x_fwd_m;
    out[hover_x_aft_] = hover.range.x_aft_m;
    out[hover_z_max_] = hover.range.z_max_m;
  }

  struct OwnItem {
    InputId mass;
    std::array<InputId, 3> position;
  };
  struct Boarding {
    std::string name;
    std::vector<std::vector<std::size_t>> steps;
  };
  struct Diagram {
    OutputId mass;
    OutputId x;
  };

  std::vector<ItemKind> kinds_;
  std::vector<OwnItem> own_;  // stand-alone items; empty in a model
  std::optional<InputId> masses_;
  std::array<InputId, 3> hover_{}, cruise_{};
  std::vector<Boarding> boarding_;
  std::vector<Diagram> diagrams_;
  InputId margin_;
  OutputId x_oem_, x_mtom_, z_mtom_, x_fwd_, x_aft_, z_max_, mass_fwd_, mass_aft_;
  OutputId hover_x_mtom_, hover_z_mtom_, hover_x_fwd_, hover_x_aft_, hover_z_max_;
};

nlohmann::json cg_excursion_example() {
  // The mass discipline's example items, standing alone, with the loading orders.
  nlohmann::json section = mass_discipline().example;
  section["loading_order"] = {"luggage", "pilot", "passengers"};
  section["boarding_orders"] = {"front_to_back", "back_to_front"};
  return section;
}

}  // namespace

// After the mass build-up, whose item list and positions it reads (paper section VII).
DisciplineEntry cg_excursion_discipline() {
  return declared_discipline<CgExcursionComponent>(kDiscipline, cg_excursion_example());
}

}  // namespace tandem::mass
