#pragma once

// Input distributions of an uncertainty study and their inverse CDFs, which map a point of the
// unit hypercube (Monte Carlo, Latin hypercube) onto the distribution. Every quantile is computed
// in double precision by our own code, so a seed gives the same cases on every platform.
#include <string>
#include <vector>

#include "core/config.hpp"

namespace tandem::sweep {

enum class DistributionType { normal, uniform, triangular, lognormal, truncated_normal, discrete };

// The study-file names of the types, in DistributionType order.
inline const std::vector<std::string> kDistributionNames = {
    "normal", "uniform", "triangular", "lognormal", "truncated_normal", "discrete"};

// One input's distribution; only the fields of its type are used.
struct Distribution {
  DistributionType type = DistributionType::uniform;
  double mean = 0.0;                 // normal, truncated_normal (of the untruncated normal)
  double sd = 1.0;                   // normal, truncated_normal
  double lower = 0.0;                // uniform, triangular, truncated_normal
  double upper = 1.0;                // uniform, triangular, truncated_normal
  double mode = 0.5;                 // triangular
  double median = 1.0;               // lognormal: exp(mu) of ln X ~ N(mu, log_sd)
  double log_sd = 1.0;               // lognormal: the sd of ln X
  std::vector<double> values = {};   // discrete
  std::vector<double> weights = {};  // discrete: the probability of each value (they sum to 1)
};

// Reads a distribution from an entry of a study's "uncertain" list ("distribution" and its
// parameters). Throws InputError naming the key's JSON pointer, the value and the allowed range:
// a non-positive sd, bounds in the wrong order, an unknown type, a probability outside [0, 1].
[[nodiscard]] Distribution read_distribution(const ConfigNode& entry);

// The p-quantile, p in (0, 1): F^-1(p).
[[nodiscard]] double quantile(const Distribution& distribution, double p);

// The standard normal CDF and its inverse (p in (0, 1)): Acklam's rational approximation
// (relative error 1.15e-9) refined by one Halley step on erfc, which gives full double precision.
[[nodiscard]] double normal_cdf(double x);
[[nodiscard]] double normal_quantile(double p);

// A unit-cube coordinate in [0, 1] moved into the open interval, where every quantile is finite:
// [2^-53, 1 - 2^-53].
[[nodiscard]] double open_unit(double u);

}  // namespace tandem::sweep
