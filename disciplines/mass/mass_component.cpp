#include "disciplines/mass/mass_component.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "core/component.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "disciplines/mass/mass_items.hpp"
#include "disciplines/mass/mass_properties.hpp"

namespace tandem::mass {

namespace {

constexpr DisciplineDeclaration kDiscipline{.name = "mass",
                                            .description =
                                                "mass build-up: OEM, MTOM, inertia, the items with "
                                                "their hover and cruise positions (paper II)",
                                            .variable_prefix = "mass.",
                                            .run_position = 50};

// The keys the combined mass-and-CG component used to read; they now belong to "cg_excursion".
const std::vector<std::string> kMovedKeys = {"loading_order", "boarding_orders", "cg_margin_m"};

enum class Shape { point, plate, box, shell, solid_cylinder };
const std::vector<std::string> kShapes = {"point", "plate", "box", "shell", "solid_cylinder"};
const std::vector<std::string> kAxes = {"x", "y", "z"};

// The dimensions each shape reads from its "shape" object, in the order its function takes them.
const std::vector<std::string>& shape_dimensions(Shape shape) {
  static const std::vector<std::vector<std::string>> dimensions = {
      {},
      {"span_m", "chord_m", "thickness_m"},
      {"length_x_m", "length_y_m", "length_z_m"},
      {"length_m", "width_m", "height_m", "wall_thickness_m"},
      {"length_m", "radius_m"}};
  return dimensions[static_cast<std::size_t>(shape)];
}

struct Item {
  ItemKind kind;
  // Either a mass input, or a fixed fraction of MTOM (Raymer-style), one of the two.
  std::optional<InputId> mass;
  std::optional<InputId> mtom_fraction;
  // With mass_from: the part of that mass another item already carries (the change is added).
  std::optional<InputId> baseline;
  // x, y, z in hover, and in cruise (the same inputs where no cruise position is given).
  std::array<InputId, 3> hover{}, cruise{};
  std::optional<InputId> ixx, iyy, izz, ixz;
  Shape shape = Shape::point;
  Axis axis = Axis::x;
  std::vector<InputId> dimensions;
};

class MassComponent final : public Component {
 public:
  explicit MassComponent(const ConfigNode& section) : Component(kDiscipline) {
    for (const auto& key : kMovedKeys) {
      if (section.has(key)) {
        throw InputError(section.pointer_of(key),
                         key +
                             " belongs to the \"cg_excursion\" section now (the CG excursion is "
                             "its own discipline); move it there");
      }
    }
    const auto nodes = section.array("items", 1);
    const auto kinds = read_item_kinds(nodes);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      items_.push_back(read_item(nodes[i], kinds[i], "items/" + std::to_string(i) + "/"));
    }
    declare_outputs();
  }

