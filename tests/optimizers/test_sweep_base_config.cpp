// One study for every aircraft (issue 16 item 4): `tandem sweep STUDY --base-config FILE` runs a
// study on the given config instead of its "base_config", the recorded study names the base it
// ran on, and a one-discipline study takes its coupled values from the converged base
// (run.coupled_from "converged"). Bad input names the value: a missing file, a discipline the base
// does not assess, an input or an output the base does not have.
#include "tests/support/sweep_fixtures.hpp"

namespace {

using namespace tandem::testing::sweep_tests;

std::string vahana() { return source("configs/vahana.json"); }

// The battery study of the Vahana, small: three battery positions.
json battery_study() {
  json study = json::parse(
      tandem::testing::read_file(source("configs/studies/vahana_battery_position.json")));
  study.erase("base_config");
  study.erase("database");
  study["inputs"][0]["linspace"]["count"] = 3;
  return study;
}

std::string metadata_of(const fs::path& db, const std::string& key) {
  sqlite3* handle = nullptr;
  REQUIRE(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  REQUIRE(sqlite3_prepare_v2(handle, "SELECT value FROM metadata WHERE key = ?", -1, &statement,
                             nullptr) == SQLITE_OK);
  sqlite3_bind_text(statement, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  std::string value;
  if (sqlite3_step(statement) == SQLITE_ROW) {
    value = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
  }
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  return value;
}

}  // namespace

TEST_CASE("A study runs on the --base-config given, and its hash follows that base",
          "[sweep][base_config]") {
  const auto dir = temp_dir();
  json study = battery_study();
  study["base_config"] = wigeon_base();  // replaced below; a Wigeon has no "battery" item
  const auto path = write_study(dir, "battery.json", study);
  const Study on_vahana = read_study(registry(), path, {.base_config = vahana()});
  CHECK(on_vahana.base_path == fs::path(vahana()));
  CHECK(on_vahana.case_count == 3);
  CHECK(on_vahana.study_json["base_config"] == fs::absolute(vahana()).lexically_normal().string());
  CHECK(on_vahana.inputs[0].names[0] == "mass.items.battery.x_m");

  // The same study on a Vahana whose battery is heavier: another base, another hash.
  json heavier = json::parse(tandem::testing::read_file(vahana()));
  for (auto& item : heavier["mass"]["items"]) {
    if (item["name"] == "battery") item["mass_kg"] = item["mass_kg"].get<double>() + 10.0;
  }
  const auto heavier_path = write_study(dir, "vahana_heavier.json", heavier);
  const Study on_heavier = read_study(registry(), path, {.base_config = heavier_path});
  CHECK(on_heavier.study_hash != on_vahana.study_hash);

  // Through the command line: the metadata names the base actually used; a resume on another
  // base is refused (exit 2, naming --restart), and --restart starts over on it.
  const auto db = dir / "battery.sqlite";
  const std::string base_args = path.string() + " --db " + db.string() + " --base-config ";
  REQUIRE(run_sweep(base_args + vahana()) == 0);
  CHECK(row_count(db) == 3);
  CHECK(metadata_of(db, "base_config") == fs::absolute(vahana()).string());
  CHECK_THAT(metadata_of(db, "study_json"), Catch::Contains("vahana.json"));
  CHECK(metadata_of(db, "study_hash") == on_vahana.study_hash);
  const auto other = run_sweep_captured(base_args + heavier_path.string());
  CHECK(other.exit_code == 2);
  CHECK_THAT(other.err, Catch::Contains("holds the cases of a different study") &&
                            Catch::Contains("--restart"));
  CHECK(run_sweep(base_args + heavier_path.string() + " --restart") == 0);
  CHECK(metadata_of(db, "base_config") == fs::absolute(heavier_path).string());
  // The same base again resumes: nothing is left to run.
  const auto again = run_sweep_captured(base_args + heavier_path.string());
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Catch::Contains("3 recorded before, 0 run now"));

  // Without --db the database is named after the study and the base, so two aircraft do not
  // share one file.
  const auto named = run_sweep_captured(path.string() + " --base-config " + vahana());
  CHECK(named.exit_code == 0);
  CHECK_THAT(named.out, Catch::Contains("battery_vahana.sqlite"));
  fs::remove("battery_vahana.sqlite");
  fs::remove("battery_vahana.sqlite.lock");
}

TEST_CASE("A bad --base-config is refused with exit 2, naming the value", "[sweep][base_config]") {
  const auto dir = temp_dir();
  json study = battery_study();
  const auto path = write_study(dir, "battery.json", study);
  const auto db = (dir / "bad.sqlite").string();
  const std::string args = path.string() + " --db " + db + " --base-config ";

  // No base at all: the study has none and the command line gives none.
  const auto none = run_sweep_captured(path.string() + " --db " + db);
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Catch::Contains("/base_config") && Catch::Contains("--base-config FILE"));

