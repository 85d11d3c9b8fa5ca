#include "disciplines/gear/gear_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::gear {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double wheelbase_m(const WheelBase& wheels) { return wheels.main_x_m - wheels.nose_x_m; }

// Local half track of the tipping line at x, as a fraction of the main half track.
double track_fraction(const WheelBase& wheels, double x_m) {
  const double along = (x_m - wheels.nose_x_m) / wheelbase_m(wheels);
  return wheels.nose_track_ratio + (1.0 - wheels.nose_track_ratio) * along;
}

// The smallest double in (lo, hi] that `meets`, for a predicate that fails at lo, holds at hi
// and switches once in between. 200 halvings reach adjacent doubles from any start.
template <class Predicate>
double smallest_meeting(double lo, double hi, Predicate meets) {
  for (int i = 0; i < 200; ++i) {
    const double mid = lo + 0.5 * (hi - lo);
    if (mid <= lo || mid >= hi) break;
    (meets(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

double distance_outboard_of_tipping_line_m(const WheelBase& wheels, double main_half_track_m,
                                           double x_m, double y_m) {
  const double line_y_m = main_half_track_m * track_fraction(wheels, x_m);
  const double slope = main_half_track_m * (1.0 - wheels.nose_track_ratio) / wheelbase_m(wheels);
  return (y_m - line_y_m) / std::sqrt(1.0 + slope * slope);
}

double cg_distance_to_tipping_line_m(const WheelBase& wheels, double main_half_track_m,
                                     double x_cg_fwd_m, double x_cg_aft_m) {
  return std::min(-distance_outboard_of_tipping_line_m(wheels, main_half_track_m, x_cg_fwd_m, 0.0),
                  -distance_outboard_of_tipping_line_m(wheels, main_half_track_m, x_cg_aft_m, 0.0));
}

double turnover_required_distance_m(double cg_height_above_ground_m,
                                    double max_turnover_angle_rad) {
  return cg_height_above_ground_m / std::tan(max_turnover_angle_rad);
}

double turnover_angle_rad(double cg_height_above_ground_m, double cg_distance_m) {
  return std::atan2(cg_height_above_ground_m, cg_distance_m);
}

double turnover_half_track_m(const WheelBase& wheels, double x_cg_fwd_m, double x_cg_aft_m,
                             double required_distance_m) {
  if (!(required_distance_m > 0.0)) return 0.0;
  const double k = required_distance_m * (1.0 - wheels.nose_track_ratio) / wheelbase_m(wheels);
  double half_track_m = 0.0;
  for (const double x_cg_m : {x_cg_fwd_m, x_cg_aft_m}) {
    const double a = track_fraction(wheels, x_cg_m);
    const double discriminant = a * a - k * k;
    if (!(a > 0.0) || !(discriminant > 0.0)) return kInfinity;
    half_track_m = std::max(half_track_m, required_distance_m / std::sqrt(discriminant));
  }
  // Rounding can leave the closed form an ulp short of the distance it was solved for.
  for (int i = 0; i < 64; ++i) {
    if (cg_distance_to_tipping_line_m(wheels, half_track_m, x_cg_fwd_m, x_cg_aft_m) >=
        required_distance_m) {
      return half_track_m;
    }
    half_track_m = std::nextafter(half_track_m, kInfinity);
  }
  return kInfinity;
}

double nose_load_fraction(const WheelBase& wheels, double x_cg_m) {
  return (wheels.main_x_m - x_cg_m) / wheelbase_m(wheels);
}

ClearanceBody rotated_wing_lowest_point(const RotatedWing& wing) {
  return {.x_m = wing.pivot_x_m,
          .y_m = wing.pivot_y_m,
          .z_m = wing.root_z_m - wing.extra_clearance_m +
                 wing.pivot_y_m * std::tan(wing.dihedral_rad) - wing.chord_behind_pivot_m,
          .radius_m = 0.0,
          .roll_angle_rad = wing.clearance_angle_rad};
}

ClearanceBody rotor_disc(double x_m, double y_m, double wing_root_z_m, double dihedral_rad,
                         double radius_m, double roll_angle_rad) {
  return {.x_m = x_m,
          .y_m = y_m,
          .z_m = wing_root_z_m + y_m * std::tan(dihedral_rad),
          .radius_m = radius_m,
          .roll_angle_rad = roll_angle_rad};
}

namespace {

// sin and cos of a roll angle, computed once for the bodies that share it (all rotors do).
struct Roll {
  double angle_rad = std::numeric_limits<double>::quiet_NaN();
  double sin = 0.0;
  double cos = 1.0;

  void set(double roll_angle_rad) {
    if (roll_angle_rad == angle_rad) return;
    angle_rad = roll_angle_rad;
    sin = std::sin(roll_angle_rad);
    cos = std::cos(roll_angle_rad);
  }
};

double clearance_height_m(const ClearanceBody& body, const Roll& roll, double distance_outboard_m) {
  const double rolled_m = (body.radius_m + distance_outboard_m * roll.sin) / roll.cos;
  return std::max(body.radius_m, rolled_m) - body.z_m;
}

}  // namespace

double clearance_height_m(const ClearanceBody& body, double distance_outboard_m) {
  Roll roll;
  roll.set(body.roll_angle_rad);
  return clearance_height_m(body, roll, distance_outboard_m);
}

double clearance_height_m(const ClearanceBody& body, const WheelBase& wheels,
                          double main_half_track_m) {
  return clearance_height_m(
      body, distance_outboard_of_tipping_line_m(wheels, main_half_track_m, body.x_m, body.y_m));
}

double clearance_height_m(std::span<const ClearanceBody> bodies, const WheelBase& wheels,
                          double main_half_track_m) {
  double height_m = -kInfinity;
  Roll roll;
  for (const ClearanceBody& body : bodies) {
    roll.set(body.roll_angle_rad);
    height_m =
        std::max(height_m, clearance_height_m(body, roll,
                                              distance_outboard_of_tipping_line_m(
                                                  wheels, main_half_track_m, body.x_m, body.y_m)));
  }
  return height_m;
}

double tip_back_angle_rad(double height_m, double main_x_m, const TailPoint& tail) {
  return std::atan2(height_m + tail.z_m, tail.x_m - main_x_m);
}

double tail_strike_height_m(double main_x_m, const TailPoint& tail, double min_angle_rad) {
  return (tail.x_m - main_x_m) * std::tan(min_angle_rad) - tail.z_m;
}

double cg_angle_from_vertical_rad(double height_m, double main_x_m, double x_cg_aft_m,
                                  double z_cg_m) {
  return std::atan2(main_x_m - x_cg_aft_m, z_cg_m + height_m);
}

double cg_angle_from_vertical_front_rad(double height_m, double front_x_m, double x_cg_fwd_m,
                                        double z_cg_m) {
  return std::atan2(x_cg_fwd_m - front_x_m, z_cg_m + height_m);
}

namespace {

// The pieces of G(w), the gear height the requirements need at main half track w.
struct HeightNeeds {
  double wing_m;
  double rotor_m;
  double tail_m;
  [[nodiscard]] double largest() const { return std::max({0.0, wing_m, rotor_m, tail_m}); }
  [[nodiscard]] HeightDriver driver() const {
    const double height_m = largest();
    if (!(height_m > 0.0)) return HeightDriver::none;
    if (wing_m == height_m) return HeightDriver::wing_clearance;
    if (rotor_m == height_m) return HeightDriver::rotor_clearance;
    return HeightDriver::tail_strike;
  }
};

HeightNeeds height_needs(const GearRequirements& r, double main_half_track_m) {
  return {.wing_m = clearance_height_m(r.wing, r.wheels, main_half_track_m),
          .rotor_m = clearance_height_m(r.rotors, r.wheels, main_half_track_m),
          .tail_m = tail_strike_height_m(r.wheels.main_x_m, r.tail, r.min_tip_back_angle_rad)};
}

double turnover_half_track_at(const GearRequirements& r, double height_m) {
  return turnover_half_track_m(
      r.wheels, r.x_cg_fwd_m, r.x_cg_aft_m,
      turnover_required_distance_m(r.z_cg_m + height_m, r.max_turnover_angle_rad));
}

double required_cg_angle_at(const GearRequirements& r, double height_m) {
  return std::max(tip_back_angle_rad(height_m, r.wheels.main_x_m, r.tail),
                  r.min_tip_back_angle_rad);
}

// Skids only: the forward CG behind the tip-forward line about the front end of the contact.
bool keeps_cg_behind_front(const GearRequirements& r, double height_m) {
  return cg_angle_from_vertical_front_rad(height_m, r.wheels.nose_x_m, r.x_cg_fwd_m, r.z_cg_m) >=
         r.min_tip_forward_angle_rad;
}

// Criterion 5(b), and for skids tip-forward: both bound the height from above.
bool keeps_cg_ahead(const GearRequirements& r, double height_m) {
  const bool behind_front = r.type != GearType::skids || keeps_cg_behind_front(r, height_m);
  return behind_front && cg_angle_from_vertical_rad(height_m, r.wheels.main_x_m, r.x_cg_aft_m,
                                                    r.z_cg_m) >= required_cg_angle_at(r, height_m);
}

double widest_track_factor(const WheelBase& wheels) {
  return 2.0 * std::max(1.0, wheels.nose_track_ratio);
}

}  // namespace

Placement place_gear(const GearRequirements& r) {
  // The widest main half track the maximum allows, rounded down so that it passes the check.
  const double factor = widest_track_factor(r.wheels);
  double max_half_track_m = r.max_track_width_m / factor;
  while (max_half_track_m * factor > r.max_track_width_m) {
    max_half_track_m = std::nextafter(max_half_track_m, 0.0);
  }
  const auto track_at = [&](double height_m) {
    return std::min(turnover_half_track_at(r, height_m), max_half_track_m);
  };
  const auto meets = [&](double height_m) {
    return height_m >= height_needs(r, track_at(height_m)).largest();
  };

  // h = G(w(h)): G falls and w rises with h, so h - G(w(h)) >= 0 switches exactly once.
  double height_m = 0.0;
  if (!meets(0.0)) {
    double hi = height_needs(r, track_at(0.0)).largest();
    for (int i = 0; i < 64 && !meets(hi); ++i) hi *= 2.0;  // guards rounding only
    height_m = smallest_meeting(0.0, hi, meets);
  }
  double half_track_m = track_at(height_m);
  TrackDriver track_driver = turnover_half_track_at(r, height_m) > max_half_track_m
                                 ? TrackDriver::max_track_width
                                 : TrackDriver::turnover;

  // Criterion 5 bounds the height from above. A wider track lowers the clearance heights; take
  // the narrowest track (up to the maximum) at which the lowest gear keeps the CG ahead.
  if (!keeps_cg_ahead(r, height_m) && track_driver == TrackDriver::turnover) {
    const auto lowest_gear_keeps_cg_ahead = [&](double w) {
      return keeps_cg_ahead(r, height_needs(r, w).largest());
    };
    if (lowest_gear_keeps_cg_ahead(max_half_track_m)) {
      half_track_m = smallest_meeting(half_track_m, max_half_track_m, lowest_gear_keeps_cg_ahead);
      height_m = height_needs(r, half_track_m).largest();
      track_driver = TrackDriver::tip_back;
    }
  }
  return {.height_m = height_m,
          .main_half_track_m = half_track_m,
          .height_driver = height_needs(r, half_track_m).driver(),
          .track_driver = track_driver};
}

GearAssessment assess(const GearRequirements& r, const Placement& placement) {
  const double h = placement.height_m;
  const double w = placement.main_half_track_m;
  GearAssessment a;
  a.track_width_m = 2.0 * w;
  a.nose_track_width_m = r.wheels.nose_track_ratio * a.track_width_m;
  a.widest_track_width_m = std::max(a.track_width_m, a.nose_track_width_m);

  a.cg_distance_m = cg_distance_to_tipping_line_m(r.wheels, w, r.x_cg_fwd_m, r.x_cg_aft_m);
  a.turnover_required_distance_m =
      turnover_required_distance_m(r.z_cg_m + h, r.max_turnover_angle_rad);
  a.turnover_angle_rad = turnover_angle_rad(r.z_cg_m + h, a.cg_distance_m);

  const bool wheels = r.type == GearType::wheels;
  bool loads_hold = true;
  if (wheels) {
    const double nose_min = nose_load_fraction(r.wheels, r.x_cg_aft_m);
    const double nose_max = nose_load_fraction(r.wheels, r.x_cg_fwd_m);
    const double main_min = 1.0 - nose_max;
    a.nose_load_fraction_min = nose_min;
    a.nose_load_fraction_max = nose_max;
    a.main_load_fraction_min = main_min;
    loads_hold = nose_min >= r.min_nose_load_fraction && main_min >= r.min_main_load_fraction;
  }

  const HeightNeeds needs = height_needs(r, w);
  a.wing_clearance_height_m = needs.wing_m;
  a.wing_point_distance_outboard_m =
      distance_outboard_of_tipping_line_m(r.wheels, w, r.wing.x_m, r.wing.y_m);
  a.rotor_clearance_height_m = needs.rotor_m;

  a.tail_strike_height_m = needs.tail_m;
  a.tip_back_angle_rad = tip_back_angle_rad(h, r.wheels.main_x_m, r.tail);
  a.cg_angle_from_vertical_rad =
      cg_angle_from_vertical_rad(h, r.wheels.main_x_m, r.x_cg_aft_m, r.z_cg_m);
  a.required_cg_angle_rad = required_cg_angle_at(r, h);
  bool front_holds = true;
  if (!wheels) {
    const double front_rad =
        cg_angle_from_vertical_front_rad(h, r.wheels.nose_x_m, r.x_cg_fwd_m, r.z_cg_m);
    a.front_cg_angle_from_vertical_rad = front_rad;
    front_holds = front_rad >= r.min_tip_forward_angle_rad;
  }

  a.feasible = a.cg_distance_m >= a.turnover_required_distance_m && loads_hold && front_holds &&
               h >= a.wing_clearance_height_m && h >= a.rotor_clearance_height_m &&
               h >= a.tail_strike_height_m &&
               a.cg_angle_from_vertical_rad >= a.required_cg_angle_rad &&
               a.widest_track_width_m <= r.max_track_width_m;
  return a;
}

}  // namespace tandem::gear
