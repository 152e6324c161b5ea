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


def _z_spec(eta, eps):
    """SPEC section 2: Z(η, ε) = 1 + (1 + ε) η g2(η), g2 = (1 - 7η/16)/(1 - η)², written out here."""
    return 1.0 + (1.0 + eps) * eta * (1.0 - 7.0 * eta / 16.0) / (1.0 - eta) ** 2


@pytest.mark.parametrize("eps", [1.0, 0.9])
def test_eos_sound_speed_is_the_isentropic_derivative_of_p(eps):
    # c² of `eos` = (∂p/∂ρ)_s of p = ρ e Z(η1 ρ) at η = 0.3: a Z² → Z slip keeps the dilute limit but not this.
    # First law de = T ds + (p/ρ²) dρ: along an isentrope de/dρ = p/ρ². A central difference of p along
    # the tangent e(ρ ± h) = e ± (p/ρ²) h is O(h²) accurate (the e'' h²/2 terms are equal on both sides and
    # cancel); h = 1e-4 ρ gives a relative error ~1e-8, so rtol 1e-6.
    eta1, rho, e = 0.2, 1.5, 0.7  # η = 0.3, T = e = 0.7 (T/T1 = 1.4)

    def p(r, en):
        return r * en * _z_spec(eta1 * r, eps)

    h = 1e-4 * rho
    de = p(rho, e) / rho**2 * h
    c2_fd = (p(rho + h, e + de) - p(rho - h, e - de)) / (2 * h)
    assert float(c.sound_speed(e / c.T1, rho, eta1, eps=eps, kind="eos")) ** 2 == pytest.approx(c2_fd, rel=1e-6)
    assert float(c.sound_speed_eos(e, 0.3, eps)) ** 2 == pytest.approx(c2_fd, rel=1e-6)


def test_paper_sound_speed_hand_value():
    # SPEC's printed formula at T/T1 = 1, η = 0.3: c² = 1 + 1/0.7² + 0.6/0.7 (the (1-η)^-1 of the last term,
    # not (1-η)^-2); it is also the isentropic exponent 1 + ηZ'/Z + Z of the Helfand Z = (1-η)^-2.
    expected = np.sqrt(1.0 + 1.0 / 0.49 + 0.6 / 0.7)
    assert float(c.sound_speed(1.0, 0.3 / 0.012, 0.012, kind="paper")) == pytest.approx(expected, rel=1e-12)
    eta = np.array([0.05, 0.3, 0.6])
    zh, dzh = (1 - eta) ** -2, 2 * (1 - eta) ** -3
    np.testing.assert_allclose(c.sound_speed_paper(c.T1, eta) ** 2, 1 + eta * dzh / zh + zh, rtol=1e-12)


def test_cooling_rate_hand_value_and_scalings():
    # dT/dt = -(4/(d√π)) (1-ε²) T^{3/2} η g2(η) F (SPEC section 2, ζ*/ρ), by hand at two points, and its
    # T^{3/2} and (1-ε²) scalings (the function has no Python caller but is part of the package).
    g2_03 = (1 - 7 * 0.3 / 16) / 0.7**2
    d, eta = 0.0390285, 0.3
    # u* = 0: every collision dissipates (F = 1). T = 2, ε = 0.9.
    hand = -(4 / (d * np.sqrt(np.pi))) * (1 - 0.81) * 2.0**1.5 * eta * g2_03
    assert float(c.cooling_rate(2.0, eta, 0.9, 0.0, d)) == pytest.approx(hand, rel=1e-12)
    # u* = 10 at T = 25 (T/T1 = 50): F = e^{-1}(1 + 1), s = u*²/(4T) = 1.
    hand = -(4 / (d * np.sqrt(np.pi))) * (1 - 0.9025) * 25.0**1.5 * eta * g2_03 * 2 * np.exp(-1.0)
    assert float(c.cooling_rate(25.0, eta, 0.95, 10.0, d)) == pytest.approx(hand, rel=1e-12)
    # Scalings at u* = 0: T → 4T multiplies the rate by 4^{3/2} = 8; ε = 0.5 vs 0.9 by 0.75/0.19.
    T = np.array([0.1, 1.0, 30.0])
    np.testing.assert_allclose(c.cooling_rate(4 * T, eta, 0.9, 0.0, d) / c.cooling_rate(T, eta, 0.9, 0.0, d),
                               8.0, rtol=1e-12)
    assert float(c.cooling_rate(1.0, eta, 0.5, 0.0, d) / c.cooling_rate(1.0, eta, 0.9, 0.0, d)) == pytest.approx(
        0.75 / 0.19, rel=1e-12)
    assert float(c.cooling_rate(0.0, eta, 0.9, 0.0, d)) == 0.0


