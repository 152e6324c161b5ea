"""Kinetic-theory closures of smooth hard disks (SPEC section 2), a numpy mirror of engines/common/closures.hpp.

Code units: lengths in λ1, speeds in u_rms1, m = 1, so T1 = ½ and T/T1 = 2T. Packing fraction η = η1 ρ/ρ1.

* g2(η) = (1 - 7η/16)/(1 - η)²  (Torquato 1995; the paper's product is a misprint for this quotient)
* Z_H(η) = (1 + η²/8)/(1 - η)² = 1 + 2η g2  (Henderson), Z(η, ε) = 1 + (1 + ε) η g2
* F(T, u*) = e^{-s}(1 + s), s = u*²/(4T): the dissipating fraction of collisions (sign corrected)
* c² = T [Z + η Z' + Z²] (``eos``) and c/u_rms1 = sqrt((T/T1)(1 + (1-η)^-2 + 2η/(1-η))) (``paper``)
All functions take numpy arrays or xarray objects and broadcast.
"""
from __future__ import annotations

import numpy as np

T1 = 0.5  # initial temperature in code units (m = u_rms1 = 1)
CLOSE_HEX_PACKING = 0.9069


def g2(eta):
    """Pair correlation at contact of hard disks, g2(η) = (1 - 7η/16)/(1 - η)²."""
    return (1.0 - 7.0 * eta / 16.0) / (1.0 - eta) ** 2


def z_henderson(eta):
    """Henderson's hard-disk compressibility Z_H(η) = (1 + η²/8)/(1 - η)²."""
    return (1.0 + eta**2 / 8.0) / (1.0 - eta) ** 2


def z_granular(eta, eps):
    """Granular compressibility Z(η, ε) = 1 + (1 + ε) η g2(η); ε = 1 gives Z_H."""
    return 1.0 + (1.0 + eps) * eta * g2(eta)


def dz_granular_deta(eta, eps):
    """dZ/dη of z_granular."""
    a = 1.0 - eta
    d_eta_g2 = ((1.0 - 7.0 * eta / 8.0) * a + 2.0 * eta * (1.0 - 7.0 * eta / 16.0)) / a**3
    return (1.0 + eps) * d_eta_g2


def diameter(eta1):
    """Disk diameter d/λ1 from λ1 = 1/(√(2π) d g2(η1) n1) and η1 = n1 π d²/4."""
    return 4.0 * np.sqrt(2.0 * np.pi) * g2(eta1) * eta1 / np.pi


def number_density(eta1):
    """Initial number density n1 λ1²."""
    return 1.0 / (np.sqrt(2.0 * np.pi) * diameter(eta1) * g2(eta1))


def pressure_unit(eta1):
    """p1 = n1 T1 Z_H(η1), the elastic equilibrium pressure of the initial state (SPEC section 1)."""
    return number_density(eta1) * T1 * z_henderson(eta1)


def threshold_fraction(T, ustar):
    """Fraction of dissipation carried by collisions with g_n > u* in a 2D Maxwellian at T (code units)."""
    T = np.asarray(T, dtype=float)
    if ustar <= 0.0:
        return np.ones_like(T)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = ustar**2 / (4.0 * T)
        f = np.exp(-s) * (1.0 + s)
    return np.where(T > 0.0, f, 0.0)


def cooling_rate(T, eta, eps, ustar, d):
    """dT/dt = ζ*/ρ = -(4/(d√π)) (1 - ε²) T^{3/2} η g2(η) F(T, u*) (code units)."""
    T = np.asarray(T, dtype=float)
    k = 4.0 / (d * np.sqrt(np.pi)) * (1.0 - eps**2) * eta * g2(eta)
    return np.where(T > 0.0, -k * np.clip(T, 0.0, None) ** 1.5 * threshold_fraction(T, ustar), 0.0)


def sound_speed_eos(T, eta, eps):
    """Sound speed consistent with p = ρ T Z(η, ε), e = T: c = sqrt(T [Z + η Z' + Z²]) (T in code units)."""
    z = z_granular(eta, eps)
    return np.sqrt(T * (z + eta * dz_granular_deta(eta, eps) + z * z))


def sound_speed_paper(T, eta):
    """Sound speed as printed in the paper: c/u_rms1 = sqrt((T/T1)(1 + (1-η)^-2 + 2η(1-η)^-1))."""
    a = 1.0 - eta
    return np.sqrt(T / T1 * (1.0 + 1.0 / a**2 + 2.0 * eta / a))


def sound_speed(T_over_T1, density, eta1, eps=1.0, kind="eos"):
    """Sound speed in u_rms1 from the fields the engines write (T/T1, ρ/ρ1).

    ``kind="eos"`` uses Z(η, ε) (pass ε = 1, the elastic Z_H, for MD fields measured on the real gas);
    ``kind="paper"`` the formula as printed.
    """
    eta = eta1 * density
    T = T1 * T_over_T1
    if kind == "eos":
        return sound_speed_eos(T, eta, eps)
    if kind == "paper":
        return sound_speed_paper(T, eta)
    raise ValueError(f"sound speed kind must be 'eos' or 'paper', not {kind!r}")


def enskog_transport(T, eta, eta1):
    """Enskog transport coefficients (μ, μ_b, κ) of smooth elastic hard disks in code units (SPEC section 10).

    Gass (1971), J. Chem. Phys. 54, 1898; Garzó & Dufty (1999), Phys. Rev. E 59, 5895, at d = 2, α = 1
    (first Sonine approximation), χ = g2(η):
    μ = μ0 [1/χ + 2η + (1 + 8/π) η² χ], μ_b = (16/π) μ0 η² χ, κ = κ0 [1/χ + 3η + (9/4 + 4/π) η² χ],
    μ0 = (1/(2d)) √(mT/π), κ0 = (2/d) √(T/(πm)) = 4 μ0/m. In code units (ρ1 = m n1) μ0 = √(T/π)/(2 d n1)
    with d, n1 of η1, and 1/(d n1) = √(2π) g2(η1). A mirror of engines/common/closures.hpp.
    """
    T = np.asarray(T, dtype=float)
    mu0 = 0.5 * np.sqrt(2.0 * np.pi) * g2(eta1) * np.sqrt(T / np.pi)
    chi = g2(eta)
    e2chi = eta**2 * chi
    mu = mu0 * (1.0 / chi + 2.0 * eta + (1.0 + 8.0 / np.pi) * e2chi)
    mu_b = mu0 * (16.0 / np.pi) * e2chi
    kappa = 4.0 * mu0 * (1.0 / chi + 3.0 * eta + (9.0 / 4.0 + 4.0 / np.pi) * e2chi)
    return mu, mu_b, kappa
