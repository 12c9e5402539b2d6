"""simspace.Atmosphere over numpy arrays."""

import numpy as np
import pytest

import simspace


def test_us76_at_sea_level_has_the_standard_values():
    air = simspace.Atmosphere("us76")(np.array([0.0]))
    # U.S. Standard Atmosphere 1976, Table I: sea-level values to their printed digits.
    assert air["temperature"][0] == pytest.approx(288.15, abs=1e-9)
    assert air["pressure"][0] == pytest.approx(101325.0, rel=1e-9)
    assert air["density"][0] == pytest.approx(1.2250, rel=1e-4)


def test_an_array_gives_arrays_of_its_shape_equal_to_single_evaluations():
    us76 = simspace.Atmosphere("us76")
    h = np.linspace(0.0, 120e3, 12).reshape(3, 4)
    air = us76(h)
    assert air["density"].shape == (3, 4)
    assert np.all(np.diff(air["density"].ravel()) < 0)  # density falls with altitude
    for (i, j), alt in np.ndenumerate(h):
        assert air["pressure"][i, j] == us76(np.array([alt]))["pressure"][0]


def test_an_altitude_outside_the_model_is_a_value_error():
    with pytest.raises(ValueError, match="us76"):
        simspace.Atmosphere("us76")(np.array([0.0, 2.0e6]))


def test_an_unknown_model_is_an_input_error():
    with pytest.raises(simspace.InputError) as e:
        simspace.Atmosphere("martian")
    assert e.value.key == "atmosphere"
