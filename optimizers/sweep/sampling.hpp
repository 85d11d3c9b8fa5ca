#pragma once

// Design-of-experiments samples on the unit hypercube and on value lists: full-factorial grid,
// Latin hypercube and Sobol sequence. Every generator is deterministic: the same arguments give
// the same points on every platform (no std:: distributions, whose output is implementation-
// defined).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <span>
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

// The same designs one point at a time, so that a study of 10^8 cases never holds its case list.
// Each gives exactly the points (bit for bit, in the same order) of the functions above, which
// are built on them.

// Full factorial: point i of the product of the value lists, by mixed-radix digits of i.
class FullFactorial {
 public:
  explicit FullFactorial(std::vector<std::vector<double>> levels);
  // The number of points (the product of the list sizes, counted with overflow checks); when it
  // exceeds 2^64 - 1, overflows() is true and count() is 2^64 - 1.
  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] bool overflows() const { return overflow_; }
  void point(std::uint64_t index, std::span<double> out) const;

 private:
  std::vector<std::vector<double>> levels_;
  std::uint64_t count_ = 0;
  bool overflow_ = false;
};

// Sobol: point i directly from the Gray code of i (x_i is the XOR of the direction numbers of the
// set bits of i ^ (i >> 1)), which is what the Gray-code recurrence produces.
class SobolSequence {
 public:
  SobolSequence(std::size_t dimensions, std::uint64_t seed);
  void point(std::uint64_t index, std::span<double> out) const;

 private:
  std::vector<std::vector<std::uint32_t>> directions_;
  std::vector<std::uint32_t> shift_;
};

// Latin hypercube, in order: the stratum permutations are drawn up front (4 bytes per point and
// dimension, the least that reproduces the seeded sequence), the jitter of each point when the
// point is drawn, from a copy of the generator positioned where the eager version draws it.
class LatinHypercubeCursor {
 public:
  LatinHypercubeCursor(std::size_t count, std::size_t dimensions, std::uint64_t seed);
  // The next point (at most `count` calls).
  void next(std::span<double> out);
  // The stratum of a point's coordinate along a dimension.
  [[nodiscard]] std::uint32_t stratum(std::size_t dimension, std::size_t point) const {
    return plan_->strata[dimension][point];
  }

 private:
  struct Plan {
    std::size_t count = 0;
    std::vector<std::vector<std::uint32_t>> strata;  // [dimension][point]
    std::vector<std::mt19937_64> jitter;             // per dimension, at its first jitter draw
  };
  std::shared_ptr<const Plan> plan_;
  std::vector<std::mt19937_64> jitter_;
  std::size_t index_ = 0;
};

// Maps unit-cube points onto [lower[d], upper[d]] per dimension.
[[nodiscard]] Points scale(const Points& unit, const std::vector<double>& lower,
                           const std::vector<double>& upper);

}  // namespace tandem::sweep
