"""analysis.closures mirrors engines/common/closures.hpp: same reference values as the C++ tests."""
import numpy as np
import pytest

from analysis import closures as c


def test_reference_values():
    assert c.z_henderson(0.3) == pytest.approx(2.063776, abs=5e-7)
    assert c.g2(0.012) == pytest.approx(1.019061, abs=5e-7)
    assert c.threshold_fraction(50 * c.T1, 10.0) == pytest.approx(0.735759, abs=5e-7)
    assert c.threshold_fraction(10 * c.T1, 10.0) == pytest.approx(0.0404, abs=5e-5)
    assert c.diameter(0.012) == pytest.approx(0.0390285, abs=5e-7)
    assert c.number_density(0.012) == pytest.approx(10.0306, abs=5e-5)


def test_contact_value_gives_henderson_and_derivative_is_consistent():
    eta = np.array([0.001, 0.012, 0.3, 0.7])
    np.testing.assert_allclose(1 + 2 * eta * c.g2(eta), c.z_henderson(eta), rtol=1e-13)
    h = 1e-6
    fd = (c.z_granular(eta + h, 0.9) - c.z_granular(eta - h, 0.9)) / (2 * h)
    np.testing.assert_allclose(c.dz_granular_deta(eta, 0.9), fd, rtol=1e-7)


def test_sound_speeds_dilute_limits():
    # c = u_rms1 at T1 in the dilute limit (γ = 2); the printed formula is √2 above it.
    assert c.sound_speed(1.0, 1e-10, 0.012, kind="eos") == pytest.approx(1.0, abs=1e-9)
    assert c.sound_speed(1.0, 1e-10, 0.012, kind="paper") == pytest.approx(np.sqrt(2.0), abs=1e-9)
    with pytest.raises(ValueError):
        c.sound_speed(1.0, 1.0, 0.012, kind="ideal")
