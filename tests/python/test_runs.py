"""Flights from Python equal the program's to the last digit, as numpy arrays with the
columns of docs/outputs.md."""

import math

import numpy as np
import pytest

import simspace


def flown(slv3, dof, azimuth=None):
    m = simspace.Mission.load(slv3)
    if azimuth is not None:
        m.set("launch.azimuth", azimuth)
    return m.run(dof=dof)


def test_a_6dof_flight_reaches_the_orbit_the_program_writes(slv3, cli_slv3_6dof):
    summary, _, _ = cli_slv3_6dof
    r = flown(slv3, 6)
    assert r.status == "completed"
    assert r.summary["dof"] == 6
    assert r.summary["final_orbit"] == summary["final_orbit"]  # bit for bit
    assert r.summary["final_orbit"]["perigee_altitude_m"] > 100e3
    assert r.summary["events"] == summary["events"]
    assert r.summary["impacts"] == summary["impacts"]


def test_a_3dof_flight_with_a_key_set_equals_the_program_with_set(slv3, cli_slv3_3dof):
    summary, _, _ = cli_slv3_3dof
    r = flown(slv3, 3, "140 deg")
    assert r.summary["dof"] == 3
    assert r.summary["final_orbit"] == summary["final_orbit"]
    assert r.summary["burnouts"] == summary["burnouts"]


def test_the_trajectory_has_the_documented_columns_in_si(slv3, cli_slv3_6dof):
    _, header, rows = cli_slv3_6dof
    tr = flown(slv3, 6).trajectory
    names = [h.split(" [")[0] for h in header]
    assert list(tr.keys()) == names
    assert tr.units["altitude"] == "m" and tr.units["gamma_inertial"] == "rad"
    for column in ("altitude", "v_inertial", "mass", "qbar"):
        assert isinstance(tr[column], np.ndarray) and tr[column].dtype == np.float64
        assert len(tr[column]) == len(rows)
    k = names.index("altitude")
    csv_alt = np.array([float(row[k]) for row in rows])
    # The CSV writes 10 significant digits: equal to that precision.
    np.testing.assert_allclose(tr["altitude"], csv_alt, rtol=1e-9, atol=1e-6)
    k = names.index("gamma_inertial")
    last_gamma_deg = float(rows[-1][k])
    assert tr["gamma_inertial"][-1] == pytest.approx(math.radians(last_gamma_deg), rel=1e-9)
    assert tr["phase"][0] == rows[0][1]


def test_events_carry_their_state_in_si(slv3):
    r = flown(slv3, 3)
    burnouts = [e for e in r.events if e["kind"] == "burnout"]
    assert len(burnouts) == len(r.summary["burnouts"])
    for e, s in zip(burnouts, r.summary["burnouts"]):
        assert e["time"] == s["t_s"]
        assert e["state"]["altitude"] == pytest.approx(s["state"]["altitude_m"], rel=1e-12)


def test_to_pandas_gives_a_frame_of_the_columns(slv3):
    pandas = pytest.importorskip("pandas")
    tr = flown(slv3, 3).trajectory
    frame = tr.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == list(tr.keys())
