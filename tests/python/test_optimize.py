"""simspace.optimize: a trajectory NLP solved from Python as `simspace optimize` solves it."""

import json

import simspace


def test_a_problem_converges_and_writes_the_outputs_of_the_program(tmp_path):
    from conftest import SOURCE_DIR
    problem = SOURCE_DIR / "examples" / "optimize" / "flat_earth_linear_tangent.yaml"
    r = simspace.optimize(problem, tmp_path / "out")
    assert r.converged, r.message
    written = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert r.summary["design_variables"] == written["design_variables"]
    assert set(r.values) == {v["name"] for v in written["design_variables"]}
    assert r.history and r.history[-1]["max_violation"] <= 1.0
    assert (tmp_path / "out" / "history.csv").exists()


def test_a_problem_with_a_bad_key_is_an_input_error(tmp_path):
    bad = tmp_path / "p.yaml"
    bad.write_text("mision: m.yaml\n")
    try:
        simspace.optimize(bad, tmp_path / "out")
    except simspace.InputError as e:
        assert e.file == str(bad)
    else:
        raise AssertionError("no InputError")
