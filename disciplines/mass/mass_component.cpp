#include "disciplines/mass/mass_component.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "core/errors.hpp"
#include "disciplines/mass/mass_properties.hpp"

namespace tandem::mass {

namespace {

enum class Category { empty, battery, luggage, pilot, passenger };

const std::vector<std::string> kCategories = {"empty", "battery", "luggage", "pilot", "passenger"};
const std::vector<std::string> kLoadingSteps = {"luggage", "pilot", "passengers"};
const std::vector<std::string> kBoardingOrders = {"front_to_back", "back_to_front"};

Category category_of(const std::string& name) {
  return static_cast<Category>(std::find(kCategories.begin(), kCategories.end(), name) -
                               kCategories.begin());
}

bool is_identifier(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

struct Item {
  std::string name;
  Category category = Category::empty;
  long row = 0;
  // Either a mass input, or a fixed fraction of MTOM (Raymer-style), one of the two.
  std::optional<InputId> mass;
  std::optional<InputId> mtom_fraction;
  // With mass_from: the part of that mass another item already carries (the change is added).
  std::optional<InputId> baseline;
  InputId x, y, z;
  std::optional<InputId> ixx, iyy, izz, ixz;
};

class MassComponent final : public Component {
 public:
  explicit MassComponent(const ConfigNode& section)
      : Component("mass", "mass, CG and loading: OEM, MTOM, CG envelope, inertia (paper II, Fig 2)",
                  "mass") {
    read_items(section);
    read_loading(section);
    margin_ = add_input({.name = "cg.margin_m",
                         .unit = "m",
                         .description = "widening of the CG envelope fore and aft",
                         .bounds = non_negative(),
                         .config_key = "cg_margin_m",
                         .default_value = 0.0});
    declare_outputs();
  }

 private:
  void read_items(const ConfigNode& section) {
    const auto items = section.array("items", 1);
    std::set<std::string> names;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const ConfigNode& node = items[i];
      Item item;
      item.name = node.string("name");
      if (!is_identifier(item.name)) {
        throw InputError(node.pointer_of("name"),
                         "item name \"" + item.name + "\" must use only a-z, 0-9 and _");
      }
      if (!names.insert(item.name).second) {
        throw InputError(node.pointer_of("name"), "item name \"" + item.name + "\" is used twice");
      }
      item.category = category_of(node.choice("category", kCategories));
      if (item.category == Category::passenger) item.row = node.integer("row", 1, 100);
      const std::string base = "mass.items." + item.name + ".";
      const std::string key = "items/" + std::to_string(i) + "/";
      const std::string label = "of " + item.name;
      const bool has_mass = node.has("mass_kg") || node.has("mass_from");
      if (node.has("mtom_fraction") == has_mass) {
        throw InputError(node.pointer(),
                         "give exactly one of mass_kg, mass_from and mtom_fraction");
      }
      if (node.has("mtom_fraction")) {
        item.mtom_fraction = add_input({.name = base + "mtom_fraction",
                                        .unit = "-",
                                        .description = "mass " + label + " as a fraction of MTOM",
                                        .bounds = {.lower = 0.0, .upper = 1.0, .upper_open = true},
                                        .config_key = key + "mtom_fraction"});
      } else if (node.has("mass_from")) {
        item.mass = add_input({.name = node.string("mass_from"),
                               .unit = "kg",
                               .description = "mass " + label + ", from its sizing discipline",
                               .bounds = non_negative()});
        if (node.has("baseline_mass_kg")) {
          item.baseline = add_input({.name = base + "baseline_mass_kg",
                                     .unit = "kg",
                                     .description = "mass " + label +
                                                    " already counted in another item; only the "
                                                    "change from it is added here",
                                     .bounds = non_negative(),
                                     .config_key = key + "baseline_mass_kg"});
        }
      } else {
        item.mass = add_input({.name = base + "mass_kg",
                               .unit = "kg",
                               .description = "mass " + label,
                               .bounds = non_negative(),
                               .config_key = key + "mass_kg"});
      }
      const auto position = [&](const std::string& axis) {
        const std::string from = axis + "_from";
        if (node.has(from)) {
          return add_input({.name = node.string(from),
                            .unit = "m",
                            .description = axis + " position " + label + ", from its discipline"});
        }
        return add_input({.name = base + axis + "_m",
                          .unit = "m",
                          .description = axis + " position " + label,
                          .config_key = key + axis + "_m"});
      };
      item.x = position("x");
      item.y = position("y");
      item.z = position("z");
      const auto own_inertia = [&](const std::string& axis) -> std::optional<InputId> {
        const std::string name = "i" + axis + "_kg_m2";
        if (!node.has(name)) return std::nullopt;
        return add_input({.name = base + name,
                          .unit = "kg m2",
                          .description = "own moment of inertia I" + axis + " " + label,
                          .bounds = axis == "xz" ? any_value() : non_negative(),
                          .config_key = key + name});
      };
      item.ixx = own_inertia("xx");
      item.iyy = own_inertia("yy");
      item.izz = own_inertia("zz");
      item.ixz = own_inertia("xz");
      items_.push_back(item);
    }
  }

  void read_loading(const ConfigNode& section) {
    // Default: luggage, pilot, passengers, each where the aircraft has such items.
    std::vector<std::string> order;
    for (const auto& step : kLoadingSteps) {
      const auto category = step == "luggage" ? Category::luggage
                            : step == "pilot" ? Category::pilot
                                              : Category::passenger;
      if (std::any_of(items_.begin(), items_.end(),
                      [&](const Item& item) { return item.category == category; })) {
        order.push_back(step);
      }
    }
    if (section.has("loading_order")) {
      order.clear();
      for (const auto& step : section.array("loading_order")) {
        const std::string name = step.json().is_string() ? step.json().get<std::string>() : "";
        if (std::find(kLoadingSteps.begin(), kLoadingSteps.end(), name) == kLoadingSteps.end()) {
          throw InputError(step.pointer(), "loading step " + step.json().dump() +
                                               " is not one of luggage, pilot, passengers");
        }
        order.push_back(name);
      }
    }
    std::vector<std::string> boarding = kBoardingOrders;
    if (section.has("boarding_orders")) {
      boarding.clear();
      for (const auto& step : section.array("boarding_orders", 1)) {
        const std::string name = step.json().is_string() ? step.json().get<std::string>() : "";
        if (std::find(kBoardingOrders.begin(), kBoardingOrders.end(), name) ==
            kBoardingOrders.end()) {
          throw InputError(step.pointer(), "boarding order " + step.json().dump() +
                                               " is not one of front_to_back, back_to_front");
        }
        boarding.push_back(name);
      }
    }
    std::set<long> rows;
    for (const auto& item : items_) {
      if (item.category == Category::passenger) rows.insert(item.row);
    }
    for (const auto& name : boarding) {
      std::vector<std::vector<std::size_t>> steps;
      for (const auto& step : order) {
        if (step == "passengers") {
          std::vector<long> sequence(rows.begin(), rows.end());
          if (name == "back_to_front") std::reverse(sequence.begin(), sequence.end());
          for (const long row : sequence) steps.push_back(items_of(Category::passenger, row));
        } else {
          const auto category = step == "luggage" ? Category::luggage : Category::pilot;
          const auto group = items_of(category, 0);
          if (group.empty()) {
            throw InputError(section.pointer_of("loading_order"),
                             "loading step \"" + step + "\" has no item of that category");
          }
          steps.push_back(group);
        }
      }
      boarding_.push_back({name, steps});
    }
  }

  std::vector<std::size_t> items_of(Category category, long row) const {
    std::vector<std::size_t> result;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      if (items_[i].category == category &&
          (category != Category::passenger || items_[i].row == row)) {
        result.push_back(i);
      }
    }
    return result;
  }

