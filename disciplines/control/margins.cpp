#include "disciplines/control/margins.hpp"

#include <cmath>
#include <limits>

#include "core/units.hpp"

namespace tandem::control {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Bisection stops when the bracket on log omega is this narrow: omega to 1e-12 relative.
constexpr double kLogTolerance = 1e-12;

// Root of f between log-frequencies lo and hi, where f changes sign; bisection on log omega.
template <class F>
double bisect(const F& f, double log_lo, double log_hi) {
  double f_lo = f(std::exp(log_lo));
  while (log_hi - log_lo > kLogTolerance) {
    const double mid = 0.5 * (log_lo + log_hi);
    const double f_mid = f(std::exp(mid));
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      log_lo = mid;
      f_lo = f_mid;
    } else {
      log_hi = mid;
    }
  }
  return std::exp(0.5 * (log_lo + log_hi));
}

}  // namespace

double wrap_degrees(double angle_deg) {
  double wrapped = std::fmod(angle_deg + 180.0, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  return wrapped - 180.0;
}

Margins stability_margins(const LinearSystem& loop, const MarginGrid& grid) {
  FrequencyResponse response(loop);
  // Crossing functions: log|L| (gain crossover) and Im L (phase crossover where Re L < 0).
  // A log|L| within rounding of zero is no crossing (a closed loop with unit DC gain has
  // |T| = 1 to rounding at low frequency).
  constexpr double kFlat = 1e-9;
  const auto log_gain = [&](double w) { return std::log(std::abs(response(w))); };
  const auto imaginary = [&](double w) { return response(w).imag(); };

  Margins m{kInfinity, kInfinity, kNaN, kInfinity, kNaN};
  double best_log_gm = kInfinity;
  const double log_min = std::log(grid.min_frequency_rad_s);
  const double log_max = std::log(grid.max_frequency_rad_s);
  const int steps = std::max(2, static_cast<int>(std::ceil(grid.points_per_decade *
                                                           (log_max - log_min) / std::log(10.0))));
  const double step = (log_max - log_min) / steps;

  double prev_log = log_min;
  std::complex<double> prev = response(grid.min_frequency_rad_s);
  for (int k = 1; k <= steps; ++k) {
    const double cur_log = log_min + k * step;
    const std::complex<double> cur = response(std::exp(cur_log));
    const double g0 = std::log(std::abs(prev)), g1 = std::log(std::abs(cur));
    if (std::isfinite(g0) && std::isfinite(g1) && (g0 < 0.0) != (g1 < 0.0) &&
        std::max(std::abs(g0), std::abs(g1)) > kFlat) {
      const double wc = bisect(log_gain, prev_log, cur_log);
      const double pm = wrap_degrees(180.0 + degrees(std::arg(response(wc))));
      if (std::abs(pm) < std::abs(m.phase_margin_deg)) {
        m.phase_margin_deg = pm;
        m.gain_crossover_rad_s = wc;
      }
    }
    if ((prev.imag() < 0.0) != (cur.imag() < 0.0) || cur.imag() == 0.0) {
      const double w180 =
          cur.imag() == 0.0 ? std::exp(cur_log) : bisect(imaginary, prev_log, cur_log);
      const std::complex<double> at = response(w180);
      if (at.real() < 0.0 && std::abs(at.imag()) <= 1e-6 * std::abs(at)) {
        const double gm = 1.0 / std::abs(at);
        if (std::abs(std::log(gm)) < best_log_gm) {
          best_log_gm = std::abs(std::log(gm));
          m.gain_margin = gm;
          m.gain_margin_db = 20.0 * std::log10(gm);
          m.phase_crossover_rad_s = w180;
        }
      }
    }
    prev = cur;
    prev_log = cur_log;
  }
  return m;
}

}  // namespace tandem::control