 private:
  // `key`: the item's config pointer relative to the section, with a trailing slash.
  Item read_item(const ConfigNode& node, const ItemKind& kind, const std::string& key) {
    Item item;
    item.kind = kind;
    const std::string base = "mass.items." + kind.name + ".";
    const std::string label = "of " + kind.name;
    const bool has_mass = node.has("mass_kg") || node.has("mass_from");
    if (node.has("mtom_fraction") == has_mass) {
      throw InputError(node.pointer(), "give exactly one of mass_kg, mass_from and mtom_fraction");
    }
    if (node.has("mtom_fraction")) {
      item.mtom_fraction = parameter({.name = base + "mtom_fraction",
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
        item.baseline = parameter({.name = base + "baseline_mass_kg",
                                   .unit = "kg",
                                   .description = "mass " + label +
                                                  " already counted in another item; only the "
                                                  "change from it is added here",
                                   .bounds = non_negative(),
                                   .config_key = key + "baseline_mass_kg"});
      }
    } else {
      item.mass = parameter({.name = base + "mass_kg",
                             .unit = "kg",
                             .description = "mass " + label,
                             .bounds = non_negative(),
                             .config_key = key + "mass_kg"});
    }
    // A number under `name` or a variable under `name_from` (name without its unit suffix).
    // `at` is the item or its shape object; `sub` its pointer below the item ("" or "shape/").
    const auto value_or_from = [&](const ConfigNode& at, const std::string& sub,
                                   const std::string& name, const std::string& description,
                                   const Bounds& bounds) {
      const std::string stem = name.substr(0, name.rfind("_m"));
      if (at.has(stem + "_from")) {
        return add_input({.name = at.string(stem + "_from"),
                          .unit = "m",
                          .description = description + ", from its discipline",
                          .bounds = bounds});
      }
      return parameter({.name = base + (sub.empty() ? "" : "shape.") + name,
                        .unit = "m",
                        .description = description,
                        .bounds = bounds,
                        .config_key = key + sub + name});
    };
    for (std::size_t a = 0; a < 3; ++a) {
      const std::string& axis = kAxes[a];
      item.hover[a] =
          value_or_from(node, "", axis + "_m", axis + " position " + label, any_value());
      // The cruise position defaults to the hover one (rotors that do not tilt, fixed parts).
      const bool own_cruise =
          node.has("cruise_" + axis + "_m") || node.has("cruise_" + axis + "_from");
      item.cruise[a] = own_cruise
                           ? value_or_from(node, "", "cruise_" + axis + "_m",
                                           axis + " position " + label + " in cruise", any_value())
                           : item.hover[a];
    }
    const auto own_inertia = [&](const std::string& axis) -> std::optional<InputId> {
      const std::string name = "i" + axis + "_kg_m2";
      if (!node.has(name)) return std::nullopt;
      return parameter({.name = base + name,
                        .unit = "kg m2",
                        .description = "own moment of inertia I" + axis + " " + label,
                        .bounds = axis == "xz" ? any_value() : non_negative(),
                        .config_key = key + name});
    };
    item.ixx = own_inertia("xx");
    item.iyy = own_inertia("yy");
    item.izz = own_inertia("zz");
    item.ixz = own_inertia("xz");
    if (const auto shape = node.optional_object("shape")) {
      item.shape = static_cast<Shape>(
          std::find(kShapes.begin(), kShapes.end(), shape->choice("type", kShapes)) -
          kShapes.begin());
      if (item.shape != Shape::point && (item.ixx || item.iyy || item.izz || item.ixz)) {
        throw InputError(shape->pointer(),
                         "give either a shape or the own inertia keys (ixx_kg_m2 ...) of " +
                             kind.name + ", not both");
      }
      if (item.shape == Shape::solid_cylinder) {
        const std::string axis = shape->choice("axis", kAxes);
        item.axis = static_cast<Axis>(std::find(kAxes.begin(), kAxes.end(), axis) - kAxes.begin());
      }
      for (const auto& dimension : shape_dimensions(item.shape)) {
        item.dimensions.push_back(value_or_from(
            *shape, "shape/", dimension,
            dimension + " of the " + kShapes[static_cast<std::size_t>(item.shape)] + " " + label,
            non_negative()));
      }
    }
    return item;
  }

  void declare_outputs() {
    oem_ = output("mass.oem_kg", "kg", "operating empty mass (no battery, no payload)", true);
    battery_ = output("mass.battery_kg", "kg", "battery mass");
    payload_ = output("mass.payload_kg", "kg", "payload: pilot, passengers, luggage");
    mtom_ = output("mass.mtom_kg", "kg", "maximum take-off mass (everything aboard)", true);
    ixx_ = output("mass.ixx_kg_m2", "kg m2", "roll inertia about the cruise CG at MTOM");
    iyy_ = output("mass.iyy_kg_m2", "kg m2", "pitch inertia about the cruise CG at MTOM");
    izz_ = output("mass.izz_kg_m2", "kg m2", "yaw inertia about the cruise CG at MTOM");
    ixz_ = output("mass.ixz_kg_m2", "kg m2", "product of inertia about the cruise CG at MTOM");
    const std::size_t n = items_.size();
    const std::string order = " of each item, in the order of mass/items";
    item_mass_ = output("mass.items.mass_kg", "kg", "mass" + order, false, n);
    for (std::size_t a = 0; a < 3; ++a) {
      hover_[a] = output("mass.items.hover_" + kAxes[a] + "_m", "m", kAxes[a] + " in hover" + order,
                         false, n);
    }
    for (std::size_t a = 0; a < 3; ++a) {
      cruise_[a] = output("mass.items.cruise_" + kAxes[a] + "_m", "m",
                          kAxes[a] + " in cruise" + order, false, n);
    }
  }

  Inertia own_inertia_of(const Item& item, double mass_kg, const Inputs& in) const {
    const auto own = [&](const std::optional<InputId>& id) { return id ? in[*id] : 0.0; };
    std::vector<double> d;
    for (const InputId id : item.dimensions) d.push_back(in[id]);
    switch (item.shape) {
      case Shape::point:
        return {.ixx_kg_m2 = own(item.ixx),
                .iyy_kg_m2 = own(item.iyy),
                .izz_kg_m2 = own(item.izz),
                .ixz_kg_m2 = own(item.ixz)};
      case Shape::plate:
        return plate_inertia(mass_kg, d[0], d[1], d[2]);
      case Shape::box:
        return box_inertia(mass_kg, d[0], d[1], d[2]);
      case Shape::shell:
        if (!(d[3] > 0.0 && 2.0 * d[3] <= std::min(d[1], d[2]))) {
          fail("the shell of " + item.kind.name +
               " needs a wall thickness above 0 and at most half its width and height");
        }
        return elliptic_shell_inertia(mass_kg, d[0], d[1], d[2], d[3]);
      case Shape::solid_cylinder:
        return solid_cylinder_inertia(mass_kg, d[0], d[1], item.axis);
    }
    return {};
  }

  void do_compute(const Inputs& in, Outputs& out) const override {
    std::vector<double> masses(items_.size());
    double fixed_mass_kg = 0.0, fraction_sum = 0.0;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const Item& item = items_[i];
      const double baseline_kg = item.baseline ? in[*item.baseline] : 0.0;
      masses[i] = item.mass ? in[*item.mass] - baseline_kg : 0.0;
      if (item.mtom_fraction) {
        fraction_sum += in[*item.mtom_fraction];
      } else {
        fixed_mass_kg += masses[i];
      }
    }
    if (fraction_sum >= 1.0) fail("the mtom_fraction items add up to 1 or more");
    const double mtom_kg = total_mass_with_fractions(fixed_mass_kg, fraction_sum);
    for (std::size_t i = 0; i < items_.size(); ++i) {
      if (items_[i].mtom_fraction) masses[i] = in[*items_[i].mtom_fraction] * mtom_kg;
    }
    if (!(mtom_kg > 0.0)) fail("the total mass is not positive");

    // The inertia is the cruise one (the dynamics and controllers are of cruise flight).
    std::vector<PointMass> cruise(items_.size());
    double oem_kg = 0.0, battery_kg = 0.0, base_kg = 0.0;
    bool has_empty = false;
    auto item_mass = out.vector(item_mass_);
    std::array<std::span<double>, 3> hover_out, cruise_out;
    for (std::size_t a = 0; a < 3; ++a) {
      hover_out[a] = out.vector(hover_[a]);
      cruise_out[a] = out.vector(cruise_[a]);
    }
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const Item& item = items_[i];
      const Inertia own = own_inertia_of(item, masses[i], in);
      cruise[i] = {.mass_kg = masses[i],
                   .x_m = in[item.cruise[0]],
                   .y_m = in[item.cruise[1]],
                   .z_m = in[item.cruise[2]],
                   .ixx_kg_m2 = own.ixx_kg_m2,
                   .iyy_kg_m2 = own.iyy_kg_m2,
                   .izz_kg_m2 = own.izz_kg_m2,
                   .ixz_kg_m2 = own.ixz_kg_m2};
      item_mass[i] = masses[i];
      for (std::size_t a = 0; a < 3; ++a) {
        hover_out[a][i] = in[item.hover[a]];
        cruise_out[a][i] = in[item.cruise[a]];
      }
      if (item.kind.category == Category::empty) {
        has_empty = true;
        oem_kg += masses[i];
      }
      if (item.kind.category == Category::battery) battery_kg += masses[i];
      // OEM with battery, summed in item order as the CG excursion's base state is.
      if (item.kind.category == Category::empty || item.kind.category == Category::battery) {
        base_kg += masses[i];
      }
    }
    if (!has_empty) fail("no item has category empty, so the OEM is undefined");
    const MassState full = combine(cruise);
    const Inertia inertia = inertia_about(cruise, full);

    out[oem_] = oem_kg;
    out[battery_] = battery_kg;
    out[payload_] = full.mass_kg - base_kg;
    out[mtom_] = full.mass_kg;
    out[ixx_] = inertia.ixx_kg_m2;
    out[iyy_] = inertia.iyy_kg_m2;
    out[izz_] = inertia.izz_kg_m2;
    out[ixz_] = inertia.ixz_kg_m2;
  }

  std::vector<Item> items_;
  OutputId oem_, battery_, payload_, mtom_, ixx_, iyy_, izz_, ixz_, item_mass_;
  std::array<OutputId, 3> hover_, cruise_;
};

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

}  // namespace

DisciplineEntry mass_discipline() {
  return declared_discipline<MassComponent>(kDiscipline, example_section());
}

}  // namespace tandem::mass
