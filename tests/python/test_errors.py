"""Each documented exception, with its message; bad input never crashes the interpreter."""

import json

import numpy as np
import pytest

import tandem
from conftest import ROOT


def test_input_error_out_of_range_carries_pointer_value_range(wigeon_fast_dict):
    config = json.loads(json.dumps(wigeon_fast_dict))
    config["wing_placement"]["area_ratio"] = -1.0
    with pytest.raises(tandem.InputError) as error:
        tandem.converge(config)
    e = error.value
    assert e.pointer == "/wing_placement/area_ratio"
    assert e.value == -1.0
    assert e.range is not None and e.range.startswith(("(", "["))
    assert str(e) == f"/wing_placement/area_ratio: {e.message}"
    assert e.message.startswith("value -1 is outside the allowed range ")
    assert isinstance(e, ValueError) and isinstance(e, tandem.TandemError)


def test_input_error_in_problem_converge(wigeon_fast):
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.converge({"wing.area_ratio": -1.0})
    e = error.value
    assert e.pointer == "/wing_placement/area_ratio" and e.value == -1.0 and e.range
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.converge({"wing.area_ratio": float("nan")})
    assert error.value.message.startswith("value NaN is not a finite number")
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.converge({"wing.area_rati": 1.0})
    assert str(error.value) == 'unknown input "wing.area_rati"; did you mean "wing.area_ratio"?'
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.converge({"mass.mtom_kg": 2000.0})
    assert str(error.value) == '"mass.mtom_kg" is not an input of the model: mass computes it'
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.converge({"/wing_placement/nothing": 1.0})
    assert str(error.value) == "/wing_placement/nothing: no input of the model has this config pointer"
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.converge({"wing.area_ratio": "big"})
    assert str(error.value) == '"wing.area_ratio": expected a number or a sequence of numbers'


def test_input_error_in_evaluate_many_names_the_row(wigeon_fast):
    x = np.array([[1.0, 6.8], [1.0, -2.0]])
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.evaluate_many(x, ["wing.area_ratio", "wing.front_aspect_ratio"])
    assert error.value.pointer == "/wing_placement/front_aspect_ratio"
    assert error.value.message.startswith("row 1, wing.front_aspect_ratio: value -2 is outside the allowed range")
    assert error.value.value == -2.0
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.evaluate_many(np.ones((3, 3)), ["wing.area_ratio", "wing.front_aspect_ratio"])
    assert str(error.value) == "inputs: expected an array of shape (n, 2), one column per input, got shape (3, 3)"
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.evaluate_many([1.0], ["wing.area_ratio"], ["mass.mtom"])
    assert str(error.value).startswith('unknown variable "mass.mtom"; did you mean')
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.evaluate_many([1.0], ["wing.area_ratio"], constraints=["wing.static"])
    assert str(error.value).startswith('unknown constraint "wing.static"')
    with pytest.raises(tandem.InputError) as error:
        wigeon_fast.evaluate_many([1.0], ["wing.area_ratio"], jobs=0)
    assert str(error.value) == "jobs: the thread count must be in [1, 1024], got 0"


def test_input_error_of_the_config_reader(tmp_path):
    with pytest.raises(tandem.InputError) as error:
        tandem.converge(tmp_path / "missing.json")
    assert "cannot open config file" in str(error.value)
    broken = tmp_path / "broken.json"
    broken.write_text('{"name": "x",}')
    with pytest.raises(tandem.InputError) as error:
        tandem.converge(broken)
    assert "line 1" in str(error.value)
    with pytest.raises(tandem.InputError) as error:
        tandem.converge({"flight_conditions": {}})
    assert 'did you mean "flight_condition"' in str(error.value)
    with pytest.raises(tandem.InputError) as error:
        tandem.converge({"flight_condition": {"altitude_m": float("nan")}})
    assert "line 1" in str(error.value) or "NaN" in str(error.value)
    with pytest.raises(TypeError):
        tandem.converge(42)


def test_input_error_of_commands(tmp_path):
    with pytest.raises(tandem.InputError) as error:
        tandem.evaluate("wing_placment", {})
    assert str(error.value).startswith('unknown discipline "wing_placment"; did you mean "wing_placement"?')
    with pytest.raises(tandem.InputError) as error:
        tandem.optimize(ROOT / "configs/wigeon.json")
    assert error.value.pointer == "/optimization"
    assert "needs an \"optimization\" section" in error.value.message
    with pytest.raises(tandem.InputError) as error:
        tandem.sweep(ROOT / "configs/studies/fig06_cm_alpha_map.json", jobs=0, db=tmp_path / "x.sqlite")
    assert str(error.value) == "-j: the thread count must be in [1, 1024], got 0"
    with pytest.raises(tandem.InputError):
        tandem.sweep(ROOT / "configs/studies/fig06_cm_alpha_map.json", progress="loud")
    with pytest.raises(tandem.InputError):
        tandem.set_log_level("loud")


def test_analysis_error_carries_the_status(wigeon_fast_dict):
    config = dict(wigeon_fast_dict, solver=dict(wigeon_fast_dict["solver"], max_iterations=1))
    result = tandem.converge(config)
    assert result.status == "max_iterations"
    with pytest.raises(tandem.AnalysisError) as error:
        result.raise_for_status()
    e = error.value
    assert (e.status, e.iterations) == ("max_iterations", 1)
    assert isinstance(e, RuntimeError) and isinstance(e, tandem.TandemError)
    assert str(e).startswith("wigeon: max_iterations after 1 iteration(s)")


def test_exceptions_pickle():
    import pickle

    e = pickle.loads(pickle.dumps(tandem.InputError("value 2 is outside the allowed range [0, 1]", "/a/b")))
    assert (e.pointer, e.value, e.range) == ("/a/b", 2.0, "[0, 1]")
    a = pickle.loads(pickle.dumps(tandem.AnalysisError("m", "stalled", "mass", 7)))
    assert (a.status, a.component, a.iterations) == ("stalled", "mass", 7)