  void declare_outputs() {
    oem_ = output("mass.oem_kg", "kg", "operating empty mass (no battery, no payload)", true);
    battery_ = output("mass.battery_kg", "kg", "battery mass");
    payload_ = output("mass.payload_kg", "kg", "payload: pilot, passengers, luggage");
    mtom_ = output("mass.mtom_kg", "kg", "maximum take-off mass (everything aboard)", true);
    x_oem_ = output("cg.x_oem_m", "m", "x of the CG at OEM", true);
    x_mtom_ = output("cg.x_mtom_m", "m", "x of the CG at MTOM");
    z_mtom_ = output("cg.z_mtom_m", "m", "z of the CG at MTOM");
    x_fwd_ = output("cg.x_fwd_m", "m", "forward end of the CG envelope (all loading states)", true);
    x_aft_ = output("cg.x_aft_m", "m", "aft end of the CG envelope (all loading states)", true);
    z_max_ = output("cg.z_m", "m", "highest z of the CG over all loading states", true);
    ixx_ = output("mass.ixx_kg_m2", "kg m2", "roll inertia about the CG at MTOM");
    iyy_ = output("mass.iyy_kg_m2", "kg m2", "pitch inertia about the CG at MTOM");
    izz_ = output("mass.izz_kg_m2", "kg m2", "yaw inertia about the CG at MTOM");
    ixz_ = output("mass.ixz_kg_m2", "kg m2", "product of inertia about the CG at MTOM");
    for (const auto& order : boarding_) {
      const std::size_t n = order.steps.size() + 1;
      const std::string prefix = "cg.loading." + order.name + ".";
      diagrams_.push_back(
          {output(prefix + "mass_kg", "kg",
                  "mass after each loading step (index 0: OEM with battery)", false, n),
           output(prefix + "x_m", "m",
                  "x of the CG after each loading step (index 0: OEM with battery)", false, n)});
    }
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    std::vector<PointMass> points(items_.size());
    double fixed_mass_kg = 0.0, fraction_sum = 0.0;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const Item& item = items_[i];
      const auto own = [&](const std::optional<InputId>& id) { return id ? in[*id] : 0.0; };
      const double baseline_kg = item.baseline ? in[*item.baseline] : 0.0;
      points[i] = {.mass_kg = item.mass ? in[*item.mass] - baseline_kg : 0.0,
                   .x_m = in[item.x],
                   .y_m = in[item.y],
                   .z_m = in[item.z],
                   .ixx_kg_m2 = own(item.ixx),
                   .iyy_kg_m2 = own(item.iyy),
                   .izz_kg_m2 = own(item.izz),
                   .ixz_kg_m2 = own(item.ixz)};
      if (item.mtom_fraction) {
        fraction_sum += in[*item.mtom_fraction];
      } else {
        fixed_mass_kg += points[i].mass_kg;
      }
    }
    if (fraction_sum >= 1.0) fail("the mtom_fraction items add up to 1 or more");
    const double mtom_kg = total_mass_with_fractions(fixed_mass_kg, fraction_sum);
    for (std::size_t i = 0; i < items_.size(); ++i) {
      if (items_[i].mtom_fraction) points[i].mass_kg = in[*items_[i].mtom_fraction] * mtom_kg;
    }
    if (!(mtom_kg > 0.0)) fail("the total mass is not positive");

