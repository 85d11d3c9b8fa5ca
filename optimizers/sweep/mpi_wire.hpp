#pragma once

// The messages of `mpirun tandem sweep` (mpi_runner.hpp) as bytes: cases to run (rank 0 to a
// worker) and their results (back). Every rank runs the same binary on the same kind of machine,
// so numbers travel in the machine's own representation, every bit of each double kept: a result
// recorded by rank 0 is the one the worker computed. No MPI here: the format is tested on its own.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "optimizers/sweep/recorder.hpp"

namespace tandem::sweep::wire {

// A case to run: its index in the study and its sampled values (one per study input).
struct CaseToRun {
  std::uint64_t index = 0;
  std::vector<double> inputs;
};

class Writer {
 public:
  void u64(std::uint64_t value);
  void f64(double value);
  void text(std::string_view value);
  void doubles(std::span<const double> values);  // the count, then the values
  [[nodiscard]] const std::vector<char>& bytes() const { return bytes_; }
  [[nodiscard]] std::vector<char> take() { return std::move(bytes_); }

 private:
  void raw(const void* data, std::size_t size);
  std::vector<char> bytes_;
};

// Reads what a Writer wrote; a message cut short or with an impossible count throws
// std::runtime_error (an internal error: the ranks run the same binary).
class Reader {
 public:
  explicit Reader(std::span<const char> bytes) : bytes_(bytes) {}
  std::uint64_t u64();
  double f64();
  std::string text();
  std::vector<double> doubles();
  [[nodiscard]] bool done() const { return offset_ == bytes_.size(); }

 private:
  void raw(void* data, std::size_t size);
  std::span<const char> bytes_;
  std::size_t offset_ = 0;
};

void write_cases(Writer& out, std::span<const CaseToRun> cases);
[[nodiscard]] std::vector<CaseToRun> read_cases(Reader& in);
void write_results(Writer& out, std::span<const CaseResult> results);
[[nodiscard]] std::vector<CaseResult> read_results(Reader& in);

}  // namespace tandem::sweep::wire
