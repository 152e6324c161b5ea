// The Navier–Stokes model's diffusive terms (SPEC section 10; engines/continuum/diffusion/): a shear
// wave decays at μk²/ρ and a heat mode at κk²/(ρ c_v) with second-order convergence, in 1D and along
// both axes in 2D; mass and energy (closed box) and momentum (periodic box) conserved to round-off;
// zero coefficients reproduce the Euler model bit for bit; the RKL2 stage count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "closures.hpp"
#include "diffusion/rkl2.hpp"
#include "simulation.hpp"

using namespace granular::euler;

namespace {

constexpr double kPi = 3.14159265358979323846;

Options elastic_ns(double eta1) {
  Options o;
  o.eos = EosKind::granular;
  o.granular = {eta1, 1.0};
  o.model = ModelKind::navier_stokes;
  o.transport = {true, eta1, {0.0, 0.0, 0.0}};
  return o;
}

Boundaries periodic_box() {
  Boundaries b;
  b.x_lo = b.x_hi = b.y_lo = b.y_hi = Bc::periodic;
  return b;
}

// Decay rate of the sine mode of wavenumber k of a field over [0, t], from its projections.
double rate(double a0, double a1, double t) { return -std::log(a1 / a0) / t; }

// A shear wave of amplitude A in a gas at rest (ρ = 1, T = 1/2): the transverse velocity
// w = A sin(k s) along the coordinate s (x, or y in 2D with `along_y`); returns its decay rate.
double shear_wave_rate(int n, bool two_d, bool along_y, double L, double t_end) {
  const Options o = elastic_ns(0.012);
  const double h = L / n, k = 2 * kPi / L, A = 1e-3;
  const int nx = two_d && along_y ? 4 : n, ny = two_d ? (along_y ? n : 4) : 1;
  Simulation s(Grid::make(two_d ? 2 : 1, nx, ny, h, h), o, periodic_box());
  const double p = o.granular.pressure(1.0, 0.5);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = s.grid().xc(i), y = s.grid().yc(j);
      s.set_primitive(i, j, along_y ? PrimState{1.0, A * std::sin(k * y), 0.0, p} : PrimState{1.0, 0.0, A * std::sin(k * x), p});
    }
  s.initialise();
  auto amplitude = [&] {
    double a = 0.0;
    for (int m = 0; m < n; ++m) {
      const PrimState w = along_y ? s.primitive(0, m) : s.primitive(m, 0);
      a += (along_y ? w.u : w.v) * std::sin(k * (m + 0.5) * h);
    }
    return 2.0 * a / n;
  };
  const double a0 = amplitude();
  s.advance_to(t_end);
  return rate(a0, amplitude(), t_end);
}

}  // namespace

TEST(Diffusion, ShearWaveDecaysAtViscousRateSecondOrder) {
  const double L = 20.0, t_end = 10.0, k = 2 * kPi / L;
  const double expected = granular::enskog_transport(0.5, 0.012, 0.012).shear * k * k;  // μ k² / ρ, ρ = 1
  double previous = 0.0;
  for (int n : {16, 32, 64}) {
    const double r1 = shear_wave_rate(n, false, false, L, t_end);
    const double rx = shear_wave_rate(n, true, false, L, t_end), ry = shear_wave_rate(n, true, true, L, t_end);
    const double err = std::fabs(r1 / expected - 1.0);
    std::printf("n = %d: rate/expected - 1 = %.3e (1D), %.3e (2D along x), %.3e (2D along y)\n", n, r1 / expected - 1,
                rx / expected - 1, ry / expected - 1);
    EXPECT_LT(err, 0.02) << n;
    EXPECT_NEAR(rx, ry, 1e-9 * expected) << "the 2D operator is the same along x and y";
    EXPECT_NEAR(std::fabs(rx / expected - 1.0) / err, 1.0, 0.1) << "2D along x differs from 1D";
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 3.5) << "second order: the error falls 4x per halving";
    }
    previous = err;
  }
}

// A heat mode T = T0 (1 + a sin kx) in a gas at rest and uniform density under the diffusive step
// alone, with a constant κ: e = T (c_v = 1), so it decays at κ k²/ρ.
TEST(Diffusion, HeatModeDecaysAtConductiveRateSecondOrder) {
  const double L = 10.0, k = 2 * kPi / L, kappa = 5.0, rho = 2.0, T0 = 0.5, a = 0.1, t_end = 2.0;
  const double expected = kappa * k * k / rho;
  double previous = 0.0;
  for (int n : {16, 32, 64}) {
    const Grid g = Grid::make(1, n, 1, L / n, 1.0);
    GranularEos eos{0.012, 1.0};
    TransportModel transport{false, 0.012, {0.0, 0.0, kappa}};
    Fields f;
    f.allocate(g);
    for (int i = 0; i < n; ++i) {
      const int c = g.index(i, 0);
      f.U[RHO][c] = rho;
      f.U[EN][c] = rho * T0 * (1.0 + a * std::sin(k * g.xc(i)));
    }
    auto amplitude = [&] {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += (f.U[EN][g.index(i, 0)] / rho - T0) * std::sin(k * g.xc(i));
      return 2.0 * s / n;
    };
    const double a0 = amplitude();
    Diffusion d;
    const int steps = n / 4;  // Δt ∝ Δx, as the CFL step: 6-26 forward-Euler limits per step
    for (int m = 0; m < steps; ++m) d.step(eos, transport, g, f, periodic_box(), 0.0, 0.0, t_end / steps);
    const double err = std::fabs(rate(a0, amplitude(), t_end) / expected - 1.0);
    std::printf("n = %d: %d RKL2 stages per step, rate/expected - 1 = %.3e\n", n, d.last_stages(), err);
    EXPECT_GE(d.last_stages(), 4);
    EXPECT_LT(err, 0.05) << n;
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 3.5) << n;
    }
    previous = err;
  }
}

