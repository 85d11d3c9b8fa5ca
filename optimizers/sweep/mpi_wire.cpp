#include "optimizers/sweep/mpi_wire.hpp"

#include <cstring>
#include <stdexcept>

namespace tandem::sweep::wire {

void Writer::raw(const void* data, std::size_t size) {
  const auto* begin = static_cast<const char*>(data);
  bytes_.insert(bytes_.end(), begin, begin + size);
}

void Writer::u64(std::uint64_t value) { raw(&value, sizeof value); }
void Writer::f64(double value) { raw(&value, sizeof value); }

void Writer::text(std::string_view value) {
  u64(value.size());
  raw(value.data(), value.size());
}

void Writer::doubles(std::span<const double> values) {
  u64(values.size());
  raw(values.data(), values.size_bytes());
}

void Reader::raw(void* data, std::size_t size) {
  if (size > bytes_.size() - offset_) {
    throw std::runtime_error("sweep message cut short (" + std::to_string(bytes_.size()) +
                             " bytes, read past " + std::to_string(offset_) + ")");
  }
  if (size > 0) std::memcpy(data, bytes_.data() + offset_, size);
  offset_ += size;
}

std::uint64_t Reader::u64() {
  std::uint64_t value = 0;
  raw(&value, sizeof value);
  return value;
}

double Reader::f64() {
  double value = 0.0;
  raw(&value, sizeof value);
  return value;
}

std::string Reader::text() {
  const std::uint64_t size = u64();
  if (size > bytes_.size() - offset_) throw std::runtime_error("sweep message: bad text length");
  std::string value(static_cast<std::size_t>(size), '\0');
  raw(value.data(), value.size());
  return value;
}

std::vector<double> Reader::doubles() {
  const std::uint64_t count = u64();
  if (count > (bytes_.size() - offset_) / sizeof(double)) {
    throw std::runtime_error("sweep message: bad number count");
  }
  std::vector<double> values(static_cast<std::size_t>(count));
  raw(values.data(), values.size() * sizeof(double));
  return values;
}

void write_cases(Writer& out, std::span<const CaseToRun> cases) {
  out.u64(cases.size());
  for (const auto& c : cases) {
    out.u64(c.index);
    out.doubles(c.inputs);
  }
}

std::vector<CaseToRun> read_cases(Reader& in) {
  const std::uint64_t count = in.u64();
  std::vector<CaseToRun> cases;
  for (std::uint64_t i = 0; i < count; ++i) {
    CaseToRun c;
    c.index = in.u64();
    c.inputs = in.doubles();
    cases.push_back(std::move(c));
  }
  return cases;
}

void write_results(Writer& out, std::span<const CaseResult> results) {
  out.u64(results.size());
  for (const auto& r : results) {
    out.u64(r.index);
    out.text(r.hash);
    out.doubles(r.inputs);
    out.text(r.status);
    out.u64(r.iterations);
    out.text(r.message);
    out.doubles(r.outputs);
    out.doubles(r.margins);
    out.u64(r.holds.size());
    for (const int h : r.holds) out.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(h)));
    out.f64(r.seconds);
  }
}

std::vector<CaseResult> read_results(Reader& in) {
  const std::uint64_t count = in.u64();
  std::vector<CaseResult> results;
  for (std::uint64_t i = 0; i < count; ++i) {
    CaseResult r;
    r.index = static_cast<std::size_t>(in.u64());
    r.hash = in.text();
    r.inputs = in.doubles();
    r.status = in.text();
    r.iterations = static_cast<std::size_t>(in.u64());
    r.message = in.text();
    r.outputs = in.doubles();
    r.margins = in.doubles();
    const std::uint64_t holds = in.u64();
    if (holds > r.margins.size()) throw std::runtime_error("sweep message: bad holds count");
    for (std::uint64_t k = 0; k < holds; ++k) {
      r.holds.push_back(static_cast<int>(static_cast<std::int64_t>(in.u64())));
    }
    r.seconds = in.f64();
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace tandem::sweep::wire
