"""Loading a mission, setting and reading its keys, and bad input as simspace.InputError."""

import math

import pytest

import simspace


def test_a_mission_loads_and_its_keys_read_in_si(slv3):
    m = simspace.Mission.load(slv3)
    assert m.file == str(slv3)
    azimuth = m.get("launch.azimuth")
    assert 0.0 < azimuth < 2.0 * math.pi  # radians: the file writes degrees


def test_a_key_set_from_text_or_si_reads_back_in_si(slv3):
    m = simspace.Mission.load(slv3)
    m.set("launch.azimuth", "140 deg")
    assert m.get("launch.azimuth") == 140.0 * math.pi / 180.0
    m.set("launch.azimuth", 2.5)
    assert m.get("launch.azimuth") == 2.5


def test_a_quantity_of_another_dimension_is_an_input_error_naming_the_key(slv3):
    m = simspace.Mission.load(slv3)
    before = m.get("launch.azimuth")
    with pytest.raises(simspace.InputError) as e:
        m.set("launch.azimuth", "140 kg")
    assert e.value.key == "launch.azimuth"
    assert e.value.file == str(slv3)
    assert "angle" in str(e.value)
    assert m.get("launch.azimuth") == before  # the mission is left as it was


def test_an_unknown_key_in_a_file_raises_with_file_line_and_key(slv3, tmp_path):
    text = slv3.read_text().replace("\nlaunch:\n", "\nlaunch:\n  azimuht: 135 deg\n", 1)
    (tmp_path / "vehicle.yaml").write_text((slv3.parent / "vehicle.yaml").read_text())
    (tmp_path / "population.csv").write_text((slv3.parent / "population.csv").read_text())
    bad = tmp_path / "mission.yaml"
    bad.write_text(text)
    with pytest.raises(simspace.InputError) as e:
        simspace.Mission.load(bad)
    line = text.splitlines().index("  azimuht: 135 deg") + 1
    assert e.value.file == str(bad)
    assert e.value.line == line
    assert e.value.key == "launch.azimuht"
    assert isinstance(e.value, ValueError)


def test_a_key_that_is_no_number_is_an_input_error(slv3):
    m = simspace.Mission.load(slv3)
    with pytest.raises(simspace.InputError) as e:
        m.get("launch")
    assert e.value.key == "launch"
