#include "optimizers/sweep/sampling.hpp"

#include <array>
#include <limits>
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

FullFactorial::FullFactorial(std::vector<std::vector<double>> levels) : levels_(std::move(levels)) {
  count_ = levels_.empty() ? 0 : 1;
  for (const auto& level : levels_) {
    if (__builtin_mul_overflow(count_, static_cast<std::uint64_t>(level.size()), &count_)) {
      overflow_ = true;
      count_ = std::numeric_limits<std::uint64_t>::max();
      return;
    }
  }
}

void FullFactorial::point(std::uint64_t index, std::span<double> out) const {
  std::uint64_t rest = index;
  for (std::size_t d = levels_.size(); d-- > 0;) {
    out[d] = levels_[d][rest % levels_[d].size()];
    rest /= levels_[d].size();
  }
}

Points full_factorial(const std::vector<std::vector<double>>& levels) {
  const FullFactorial design(levels);
  if (design.overflows()) throw std::length_error("full factorial: more than 2^64 - 1 points");
  Points points(design.count(), std::vector<double>(levels.size()));
  for (std::size_t i = 0; i < points.size(); ++i) design.point(i, points[i]);
  return points;
}

LatinHypercubeCursor::LatinHypercubeCursor(std::size_t count, std::size_t dimensions,
                                           std::uint64_t seed) {
  if (count > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("Latin hypercube: at most 2^32 - 1 points");
  }
  auto plan = std::make_shared<Plan>();
  plan->count = count;
  plan->strata.assign(dimensions, std::vector<std::uint32_t>(count));
  std::mt19937_64 rng(seed);
  for (std::size_t d = 0; d < dimensions; ++d) {
    auto& strata = plan->strata[d];
    for (std::size_t i = 0; i < count; ++i) strata[i] = static_cast<std::uint32_t>(i);
    for (std::size_t i = count; i-- > 1;) std::swap(strata[i], strata[rng() % (i + 1)]);
    plan->jitter.push_back(rng);
    rng.discard(count);  // this dimension's jitter, drawn by the cursor
  }
  jitter_ = plan->jitter;
  plan_ = std::move(plan);
}

void LatinHypercubeCursor::next(std::span<double> out) {
  const Plan& plan = *plan_;
  for (std::size_t d = 0; d < plan.strata.size(); ++d) {
    out[d] = (static_cast<double>(plan.strata[d][index_]) + unit_random(jitter_[d])) /
             static_cast<double>(plan.count);
  }
  ++index_;
}

Points latin_hypercube(std::size_t count, std::size_t dimensions, std::uint64_t seed) {
  LatinHypercubeCursor cursor(count, dimensions, seed);
  Points points(count, std::vector<double>(dimensions));
  for (auto& point : points) cursor.next(point);
  return points;
}

SobolSequence::SobolSequence(std::size_t dimensions, std::uint64_t seed) {
  if (dimensions > kSobolMaxDimensions) {
    throw std::invalid_argument("Sobol sequence supports at most 12 dimensions");
  }
  shift_.assign(dimensions, 0);
  std::mt19937_64 rng(seed);
  for (std::size_t d = 0; d < dimensions; ++d) {
    const auto v = direction_numbers(d);
    directions_.emplace_back(v.begin(), v.end());
    if (seed != 0) shift_[d] = static_cast<std::uint32_t>(rng() >> 32);
  }
}

void SobolSequence::point(std::uint64_t index, std::span<double> out) const {
  const std::uint64_t gray = index ^ (index >> 1);
  for (std::size_t d = 0; d < directions_.size(); ++d) {
    std::uint32_t x = 0;
    for (unsigned bit = 0; bit < kBits; ++bit) {
      if ((gray >> bit) & 1U) x ^= directions_[d][bit];
    }
    out[d] = static_cast<double>(x ^ shift_[d]) * 0x1.0p-32;
  }
}

Points sobol(std::size_t count, std::size_t dimensions, std::uint64_t seed) {
  const SobolSequence sequence(dimensions, seed);
  Points points(count, std::vector<double>(dimensions));
  for (std::size_t i = 0; i < count; ++i) sequence.point(i, points[i]);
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
