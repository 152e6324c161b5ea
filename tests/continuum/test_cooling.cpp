// Homogeneous cooling of the granular gas through the full engine (closed box, Strang-split
// source): Haff's law for u* = 0, T = T0/(1 + t/t0)², t0 = 4/((1 - ε²) ν0), with the Enskog
// collision frequency ν0 = 2√π n d g2(η) √T0 (= 1 per λ1/u_rms1 at η1, T1); and for u* > 0 an
// independent adaptive Dormand–Prince RK45 integration of dT/dt = ζ*/ρ (SPEC section 2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "closures.hpp"
#include "simulation.hpp"

using namespace granular::euler;

namespace {

Simulation closed_box(double eta1, double eps, double ustar, double rho, double T) {
  Options o;
  o.eos = EosKind::granular;
  o.granular = {eta1, eps};
  o.cooling = {true, eta1, eps, ustar, granular::diameter(eta1), 0.0};
  Boundaries bc;
  bc.x_lo = bc.x_hi = bc.y_lo = bc.y_hi = Bc::reflective;
  Simulation s(Grid::make(2, 4, 4, 1.0, 1.0), o, bc);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) s.set_primitive(i, j, {rho, 0.0, 0.0, o.granular.pressure(rho, T)});
  s.initialise();
  return s;
}

// dT/dt = -(4/(d√π))(1-ε²) η g2(η) T^{3/2} e^{-s}(1+s), s = u*²/(4T), by Dormand–Prince 5(4).
double reference_temperature(double T0, double t_end, double eta, double eps, double ustar, double d) {
  const double g2 = (1 - 7 * eta / 16) / ((1 - eta) * (1 - eta));
  const double k = 4 / (d * std::sqrt(std::numbers::pi)) * (1 - eps * eps) * eta * g2;
  auto f = [&](double T) {
    const double s = ustar * ustar / (4 * T);
    return -k * T * std::sqrt(T) * std::exp(-s) * (1 + s);
  };
  static const double c[7] = {0, 1. / 5, 3. / 10, 4. / 5, 8. / 9, 1, 1};
  static const double a[7][6] = {{},
                                 {1. / 5},
                                 {3. / 40, 9. / 40},
                                 {44. / 45, -56. / 15, 32. / 9},
                                 {19372. / 6561, -25360. / 2187, 64448. / 6561, -212. / 729},
                                 {9017. / 3168, -355. / 33, 46732. / 5247, 49. / 176, -5103. / 18656},
                                 {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84}};
  static const double b5[7] = {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84, 0};
  static const double b4[7] = {5179. / 57600, 0, 7571. / 16695, 393. / 640, -92097. / 339200, 187. / 2100, 1. / 40};
  (void)c;
  double t = 0, T = T0, h = 1e-4;
  while (t < t_end) {
    h = std::min(h, t_end - t);
    double kk[7];
    for (int st = 0; st < 7; ++st) {
      double y = T;
      for (int m = 0; m < st; ++m) y += h * a[st][m] * kk[m];
      kk[st] = f(y);
    }
    double y5 = T, y4 = T;
    for (int st = 0; st < 7; ++st) {
      y5 += h * b5[st] * kk[st];
      y4 += h * b4[st] * kk[st];
    }
    const double err = std::fabs(y5 - y4) / (1e-13 + 1e-11 * std::fabs(T));
    if (err <= 1.0) {
      t += h;
      T = y5;
    }
    h *= std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
  }
  return T;
}

}  // namespace

TEST(Cooling, HaffLawPurelyInelastic) {
  const double eta1 = 0.012, eps = 0.9, T0 = granular::kT1;
  Simulation s = closed_box(eta1, eps, 0.0, 1.0, T0);
  const double d = granular::diameter(eta1), n = granular::number_density(eta1);
  const double nu0 = 2 * std::sqrt(std::numbers::pi) * n * d * granular::g2(eta1) * std::sqrt(T0);
  EXPECT_NEAR(nu0, 1.0, 1e-12);  // one collision per disk per λ1/u_rms1 (SPEC section 1)
  const double t0 = 4.0 / ((1 - eps * eps) * nu0);
  double worst = 0.0;
  for (double t : {1.0, 5.0, 20.0, 60.0, 200.0}) {
    s.advance_to(t);
    const double haff = T0 / ((1 + t / t0) * (1 + t / t0));
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) worst = std::max(worst, std::fabs(s.temperature(i, j) / haff - 1));
    EXPECT_NEAR(s.primitive(1, 2).u, 0.0, 1e-14);
  }
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(s.temperature(0, 0), 0.1 * T0);  // it did cool, by more than 10x
}

TEST(Cooling, ThresholdMatchesIndependentOde) {
  // Dense and strongly inelastic so the threshold cut-off is crossed within the run.
  const double eta1 = 0.1, eps = 0.8, ustar = 1.0, T0 = 0.5, rho = 1.0;
  Simulation s = closed_box(eta1, eps, ustar, rho, T0);
  const double d = granular::diameter(eta1);
  for (double t : {0.5, 2.0, 10.0, 50.0}) {
    s.advance_to(t);
    const double ref = reference_temperature(T0, t, eta1 * rho, eps, ustar, d);
    EXPECT_NEAR(s.temperature(2, 1) / ref, 1.0, 1e-5) << "t = " << t;
  }
  // The threshold stops the cooling: the gas ends far above the purely inelastic Haff value.
  EXPECT_GT(s.temperature(0, 0), 0.05);
}

TEST(Cooling, StepIsPositiveForAnyDt) {
  granular::euler::Cooling c{true, 0.3, 0.5, 10.0, 0.039, 0.0};
  for (double dt : {1e-3, 1.0, 1e3, 1e8}) {
    const double T = c.cool(500.0, 1.0, dt);
    EXPECT_GT(T, 0.0);
    EXPECT_LT(T, 500.0);
    EXPECT_TRUE(std::isfinite(T));
  }
  c.ustar = 0.0;
  EXPECT_GT(c.cool(500.0, 1.0, 1e8), 0.0);
  c.eta_elastic = 0.2;  // η = 0.3 is above the cut-off: no cooling
  EXPECT_EQ(c.cool(500.0, 1.0, 1.0), 500.0);
}

// Cold gas far below the threshold (T1 = 1/2 at u* = 10: e^{-50}) cools by less than round-off over any
// time: the temperature comes back exactly, also in one call over a whole run (the inflow's gas).
// (1/w² of the unchanged w = T^{-1/2} had given 0.5000000000000001 once the RK4 path was taken.)
TEST(Cooling, ColdGasBelowTheThresholdIsUnchangedExactly) {
  granular::euler::Cooling c{true, 0.012, 0.8, 10.0, granular::diameter(0.012), 0.0};
  for (double rho : {0.7, 1.0, 1.3})
    for (double dt : {1e-3, 1.0, 6.0, 20.0, 1e3}) EXPECT_EQ(c.cool(0.5, rho, dt), 0.5) << rho << " " << dt;
}
