// Shock-tube verification of granular-continuum with the ideal-gas EOS (γ = 1.4) against the exact
// Riemann solver of Toro ch. 4 (exact_riemann.hpp): Sod, and Toro's five tests (Toro, "Riemann
// Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., table 4.1 / section 10.8).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "exact_riemann.hpp"
#include "simulation.hpp"

using namespace granular::euler;

namespace {

struct Problem {
  const char* name;
  exact::State left, right;
  double x0, t_end;
};

// Toro table 4.1.
const Problem kToro[] = {
    {"Toro1", {1.0, 0.75, 1.0}, {0.125, 0.0, 0.1}, 0.3, 0.2},
    {"Toro2_123", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.5, 0.15},
    {"Toro3", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 0.5, 0.012},
    {"Toro4", {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 0.4, 0.035},
    {"Toro5", {1.0, -19.59745, 1000.0}, {1.0, -19.59745, 0.01}, 0.8, 0.012},
};
const Problem kSod{"Sod", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.5, 0.25};

struct Result {
  double l1_rho;
  double min_rho, min_p;
};

Result run(const Problem& pr, int cells, const std::string& riemann = "hllc", const std::string& limiter = "vanleer") {
  Options o;
  o.eos = EosKind::ideal;
  o.ideal.gamma = 1.4;
  o.riemann = from_name(kRiemannNames, riemann);
  o.limiter = from_name(kLimiterNames, limiter);
  o.cfl = 0.8;
  Boundaries bc;
  bc.x_lo = bc.x_hi = Bc::outflow;
  const Grid g = Grid::make(1, cells, 1, 1.0 / cells, 1.0);
  Simulation s(g, o, bc);
  for (int i = 0; i < cells; ++i) {
    const exact::State& w = g.xc(i) < pr.x0 ? pr.left : pr.right;
    s.set_primitive(i, 0, {w.rho, w.u, 0.0, w.p});
  }
  s.initialise();
  Result r{0.0, 1e300, 1e300};
  // Check positivity after every step, not just at the end.
  while (s.time() < pr.t_end) {
    s.step(pr.t_end - s.time());
    for (int i = 0; i < cells; ++i) {
      r.min_rho = std::min(r.min_rho, s.primitive(i, 0).rho);
      r.min_p = std::min(r.min_p, s.primitive(i, 0).p);
    }
    if (pr.t_end - s.time() < 1e-14) break;
  }
  const exact::RiemannSolution ex(pr.left, pr.right, 1.4);
  for (int i = 0; i < cells; ++i)
    r.l1_rho += std::fabs(s.primitive(i, 0).rho - ex.sample((g.xc(i) - pr.x0) / pr.t_end).rho) * g.dx;
  return r;
}

}  // namespace

TEST(ExactRiemann, ToroStarStates) {
  // The five tests of Toro's chapter 4 (table 4.1) and their star states (table 4.2).
  const exact::State l[] = {{1, 0, 1}, {1, -2, 0.4}, {1, 0, 1000}, {1, 0, 0.01}, {5.99924, 19.5975, 460.894}};
  const exact::State r[] = {{0.125, 0, 0.1}, {1, 2, 0.4}, {1, 0, 0.01}, {1, 0, 100}, {5.99242, -6.19633, 46.0950}};
  const double p_star[] = {0.30313, 0.00189, 460.894, 46.0950, 1691.64};
  const double u_star[] = {0.92745, 0.0, 19.5975, -6.19633, 8.68975};
  for (int n = 0; n < 5; ++n) {
    const exact::RiemannSolution ex(l[n], r[n], 1.4);
    EXPECT_NEAR(ex.p_star(), p_star[n], 1e-4 * p_star[n] + 1e-5) << "test " << n + 1;
    EXPECT_NEAR(ex.u_star(), u_star[n], 1e-4 * std::fabs(u_star[n]) + 1e-5) << "test " << n + 1;
  }
}

TEST(Riemann, Sod128CellsL1) {
  const Result r = run(kSod, 128);
  std::printf("Sod 128 cells: L1(rho) = %.4e\n", r.l1_rho);
  EXPECT_LE(r.l1_rho, 5e-3);
  EXPECT_GT(r.min_rho, 0.0);
  EXPECT_GT(r.min_p, 0.0);
}

TEST(Riemann, SodErrorsFallWithResolution) {
  double previous = 1e300;
  for (int cells : {64, 128, 256, 512}) {
    const double l1 = run(kSod, cells).l1_rho;
    EXPECT_LT(l1, 0.75 * previous) << cells << " cells";
    previous = l1;
  }
}

TEST(Riemann, ToroTestsPositiveAndConverging) {
  // Toro's chapter-10 tests (modified Sod, 123, blast, shock collision, stationary contact):
  // L1(ρ) at 200 and 800 cells, no negative density or pressure after any step; the L1 error at 200
  // cells below 1.5 % of the peak exact density (the thin shells of tests 3-5 dominate).
  for (int n = 0; n < 5; ++n) {
    const Result a = run(kToro[n], 200), b = run(kToro[n], 800);
    const exact::RiemannSolution ex(kToro[n].left, kToro[n].right, 1.4);
    double rho_max = 0.0;
    for (int m = 0; m <= 4000; ++m) rho_max = std::max(rho_max, ex.sample((m / 4000.0 - kToro[n].x0) / kToro[n].t_end).rho);
    std::printf("%s: L1(rho) 200 cells %.4e, 800 cells %.4e (peak density %.3f)\n", kToro[n].name, a.l1_rho,
                b.l1_rho, rho_max);
    EXPECT_GT(std::min(a.min_rho, b.min_rho), 0.0) << kToro[n].name;
    EXPECT_GT(std::min(a.min_p, b.min_p), 0.0) << kToro[n].name;
    EXPECT_LT(a.l1_rho, 0.015 * rho_max) << kToro[n].name;
    EXPECT_LT(b.l1_rho, 0.6 * a.l1_rho) << kToro[n].name;
  }
}

TEST(Riemann, HlleAndLimitersAlsoConverge) {
  for (const char* lim : {"minmod", "mc", "superbee"}) {
    const double a = run(kSod, 100, "hllc", lim).l1_rho, b = run(kSod, 400, "hllc", lim).l1_rho;
    EXPECT_LT(b, 0.5 * a) << lim;
  }
  const double a = run(kSod, 100, "hlle").l1_rho, b = run(kSod, 400, "hlle").l1_rho;
  EXPECT_LT(b, 0.5 * a);
  EXPECT_LT(run(kSod, 128, "hllc").l1_rho, run(kSod, 128, "hlle").l1_rho);  // HLLC resolves the contact
}
