"""Problem: assembled once, reused; evaluate_many on 1 and 2 threads; the vector callable."""

import json

import numpy as np
import pytest

import tandem

AREA = "wing.area_ratio"
ASPECT = "wing.front_aspect_ratio"


def without_hash(document):
    return {k: v for k, v in document.items() if k != "config_hash"}


def modified(config, section_key_values):
    config = json.loads(json.dumps(config))
    for section, key, value in section_key_values:
        config[section][key] = value
    return config


def test_reuse_equals_fresh_converges(wigeon_fast, wigeon_fast_dict):
    first = wigeon_fast.converge()
    assert first.json == tandem.converge(wigeon_fast_dict).json
    for area, aspect in [(1.1, 7.5), (0.85, 6.0), (1.0, 6.8)]:
        reused = wigeon_fast.converge({AREA: area, ASPECT: aspect})
        fresh = tandem.converge(modified(wigeon_fast_dict, [("wing_placement", "area_ratio", area),
                                                             ("wing_placement", "front_aspect_ratio", aspect)]))
        assert without_hash(reused.to_dict()) == without_hash(fresh.to_dict())
        assert reused.outputs[AREA] == area
    # Nothing is left behind between calls: the first design again is the first result.
    assert wigeon_fast.converge().json == first.json
    # An input by its config pointer is the same input.
    by_pointer = wigeon_fast.converge({"/wing_placement/area_ratio": 1.1, ASPECT: 7.5})
    assert by_pointer.json == wigeon_fast.converge({AREA: 1.1, ASPECT: 7.5}).json


def test_result_is_lazy_and_complete(wigeon_fast):
    result = wigeon_fast.converge()
    assert result.converged and result.status == "converged"
    assert result.iterations == len(result.residual_history)
    mtom = result.outputs["mass.mtom_kg"]
    assert isinstance(mtom, float) and 2000 < mtom < 3000
    vectors = [name for name, value in result.outputs.items() if isinstance(value, np.ndarray)]
    assert vectors, "the Wigeon has vector outputs (the loading diagram)"
    assert len(result.outputs) == len(result.outputs.keys()) == len(wigeon_fast.variables)
    assert result.value(vectors[0] + "[0]") == result.outputs[vectors[0]][0]
    c = result.constraint("wing.static_stability")
    assert c.bounds == (c.lower, c.upper) and c.variable == "wing.static_margin"
    assert list(result.margins) == [c.margin for c in result.constraints]
    assert [c.name for c in result.constraints] == wigeon_fast.constraint_names
    assert "mass.mtom_kg" in result.outputs and "nothing" not in result.outputs
    with pytest.raises(KeyError):
        result.outputs["nothing"]


def test_vector_input(wigeon_fast):
    info = [wigeon_fast.info(n) for n in wigeon_fast.inputs]
    vector = next((i for i in info if i["size"] > 1), None)
    if vector is None:
        pytest.skip("no vector input in this config")
    start = np.asarray(vector["start"])
    same = wigeon_fast.converge({vector["name"]: start})
    assert same.json == wigeon_fast.converge().json


def test_evaluate_many_one_and_two_jobs(wigeon_fast):
    rng = np.random.default_rng(7)
    x = np.column_stack([rng.uniform(0.7, 1.3, 24), rng.uniform(5.0, 9.0, 24)])
    outputs = ["mass.mtom_kg", "wing.static_margin", "cg.x_aft_m"]
    one = wigeon_fast.evaluate_many(x, [AREA, ASPECT], outputs, jobs=1)
    two = wigeon_fast.evaluate_many(x, [AREA, ASPECT], outputs, jobs=2)
    for name in ["inputs", "outputs", "margins", "holds", "iterations", "status"]:
        a, b = getattr(one, name), getattr(two, name)
        assert a.tobytes() == b.tobytes(), name  # bit for bit, NaNs included
    assert one.outputs.shape == (24, 3) and one.margins.shape == (24, len(wigeon_fast.constraint_names))
    # Each row is the design's own converge.
    for i in [0, 5, 23]:
        result = wigeon_fast.converge({AREA: x[i, 0], ASPECT: x[i, 1]})
        assert one.status[i] == result.status
        assert [result.outputs[n] for n in outputs] == list(one.outputs[i])
        assert list(result.margins) == list(one.margins[i])
    frame = one.to_frame()
    assert list(frame.columns[:4]) == [AREA, ASPECT, "status", "iterations"]
    assert frame["margin:wing.static_stability"].tolist() == list(one.margins[:, one.constraint_names.index("wing.static_stability")])


def test_evaluate_many_chooses_constraints_and_elements(wigeon_fast):
    result = wigeon_fast.converge()
    vector = next(n for n, v in result.outputs.items() if isinstance(v, np.ndarray))
    batch = wigeon_fast.evaluate_many([1.0], [AREA], [vector + "[1]"], ["wing.static_stability"])
    assert batch.outputs[0, 0] == result.outputs[vector][1]
    assert batch.margins[0, 0] == result.constraint("wing.static_stability").margin
    assert batch.constraint_names == ["wing.static_stability"]


def test_vector_function(wigeon_fast):
    f = wigeon_fast.function([AREA, ASPECT], ["wing.cruise_induced_drag_coefficient"],
                             ["wing.static_stability", "wing.pitch_controllability"])
    assert f.input_names == [AREA, ASPECT]
    assert f.size_in == 2 and f.size_out == 3
    assert list(f.x0) == [1.0, 6.8]
    assert np.all(f.lower <= f.x0) and np.all(f.x0 <= f.upper)
    y = f(np.array([1.1, 7.0]))
    result = wigeon_fast.converge({AREA: 1.1, ASPECT: 7.0})
    assert list(y) == [result.outputs["wing.cruise_induced_drag_coefficient"],
                       result.constraint("wing.static_stability").margin,
                       result.constraint("wing.pitch_controllability").margin]
    assert f.result([1.1, 7.0]).json == result.json


def test_vector_function_failure(wigeon_fast_dict):
    problem = tandem.Problem(dict(wigeon_fast_dict, solver=dict(wigeon_fast_dict["solver"], max_iterations=2)))
    raising = problem.function([AREA], ["mass.mtom_kg"])
    with pytest.raises(tandem.AnalysisError) as error:
        raising([1.0])
    assert error.value.status == "max_iterations"
    assert "did not converge (max_iterations after 2 iteration(s))" in str(error.value)
    quiet = problem.function([AREA], ["mass.mtom_kg"], on_failure="nan")
    assert np.isnan(quiet([1.0])).all()


def test_problem_metadata(wigeon_fast):
    assert wigeon_fast.name == "wigeon"
    assert AREA in wigeon_fast.inputs and "mass.mtom_kg" not in wigeon_fast.inputs
    info = wigeon_fast.info(AREA)
    assert info["pointer"] == "/wing_placement/area_ratio" and info["input"]
    assert info["start"] == 1.0
    assert wigeon_fast.info("mass.mtom_kg")["producer"] == "mass"
    assert wigeon_fast.config["name"] == "wigeon"
    assert "Problem wigeon" in repr(wigeon_fast)
