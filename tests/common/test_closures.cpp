// Closures of SPEC section 2 against independently computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "closures.hpp"

using namespace granular;

TEST(Closures, HendersonEquationOfState) {
  // (1 + η²/8)/(1-η)² by hand: η = 0.3 → 1.01125/0.49, η = 0.5 → 1.03125/0.25.
  EXPECT_NEAR(z_henderson(0.3), 2.063776, 5e-7);
  EXPECT_NEAR(z_henderson(0.5), 4.125, 1e-12);
}

TEST(Closures, ContactValueReproducesHenderson) {
  for (double eta : {0.001, 0.012, 0.1, 0.3, 0.5, 0.7, 0.85})
    EXPECT_NEAR(1.0 + 2.0 * eta * g2(eta), z_henderson(eta), 1e-13 * z_henderson(eta)) << eta;
  for (double eta : {0.012, 0.3}) EXPECT_DOUBLE_EQ(z_granular(eta, 1.0), z_henderson(eta));
}

TEST(Closures, PaperUnitsAtEta1) {
  EXPECT_NEAR(g2(0.012), 1.019061, 5e-7);
  EXPECT_NEAR(diameter(0.012), 0.0390285, 5e-7);
  EXPECT_NEAR(number_density(0.012), 10.0306, 5e-5);
  // η1 = n1 π d²/4 closes the loop.
  const double d = diameter(0.012);
  EXPECT_NEAR(number_density(0.012) * M_PI * d * d / 4.0, 0.012, 1e-15);
}

TEST(Closures, ThresholdFraction) {
  // F = e^{-s}(1+s), s = u*²/(2 u_rms²) = u*²/(4T); T = (T/T1)·½.
  EXPECT_NEAR(threshold_fraction(50 * kT1, 10.0), 0.735759, 5e-7);
  EXPECT_NEAR(threshold_fraction(100 * kT1, 10.0), 0.909796, 5e-7);
  EXPECT_NEAR(threshold_fraction(10 * kT1, 10.0), 0.0404, 5e-5);
  EXPECT_NEAR(threshold_fraction(200 * kT1, 10.0), 0.9735, 5e-5);
  EXPECT_EQ(threshold_fraction(1.0, 0.0), 1.0);
}

TEST(Closures, DerivativeOfCompressibility) {
  for (double eps : {0.8, 1.0})
    for (double eta : {0.01, 0.2, 0.6}) {
      const double h = 1e-6;
      const double fd = (z_granular(eta + h, eps) - z_granular(eta - h, eps)) / (2 * h);
      EXPECT_NEAR(dz_granular_deta(eta, eps), fd, 1e-7 * std::abs(fd)) << eta;
    }
}

TEST(Closures, SoundSpeeds) {
  // Dilute limit: c² = 2T (γ = 2), so c = u_rms at T1; the printed formula gives √2 u_rms.
  EXPECT_NEAR(sound_speed_eos(kT1, 1e-12, 0.95), 1.0, 1e-10);
  EXPECT_NEAR(sound_speed_paper(kT1, 1e-12), std::sqrt(2.0), 1e-10);
  // Thermodynamic consistency: c² = (∂p/∂ρ)_e + (p/ρ²)(∂p/∂e)_ρ for p = ρ e Z(η), η ∝ ρ.
  const double eta1 = 0.012, eps = 0.9, rho = 7.0, e = 3.0, h = 1e-6;
  auto p = [&](double r, double en) { return r * en * z_granular(eta1 * r, eps); };
  const double dp_drho = (p(rho + h, e) - p(rho - h, e)) / (2 * h);
  const double dp_de = (p(rho, e + h) - p(rho, e - h)) / (2 * h);
  const double c2 = dp_drho + p(rho, e) / (rho * rho) * dp_de;
  EXPECT_NEAR(sound_speed_eos(e, eta1 * rho, eps), std::sqrt(c2), 1e-7);
}

TEST(Closures, CoolingIsHaffRate) {
  // ζ/ρ = -(1-ε²) ν T / 2 with the Enskog rate ν = 2 n d g2 √(π T): at η1, T1 ν = 1 by the units.
  const double eta = 0.012, eps = 0.9, d = diameter(eta);
  EXPECT_NEAR(cooling_rate(kT1, eta, eps, 0.0, d), -(1 - eps * eps) * 1.0 * kT1 / 2.0, 1e-12);
  EXPECT_LT(cooling_rate(kT1, eta, eps, 10.0, d), 0.0);
  EXPECT_EQ(cooling_rate(kT1, eta, 1.0, 0.0, d), 0.0);
}

// Enskog transport (SPEC section 10) at η1 = 0.012 in code units, against the table that
// tests/python/test_analysis_closures.py computes from the d-dimensional Enskog formulas (checked there
// against Chapman & Cowling's spheres at d = 3): the C++ closures and their Python mirror agree.
TEST(Closures, EnskogTransportAgainstIndependentTable) {
  struct Row { double T, eta, mu, mu_b, kappa; };
  for (const Row& r : {Row{0.5, 0.012, 0.512493901985, 0.000380805071557, 2.07442611447},
                       Row{0.5, 0.1, 0.554841351688, 0.0306356149399, 2.42261837892},
                       Row{3.0, 0.3, 2.15910403972, 1.01427809233, 10.1156105125},
                       Row{50.0, 0.4, 12.9254568033, 9.51506158134, 59.680641194}}) {
    const Transport t = enskog_transport(r.T, r.eta, 0.012);
    EXPECT_NEAR(t.shear, r.mu, 2e-10 * r.mu) << r.eta;
    EXPECT_NEAR(t.bulk, r.mu_b, 2e-10 * r.mu_b) << r.eta;
    EXPECT_NEAR(t.conductivity, r.kappa, 2e-10 * r.kappa) << r.eta;
  }
}

TEST(Closures, EnskogDiluteLimitIsChapmanEnskogForDisks) {
  // μ0 = (1/(2d)) √(mT/π), κ0 = (2/d) √(T/(πm)) per disk; code units divide by n1 (ρ1 = m n1).
  const double eta1 = 0.012, d = diameter(eta1), n1 = number_density(eta1);
  for (double T : {0.5, 7.0}) {
    const Transport t = enskog_transport(T, 1e-12, eta1);
    EXPECT_NEAR(t.shear, std::sqrt(T / M_PI) / (2 * d) / n1, 1e-10 * t.shear);
    EXPECT_NEAR(t.conductivity, 2 / d * std::sqrt(T / M_PI) / n1, 1e-10 * t.conductivity);
    EXPECT_LT(t.bulk, 1e-20);
  }
}