    std::vector<PointMass> empty, base;
    double battery_kg = 0.0;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      if (items_[i].category == Category::empty) empty.push_back(points[i]);
      if (items_[i].category == Category::empty || items_[i].category == Category::battery) {
        base.push_back(points[i]);
      }
      if (items_[i].category == Category::battery) battery_kg += points[i].mass_kg;
    }
    if (empty.empty()) fail("no item has category empty, so the OEM is undefined");
    const MassState oem = combine(empty);
    const MassState base_state = combine(base);
    const MassState full = combine(points);
    const Inertia inertia = inertia_about(points, full);

    out[oem_] = oem.mass_kg;
    out[battery_] = battery_kg;
    out[payload_] = full.mass_kg - base_state.mass_kg;
    out[mtom_] = full.mass_kg;
    out[x_oem_] = oem.x_m;
    out[x_mtom_] = full.x_m;
    out[z_mtom_] = full.z_m;
    out[ixx_] = inertia.ixx_kg_m2;
    out[iyy_] = inertia.iyy_kg_m2;
    out[izz_] = inertia.izz_kg_m2;
    out[ixz_] = inertia.ixz_kg_m2;

    std::vector<MassState> all_states;
    for (std::size_t b = 0; b < boarding_.size(); ++b) {
      std::vector<std::vector<PointMass>> steps;
      for (const auto& step : boarding_[b].steps) {
        std::vector<PointMass> group;
        for (const std::size_t i : step) group.push_back(points[i]);
        steps.push_back(std::move(group));
      }
      const auto states = loading_sequence(base_state, steps);
      auto masses = out.vector(diagrams_[b].mass);
      auto xs = out.vector(diagrams_[b].x);
      masses[0] = base_state.mass_kg;
      xs[0] = base_state.x_m;
      for (std::size_t s = 0; s < states.size(); ++s) {
        masses[s + 1] = states[s].mass_kg;
        xs[s + 1] = states[s].x_m;
      }
      all_states.insert(all_states.end(), states.begin(), states.end());
    }
    // With no loading steps at all, the only flight state is the aircraft as built.
    if (all_states.empty()) all_states.push_back(full);
    const CgEnvelope range = envelope(all_states, in[margin_]);
    out[x_fwd_] = range.x_fwd_m;
    out[x_aft_] = range.x_aft_m;
    out[z_max_] = range.z_max_m;
  }

  struct Boarding {
    std::string name;
    std::vector<std::vector<std::size_t>> steps;
  };
  struct Diagram {
    OutputId mass;
    OutputId x;
  };

  std::vector<Item> items_;
  std::vector<Boarding> boarding_;
  std::vector<Diagram> diagrams_;
  InputId margin_;
  OutputId oem_, battery_, payload_, mtom_, x_oem_, x_mtom_, z_mtom_, x_fwd_, x_aft_, z_max_;
  OutputId ixx_, iyy_, izz_, ixz_;
};

}  // namespace

std::unique_ptr<Component> make_mass_component(const ConfigNode& section) {
  return std::make_unique<MassComponent>(section);
}

nlohmann::json example_section() {
  const auto item = [](const char* name, const char* category, double mass_kg, double x_m) {
    return nlohmann::json{{"name", name}, {"category", category}, {"mass_kg", mass_kg},
                          {"x_m", x_m},   {"y_m", 0.0},           {"z_m", 0.5}};
  };
  nlohmann::json passenger = item("passenger", "passenger", 88.0, 2.5);
  passenger["row"] = 1;
  return {{"items",
           {item("structure", "empty", 1000.0, 3.0), item("battery", "battery", 500.0, 2.0),
            item("pilot", "pilot", 88.0, 1.75), passenger, item("luggage", "luggage", 35.0, 6.5)}}};
}

}  // namespace tandem::mass
