#include "optimizers/sweep/sampling.hpp"

#include <array>
#include <random>
#include <stdexcept>

namespace tandem::sweep {

namespace {

// 53 random bits as a double in [0, 1): the same on every standard library (mt19937_64's output
// sequence is fixed by the standard, unlike uniform_real_distribution's).
double unit_random(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Joe and Kuo (2008), file new-joe-kuo-6.21201, dimensions 2 to 12: degree s of the primitive
// polynomial, its coefficients a (bits), and the initial direction integers m_1..m_s. Dimension 1
// is the van der Corput sequence (every m = 1).
struct SobolRow {
  unsigned s;
  unsigned a;
  std::array<unsigned, 5> m;
};
constexpr std::array<SobolRow, kSobolMaxDimensions - 1> kJoeKuo = {{
    {1, 0, {1, 0, 0, 0, 0}},
    {2, 1, {1, 3, 0, 0, 0}},
    {3, 1, {1, 3, 1, 0, 0}},
    {3, 2, {1, 1, 1, 0, 0}},
    {4, 1, {1, 1, 3, 3, 0}},
    {4, 4, {1, 3, 5, 13, 0}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
}};

constexpr unsigned kBits = 32;

// Direction numbers v_1..v_32 of one dimension, scaled to 32-bit integers (Bratley and Fox 1988
// recurrence as Joe and Kuo give it).
std::array<std::uint32_t, kBits> direction_numbers(std::size_t dimension) {
  std::array<std::uint32_t, kBits> v{};
  if (dimension == 0) {
    for (unsigned i = 0; i < kBits; ++i) v[i] = std::uint32_t{1} << (kBits - 1 - i);
    return v;
  }
  const SobolRow& row = kJoeKuo[dimension - 1];
  for (unsigned i = 0; i < row.s; ++i) v[i] = row.m[i] << (kBits - 1 - i);
  for (unsigned i = row.s; i < kBits; ++i) {
    v[i] = v[i - row.s] ^ (v[i - row.s] >> row.s);
    for (unsigned k = 1; k < row.s; ++k) {
      if ((row.a >> (row.s - 1 - k)) & 1U) v[i] ^= v[i - k];
    }
  }
  return v;
}

}  // namespace

std::vector<double> linspace(double from, double to, std::size_t count) {
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i) {
    values[i] = count == 1
                    ? from
                    : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
  }
  if (count > 1) values.back() = to;
  return values;
}

Points full_factorial(const std::vector<std::vector<double>>& levels) {
  std::size_t count = levels.empty() ? 0 : 1;
  for (const auto& level : levels) count *= level.size();
  Points points(count, std::vector<double>(levels.size()));
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t rest = i;
    for (std::size_t d = levels.size(); d-- > 0;) {
      points[i][d] = levels[d][rest % levels[d].size()];
      rest /= levels[d].size();
    }
  }
  return points;
}

Points latin_hypercube(std::size_t count, std::size_t dimensions, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Points points(count, std::vector<double>(dimensions));
  std::vector<std::size_t> strata(count);
  for (std::size_t d = 0; d < dimensions; ++d) {
    for (std::size_t i = 0; i < count; ++i) strata[i] = i;
    for (std::size_t i = count; i-- > 1;) std::swap(strata[i], strata[rng() % (i + 1)]);
    for (std::size_t i = 0; i < count; ++i) {
      points[i][d] =
          (static_cast<double>(strata[i]) + unit_random(rng)) / static_cast<double>(count);
    }
  }
  return points;
}

Points sobol(std::size_t count, std::size_t dimensions, std::uint64_t seed) {
  if (dimensions > kSobolMaxDimensions) {
    throw std::invalid_argument("Sobol sequence supports at most 12 dimensions");
  }
  std::vector<std::array<std::uint32_t, kBits>> v(dimensions);
  std::vector<std::uint32_t> shift(dimensions, 0);
  std::mt19937_64 rng(seed);
  for (std::size_t d = 0; d < dimensions; ++d) {
    v[d] = direction_numbers(d);
    if (seed != 0) shift[d] = static_cast<std::uint32_t>(rng() >> 32);
  }
  Points points(count, std::vector<double>(dimensions));
  std::vector<std::uint32_t> x(dimensions, 0);
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) {
      // Gray-code update: flip the direction number of the lowest zero bit of i - 1.
      unsigned c = 0;
      for (std::size_t n = i - 1; n & 1U; n >>= 1) ++c;
      for (std::size_t d = 0; d < dimensions; ++d) x[d] ^= v[d][c];
    }
    for (std::size_t d = 0; d < dimensions; ++d) {
      points[i][d] = static_cast<double>(x[d] ^ shift[d]) * 0x1.0p-32;
    }
  }
  return points;
}

Points scale(const Points& unit, const std::vector<double>& lower,
             const std::vector<double>& upper) {
  Points points = unit;
  for (auto& point : points) {
    for (std::size_t d = 0; d < point.size(); ++d) {
      point[d] = lower[d] + (upper[d] - lower[d]) * point[d];
    }
  }
  return points;
}

}  // namespace tandem::sweep
