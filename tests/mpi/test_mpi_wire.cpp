// `mpirun tandem sweep` (issue 17): the messages between rank 0 and the workers keep every bit of
// a result, and a message cut short is an error, not garbage; the launch is read from the
// launchers' environment.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <span>

#include "app/mpi_launch.hpp"
#include "optimizers/sweep/mpi_wire.hpp"

using namespace tandem::sweep;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

CaseResult sample_result(std::size_t index) {
  CaseResult r;
  r.index = index;
  r.hash = "0123456789abcdef";
  r.inputs = {0.1, -0.0, 1e-308, 5e-324};
  r.status = "max_iterations";
  r.iterations = 42;
  r.message = std::string("trim: no solution\0with a NUL", 28);
  r.outputs = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
               3.141592653589793};
  r.margins = {-1.5, 2.25};
  r.holds = {0, 1};
  r.seconds = 0.125;
  return r;
}

}  // namespace

TEST_CASE("cases and results cross the wire bit for bit", "[mpi]") {
  std::vector<wire::CaseToRun> cases = {{7, {0.7, 1.3, 19.0}}, {8, {}}, {1ULL << 40, {-0.0}}};
  std::vector<CaseResult> results = {sample_result(3), CaseResult{}, sample_result(1ULL << 33)};
  wire::Writer out;
  out.u64(99);
  wire::write_cases(out, cases);
  wire::write_results(out, results);
  const std::vector<char> bytes = out.take();

  wire::Reader in(bytes);
  CHECK(in.u64() == 99);
  const auto cases_back = wire::read_cases(in);
  const auto results_back = wire::read_results(in);
  CHECK(in.done());
  REQUIRE(cases_back.size() == cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CHECK(cases_back[i].index == cases[i].index);
    REQUIRE(cases_back[i].inputs.size() == cases[i].inputs.size());
    for (std::size_t k = 0; k < cases[i].inputs.size(); ++k) {
      CHECK(same_bits(cases_back[i].inputs[k], cases[i].inputs[k]));
    }
  }
  REQUIRE(results_back.size() == results.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseResult& a = results[i];
    const CaseResult& b = results_back[i];
    CHECK(b.index == a.index);
    CHECK(b.hash == a.hash);
    CHECK(b.status == a.status);
    CHECK(b.iterations == a.iterations);
    CHECK(b.message == a.message);
    CHECK(b.holds == a.holds);
    CHECK(same_bits(b.seconds, a.seconds));
    for (const auto& [x, y] : {std::pair{&a.inputs, &b.inputs}, std::pair{&a.outputs, &b.outputs},
                               std::pair{&a.margins, &b.margins}}) {
      REQUIRE(x->size() == y->size());
      for (std::size_t k = 0; k < x->size(); ++k) CHECK(same_bits((*x)[k], (*y)[k]));
    }
  }
}

TEST_CASE("a message cut short or with impossible counts is refused", "[mpi]") {
  wire::Writer out;
  wire::write_results(out, std::vector<CaseResult>{sample_result(5)});
  const std::vector<char> bytes = out.take();
  for (std::size_t cut = 0; cut < bytes.size(); cut += 7) {
    INFO(cut);
    wire::Reader in(std::span<const char>(bytes.data(), cut));
    CHECK_THROWS_AS(wire::read_results(in), std::runtime_error);
  }
  wire::Writer huge;
  huge.u64(1);           // one case
  huge.u64(0);           // index
  huge.u64(1ULL << 60);  // an input count no message can hold
  const std::vector<char> lie = huge.take();
  wire::Reader in(lie);
  CHECK_THROWS_AS(wire::read_cases(in), std::runtime_error);
}

TEST_CASE("an MPI launch is read from the launchers' environment", "[mpi]") {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK",
                           "PMI_SIZE", "SLURM_NTASKS"}) {
    ::unsetenv(name);
  }
  CHECK_FALSE(tandem::app::launched_by_mpi());
  CHECK(tandem::app::launched_size() == 0);
  CHECK(tandem::app::launched_rank() == -1);
  ::setenv("SLURM_NTASKS", "8", 1);  // an allocation, not a launch: srun without --mpi
  CHECK_FALSE(tandem::app::launched_by_mpi());
  CHECK(tandem::app::launched_size() == 0);
  ::setenv("OMPI_COMM_WORLD_SIZE", "4", 1);
  ::setenv("OMPI_COMM_WORLD_RANK", "3", 1);
  CHECK(tandem::app::launched_by_mpi());
  CHECK(tandem::app::launched_size() == 4);
  CHECK(tandem::app::launched_rank() == 3);
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::unsetenv("OMPI_COMM_WORLD_RANK");
  ::setenv("PMIX_RANK", "0", 1);  // srun --mpi=pmix: the size from SLURM_NTASKS
  CHECK(tandem::app::launched_by_mpi());
  CHECK(tandem::app::launched_size() == 8);
  CHECK(tandem::app::launched_rank() == 0);
  ::unsetenv("PMIX_RANK");
  ::unsetenv("SLURM_NTASKS");
}