  const auto missing = run_sweep_captured(args + (dir / "no_such_aircraft.json").string());
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err,
             Catch::Contains("--base-config") && Catch::Contains("no_such_aircraft.json"));

  // An input the base does not have: the Vahana has one seat, not the Wigeon's passenger rows.
  study["inputs"][0]["name"] = "mass.items.passenger_1.x_m";
  const auto row_path = write_study(dir, "rows.json", study);
  const auto unknown =
      run_sweep_captured(row_path.string() + " --db " + db + " --base-config " + vahana());
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("/inputs/0/name") &&
                              Catch::Contains("unknown input \"mass.items.passenger_1.x_m\"") &&
                              Catch::Contains("vahana.json") && Catch::Contains("did you mean"));

  // An output of a discipline the base does not assess: the message names what it leaves out.
  study = battery_study();
  study["outputs"] = {"wing.static_margin", "control.pitch_kp_applied"};
  const auto output_path = write_study(dir, "outputs.json", study);
  const auto output =
      run_sweep_captured(output_path.string() + " --db " + db + " --base-config " + vahana());
  CHECK(output.exit_code == 2);
  CHECK_THAT(output.err, Catch::Contains("/outputs/1") &&
                             Catch::Contains("unknown variable \"control.pitch_kp_applied\"") &&
                             Catch::Contains("does not assess cruise_control"));

  // A one-discipline study of a discipline the base does not assess: its reason is quoted.
  const json tuning = {{"run", {{"discipline", "cruise_control"}}},
                       {"design", {{"type", "grid"}}},
                       {"inputs", {{{"name", "x"}, {"values", {1.0}}}}}};
  const auto tuning_path = write_study(dir, "tuning.json", tuning);
  const auto not_assessed =
      run_sweep_captured(tuning_path.string() + " --db " + db + " --base-config " + vahana());
  CHECK(not_assessed.exit_code == 2);
  CHECK_THAT(not_assessed.err, Catch::Contains("/run/discipline") &&
                                   Catch::Contains("does not assess \"cruise_control\"") &&
                                   Catch::Contains("not_assessed"));

  // A whole base that lacks the discipline's section (and does not say why).
  json no_trim = json::parse(tandem::testing::read_file(vahana()));
  no_trim.erase("cruise_control");
  no_trim["not_assessed"].erase("cruise_control");
  const auto no_trim_path = write_study(dir, "vahana_no_tuning_reason.json", no_trim);
  const auto lacking = run_sweep_captured(tuning_path.string() + " --db " + db + " --base-config " +
                                          no_trim_path.string());
  CHECK(lacking.exit_code == 2);
  CHECK_THAT(lacking.err,
             Catch::Contains("/run/discipline") && Catch::Contains("has no \"cruise_control\""));
  CHECK_FALSE(fs::exists(db));  // nothing was written
}