# Enskog transport, written independently of analysis.closures: the d-dimensional first-Sonine
# Enskog coefficients of elastic hard spheres (Garzó & Dufty 1999 at α = 1, c* = 0) in units of the
# dilute values, with φ the packing fraction and χ the contact value,
#   μ/μ0 = [1 + 2^d φχ/(d+2)]²/χ + (d/(d+2)) μ_b/μ0,   μ_b/μ0 = 2^{2d+2} φ²χ / (π(d+2)),
#   κ/κ0 = [1 + 3·2^{d-1} φχ/(d+2)]²/χ + 2^{2d+2} (d-1) φ²χ / (π(d+2)²),
# and the dilute Chapman–Enskog values μ0 = ((d+2)/8) Γ(d/2) π^{-(d-1)/2} σ^{1-d} √(mT),
# κ0 = d(d+2)/(2(d-1)) μ0/m (k_B = 1).
def _enskog_d(d, phi, chi):
    mu_b = 2 ** (2 * d + 2) * phi**2 * chi / (np.pi * (d + 2))
    mu = (1 + 2**d * phi * chi / (d + 2)) ** 2 / chi + d / (d + 2) * mu_b
    kappa = (1 + 3 * 2 ** (d - 1) * phi * chi / (d + 2)) ** 2 / chi + 2 ** (2 * d + 2) * (d - 1) * phi**2 * chi / (
        np.pi * (d + 2) ** 2)
    return mu, mu_b, kappa


def _dilute_d(d, sigma, T, m=1.0):
    from math import gamma
    mu0 = (d + 2) / 8 * gamma(d / 2) * np.pi ** (-(d - 1) / 2) * sigma ** (1 - d) * np.sqrt(m * T)
    return mu0, d * (d + 2) / (2 * (d - 1)) * mu0 / m


def test_enskog_general_d_reproduces_chapman_cowling_spheres():
    # The d-dimensional form at d = 3 is Chapman & Cowling's dense-sphere result in y = bρχ = 4φχ:
    # μ/μ0 = (bρ/y)[1 + 4y/5 + (4/25)(1 + 12/π) y²], κ/κ0 = (bρ/y)[1 + 6y/5 + (9/25)(1 + 32/(9π)) y²],
    # and the dilute μ0 = (5/(16σ²)) √(mT/π), κ0 = (15/4) μ0/m.
    for phi, chi in [(0.1, 1.3), (0.3, 2.5)]:
        y = 4 * phi * chi
        mu, _, kappa = _enskog_d(3, phi, chi)
        assert mu == pytest.approx((1 + 0.8 * y + 4 / 25 * (1 + 12 / np.pi) * y**2) / chi, rel=1e-12)
        assert kappa == pytest.approx((1 + 1.2 * y + 9 / 25 * (1 + 32 / (9 * np.pi)) * y**2) / chi, rel=1e-12)
    mu0, k0 = _dilute_d(3, 0.7, 2.0)
    assert mu0 == pytest.approx(5 / (16 * 0.7**2) * np.sqrt(2.0 / np.pi), rel=1e-12)
    assert k0 == pytest.approx(15 / 4 * mu0, rel=1e-12)


# (T, η) → (μ, μ_b, κ) in code units at η1 = 0.012, from _enskog_d(2, ...) and _dilute_d(2, ...);
# tests/common/test_closures.cpp checks the C++ closures against the same table.
ENSKOG_TABLE = [
    ((0.5, 0.012), (0.512493901985, 0.000380805071557, 2.07442611447)),
    ((0.5, 0.1), (0.554841351688, 0.0306356149399, 2.42261837892)),
    ((3.0, 0.3), (2.15910403972, 1.01427809233, 10.1156105125)),
    ((50.0, 0.4), (12.9254568033, 9.51506158134, 59.680641194)),
]


def test_enskog_table_from_the_independent_formulas():
    eta1 = 0.012
    for (T, eta), expected in ENSKOG_TABLE:
        # μ0 per disk in units m, λ1, u_rms1, converted to code units by dividing by n1 (ρ1 = m n1).
        mu0, k0 = _dilute_d(2, c.diameter(eta1), T)
        scale = np.array([mu0, mu0, k0]) / c.number_density(eta1)
        ref = scale * np.array(_enskog_d(2, eta, c.g2(eta)))
        np.testing.assert_allclose(ref, expected, rtol=2e-10)
        np.testing.assert_allclose(c.enskog_transport(T, eta, eta1), ref, rtol=1e-13)


def test_enskog_dilute_limit_is_chapman_enskog_for_disks():
    # η → 0: μ → μ0 = (1/(2d)) √(mT/π), κ → κ0 = (2/d) √(T/(πm)) = 4 μ0 (per disk; divided by n1 in
    # code units), μ_b → 0; at T1 and η1 = 0.012, μ0 = √(2π) g2(η1) √(T1/π)/2 = g2(η1)/2.
    eta1, T = 0.012, 0.5
    d, n1 = c.diameter(eta1), c.number_density(eta1)
    mu, mu_b, kappa = c.enskog_transport(T, 1e-12, eta1)
    assert mu == pytest.approx(np.sqrt(T / np.pi) / (2 * d) / n1, rel=1e-10)
    assert kappa == pytest.approx(2 / d * np.sqrt(T / np.pi) / n1, rel=1e-10)
    assert mu == pytest.approx(c.g2(eta1) / 2, rel=1e-10)
    assert mu_b < 1e-20
    # kinematic viscosity ν = μ/ρ of the initial gas, about half a mean free path times u_rms1
    assert 0.4 < mu < 0.6
