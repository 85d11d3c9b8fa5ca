#pragma once

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <string>
#include <vector>

// Eigenmotions of the linear cruise dynamics (paper III.E, Table 8, Appendix B).
namespace tandem::dynamics {

enum class Motion { symmetric, asymmetric };

// Which eigenmotion a mode is (paper III.E, Table 8).
enum class ModeKind {
  short_period,
  phugoid,
  aperiodic_roll,
  dutch_roll,
  spiral,
  coupled_roll_spiral
};

// One eigenmotion: a real root or a complex pair (eigenvalue with Im >= 0 stands for the pair).
struct Mode {
  ModeKind kind = ModeKind::short_period;
  // 0 for a mode of its usual form; 1 or 2 for the two real roots an oscillatory mode (short
  // period, phugoid, Dutch roll) split into, faster first.
  int aperiodic_root = 0;
  std::string name;  // mode_name(kind, aperiodic_root), for reports
  std::complex<double> eigenvalue_per_s;
  // lambda c/V0 (symmetric) or lambda b/V0 (asymmetric), Appendix B.
  std::complex<double> normalised;
  bool oscillatory = false;
  double natural_frequency_rad_s = 0;  // |lambda|
  double damping_ratio = 0;            // -Re / |lambda|
  double period_s = 0;                 // 2 pi / Im, 0 for a real root
  // Time to half amplitude (stable, Re < 0) or to double (unstable, Re > 0), ln 2 / |Re|;
  // 0 when Re = 0.
  double half_or_double_time_s = 0;
  bool stable = false;
};

// A mode's name as Table 8 writes it: "spiral", "Dutch roll", "short period (aperiodic 1)".
[[nodiscard]] std::string mode_name(ModeKind kind, int aperiodic_root = 0);

// Eigenvalues of A in 1/s, sorted by real part (ascending), conjugate pairs adjacent.
[[nodiscard]] std::vector<std::complex<double>> eigenvalues(const Eigen::Matrix4d& a);

// Groups the eigenvalues into modes and names them. Symmetric: the faster pair or real roots are
// the short period, the slower the phugoid (the tandem's short period may be two real roots,
// paper III.E: such roots are named "short period (aperiodic 1/2)"). Asymmetric: the pair is
// the Dutch roll, the fastest real root the aperiodic roll, the slowest the spiral.
// `reference_time_s` is c/V0 or b/V0 for the normalised eigenvalues.
[[nodiscard]] std::vector<Mode> classify_modes(const std::vector<std::complex<double>>& roots,
                                               Motion motion, double reference_time_s);

// Coefficients of det(sI - A), highest power first (s^4 + a3 s^3 + ...), by Faddeev-LeVerrier.
[[nodiscard]] std::array<double, 5> characteristic_polynomial(const Eigen::Matrix4d& a);

}  // namespace tandem::dynamics
