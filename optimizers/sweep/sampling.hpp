#pragma once

// Design-of-experiments samples on the unit hypercube and on value lists: full-factorial grid,
// Latin hypercube and Sobol sequence. Every generator is deterministic: the same arguments give
// the same points on every platform (no std:: distributions, whose output is implementation-
// defined).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tandem::sweep {

// Points as rows: points[i][d] is coordinate d of point i.
using Points = std::vector<std::vector<double>>;

// `count` evenly spaced values from `from` to `to`, both ends included (count >= 1; count 1
// gives `from`).
[[nodiscard]] std::vector<double> linspace(double from, double to, std::size_t count);

// Full factorial over the value lists: the first list varies slowest (nested loops in the order
// given). The number of points is the product of the list sizes.
[[nodiscard]] Points full_factorial(const std::vector<std::vector<double>>& levels);

// Latin hypercube on [0, 1)^dimensions: each dimension's [0, 1) is cut into `count` strata, each
// stratum holds exactly one point, placed uniformly inside it (McKay, Beckman, Conover 1979).
[[nodiscard]] Points latin_hypercube(std::size_t count, std::size_t dimensions, std::uint64_t seed);

// The Sobol sequence with the Joe-Kuo direction numbers (new-joe-kuo-6.21201, the first
// kSobolMaxDimensions rows), Gray-code order, starting with the all-zero point as scipy's
// unscrambled Sobol does. seed 0: the plain sequence; another seed: a random digital shift
// (every coordinate's 32 bits XOR a seeded random word), which keeps the net property.
inline constexpr std::size_t kSobolMaxDimensions = 12;
[[nodiscard]] Points sobol(std::size_t count, std::size_t dimensions, std::uint64_t seed);

// Maps unit-cube points onto [lower[d], upper[d]] per dimension.
[[nodiscard]] Points scale(const Points& unit, const std::vector<double>& lower,
                           const std::vector<double>& upper);

}  // namespace tandem::sweep
