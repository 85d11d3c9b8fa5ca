#include "optimizers/sweep/distributions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem::sweep {

namespace {

// Probabilities of a discrete distribution must sum to 1 within this (relative to 1): several
// decimal probabilities such as 0.1 + 0.2 + 0.7 sum to 1 only within rounding.
constexpr double kProbabilitySumTolerance = 1e-9;

void check_order(const ConfigNode& entry, double lower, double upper) {
  if (!(lower < upper)) {
    throw InputError(entry.pointer_of("upper"),
                     "bounds in the wrong order: lower = " + format_number(lower) +
                         " must be below upper = " + format_number(upper) +
                         " (allowed: upper > lower)");
  }
}

Distribution read_discrete(const ConfigNode& entry) {
  Distribution d;
  d.type = DistributionType::discrete;
  for (const auto& element : entry.array("values", 1)) {
    check_number(element.pointer(), element.json(), "", any_value());
    element.mark_read();
    d.values.push_back(element.json().get<double>());
  }
  const auto probabilities = entry.array("probabilities", 1);
  if (probabilities.size() != d.values.size()) {
    throw InputError(entry.pointer_of("probabilities"),
                     std::to_string(probabilities.size()) + " probabilities for " +
                         std::to_string(d.values.size()) + " values; give one per value");
  }
  double sum = 0.0;
  for (const auto& element : probabilities) {
    check_number(element.pointer(), element.json(), "", unit_interval());
    element.mark_read();
    d.weights.push_back(element.json().get<double>());
    sum += d.weights.back();
  }
  if (!(std::abs(sum - 1.0) <= kProbabilitySumTolerance)) {
    throw InputError(
        entry.pointer_of("probabilities"),
        "the probabilities sum to " + format_number(sum) + "; they must sum to 1 (within 1e-9)");
  }
  return d;
}

// A standard normal quantile of the interval [Phi(a), Phi(b)] at fraction p, computed on the
// side of zero where the CDF differences keep their digits (both bounds above the mean: by
// symmetry on the upper tail).
double truncated_standard_quantile(double a, double b, double p) {
  if (a > 0.0) return -truncated_standard_quantile(-b, -a, 1.0 - p);
  const double low = normal_cdf(a);
  const double high = normal_cdf(b);
  return normal_quantile(std::clamp(low + p * (high - low), 0x1.0p-1074, 1.0 - 0x1.0p-53));
}

}  // namespace

double open_unit(double u) { return std::clamp(u, 0x1.0p-53, 1.0 - 0x1.0p-53); }

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double normal_quantile(double p) {
  // Acklam (2003), "An algorithm for computing the inverse normal cumulative distribution
  // function"; the refinement is his Halley step.
  constexpr std::array<double, 6> a = {-3.969683028665376e+01, 2.209460984245205e+02,
                                       -2.759285104469687e+02, 1.383577518672690e+02,
                                       -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr std::array<double, 5> b = {-5.447609879822406e+01, 1.615858368580409e+02,
                                       -1.556989798598866e+02, 6.680131188771972e+01,
                                       -1.328068155288572e+01};
  constexpr std::array<double, 6> c = {-7.784894002430293e-03, -3.223964580411365e-01,
                                       -2.400758277161838e+00, -2.549732539343734e+00,
                                       4.374664141464968e+00,  2.938163982698783e+00};
  constexpr std::array<double, 4> d = {7.784695709041462e-03, 3.224671290700398e-01,
                                       2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  auto tail = [&](double q) {
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  };
  double x = 0.0;
  if (p < kLow) {
    x = tail(std::sqrt(-2.0 * std::log(p)));
  } else if (p > 1.0 - kLow) {
    x = -tail(std::sqrt(-2.0 * std::log1p(-p)));
  } else {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  // Halley on the upper or lower tail probability, whichever is the smaller (no cancellation).
  // Both forms are Phi(x) - p.
  const double error =
      x < 0.0 ? normal_cdf(x) - p : (1.0 - p) - 0.5 * std::erfc(x / std::numbers::sqrt2);
  const double step = error * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - step / (1.0 + 0.5 * x * step);
}

double quantile(const Distribution& dist, double p) {
  switch (dist.type) {
    case DistributionType::normal:
      return dist.mean + dist.sd * normal_quantile(p);
    case DistributionType::uniform:
      return dist.lower + (dist.upper - dist.lower) * p;
    case DistributionType::triangular: {
      const double width = dist.upper - dist.lower;
      const double split = (dist.mode - dist.lower) / width;
      return p < split ? dist.lower + std::sqrt(p * width * (dist.mode - dist.lower))
                       : dist.upper - std::sqrt((1.0 - p) * width * (dist.upper - dist.mode));
    }
    case DistributionType::lognormal:
      return dist.median * std::exp(dist.log_sd * normal_quantile(p));
    case DistributionType::truncated_normal: {
      const double z = truncated_standard_quantile((dist.lower - dist.mean) / dist.sd,
                                                   (dist.upper - dist.mean) / dist.sd, p);
      return std::clamp(dist.mean + dist.sd * z, dist.lower, dist.upper);
    }
    case DistributionType::discrete: {
      double cumulative = 0.0;
      for (std::size_t i = 0; i + 1 < dist.values.size(); ++i) {
        cumulative += dist.weights[i];
        if (p < cumulative) return dist.values[i];
      }
      return dist.values.back();
    }
  }
  return dist.mean;
}

Distribution read_distribution(const ConfigNode& entry) {
  const std::string name = entry.choice("distribution", kDistributionNames);
  Distribution d;
  d.type = static_cast<DistributionType>(
      std::find(kDistributionNames.begin(), kDistributionNames.end(), name) -
      kDistributionNames.begin());
  switch (d.type) {
    case DistributionType::normal:
      d.mean = entry.number("mean", "", any_value());
      d.sd = entry.number("sd", "", positive());
      return d;
    case DistributionType::uniform:
      d.lower = entry.number("lower", "", any_value());
      d.upper = entry.number("upper", "", any_value());
      check_order(entry, d.lower, d.upper);
      return d;
    case DistributionType::triangular:
      d.lower = entry.number("lower", "", any_value());
      d.upper = entry.number("upper", "", any_value());
      check_order(entry, d.lower, d.upper);
      d.mode = entry.number("mode", "", closed(d.lower, d.upper));
      return d;
    case DistributionType::lognormal:
      d.median = entry.number("median", "", positive());
      d.log_sd = entry.number("log_sd", "", positive());
      return d;
    case DistributionType::truncated_normal: {
      d.mean = entry.number("mean", "", any_value());
      d.sd = entry.number("sd", "", positive());
      d.lower = entry.number("lower", "", any_value());
      d.upper = entry.number("upper", "", any_value());
      check_order(entry, d.lower, d.upper);
      // Beyond about 37 sd the normal CDF underflows: the interval would hold no probability.
      const double a = (d.lower - d.mean) / d.sd;
      const double b = (d.upper - d.mean) / d.sd;
      const double mass = a > 0.0 ? normal_cdf(-a) - normal_cdf(-b) : normal_cdf(b) - normal_cdf(a);
      if (!(mass > 0.0)) {
        throw InputError(entry.pointer(),
                         "the interval [" + format_number(d.lower) + ", " + format_number(d.upper) +
                             "] holds no probability of the normal (mean " + format_number(d.mean) +
                             ", sd " + format_number(d.sd) + ")");
      }
      return d;
    }
    case DistributionType::discrete:
      return read_discrete(entry);
  }
  return d;
}

}  // namespace tandem::sweep
