"""simspace.design: `simspace design` from Python, its progress lines passed to a callback."""

import json
import shutil

import simspace


def test_a_small_design_meets_its_requirements_and_reports_each_level(tmp_path):
    from conftest import SOURCE_DIR
    base = SOURCE_DIR / "tests" / "corpus" / "base"
    for name in ("design.yaml", "design_mission.yaml"):
        shutil.copy(base / name, tmp_path / name)
    lines = []
    summary = simspace.design(tmp_path / "design.yaml", tmp_path / "out", progress=lines.append)
    assert summary["met"], summary["message"]
    written = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary == written
    assert [r["level"] for r in summary["levels"]][:2] == ["1", "2"]
    assert any(line.startswith("level 1") for line in lines)
    assert any(line.startswith("level 3 cycle 1 trajectory") for line in lines)
    assert (tmp_path / "out" / "vehicle.yaml").exists()


def test_reversed_bounds_are_an_input_error_naming_the_key(tmp_path):
    from conftest import SOURCE_DIR
    base = SOURCE_DIR / "tests" / "corpus" / "base"
    text = (base / "design.yaml").read_text().replace("lower: 3 deg, upper: 9 deg",
                                                       "lower: 9 deg, upper: 3 deg")
    (tmp_path / "design.yaml").write_text(text)
    shutil.copy(base / "design_mission.yaml", tmp_path / "design_mission.yaml")
    try:
        simspace.design(tmp_path / "design.yaml", tmp_path / "out")
    except simspace.InputError as e:
        assert e.file == str(tmp_path / "design.yaml")
        assert "reversed" in e.message
    else:
        raise AssertionError("no InputError")
