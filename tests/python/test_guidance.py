"""The explicit guidance from Python: keys addressed by phase name, a guided flight to the
orbit they set, its losses and cut-off events in the summary."""

import pytest

import simspace
from conftest import SOURCE_DIR

GUIDED = SOURCE_DIR / "examples" / "delta2" / "mission_guided.yaml"
#: The issue's figure for a guided orbit: 1 km in perigee and apogee, 0.01 deg.
ORBIT_TOL_M = 1000.0


def test_keys_by_phase_name_set_the_guided_orbit():
    m = simspace.Mission.load(GUIDED)
    # Raise the apogee first: a perigee above the apogee is refused as set.
    for phase in ("stage2_burn1", "stage2_burn2"):
        m.set(f"phases[{phase}].guidance.explicit.target.apogee_altitude", "650 km")
    m.set("phases[stage2_burn2].guidance.explicit.target.perigee_altitude", "650 km")
    assert m.get("phases[stage2_burn2].guidance.explicit.target.perigee_altitude") == 650e3
    r = m.run(dof=3)
    orbit = r.summary["final_orbit"]
    assert orbit["perigee_altitude_m"] == pytest.approx(650e3, abs=ORBIT_TOL_M)
    assert orbit["apogee_altitude_m"] == pytest.approx(650e3, abs=ORBIT_TOL_M)
    assert orbit["inclination_deg"] == pytest.approx(35.0, abs=0.01)
    kinds = [e["kind"] for e in r.summary["events"]]
    assert kinds.count("guidance_cutoff") == 2
    assert "phase_event" in kinds  # the fairing on its heat-flux limit
    assert r.summary["velocity_losses"]["total"]["gravity_m_s"] > 1000.0


def test_an_unknown_phase_name_is_an_input_error_listing_the_names():
    m = simspace.Mission.load(GUIDED)
    with pytest.raises(simspace.InputError) as e:
        m.set("phases[stage3_burn].guidance.explicit.target.apogee_altitude", "650 km")
    assert "stage2_burn1" in str(e.value)
