"""Every result of the module equals the CLI's for the same config, to the last bit: the JSON
text (shortest round-trip numbers, so equal text is equal bits), the dict, and what it prints."""

import json

import pytest

import tandem
from conftest import ROOT, load, run_cli

CONFIGS = ["configs/wigeon.json", "configs/vahana.json", "configs/wigeon_published.json",
           "configs/wigeon_design_code.json", "configs/wigeon_optimize.json"]


@pytest.mark.parametrize("config", CONFIGS)
def test_converge_equals_cli(config, tmp_path):
    output = tmp_path / "result.json"
    code, printed, _ = run_cli("converge", config, "-o", output)
    cli = output.read_text()
    result = tandem.converge(ROOT / config)
    assert result.json == cli
    assert result.to_dict() == json.loads(cli)
    assert result.summary() == printed
    # The properties are the document's values.
    document = json.loads(cli)
    assert result.status == document["status"]
    assert result.iterations == document["iterations"]
    assert result.config_hash == document["config_hash"]
    assert result.all_constraints_hold == document["all_constraints_hold"]
    assert {0: True, 4: False}.get(code) == result.all_constraints_hold
    for c, d in zip(result.constraints, document["constraints"]):
        assert (c.name, c.value, c.margin, c.holds) == (d["name"], d["value"], d["margin"], d["holds"])
    for name, value in document["outputs"].items():
        got = result.outputs[name]
        if isinstance(value, list):
            assert [None if x != x else float(x) for x in got] == value
        elif value is not None:
            assert got == value


def test_converge_from_a_dict_equals_the_file(tmp_path):
    output = tmp_path / "result.json"
    run_cli("converge", "configs/wigeon.json", "-o", output)
    assert tandem.converge(load("wigeon.json")).json == output.read_text()


def test_summary_all_equals_cli():
    _, printed, _ = run_cli("converge", "configs/vahana.json", "--all")
    assert tandem.converge(ROOT / "configs/vahana.json").summary(all=True) == printed


def test_not_converged_equals_cli(tmp_path, wigeon_fast_dict):
    config = dict(wigeon_fast_dict, solver=dict(wigeon_fast_dict["solver"], max_iterations=2))
    path = tmp_path / "two_passes.json"
    path.write_text(json.dumps(config))
    output = tmp_path / "result.json"
    code, printed, _ = run_cli("converge", path, "-o", output)
    assert code == 3
    result = tandem.converge(path)
    assert result.status == "max_iterations" and not result.converged
    assert result.json == output.read_text()
    assert result.summary() == printed
    with pytest.raises(tandem.AnalysisError) as error:
        result.raise_for_status()
    assert error.value.status == "max_iterations"
    assert error.value.iterations == 2
    assert "max_iterations after 2 iteration(s)" in str(error.value)


def test_warm_start_equals_cli(tmp_path, fast_config_file):
    previous = tmp_path / "previous.json"
    run_cli("converge", "configs/wigeon_published.json", "-o", previous)
    output = tmp_path / "result.json"
    run_cli("converge", fast_config_file, "--warm-start", previous, "-o", output)
    cli = output.read_text()
    assert tandem.converge(fast_config_file, warm_start=previous).json == cli
    assert tandem.converge(fast_config_file, warm_start=json.loads(previous.read_text())).json == cli
    warm = tandem.converge(ROOT / "configs/wigeon_published.json")
    assert tandem.converge(fast_config_file, warm_start=warm).json == cli


def _discipline_of(stem):
    names = sorted((d["name"] for d in tandem.disciplines()), key=len, reverse=True)
    return next(n for n in names if stem.startswith(n))


@pytest.mark.parametrize("path", sorted((ROOT / "configs/eval").glob("*.json")), ids=lambda p: p.stem)
def test_evaluate_equals_cli(path):
    discipline = _discipline_of(path.stem)
    code, printed, _ = run_cli("eval", discipline, path)
    result = tandem.evaluate(discipline, path)
    assert result.json == printed
    assert result.exit_code == code
    assert result.status == json.loads(printed)["status"]
    # A dict of the same inputs gives the same document.
    assert tandem.evaluate(discipline, json.loads(path.read_text())).json == printed


def test_describe_equals_cli_list(monkeypatch):
    monkeypatch.chdir(ROOT)
    _, printed, _ = run_cli("list")
    description = tandem.describe()
    assert description.text == printed
    assert [d["name"] for d in description.disciplines] == [d["name"] for d in tandem.disciplines()]
    _, printed, _ = run_cli("list", "configs/vahana.json")
    description = tandem.describe("configs/vahana.json")
    assert description.text == printed
    assert description["cruise_control"]["not_assessed"]
    assert description["wing_placement"]["in_config"]


def test_optimize_equals_cli(tmp_path):
    output = tmp_path / "optimum.json"
    code, printed, _ = run_cli("optimize", "configs/wigeon_optimize.json", "-o", output)
    result = tandem.optimize(ROOT / "configs/wigeon_optimize.json")
    assert result.json == output.read_text()
    assert result.exit_code == code
    assert result.summary == printed
    assert result.design == {v["name"]: v["value"] for v in json.loads(output.read_text())["design_variables"]}
