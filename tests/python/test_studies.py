"""tandem.sweep runs a study exactly as the CLI does: the same database, timing aside; the
reader gives it as a DataFrame; evaluate_many of the same designs gives the same numbers."""

import numpy as np
import pytest

import tandem
from conftest import ROOT, run_cli

TIMING = ["seconds", "recorded_at"]
RUN_METADATA = {"created_at", "last_run_started_at", "last_run_finished_at"}


def compare_databases(a, b):
    fa, fb = tandem.read_study(a), tandem.read_study(b)
    assert list(fa.columns) == list(fb.columns)
    left, right = fa.drop(columns=TIMING), fb.drop(columns=TIMING)
    assert left.equals(right)
    ma, mb = tandem.read_study_metadata(a), tandem.read_study_metadata(b)
    assert {k: v for k, v in ma.items() if k not in RUN_METADATA} == \
           {k: v for k, v in mb.items() if k not in RUN_METADATA}
    return fa


@pytest.mark.parametrize("study", ["fig06_cm_alpha_map", "wigeon_lhs"])
def test_sweep_equals_cli(study, tmp_path):
    path = ROOT / "configs/studies" / f"{study}.json"
    cli_db, module_db = tmp_path / "cli.sqlite", tmp_path / "module.sqlite"
    run_cli("sweep", path, "-j", 2, "--db", cli_db, "--progress", "none", check_codes=(0,))
    result = tandem.sweep(path, jobs=2, db=module_db)
    assert result.exit_code == 0
    assert result.database == str(module_db)
    assert f"database: {module_db}" in result.report
    frame = compare_databases(cli_db, module_db)
    assert len(frame) == int(result.metadata()["case_count"])
    # Run again: everything is recorded, nothing runs, the database is unchanged.
    again = tandem.sweep(path, jobs=1, db=module_db)
    assert "0 run now" in again.report
    assert again.frame().drop(columns=TIMING).equals(frame.drop(columns=TIMING))


def test_sweep_default_database_and_csv(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    study = tmp_path / "map.json"
    text = (ROOT / "configs/studies/fig06_cm_alpha_map.json").read_text()
    study.write_text(text.replace('"../eval/wing_placement.json"',
                                  '"' + str(ROOT / "configs/eval/wing_placement.json") + '"')
                         .replace('"count": 41', '"count": 5'))
    result = tandem.sweep(study, jobs=1, csv=tmp_path / "cases.csv")
    assert result.database == "fig06_cm_alpha_map.sqlite"
    assert (tmp_path / "fig06_cm_alpha_map.sqlite").exists()
    assert len(result.frame()) == 25
    assert (tmp_path / "cases.csv").read_text().count("\n") == 26


def test_sweep_cases_equal_evaluate_many(tmp_path, wigeon_fast):
    """The LHS study's designs, converged through Problem.evaluate_many, give the database's values."""
    path = ROOT / "configs/studies/wigeon_lhs.json"
    frame = tandem.sweep(path, jobs=2, db=tmp_path / "lhs.sqlite").frame()
    inputs = ["wing.area_ratio", "wing.front_aspect_ratio", "wing.total_area_m2"]
    outputs = ["mass.mtom_kg", "cg.x_aft_m", "wing.static_margin", "trim.lift_to_drag"]
    batch = wigeon_fast.evaluate_many(frame[inputs].to_numpy(), inputs, outputs, jobs=2)
    assert list(batch.status) == list(frame["status"])
    assert batch.outputs.tobytes() == frame[outputs].to_numpy().tobytes()
    margins = [c for c in frame.columns if c.startswith("margin:")]
    names = [c[len("margin:"):] for c in margins]
    columns = [batch.constraint_names.index(n) for n in names]
    np.testing.assert_array_equal(batch.margins[:, columns], frame[margins].to_numpy())
