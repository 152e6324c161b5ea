// The transport modes of setup/modes.hpp imposed mid-run: the shear mode's cosine projection is its
// amplitude (plus the thermal noise of N disks) and it adds no momentum; the thermal mode keeps the
// mean kinetic energy and puts a (1 + a cos kx) profile on it; afterwards the run goes on with every
// event re-predicted: elastic energy conserved and no overlap.
#include <gtest/gtest.h>

#include <cmath>

#include "closures.hpp"
#include "scheduler/simulation.hpp"
#include "setup/modes.hpp"
#include "setup/setup.hpp"

using namespace granular;
using namespace granular::md;

namespace {

Simulation equilibrium(std::size_t n, double eta, std::uint64_t seed) {
  const Box box = gas_box(n, eta, 20.0, true);
  Simulation sim(box, CollisionRule{1.0, 0.0, 0.0, false}, 0.0, default_cell_size(box.d, number_density(eta), 4.0),
                 random_disks(box, n, seed), 0.0);
  sim.advance_to(3.0);
  return sim;
}

}  // namespace

TEST(Modes, ShearModeHasItsAmplitudeAndNoMomentum) {
  const std::size_t n = 8000;
  Simulation sim = equilibrium(n, 0.1, 5);
  double py0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) py0 += sim.disks()[i].vy;
  const double a = 0.3, k = mode_wavenumber(sim.box().lx);
  impose_mode(sim, Mode::shear, a);
  double proj = 0.0, py = 0.0, cos_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Disk& d = sim.disks()[i];
    proj += d.vy * std::cos(k * d.x_at(sim.now()));
    cos_sum += std::cos(k * d.x_at(sim.now()));
    py += d.vy;
  }
  // 2/N Σ v_y cos kx = a + noise of about √(2 T / N) = 0.011 (T = 1/2); the momentum added is
  // a Σ cos kx, zero but for the disks' own scatter (about a √(N/2)), exactly.
  EXPECT_NEAR(2.0 * proj / n, a, 0.05);
  EXPECT_NEAR(py - py0, a * cos_sum, 1e-9 * n);
  EXPECT_LT(std::fabs(cos_sum), 4.0 * std::sqrt(0.5 * n));
  const double ke = sim.kinetic_energy();
  sim.advance_to(8.0);
  EXPECT_LT(std::abs(sim.kinetic_energy() - ke) / ke, 1e-10);
  EXPECT_LT(sim.max_overlap(), 1e-10 * sim.box().d);
}

TEST(Modes, ThermalModeModulatesTheTemperature) {
  const std::size_t n = 8000;
  Simulation sim = equilibrium(n, 0.1, 6);
  const double ke0 = sim.kinetic_energy(), a = 0.4, k = mode_wavenumber(sim.box().lx);
  impose_mode(sim, Mode::thermal, a);
  double proj = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Disk& d = sim.disks()[i];
    proj += 0.5 * (d.vx * d.vx + d.vy * d.vy) * std::cos(k * d.x_at(sim.now()));
  }
  // Σ e_i cos kx = a Σ e_i^0 cos² kx ≈ a KE0/2; the mean energy unchanged (Σ cos kx ≈ 0).
  EXPECT_NEAR(proj / (0.5 * a * ke0), 1.0, 0.1);
  EXPECT_NEAR(sim.kinetic_energy() / ke0, 1.0, 0.02);
  const double ke = sim.kinetic_energy();
  sim.advance_to(8.0);
  EXPECT_LT(std::abs(sim.kinetic_energy() - ke) / ke, 1e-10);
  EXPECT_LT(sim.max_overlap(), 1e-10 * sim.box().d);
}