namespace {

// A smooth, non-trivial state on a 2D grid: density, velocity and temperature all varying.
void stir(Simulation& s, double p_scale) {
  const Grid& g = s.grid();
  const double Lx = g.nx * g.dx, Ly = g.ny * g.dy;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double x = 2 * kPi * g.xc(i) / Lx, y = 2 * kPi * g.yc(j) / Ly;
      const double rho = 1.0 + 0.3 * std::sin(x) * std::cos(2 * y);
      s.set_primitive(i, j, {rho, 0.4 * std::cos(x + y), -0.3 * std::sin(2 * x - y), p_scale * (1.0 + 0.5 * std::cos(3 * x) * std::sin(y))});
    }
  s.initialise();
}

}  // namespace

TEST(Diffusion, ClosedBoxConservesMassAndEnergy) {
  // Reflective walls on all four sides: free-slip and adiabatic, so no energy crosses them.
  Options o = elastic_ns(0.3);
  Boundaries walls;
  walls.x_lo = walls.x_hi = walls.y_lo = walls.y_hi = Bc::reflective;
  Simulation s(Grid::make(2, 24, 16, 0.25, 0.25), o, walls);
  stir(s, 1.0);
  const double m0 = s.total_mass(), e0 = s.total_energy();
  for (int n = 0; n < 40; ++n) s.step(1.0);
  EXPECT_GT(s.diffusion_stages(), 3 * 40);
  EXPECT_NEAR(s.total_mass(), m0, 1e-14 * m0);
  EXPECT_NEAR(s.total_energy(), e0, 2e-14 * e0);
}

TEST(Diffusion, PeriodicBoxConservesMomentum) {
  Options o = elastic_ns(0.3);
  Simulation s(Grid::make(2, 24, 16, 0.25, 0.25), o, periodic_box());
  stir(s, 1.0);
  auto momentum = [&](int q) {
    double m = 0.0;
    for (int j = 0; j < s.grid().ny; ++j)
      for (int i = 0; i < s.grid().nx; ++i) m += s.fields().U[q][s.grid().index(i, j)];
    return m;
  };
  const double px = momentum(MX), py = momentum(MY), e0 = s.total_energy();
  for (int n = 0; n < 40; ++n) s.step(1.0);
  EXPECT_NEAR(momentum(MX), px, 1e-13);
  EXPECT_NEAR(momentum(MY), py, 1e-13);
  EXPECT_NEAR(s.total_energy(), e0, 2e-14 * e0);
}

TEST(Diffusion, ZeroCoefficientsReproduceEulerBitForBit) {
  // The piston problem with cooling (ε = 0.95, u* = 10), 1D and 2D: every stage of the diffusive
  // step runs, with μ = μ_b = κ = 0.
  for (int dim : {1, 2}) {
    Options euler;
    euler.eos = EosKind::granular;
    euler.granular = {0.012, 0.95};
    euler.cooling = {true, 0.012, 0.95, 10.0, granular::diameter(0.012), 0.0};
    Options ns = euler;
    ns.model = ModelKind::navier_stokes;
    ns.transport = {false, 0.012, {0.0, 0.0, 0.0}};
    Boundaries bc;
    bc.x_lo = Bc::reflective;
    bc.x_hi = Bc::inflow;
    bc.inflow = [&](double, double, double, double) { return PrimState{1.0, -20.0, 0.0, euler.granular.pressure(1.0, 0.5)}; };
    const Grid g = Grid::make(dim, 200, dim == 2 ? 12 : 1, 0.05, 0.05);
    Simulation a(g, euler, bc), b(g, ns, bc);
    for (Simulation* s : {&a, &b}) {
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          s->set_primitive(i, j, {1.0 + 0.1 * std::sin(0.7 * i + 1.3 * j), -20.0, 0.0, euler.granular.pressure(1.0, 0.5)});
      s->initialise();
      s->advance_to(0.3);
    }
    EXPECT_EQ(a.steps(), b.steps());
    EXPECT_GE(b.diffusion_stages(), 3 * b.steps());
    for (int q = 0; q < 4; ++q)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const int k = g.index(i, j);
          ASSERT_EQ(a.fields().U[q][k], b.fields().U[q][k]) << "dim " << dim << " var " << q << " cell " << i << "," << j;
        }
  }
}

TEST(Diffusion, Rkl2StageCount) {
  // The smallest s >= 3 with Δt <= Δt_FE (s² + s - 2)/4.
  EXPECT_EQ(Diffusion::stages_for(1.0, 1.0), 3);
  EXPECT_EQ(Diffusion::stages_for(2.5, 1.0), 3);   // (9 + 3 - 2)/4 = 2.5
  EXPECT_EQ(Diffusion::stages_for(2.51, 1.0), 4);  // (16 + 4 - 2)/4 = 4.5
  EXPECT_EQ(Diffusion::stages_for(100.0, 1.0), 20);  // s = 19 gives 94.5, 20 gives 104.5
  EXPECT_EQ(Diffusion::stages_for(1.0, std::numeric_limits<double>::infinity()), 3);
}