TEST_CASE("A one-discipline study takes its coupled values from the converged base",
          "[sweep][base_config]") {
  const auto dir = temp_dir();
  json study = json::parse(tandem::testing::read_file(source("configs/studies/acai_cg.json")));
  study.erase("base_config");
  study["inputs"][0]["linspace"] = {{"from", 1.5}, {"to", 3.5}, {"count", 5}};
  const auto path = write_study(dir, "acai.json", study);
  const Study on_vahana = read_study(registry(), path, {.base_config = vahana()});
  // The Vahana's converged design: 735 kg, its rotor lines, and its thrust held fixed.
  const json& coupled = on_vahana.base_json["coupled"];
  CHECK(coupled["mass.mtom_kg"].get<double>() == Approx(735.0).epsilon(1e-4));
  CHECK(coupled["wing.front_x_ac_m"].get<double>() == Approx(0.45));
  CHECK(coupled["wing.rear_x_ac_m"].get<double>() == Approx(4.95));
  const auto results = run_all(on_vahana, 2);
  REQUIRE(results.size() == 5);
  std::size_t per_rotor = 0, thrust = 0;
  for (std::size_t i = 0; i < on_vahana.outputs.size(); ++i) {
    const std::string& column = on_vahana.outputs[i].column;
    per_rotor += column.starts_with("hover.single_failure_acai[") ? 1 : 0;
    if (column == "hover.thrust_to_weight") thrust = i;
  }
  CHECK(per_rotor == 8);  // the Vahana's own eight rotors
  REQUIRE(on_vahana.outputs[thrust].column == "hover.thrust_to_weight");
  for (const auto& r : results) {
    CHECK(r.status == "evaluated");
    CHECK(r.outputs[thrust] == Approx(1.7));  // the converged design's, held fixed
  }
  // The Wigeon from the same study file: twelve rotors.
  const Study on_wigeon = read_study(registry(), path, {.base_config = wigeon_base()});
  std::size_t wigeon_rotors = 0;
  for (const auto& output : on_wigeon.outputs) {
    wigeon_rotors += output.column.starts_with("hover.single_failure_acai[") ? 1 : 0;
  }
  CHECK(wigeon_rotors == 12);

  // {"converged": NAME} needs a converged base, and NAME must be a variable of it.
  json bad = study;
  bad["fixed"]["hover.min_thrust_to_weight"] = {{"converged", "hover.thrust_to_weigth"}};
  CHECK_THROWS_WITH(
      read_study(registry(), write_study(dir, "bad.json", bad), {.base_config = vahana()}),
      Catch::Contains("/fixed/hover.min_thrust_to_weight/converged") &&
          Catch::Contains("did you mean \"hover.thrust_to_weight\""));
  // A discipline section is no converged design.
  bad = study;
  bad["run"] = {{"discipline", "wing_placement"}, {"coupled_from", "converged"}};
  bad.erase("fixed");
  bad["inputs"] = {{{"name", "wing.area_ratio"}, {"values", {1.0}}}};
  bad["outputs"] = {"wing.static_margin"};
  CHECK_THROWS_WITH(
      read_study(registry(), write_study(dir, "bad.json", bad),
                 {.base_config = source("configs/eval/wing_placement.json")}),
      Catch::Contains("/run/coupled_from") && Catch::Contains("is a discipline section"));
}

TEST_CASE("\"without\" a discipline the base does not have is no error", "[sweep][base_config]") {
  // The base-agnostic studies leave out the controller tuning; the Vahana does not assess it.
  const auto dir = temp_dir();
  const auto path = write_study(dir, "battery.json", battery_study());
  const Study study = read_study(registry(), path, {.base_config = vahana()});
  CHECK_FALSE(study.base_json.contains("cruise_control"));
  const auto results = run_all(study, 2);
  REQUIRE(results.size() == 3);
  for (const auto& r : results) CHECK(r.status == "converged");
}
