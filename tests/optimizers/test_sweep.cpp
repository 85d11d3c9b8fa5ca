// Design-space sweeps (issue 10): samples and their lazy generators, studies and the parallel
// runner, progress lines. Recording and the command: test_sweep_recorder.cpp; hostile input
// and faults: test_sweep_outputs.cpp; the plot scripts: test_sweep_plots.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "disciplines/all.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/sampling.hpp"
#include "optimizers/sweep/study.hpp"
#include "tests/support/sweep_fixtures.hpp"

using namespace tandem;
using namespace tandem::sweep;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace tandem::testing::sweep_tests;

namespace {

// Bit-identical equality, NaN equal to NaN (a failed case's outputs).
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Samples

TEST_CASE("linspace includes both ends and full_factorial varies the first input slowest",
          "[sweep][sampling]") {
  CHECK(linspace(1.0, 2.0, 5) == std::vector<double>{1.0, 1.25, 1.5, 1.75, 2.0});
  CHECK(linspace(3.0, 9.0, 1) == std::vector<double>{3.0});
  const Points grid = full_factorial({{1.0, 2.0}, {10.0, 20.0, 30.0}});
  REQUIRE(grid.size() == 6);
  CHECK(grid[0] == std::vector<double>{1.0, 10.0});
  CHECK(grid[2] == std::vector<double>{1.0, 30.0});
  CHECK(grid[3] == std::vector<double>{2.0, 10.0});
  CHECK(grid[5] == std::vector<double>{2.0, 30.0});
}

TEST_CASE("Latin hypercube: one point per stratum in every dimension, reproducible by seed",
          "[sweep][sampling]") {
  const std::size_t n = 50;
  const Points a = latin_hypercube(n, 3, 7);
  for (std::size_t d = 0; d < 3; ++d) {
    std::set<std::size_t> strata;
    for (const auto& p : a) {
      REQUIRE(p[d] >= 0.0);
      REQUIRE(p[d] < 1.0);
      strata.insert(static_cast<std::size_t>(p[d] * static_cast<double>(n)));
    }
    CHECK(strata.size() == n);
  }
  CHECK(latin_hypercube(n, 3, 7) == a);
  CHECK(latin_hypercube(n, 3, 8) != a);
}

TEST_CASE("Sobol matches the Joe-Kuo sequence (scipy.stats.qmc.Sobol, scramble=False)",
          "[sweep][sampling]") {
  // Reference points: scipy 1.10.1, Sobol(d=12, scramble=False).random(64), times 64 (exact).
  const Points p = sobol(64, 12, 0);
  auto scaled = [&](std::size_t i) {
    std::vector<int> row;
    for (const double v : p[i]) row.push_back(static_cast<int>(std::lround(v * 64.0)));
    return row;
  };
  CHECK(scaled(0) == std::vector<int>(12, 0));
  CHECK(scaled(1) == std::vector<int>(12, 32));
  CHECK(scaled(7) == std::vector<int>{8, 40, 24, 8, 8, 24, 40, 40, 40, 56, 40, 8});
  CHECK(scaled(13) == std::vector<int>{52, 44, 52, 4, 28, 60, 36, 36, 36, 28, 52, 60});
  CHECK(scaled(31) == std::vector<int>{2, 34, 58, 62, 62, 50, 22, 34, 10, 38, 2, 22});
  CHECK(scaled(50) == std::vector<int>{53, 31, 35, 25, 43, 53, 1, 45, 17, 57, 47, 23});
  CHECK(scaled(63) == std::vector<int>{1, 51, 23, 29, 55, 9, 37, 9, 53, 37, 27, 43});
}

TEST_CASE("a seeded Sobol digital shift is reproducible and keeps one point per 1/n interval",
          "[sweep][sampling]") {
  const Points a = sobol(16, 4, 42);
  CHECK(sobol(16, 4, 42) == a);
  CHECK(sobol(16, 4, 43) != a);
  CHECK(a != sobol(16, 4, 0));
  for (std::size_t d = 0; d < 4; ++d) {
    std::set<int> cells;
    for (const auto& point : a) cells.insert(static_cast<int>(point[d] * 16.0));
    CHECK(cells.size() == 16);  // the (0, m, s)-net property survives the shift
  }
  CHECK_THROWS_AS(sobol(4, kSobolMaxDimensions + 1, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Studies and the runner

TEST_CASE("a one-discipline grid gives the values of the same points run one by one",
          "[sweep][study]") {
  const auto dir = temp_dir();
  const json study_json = wing_study(
      {{{"name", "wing.area_ratio"}, {"values", {0.8, 1.0, 1.3}}},
       {{"name", "/front_aspect_ratio"}, {"linspace", {{"from", 5}, {"to", 8}, {"count", 4}}}}});
  const Study study = read_study(registry(), write_study(dir, "grid.json", study_json));
  REQUIRE(study.case_count == 12);
  const auto cases = all_cases(study);
  // The JSON pointer was resolved to the input's name.
  CHECK(study.inputs[1].names == std::vector<std::string>{"wing.front_aspect_ratio"});
  const auto results = run_all(study, 2);
  REQUIRE(results.size() == 12);

  const Problem single =
      assemble_single(*registry().find("wing_placement"),
                      ConfigDocument::load(source("configs/eval/wing_placement.json")));
  for (const auto& r : results) {
    std::vector<double> values = single.start;
    set_parameter(single, values, "wing.area_ratio", cases[r.index][0]);
    set_parameter(single, values, "wing.front_aspect_ratio", cases[r.index][1]);
    single.model->run(values);
    CHECK(r.status == "evaluated");
    CHECK(r.outputs[0] == values[single.model->variable("wing.cm_alpha_aft_cg_per_rad").start]);
    CHECK(r.outputs[1] == values[single.model->variable("wing.neutral_point_x_m").start]);
  }
  // The design point (S_rear/S_fwd = 1, AR_fwd = 6.8 is not on this grid; AR 6 and 7 are): the
  // Fig 6 trend, more negative C_m_alpha with a larger rear wing.
  CHECK(results[8].outputs[0] < results[4].outputs[0]);
}

TEST_CASE("a converge grid gives the values of the same designs converged one by one",
          "[sweep][study]") {
  const auto dir = temp_dir();
  json study_json = converge_study(1);
  study_json["design"] = {{"type", "grid"}};
  study_json["inputs"] = {{{"name", "wing.area_ratio"}, {"values", {0.9, 1.0}}}};
  const Study study = read_study(registry(), write_study(dir, "converge.json", study_json));
  const auto results = run_all(study, 1);
  REQUIRE(results.size() == 2);
  const auto cases = all_cases(study);

  const Problem problem = assemble_problem(registry(), ConfigDocument::load(wigeon_base()));
  for (const auto& r : results) {
    std::vector<double> values = problem.start;
    set_parameter(problem, values, "wing.area_ratio", cases[r.index][0]);
    const RunResult run = converge(problem, values);
    CHECK(r.status == "converged");
    CHECK(r.iterations == run.solve.iterations);
    CHECK(r.outputs[0] == run.values[problem.model->variable("mass.mtom_kg").start]);
    REQUIRE(r.margins.size() == run.constraints.size());
    for (std::size_t c = 0; c < r.margins.size(); ++c) {
      CHECK(same(r.margins[c], run.constraints[c].margin));
      CHECK(study.constraints[c] == run.constraints[c].name);
    }
  }
  // The base design (area ratio 1) is the Wigeon, which holds every constraint
  // (configs/wigeon.json converges with every constraint satisfied).
  for (const int h : results[1].holds) CHECK(h == 1);
}

TEST_CASE("\"without\" leaves a discipline out: the same cases as a base config without it",
          "[sweep][study]") {
  const auto dir = temp_dir();
  json study_json = converge_study(3);
  const Study reference = read_study(registry(), write_study(dir, "reference.json", study_json));
  study_json["base_config"] = source("configs/wigeon.json");
  study_json["without"] = {"cruise_control"};
  const Study without = read_study(registry(), write_study(dir, "without.json", study_json));
  CHECK_FALSE(without.problem->model->find("control.heading_closed_loop_damping"));
  const auto expected = run_all(reference, 1);
  const auto got = run_all(without, 1);
  REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK(got[i].status == "converged");
    CHECK(got[i].outputs == expected[i].outputs);
  }

  struct Bad {
    json without;
    std::string pointer;
    std::string message;
  };
  const std::vector<Bad> cases = {
      {{"cruise_contrl"}, "/without/0", "did you mean \"cruise_control\""},
      {{1}, "/without/0", "expected a discipline name"},
      {json::array(), "/without", ""},
  };
  for (const auto& bad : cases) {
    study_json["without"] = bad.without;
    INFO(bad.without.dump());
    CHECK_THROWS_WITH(read_study(registry(), write_study(dir, "bad.json", study_json)),
                      Catch::Contains(bad.pointer) && Catch::Contains(bad.message));
  }
  // A section the base config lacks is out already (a study runs on any base: --base-config);
  // a one-discipline study is refused by name.
  study_json["base_config"] = wigeon_base();
  study_json["without"] = {"cruise_control"};
  CHECK_NOTHROW(read_study(registry(), write_study(dir, "bad.json", study_json)));
  json one = wing_study({{{"name", "wing.area_ratio"}, {"values", {1.0}}}});
  one["without"] = {"cruise_control"};
  CHECK_THROWS_WITH(read_study(registry(), write_study(dir, "bad.json", one)),
                    Catch::Contains("/without") && Catch::Contains("one discipline"));
}

TEST_CASE("results do not depend on the thread count, values and order alike", "[sweep][study]") {
  const auto dir = temp_dir();
  const Study study = read_study(registry(), write_study(dir, "lhs.json", converge_study(24)));
  const auto one = run_all(study, 1);
  const auto two = run_all(study, 2);
  const auto four = run_all(study, 4);
  REQUIRE(one.size() == 24);
  REQUIRE(two.size() == 24);
  REQUIRE(four.size() == 24);
  for (std::size_t i = 0; i < one.size(); ++i) {
    for (const auto* other : {&two, &four}) {
      const CaseResult& r = (*other)[i];
      CHECK(r.index == one[i].index);
      CHECK(r.hash == one[i].hash);
      CHECK(r.status == one[i].status);
      CHECK(r.iterations == one[i].iterations);
      for (std::size_t k = 0; k < r.outputs.size(); ++k)
        CHECK(same(r.outputs[k], one[i].outputs[k]));
      for (std::size_t k = 0; k < r.margins.size(); ++k)
        CHECK(same(r.margins[k], one[i].margins[k]));
    }
  }
}

TEST_CASE("tied inputs take one value, and fixed values apply to every case", "[sweep][study]") {
  // The Fig 26 study itself: x_cg swept with cg.hover_x_fwd_m = cg.hover_x_aft_m, thrust held
  // fixed.
  const Study study = read_study(registry(), source("configs/studies/fig26_acai_cg.json"));
  REQUIRE(study.inputs[0].names ==
          std::vector<std::string>{"cg.hover_x_fwd_m", "cg.hover_x_aft_m"});
  REQUIRE(study.outputs[0].column == "hover.acai_nominal");
  const auto results = run_all(study, 2);
  const auto cases = all_cases(study);
  const auto x = [&](std::size_t i) { return cases[i][0]; };
  // Both tied inputs are recorded with the swept value.
  CHECK(results[3].inputs == std::vector<double>{x(3), x(3)});
  // The ACAI is symmetric about the middle of the rotor lines (0.5 and 6.1 m, paper IV): the
  // rotor layout is symmetric fore and aft. Relative 1e-9: only round-off differs.
  const std::size_t n = results.size();
  for (std::size_t i = 0; i < n / 2; ++i) {
    CHECK(std::abs(x(i) + x(n - 1 - i) - 6.6) < 1e-12);
    CHECK(results[i].outputs[0] ==
          Approx(results[n - 1 - i].outputs[0]).epsilon(1e-9).margin(1e-9));
  }
  // Best controllability with the CG midway between the wings (paper IV on Fig 26).
  const auto best =
      std::max_element(results.begin(), results.end(),
                       [](const auto& a, const auto& b) { return a.outputs[0] < b.outputs[0]; });
  CHECK(std::abs(x(best->index) - 3.3) < 0.6);
}

TEST_CASE("the Wigeon ACAI at x_cg = 2.604 m and k_mu = 0.1 from the Fig 27 study",
          "[sweep][study]") {
  const Study study = read_study(registry(), source("configs/studies/fig27_acai_k_mu.json"));
  const auto results = run_all(study, 2);
  const auto cases = all_cases(study);
  for (const auto& r : results) {
    if (std::abs(cases[r.index][0] - 0.1) < 1e-12) {
      // wigeon.md section 2: ACAI about 714 at x_cg = 2.604 m (the paper's 350.0 does not
      // reproduce). 0.1 %: the reference gives the value to three digits.
      CHECK(r.outputs[0] == Approx(714.0).epsilon(1e-3));
    }
    if (cases[r.index][0] == 0.0) {
      CHECK(r.outputs[0] <= 0.0);  // paper IV: uncontrollable at k_mu = 0
    }
  }
}

TEST_CASE("progress lines: a bar on a terminal, plain text otherwise", "[sweep][progress]") {
  Progress p{.done = 120,
             .total = 400,
             .skipped = 20,
             .failed = 2,
             .elapsed_s = 1.0,
             .rate_per_s = 100.0,
             .finished = false};
  const std::string bar = progress_text(p, true);
  CHECK_THAT(bar, Catch::Contains("[#########---------------------] 120/400 (30%)"));
  CHECK_THAT(bar, Catch::Contains("100 cases/s, 0:03 left, 2 failed"));
  CHECK(progress_text(p, false) == "sweep: 120/400 cases (30%), 100 cases/s, 3 s left, 2 failed");
  p.rate_per_s = 0.0;  // nothing finished yet in this run
  CHECK_THAT(progress_text(p, true), Catch::Contains("--:-- left"));
  CHECK_THAT(progress_text(p, false), Catch::Contains("time left unknown"));
  p.done = 400;
  p.finished = true;
  CHECK_THAT(progress_text(p, false), Catch::Contains("done in 1 s"));
}

TEST_CASE("class 4: grid sizes are counted with overflow checks and refused over 10^8",
          "[sweep][class4]") {
  // Issue 21: 2^64 cases became "0 cases", exit 0; 10^10 cases was bad_alloc.
  const auto dir = temp_dir();
  const auto grid = [](long count, int inputs) {
    const std::vector<std::string> names = {"wing.area_ratio", "wing.front_aspect_ratio",
                                            "wing.rear_aspect_ratio", "wing.front_taper"};
    json list = json::array();
    for (int i = 0; i < inputs; ++i) {
      list.push_back(
          {{"name", names[i]}, {"linspace", {{"from", 0.5}, {"to", 0.9}, {"count", count}}}});
    }
    return wing_study(list);
  };
  struct Size {
    json study;
    std::string count;
  };
  for (const auto& [study, count] :
       {Size{grid(65536, 4),
             "more than 18446744073709551615 cases (65536 x 65536 x 65536 x "
             "65536 levels)"},
        Size{grid(100000, 2), "10000000000 cases (100000 x 100000 levels)"},
        Size{grid(10001, 2), "100020001 cases"}}) {
    const auto path = write_study(dir, "huge.json", study);
    const auto db = dir / "huge.sqlite";
    const auto result = run_sweep_captured(path.string() + " --db " + db.string());
    INFO(result.err);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Catch::Contains("/inputs: the grid has " + count) &&
                               Catch::Contains("at most 100000000"));
    CHECK_FALSE(fs::exists(db));
  }
  // The documented maximum itself is accepted, and reading it builds no case list: 10^8 cases
  // would be about 60 GB as a list of vectors.
  const Study largest = make_study(registry(), grid(10000, 2), dir / "largest.json");
  CHECK(largest.case_count == 100'000'000);
  CaseCursor cursor(largest);
  std::uint64_t index = 1;
  std::vector<double> values;
  REQUIRE(cursor.next(index, values));
  CHECK(index == 0);
  CHECK(values == std::vector<double>{0.5, 0.5});
  REQUIRE(cursor.next(index, values));
  CHECK(index == 1);
  CHECK(values[0] == 0.5);  // the first input varies slowest
  CHECK(values[1] > 0.5);
}

TEST_CASE("class 4: the lazy generators give the eager designs bit for bit", "[sweep][class4]") {
  // FNV-1a over every coordinate's bits, from the list-building generators as they were before
  // the lazy ones (main at feb0918, compiled on its own): the case order, and so the case hashes
  // and the database rows, of existing studies do not change.
  const auto fingerprint = [](const Points& points) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const auto& point : points) {
      for (const double d : point) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &d, sizeof bits);
        for (int k = 0; k < 8; ++k) {
          h ^= (bits >> (8 * k)) & 255U;
          h *= 1099511628211ULL;
        }
      }
    }
    return h;
  };
  CHECK(fingerprint(latin_hypercube(1000, 3, 7)) == 0xa488f39c1ba48e9bULL);
  CHECK(fingerprint(latin_hypercube(37, 5, 0)) == 0x80c78b23a36f0205ULL);
  CHECK(fingerprint(latin_hypercube(1, 2, 3)) == 0x8473eec28ed32108ULL);
  CHECK(fingerprint(sobol(1000, 12, 42)) == 0xfa1080e6e9d16914ULL);
  CHECK(fingerprint(sobol(777, 3, 0)) == 0x49576acb0f0c3938ULL);
  CHECK(fingerprint(full_factorial({{1, 2, 3}, {4, 5}, {6, 7, 8, 9}})) == 0xd0d9906648404723ULL);
  // A study's cursor gives the scaled points of the same designs.
  const auto dir = temp_dir();
  for (const char* type : {"latin_hypercube", "sobol"}) {
    INFO(type);
    const Study study = make_study(
        registry(),
        wing_study({{{"name", "wing.area_ratio"}, {"lower", 0.8}, {"upper", 1.2}},
                    {{"name", "wing.front_aspect_ratio"}, {"lower", 5.0}, {"upper", 8.0}}},
                   {{"type", type}, {"samples", 300}, {"seed", 11}}),
        dir / "sampled.json");
    const Points unit =
        std::string(type) == "sobol" ? sobol(300, 2, 11) : latin_hypercube(300, 2, 11);
    CHECK(all_cases(study) == scale(unit, {0.8, 5.0}, {1.2, 8.0}));
  }
}

TEST_CASE("A case hash is FNV-1a of the case's text form, as the databases recorded it",
          "[sweep][hash]") {
  // case_hash no longer builds "NAME=BITS;..." or formats numbers; the keys of databases recorded
  // before must stay valid. The pinned key is case 0 of configs/studies/fig26_acai_cg.json as the
  // engine of beab204 (snprintf of each value's bits) recorded it.
  Study study;
  StudyInput input;
  input.names = {"cg.hover_x_fwd_m", "cg.hover_x_aft_m"};
  study.inputs.push_back(input);
  CHECK(case_hash(study, 0, {0.5}) == "2b4e6508f10baba7");
  std::uint64_t bits = 0;
  const double value = 0.50112;
  std::memcpy(&bits, &value, sizeof bits);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(bits));
  const std::string text =
      std::string("cg.hover_x_fwd_m=") + hex + ";cg.hover_x_aft_m=" + hex + ";";
  CHECK(case_hash(study, 1, {value}) == hash_text(text));
  CHECK(case_hash(study, 1, {value}) == "6cae6c5b404fd8fb");
  study.hash_by_index = true;
  CHECK(case_hash(study, 42, {value}) == hash_text("case=42;" + text));
}
