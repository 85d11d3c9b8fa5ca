#pragma once

#include <optional>
#include <span>

// Landing-gear placement for ground stability (paper section VI, Eq 83-84, Fig 28).
//
// Frame: x from the nose, positive aft; y positive starboard; z positive up from the FUSELAGE
// BOTTOM (the datum of wigeon.md). The gear height h is the height of the fuselage bottom above
// the ground with the aircraft standing on its wheels, so a point at z stands h + z above the
// ground. Quadricycle gear: two nose wheels at x_nose, two main wheels at x_main. The tipping line
// of the starboard side runs through the starboard nose- and main-wheel ground contacts (Fig 28);
// everything is symmetric, so starboard bodies (y >= 0) and that line cover both sides.
//
// Skids (our extension; the paper places wheels only): two skids, each touching the ground along
// a straight contact from x_front to x_rear, half a track from the centreline. They are the
// quadricycle with one track width (nose_track_ratio = 1) whose "nose" and "main" stations are
// the front and rear ends of the contact: the starboard skid is the tipping line of criterion 1
// (Eq 83, d = tw / 2), the clearance criteria 3 and 4 roll about it, and the aircraft pitches
// nose-up about the rear end (criterion 5) and nose-down about the front end (tip-forward, ours).
// Criterion 2 (nose and main wheel load shares) does not apply: a skid has no steering wheel and
// carries the weight along its contact.
// SI units, angles in radians.
namespace tandem::gear {

// What the aircraft stands on.
enum class GearType { wheels, skids };

struct WheelBase {
  double nose_x_m = 0.0;
  double main_x_m = 0.0;
  // Nose track width / main track width: 1 for one track width (the paper's choice, section VI),
  // 0 for a single nose wheel on the centreline (a tricycle).
  double nose_track_ratio = 1.0;
};

// Distance in the ground plane from the point (x_m, y_m) to the starboard tipping line, measured
// perpendicular to that line, positive outboard of it. `main_half_track_m` is half the main
// track width; the nose half track is nose_track_ratio times it. Requires main_x_m > nose_x_m.
[[nodiscard]] double distance_outboard_of_tipping_line_m(const WheelBase& wheels,
                                                         double main_half_track_m, double x_m,
                                                         double y_m);

// Criterion 1, Eq 83 extended to the quadricycle (Fig 28): the CG's distance inboard of the
// tipping line, the smaller over the two ends of the CG envelope (the most critical x_cg; with
// one track width it is half the track at every x_cg).
[[nodiscard]] double cg_distance_to_tipping_line_m(const WheelBase& wheels,
                                                   double main_half_track_m, double x_cg_fwd_m,
                                                   double x_cg_aft_m);

// Eq 83, tan(psi_to) = (z_cg + h) / d, solved for the distance d the maximum turn-over angle
// needs: d = (z_cg + h) / tan(psi_max). With one track width d = tw / 2.
[[nodiscard]] double turnover_required_distance_m(double cg_height_above_ground_m,
                                                  double max_turnover_angle_rad);

// Eq 83: the turn-over angle psi_to = atan((z_cg + h) / d) (atan2, so a CG outside the tipping
// line, d <= 0, gives 90 deg or more).
[[nodiscard]] double turnover_angle_rad(double cg_height_above_ground_m, double cg_distance_m);

// The narrowest main half track whose tipping line keeps the CG (both envelope ends) at least
// `required_distance_m` inboard, in closed form: per envelope end the distance is
// w a / sqrt(1 + (w (1 - r) / wheelbase)^2) with a the local track fraction, so
// w = d / sqrt(a^2 - (d (1 - r) / wheelbase)^2). +infinity when no track width is enough (a
// tapering track, r != 1, whose distance tends to a finite limit, or a CG outside the
// wheelbase). The result satisfies cg_distance_to_tipping_line_m(...) >= required_distance_m in
// floating point, so a solved placement meets Eq 83 exactly as it is later checked.
[[nodiscard]] double turnover_half_track_m(const WheelBase& wheels, double x_cg_fwd_m,
                                           double x_cg_aft_m, double required_distance_m);

// Criterion 2: static share of the weight on the nose wheels, (x_main - x_cg) / (x_main - x_nose).
[[nodiscard]] double nose_load_fraction(const WheelBase& wheels, double x_cg_m);

// Criteria 3 and 4: a body that must stay clear of the ground while the aircraft rolls about the
// tipping line by up to `roll_angle_rad`: a point (radius 0) or a disc in the y-z plane.
struct ClearanceBody {
  double x_m = 0.0;
  double y_m = 0.0;
  // Centre height above the fuselage bottom.
  double z_m = 0.0;
  // Disc radius plus the ground clearance it must keep; 0 for a point.
  double radius_m = 0.0;
  double roll_angle_rad = 0.0;
};

// Criterion 3, Eq 84: the front wing rotated vertical. Its lowest point is the trailing edge at
// the pivot station, r_rot below the pivot line (r_rot = chord length behind the pivot, the
// radius of the circle the trailing edge traces): z = z_f - extra + y_rot tan(Gamma) - r_rot.
// The FULL r_rot is subtracted, not the printed r_rot/2 (reference erratum 10; see
// docs/equations.md (VI)). `extra_clearance_m` is the paper's 10 cm by which z_f is decreased.
struct RotatedWing {
  double pivot_x_m = 0.0;
  double pivot_y_m = 0.0;
  // z_f: height of the wing root chord above the fuselage bottom.
  double root_z_m = 0.0;
  double dihedral_rad = 0.0;
  double chord_behind_pivot_m = 0.0;
  double extra_clearance_m = 0.0;
  double clearance_angle_rad = 0.0;
};
[[nodiscard]] ClearanceBody rotated_wing_lowest_point(const RotatedWing& wing);

// Criterion 4: a rotor disc with the wings horizontal, its hub on the wing's chord line at
// spanwise station y (z = z_wing + y tan(Gamma)); `radius_m` includes the ground clearance.
[[nodiscard]] ClearanceBody rotor_disc(double x_m, double y_m, double wing_root_z_m,
                                       double dihedral_rad, double radius_m, double roll_angle_rad);

// The gear height a body needs, given its distance outboard of the tipping line. Rolled by theta
// about the line, the body's centre stands (h + z) cos(theta) - dy sin(theta) above the ground,
// a concave function of theta, so the level attitude and the full roll angle bound it:
// h = max(R, (R + dy sin(phi)) / cos(phi)) - z. For a point outboard of the line (R = 0, dy > 0)
// this is Eq 84 solved for h: tan(phi) = (h + z) / dy. A point inboard (dy <= 0) rises as the
// aircraft rolls towards it, so only its height above the ground counts.
[[nodiscard]] double clearance_height_m(const ClearanceBody& body, double distance_outboard_m);

// The clearance height of a body at a placement's main half track.
[[nodiscard]] double clearance_height_m(const ClearanceBody& body, const WheelBase& wheels,
                                        double main_half_track_m);

// The largest clearance height over `bodies` (-infinity when there is none).
[[nodiscard]] double clearance_height_m(std::span<const ClearanceBody> bodies,
                                        const WheelBase& wheels, double main_half_track_m);

// Criterion 5 (tip-back, for an emergency landing with the wings horizontal): the aft fuselage
// point that strikes the ground first when the aircraft pitches nose-up about the main wheels.
struct TailPoint {
  double x_m = 0.0;
  double z_m = 0.0;
};

// Tip-back angle: the nose-up pitch about the main wheels at which the tail point touches,
// atan((h + z_tail) / (x_tail - x_main)).
[[nodiscard]] double tip_back_angle_rad(double height_m, double main_x_m, const TailPoint& tail);

// The gear height for a tip-back angle of at least `min_angle_rad`:
// (x_tail - x_main) tan(min_angle) - z_tail.
[[nodiscard]] double tail_strike_height_m(double main_x_m, const TailPoint& tail,
                                          double min_angle_rad);

// Angle between the vertical through the main wheels and the line from them to the aft CG,
// atan((x_main - x_cg_aft) / (z_cg + h)). Raymer's rule: at least the tip-back angle and at least
// the minimum angle (15 deg), so that the aircraft does not sit on its tail.
[[nodiscard]] double cg_angle_from_vertical_rad(double height_m, double main_x_m, double x_cg_aft_m,
                                                double z_cg_m);

// Skids, tip-forward (our extension, the mirror of criterion 5(b) about the front end of the skid
// contact): the angle from the vertical at the front end to the forward, highest CG,
// atan((x_cg_fwd - x_front) / (z_cg + h)); negative when the CG lies ahead of the contact.
[[nodiscard]] double cg_angle_from_vertical_front_rad(double height_m, double front_x_m,
                                                      double x_cg_fwd_m, double z_cg_m);

// Everything the placement depends on.
struct GearRequirements {
  // Skids: nose_x_m and main_x_m are the front and rear ends of the skid contact,
  // nose_track_ratio 1.
  WheelBase wheels;
  double x_cg_fwd_m = 0.0;
  double x_cg_aft_m = 0.0;
  // Highest CG over the loading states, above the fuselage bottom (> 0).
  double z_cg_m = 0.0;
  double max_turnover_angle_rad = 0.0;
  double min_nose_load_fraction = 0.0;
  double min_main_load_fraction = 0.0;
  // The lowest point of the rotated front wing (criterion 3) and the rotor discs (criterion 4).
  ClearanceBody wing;
  std::span<const ClearanceBody> rotors;
  TailPoint tail;
  double min_tip_back_angle_rad = 0.0;
  // The widest track (nose or main) allowed.
  double max_track_width_m = 0.0;
  // Wheels: criteria 1-5. Skids: criteria 1, 3, 4, 5 and tip-forward; the load fractions
  // (min_nose_load_fraction, min_main_load_fraction) are not read.
  GearType type = GearType::wheels;
  // Skids only: the smallest angle cg_angle_from_vertical_front_rad must reach.
  double min_tip_forward_angle_rad = 0.0;
};

// Which requirement sets the gear height (numbered as in the component's output).
enum class HeightDriver { none = 0, wing_clearance = 1, rotor_clearance = 2, tail_strike = 3 };
// Which requirement sets the track width.
enum class TrackDriver { turnover = 1, tip_back = 2, max_track_width = 3 };

struct Placement {
  double height_m = 0.0;
  double main_half_track_m = 0.0;
  HeightDriver height_driver = HeightDriver::none;
  TrackDriver track_driver = TrackDriver::turnover;
};

// Solves Eq 83 and 84 together with the other height requirements, without a grid.
// Height requirements (wing and rotor clearance, tail strike, h >= 0) fall as the track widens;
// the turn-over track grows with the height. Their intersection is the narrowest track that
// works and, at that track, the lowest gear: h* solves h = G(w(h)), with w(h) the turn-over
// track (capped at the maximum) and G the largest height requirement at that track. h - G(w(h))
// increases strictly, so bisection on it converges to the double-precision root; with one track
// width every piece is linear and this is the closed-form solution of Eq 83 and 84.
// If the aft CG would then fall behind the tip-back line (criterion 5), or for skids the forward
// CG ahead of the tip-forward line, the track is widened (a second monotone bisection) until a
// lower gear keeps it inside, when the maximum track allows.
// Every requirement the returned placement meets holds in floating point as `assess` checks it;
// when no placement meets them all, the narrowest-track solution is returned and `assess` flags it.
[[nodiscard]] Placement place_gear(const GearRequirements& requirements);

// Every criterion evaluated at a placement.
struct GearAssessment {
  double track_width_m = 0.0;
  double nose_track_width_m = 0.0;
  double widest_track_width_m = 0.0;
  // Criterion 1
  double cg_distance_m = 0.0;
  double turnover_required_distance_m = 0.0;
  double turnover_angle_rad = 0.0;
  // Criterion 2 (wheels only; empty for skids: not applicable)
  std::optional<double> nose_load_fraction_min;
  std::optional<double> nose_load_fraction_max;
  std::optional<double> main_load_fraction_min;
  // Criteria 3 and 4: the gear height each needs at this track
  double wing_clearance_height_m = 0.0;
  double wing_point_distance_outboard_m = 0.0;
  double rotor_clearance_height_m = 0.0;
  // Criterion 5
  double tail_strike_height_m = 0.0;
  double tip_back_angle_rad = 0.0;
  double cg_angle_from_vertical_rad = 0.0;
  double required_cg_angle_rad = 0.0;
  // Tip-forward (skids only; empty for wheels)
  std::optional<double> front_cg_angle_from_vertical_rad;
  // All of the above hold, and the widest track is within the maximum.
  bool feasible = false;
};

[[nodiscard]] GearAssessment assess(const GearRequirements& requirements,
                                    const Placement& placement);

}  // namespace tandem::gear
