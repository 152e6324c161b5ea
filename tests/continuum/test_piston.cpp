// Piston-frame shocks and conservation: the elastic (ε = 1) granular gas hitting the wall at
// -u_p against the Rankine–Hugoniot solution of the granular EOS (Henderson limit), mass
// conservation to round-off in a closed box, zero mass flux through a reflective wall, and the
// non-physical-state error.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "closures.hpp"
#include "rsolvers/hllc.hpp"
#include "rsolvers/hlle.hpp"
#include "simulation.hpp"

using namespace granular::euler;

namespace {

// Post-shock state of gas (ρ1, e1 = T1, u = -u_p) stopped by a wall, for the EOS `eos`: the shock
// moves at D away from the wall; mass ρ1 (u_p + D) = ρ2 D, momentum p2 = p1 + ρ1 (u_p + D) u_p,
// energy h1 + ½(u_p + D)² = h2 + ½ D². Bisection on ρ2 of p(ρ2, e2) - p2.
struct Hugoniot {
  double rho2, D, p2;
};
Hugoniot rankine_hugoniot(const GranularEos& eos, double up, double T1) {
  const double rho1 = 1.0, p1 = eos.pressure(rho1, T1);
  auto residual = [&](double rho2, Hugoniot* out) {
    const double D = rho1 * up / (rho2 - rho1), w1 = up + D;
    const double p2 = p1 + rho1 * w1 * up;
    const double e2 = T1 + p1 / rho1 - p2 / rho2 + 0.5 * (w1 * w1 - D * D);
    if (out) *out = {rho2, D, p2};
    return eos.pressure(rho2, e2) - p2;
  };
  double lo = 1.0 + 1e-9, hi = 0.9 / eos.eta1;
  const double flo = residual(lo, nullptr);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((residual(mid, nullptr) > 0) == (flo > 0)) lo = mid; else hi = mid;
  }
  Hugoniot h{};
  residual(0.5 * (lo + hi), &h);
  return h;
}

// x where ρ falls through `level`, searched from the far end, linearly interpolated.
double front(const Simulation& s, double level) {
  const Grid& g = s.grid();
  for (int i = g.nx - 2; i >= 0; --i) {
    const double a = s.primitive(i, 0).rho, b = s.primitive(i + 1, 0).rho;
    if (a >= level && b < level) return g.xc(i) + (a - level) / (a - b) * g.dx;
  }
  return 0.0;
}

}  // namespace

TEST(Piston, ElasticShockSpeedMatchesRankineHugoniot) {
  for (double eta1 : {0.012, 0.1}) {
    const double up = 5.0, T1 = 0.5, L = 10.0;
    const int n = 1000;
    Options o;
    o.eos = EosKind::granular;
    o.granular = {eta1, 1.0};  // ε = 1: Z = Z_H
    Boundaries bc;
    bc.x_lo = Bc::reflective;
    bc.x_hi = Bc::inflow;
    bc.inflow = [&](double, double, double, double) { return PrimState{1.0, -up, 0.0, o.granular.pressure(1.0, T1)}; };
    Simulation s(Grid::make(1, n, 1, L / n, 1.0), o, bc);
    for (int i = 0; i < n; ++i) s.set_primitive(i, 0, bc.inflow(0, 0, 0, 0));
    s.initialise();
    const Hugoniot h = rankine_hugoniot(o.granular, up, T1);
    const double level = 0.5 * (1.0 + h.rho2);
    s.advance_to(0.6);
    const double x_a = front(s, level);
    s.advance_to(1.6);
    const double x_b = front(s, level);
    const double D = (x_b - x_a) / 1.0;
    std::printf("eta1 = %.3f: RH rho2 = %.4f D = %.4f, measured D = %.4f, rho behind = %.4f\n", eta1, h.rho2, h.D,
                D, s.primitive(static_cast<int>(0.5 * x_b / (L / n)), 0).rho);
    EXPECT_NEAR(D / h.D, 1.0, 0.01);
    // The compressed state between wall and shock (away from the wall-heating cells).
    EXPECT_NEAR(s.primitive(static_cast<int>(0.5 * x_b / (L / n)), 0).rho / h.rho2, 1.0, 0.01);
    EXPECT_NEAR(std::fabs(s.primitive(static_cast<int>(0.5 * x_b / (L / n)), 0).u), 0.0, 0.02 * up);
  }
}

TEST(Conservation, ClosedBoxMassToRoundOff) {
  Options o;
  o.eos = EosKind::granular;
  o.granular = {0.05, 0.9};
  o.cooling = {true, 0.05, 0.9, 0.5, granular::diameter(0.05), 0.0};
  Boundaries bc;
  bc.x_lo = bc.x_hi = bc.y_lo = bc.y_hi = Bc::reflective;
  const int n = 32;
  Simulation s(Grid::make(2, n, n, 0.5, 0.5), o, bc);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      s.set_primitive(i, j, {1.0 + 0.5 * U(rng), 2.0 * U(rng), 2.0 * U(rng), o.granular.pressure(1.0, 1.0 + 0.5 * U(rng))});
  s.initialise();
  const double m0 = s.total_mass(), e0 = s.total_energy();
  for (int k = 0; k < 300; ++k) s.step(1e9);
  EXPECT_NEAR(s.total_mass() / m0, 1.0, 1e-13);
  EXPECT_LT(s.total_energy(), e0);  // cooling only removes energy
}

TEST(Conservation, ReflectiveWallCarriesNoMass) {
  const GranularEos eos{0.05, 0.95};
  for (double u : {-3.0, -0.1, 0.7, 5.0}) {
    const FaceState l{2.0, -u, 0.3, 1.5}, r{2.0, u, 0.3, 1.5};  // mirror images across the wall
    EXPECT_EQ(hllc_flux(eos, l, r).mass, 0.0) << u;
    EXPECT_EQ(hllc_flux(eos, l, r).energy, 0.0) << u;
    EXPECT_EQ(hlle_flux(eos, l, r).mass, 0.0) << u;
  }
  // A 1D gas driven against walls at both ends keeps its mass exactly (bit for bit per step:
  // the wall fluxes vanish and interior fluxes telescope).
  Options o;
  o.eos = EosKind::granular;
  o.granular = {0.012, 1.0};
  Boundaries bc;
  bc.x_lo = bc.x_hi = Bc::reflective;
  Simulation s(Grid::make(1, 200, 1, 0.05, 1.0), o, bc);
  for (int i = 0; i < 200; ++i) s.set_primitive(i, 0, {1.0, i < 100 ? -4.0 : 4.0, 0.0, 0.5});
  s.initialise();
  const double m0 = s.total_mass();
  for (int k = 0; k < 500; ++k) s.step(1e9);
  EXPECT_NEAR(s.total_mass() / m0, 1.0, 1e-13);
}

TEST(Errors, NonPhysicalStateNamesTimeCellAndVariable) {
  Options o;
  o.eos = EosKind::ideal;
  Boundaries bc;
  bc.x_lo = bc.x_hi = Bc::outflow;
  Simulation s(Grid::make(1, 10, 1, 0.1, 1.0), o, bc);
  for (int i = 0; i < 10; ++i) s.set_primitive(i, 0, {1.0, 0.0, 0.0, i == 3 ? -1.0 : 1.0});
  try {
    s.initialise();
    FAIL() << "no error";
  } catch (const StateError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("cell i = 3"), std::string::npos) << m;
    EXPECT_NE(m.find("internal energy"), std::string::npos) << m;
  }
}
