// Second-order convergence of the 2D scheme on a smooth problem (a density wave advected along
// the diagonal of a periodic box, exact solution its translate), and x–y symmetry: the same
// shock tube run along x and along y gives the same answer.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "simulation.hpp"

using namespace granular::euler;

namespace {

double wave_error(int n, const std::string& limiter) {
  Options o;
  o.eos = EosKind::ideal;
  o.ideal.gamma = 1.4;
  o.limiter = from_name(kLimiterNames, limiter);
  o.cfl = 0.4;
  Boundaries bc;
  bc.x_lo = bc.x_hi = bc.y_lo = bc.y_hi = Bc::periodic;
  const Grid g = Grid::make(2, n, n, 1.0 / n, 1.0 / n);
  Simulation s(g, o, bc);
  const double two_pi = 2.0 * std::numbers::pi, a = 0.2, u = 1.0, v = 0.5, t_end = 1.0;
  // Cell averages of ρ = 1 + a sin(2π(x + y)).
  auto average = [&](int i, int j, double shift_x, double shift_y) {
    const double x0 = i * g.dx - shift_x, y0 = j * g.dy - shift_y, h = g.dx;
    // ∫∫ sin(k(x+y)) over the cell / h² with k = 2π
    const double k = two_pi;
    const double integral = (std::sin(k * (x0 + y0)) - std::sin(k * (x0 + h + y0)) - std::sin(k * (x0 + y0 + h)) +
                             std::sin(k * (x0 + h + y0 + h))) / (-k * k);
    return 1.0 + a * integral / (h * h);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.set_primitive(i, j, {average(i, j, 0, 0), u, v, 1.0});
  s.initialise();
  s.advance_to(t_end);
  double l1 = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) l1 += std::fabs(s.primitive(i, j).rho - average(i, j, u * t_end, v * t_end));
  return l1 / (n * n);
}

}  // namespace

TEST(Convergence, SmoothWave2DSecondOrder) {
  // The scheme itself (unlimited slopes) is second order from the coarsest grid on; the limited
  // schemes clip the extrema, which costs accuracy on coarse grids, and reach the ratio by 32 -> 64.
  for (const char* limiter : {"central", "vanleer", "mc"}) {
    const double e16 = wave_error(16, limiter), e32 = wave_error(32, limiter), e64 = wave_error(64, limiter);
    std::printf("%s: L1 %.3e %.3e %.3e, ratios %.2f %.2f\n", limiter, e16, e32, e64, e16 / e32, e32 / e64);
    if (std::string(limiter) == "central") {
      EXPECT_GE(e16 / e32, 3.5) << limiter;
    }
    EXPECT_GE(e32 / e64, 3.5) << limiter;
  }
}

TEST(Symmetry, ShockTubeAlongXEqualsAlongY) {
  const int n = 64, m = 4;
  Options o;
  o.eos = EosKind::ideal;
  o.ideal.gamma = 1.4;
  o.cfl = 0.4;
  Boundaries bx;  // tube along x, walls along y
  bx.x_lo = Bc::reflective;
  bx.x_hi = Bc::outflow;
  bx.y_lo = bx.y_hi = Bc::reflective;
  Boundaries by = bx;
  const Grid gx = Grid::make(2, n, m, 1.0 / n, 1.0 / n), gy = Grid::make(2, m, n, 1.0 / n, 1.0 / n);
  // The y run: walls along x, the tube's wall and free end along y.
  by.x_lo = by.x_hi = Bc::reflective;
  by.y_lo = Bc::reflective;
  by.y_hi = Bc::outflow;
  Simulation sx(gx, o, bx), sy(gy, o, by);
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < m; ++l) {
      const bool left = (k + 0.5) / n < 0.5;
      const double rho = left ? 1.0 : 0.125, p = left ? 1.0 : 0.1, u = left ? 0.3 : -0.2;
      sx.set_primitive(k, l, {rho, u, 0.0, p});
      sy.set_primitive(l, k, {rho, 0.0, u, p});
    }
  sx.initialise();
  sy.initialise();
  sx.advance_to(0.2);
  sy.advance_to(0.2);
  EXPECT_EQ(sx.steps(), sy.steps());
  double worst = 0.0;
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < m; ++l) {
      const PrimState a = sx.primitive(k, l), b = sy.primitive(l, k);
      worst = std::max({worst, std::fabs(a.rho - b.rho), std::fabs(a.u - b.v), std::fabs(a.v - b.u),
                        std::fabs(a.p - b.p)});
    }
  EXPECT_LT(worst, 1e-12);
}
