// Many-disk runs of the scheduler: elastic energy conservation (1e-10), the energy balance
// KE(t) - KE(0) = W_piston - Q_dissipated (1e-9) with the piston and dissipation, no overlap beyond
// round-off in the dense zone at the piston, the TC model at u* = 0, and the two queues giving
// identical runs; look-ahead prefetching and the pre-test of the scans change nothing, and the
// cells' crossing hysteresis no trajectory; the cost model's crossing rate against a run's.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "closures.hpp"
#include "setup/setup.hpp"
#include "scheduler/simulation.hpp"

using namespace granular;
using namespace granular::md;

TEST(Dynamics, ElasticEquilibriumConservesEnergyAndNeverOverlaps) {
  for (bool periodic : {false, true}) {
    for (double eta : {0.012, 0.3}) {
      const std::size_t n = 1500;
      const Box box = gas_box(n, eta, eta < 0.1 ? 10.0 : 40.0, periodic);
      Simulation sim(box, CollisionRule{1.0, 0.0, 0.0, false}, 0.0, default_cell_size(box.d, number_density(eta)),
                     random_disks(box, n, 7), 0.0);
      const double ke0 = sim.kinetic_energy();
      EXPECT_NEAR(ke0, 0.5 * n, 1e-9);  // equal speeds u_rms1 = 1
      for (double t = 1; t <= 10; t += 1) {
        sim.advance_to(t);
        EXPECT_LT(std::abs(sim.kinetic_energy() - ke0) / ke0, 1e-10) << "eta " << eta << " t " << t;
        EXPECT_LT(sim.max_overlap(), 1e-10 * box.d) << "eta " << eta << " t " << t;
      }
      // about one collision per disk per unit time at eta1 (units of SPEC section 1)
      EXPECT_GT(sim.counters.collisions, 4u * n);
    }
  }
}

TEST(Dynamics, PistonEnergyBalanceAndDenseZone) {
  // The paper case at small N: u_p = 20, ε = 0.95, u* = 10; the equilibrium zone at the piston
  // becomes dense. Energy balance at every sample, overlaps only at round-off level.
  const std::size_t n = 2000;
  const Box box = gas_box(n, 0.012, 5.0, false);
  CollisionRule rule{0.95, 10.0, 0.0, true};
  Simulation sim(box, rule, 20.0, default_cell_size(box.d, number_density(0.012)), random_disks(box, n, 3), -2.0);
  sim.advance_to(0.0);
  sim.start_piston();
  const double ke0 = sim.kinetic_energy();
  EXPECT_EQ(sim.piston_work, 0.0);
  EXPECT_EQ(sim.dissipated, 0.0);  // thermalisation is elastic
  for (double t = 0.25; t <= 1.5 + 1e-12; t += 0.25) {
    sim.advance_to(t);
    const double ke = sim.kinetic_energy();
    const double balance = (ke - ke0) - (sim.piston_work - sim.dissipated);
    EXPECT_LT(std::abs(balance) / ke, 1e-9) << "t " << t;
    EXPECT_LT(sim.max_overlap(), 1e-9 * box.d) << "t " << t;
  }
  EXPECT_GT(sim.counters.inelastic, 1000u);
  EXPECT_GT(sim.dissipated, 0.0);
  EXPECT_GT(sim.piston_work, 0.0);
}

TEST(Dynamics, TcModelPreventsCollapseAtZeroThreshold) {
  // u* = 0, ε = 0.5, periodic box: without the TC model the cooling gas may collapse; with it the
  // run finishes and stays overlap-free.
  const std::size_t n = 1000;
  const Box box = gas_box(n, 0.1, 20.0, true);
  Simulation sim(box, CollisionRule{0.5, 0.0, 1e-3, false}, 0.0, default_cell_size(box.d, number_density(0.1)),
                 random_disks(box, n, 5), 0.0);
  const double ke0 = sim.kinetic_energy();
  sim.advance_to(20.0);
  EXPECT_LT(sim.kinetic_energy(), 0.5 * ke0);  // it cools
  EXPECT_NEAR((ke0 - sim.kinetic_energy()) / ke0, sim.dissipated / ke0, 1e-9);
  EXPECT_LT(sim.max_overlap(), 1e-9 * box.d);
}

TEST(Dynamics, RandomDisksDoNotOverlapAndAreSeeded) {
  const Box box = gas_box(3000, 0.3, 40.0, false);
  const Disks a = random_disks(box, 3000, 11), b = random_disks(box, 3000, 11), c = random_disks(box, 3000, 12);
  Simulation sim(box, CollisionRule{}, 0.0, box.d, a, 0.0);
  EXPECT_LT(sim.max_overlap(), 0.0);
  bool same = true, differ = false;
  for (std::size_t i = 0; i < 3000; ++i) {
    same = same && a[i].x == b[i].x && a[i].vy == b[i].vy;
    differ = differ || a[i].x != c[i].x;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differ);
}

TEST(Dynamics, RegridMidRunKeepsEnergyAndNoOverlap) {
  const std::size_t n = 2000;
  for (bool periodic : {false, true}) {
    const Box box = gas_box(n, 0.05, 10.0, periodic);
    Simulation sim(box, CollisionRule{1.0, 0.0, 0.0, false}, 0.0, default_cell_size(box.d, number_density(0.05)),
                   random_disks(box, n, 9), 0.0);
    const double ke0 = sim.kinetic_energy();
    const double sizes[] = {box.d, 3 * box.d, 1.0, box.d * 1.3};
    for (int k = 0; k < 4; ++k) {
      sim.advance_to(1.0 + k);
      sim.regrid(sizes[k]);
      EXPECT_NEAR(sim.cell_size(), sizes[k], 0.2 * sizes[k]);
      EXPECT_LT(sim.max_overlap(), 1e-10 * box.d);
    }
    sim.advance_to(6.0);
    EXPECT_LT(std::abs(sim.kinetic_energy() - ke0) / ke0, 1e-10);
    EXPECT_LT(sim.max_overlap(), 1e-10 * box.d);
    // about one collision per disk per unit time at η1 = η: ~ n/2 per unit time
    EXPECT_NEAR(static_cast<double>(sim.counters.collisions) / (0.5 * n * 6.0), 1.0, 0.1);
  }
}

TEST(Dynamics, CellHysteresisKeepsEveryNearPairInNeighbouringCells) {
  // With the crossing hysteresis a disk may sit up to a band h outside its cell; the scans are
  // right only if every pair closer than L - 2h (> d) is in neighbouring cells. Checked against all
  // pairs, by brute force, in both gases, reflective and periodic, and each disk within h of its cell.
  const std::size_t n = 1500;
  for (bool periodic : {false, true}) {
    for (double eta : {0.012, 0.3}) {
      const Box box = gas_box(n, eta, eta < 0.1 ? 10.0 : 40.0, periodic);
      Simulation sim(box, CollisionRule{1.0, 0.0, 0.0, false}, 0.0, default_cell_size(box.d, number_density(eta)),
                     random_disks(box, n, 17), 0.0);
      const CellGrid& cells = sim.cells();
      const double hx = hysteresis_band(cells.wx, box.d), hy = hysteresis_band(cells.wy, box.d);
      ASSERT_GT(hx, 0.1 * box.d);
      std::size_t outside = 0, near_pairs = 0;
      for (double t = 1; t <= 4; t += 1) {
        sim.advance_to(t);
        const Disks& s = sim.disks();
        for (std::size_t i = 0; i < n; ++i) {
          const double x = s[i].x_at(t), y = s[i].y_at(t), tol = 1e-12;
          EXPECT_GE(x, s[i].cx * cells.wx - hx - tol);
          EXPECT_LE(x, (s[i].cx + 1) * cells.wx + hx + tol);
          EXPECT_GE(y, s[i].cy * cells.wy - hy - tol);
          EXPECT_LE(y, (s[i].cy + 1) * cells.wy + hy + tol);
          outside += x < s[i].cx * cells.wx || x > (s[i].cx + 1) * cells.wx;
        }
        const double reach = std::min(cells.wx - 2 * hx, cells.wy - 2 * hy);
        ASSERT_GE(reach, box.d) << "disks two cells apart could touch";
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = i + 1; j < n; ++j) {
            const double rx = s[j].x_at(t) - s[i].x_at(t);
            double ry = s[j].y_at(t) - s[i].y_at(t);
            if (periodic) ry -= box.ly * std::round(ry / box.ly);
            if (rx * rx + ry * ry >= reach * reach) continue;
            ++near_pairs;
            int dy = std::abs(s[i].cy - s[j].cy);
            if (periodic) dy = std::min(dy, cells.ny - dy);
            EXPECT_LE(std::abs(s[i].cx - s[j].cx), 1) << "eta " << eta << " t " << t << " pair " << i << ", " << j;
            EXPECT_LE(dy, 1) << "eta " << eta << " t " << t << " pair " << i << ", " << j;
          }
      }
      EXPECT_GT(outside, n / 10) << "the band is in use";
      EXPECT_GT(near_pairs, n / 50) << "near pairs were checked";
    }
  }
}

TEST(Dynamics, CellHysteresisChangesNoTrajectory) {
  // The hysteresis changes which events are scheduled, not the dynamics: from the same start, runs
  // with and without it carry out the same collisions, so the disks agree to round-off and the
  // collision counts are the same. The gas's chaos amplifies the round-off tenfold every 0.05 here
  // (it reaches O(d) by t = 0.5 behind the piston): compared at t = 0.2, about 1e-10, where a missed
  // or spurious collision would be O(d). Both gases, a piston with dissipation, reflective and periodic.
  const std::size_t n = 2000;
  for (bool periodic : {false, true}) {
    for (double eta : {0.012, 0.3}) {
      const Box box = gas_box(n, eta, eta < 0.1 ? 10.0 : 40.0, periodic);
      auto run = [&](double hysteresis) {
        Simulation sim(box, CollisionRule{0.9, 0.0, 0.0, false}, 5.0, default_cell_size(box.d, number_density(eta)),
                       random_disks(box, n, 19), -0.5);
        sim.set_hysteresis(hysteresis);
        sim.advance_to(0.0);
        sim.start_piston();
        sim.advance_to(0.2);
        return sim;
      };
      const Simulation with = run(kCellHysteresis), without = run(0.0);
      EXPECT_LT(with.counters.cell_crossings, 0.9 * static_cast<double>(without.counters.cell_crossings));
      EXPECT_EQ(with.counters.collisions, without.counters.collisions) << "eta " << eta;
      EXPECT_GT(with.counters.collisions, n / 4);
      double worst = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(with.disks()[i].x_at(0.2) - without.disks()[i].x_at(0.2)));
        worst = std::max(worst, std::abs(with.disks()[i].vx - without.disks()[i].vx));
      }
      EXPECT_LT(worst, 1e-6 * box.d) << "eta " << eta << " periodic " << periodic;
    }
  }
}

TEST(CellSize, CrossingRateAgreesWithTheCrossingsOfARun) {
  // The cost model's crossing rate against the crossings counted in relaxed equilibrium runs
  // (periodic y, so that no row edge is a wall), at the default side and a larger one: the
  // Maxwellian flux without hysteresis within 4 %, the random-walk estimate with it within 20 %.
  for (double eta : {0.012, 0.3}) {
    const std::size_t n = 3000;
    const Box box = gas_box(n, eta, eta < 0.1 ? 10.0 : 40.0, true);
    const double n_density = number_density(eta), d = box.d;
    const double nu = 2 * n_density * d * g2(eta) * std::sqrt(std::numbers::pi * kT1);  // Enskog
    for (double scale : {1.0, 1.6}) {
      const double side = scale * default_cell_size(d, n_density);
      for (double fraction : {0.0, kCellHysteresis}) {
        Simulation sim(box, CollisionRule{1.0, 0.0, 0.0, false}, 0.0, side, random_disks(box, n, 23), 0.0);
        sim.advance_to(5.0);  // relax the equal speeds to a Maxwellian
        sim.set_hysteresis(fraction);
        sim.advance_to(6.0);  // (a regrid starts each disk mid-band)
        const auto before = sim.counters.cell_crossings;
        sim.advance_to(11.0);
        const double measured = static_cast<double>(sim.counters.cell_crossings - before) / (n * 5.0);
        const double L = sim.cell_size();
        const double model = crossing_rate(L, hysteresis_band(L, d, fraction), kT1, nu, 0.0);
        EXPECT_NEAR(measured / model, 1.0, fraction == 0.0 ? 0.04 : 0.2)
            << "eta " << eta << " side " << L << " hysteresis " << fraction << ": measured " << measured << ", model " << model;
      }
    }
  }
}

TEST(CellSize, CostModelFollowsDensityAndIsAtLeastD) {
  const double d = diameter(0.012), n1 = number_density(0.012);
  const double dilute = default_cell_size(d, n1);
  EXPECT_GT(dilute, 0.15);  // several disk diameters in the dilute gas
  EXPECT_LT(dilute, 0.6);
  // a strip of the dense zone at the piston (ρ = 30 ρ1, T = 50 T1, moving at u_p = 20) dominates
  std::vector<StripState> strips{{1000, n1, kT1, 0.0}, {3000, 30 * n1, 25.0, 20.0}};
  const double dense = optimal_cell_size(d, strips, 17.2);
  EXPECT_LT(dense, 0.5 * dilute);
  EXPECT_GE(dense, d);
  // dense equilibrium gas: cells of about one and a half diameters, scanned directly (measured
  // optimum 1.4-1.6 d, 6 % faster than 2.1 d; measured with `md-cell-size-scan`)
  const double d3 = diameter(0.3);
  EXPECT_NEAR(default_cell_size(d3, number_density(0.3)), 1.55 * d3, 0.25 * d3);
}

TEST(CellSize, SearchFindsTheLowestCostSideOfAll) {
  // optimal_cell_size follows each piece of the cost (direct scans below kPrefilterCells d,
  // pre-tested above) only until it rises: it must pick the side an exhaustive search over the same
  // sides picks, for gases from uniform to the piston's dense, hot, moving zone next to a dilute one.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double eta1 : {0.012, 0.1, 0.3}) {
    const double d = diameter(eta1), n1 = number_density(eta1), ly = 17.2;
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<StripState> strips;
      const int count = 1 + static_cast<int>(40 * u(rng));
      for (int k = 0; k < count; ++k) {
        const double dense = u(rng) < 0.3 ? 1 + 40 * u(rng) : 1.0;  // ρ/ρ1
        const double n = std::min(dense * n1, 0.8 * 4 / (std::numbers::pi * d * d));
        strips.push_back({1 + 2000 * u(rng), n, kT1 * (0.05 + 100 * u(rng) * u(rng)), 25 * u(rng) * (dense > 1)});
      }
      const CellCostModel model(d, strips);
      double best = d, best_cost = HUGE_VAL;
      for (double L = d; L <= ly; L *= 1.05)
        if (const double c = model.cost(L); c < best_cost) {
          best_cost = c;
          best = L;
        }
      ASSERT_EQ(optimal_cell_size(d, strips, ly), best) << "eta1 " << eta1 << ", trial " << trial;
    }
  }
}

TEST(Dynamics, LookAheadPrefetchingChangesNothing) {
  // The look-ahead (on for large N) only prefetches: a piston run with it forced on ends in the
  // same state, bit for bit, as without (and so do the event counts).
  const std::size_t n = 3000;
  for (bool periodic : {false, true}) {
    const Box box = gas_box(n, 0.012, 10.0, periodic);
    auto run = [&](bool look_ahead) {
      Simulation sim(box, CollisionRule{0.9, 0.0, 0.0, false}, 5.0, default_cell_size(box.d, number_density(0.012)),
                     random_disks(box, n, 11), -1.0);
      sim.look_ahead = look_ahead;
      sim.advance_to(0.0);
      sim.start_piston();
      sim.advance_to(2.0);
      return sim;
    };
    const Simulation with = run(true), without = run(false);
    ASSERT_EQ(with.counters.events, without.counters.events);
    EXPECT_GT(with.counters.inelastic, 0u);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(with.disks()[i].x_at(2.0), without.disks()[i].x_at(2.0)) << i;
      ASSERT_EQ(with.disks()[i].vx, without.disks()[i].vx) << i;
      ASSERT_EQ(with.disks()[i].vy, without.disks()[i].vy) << i;
    }
  }
}

TEST(Dynamics, PairPreTestChangesNothing) {
  // The single-precision pre-test of the scans only skips pairs that cannot meet: with it, with its
  // bounds widened so that every pair reaches the double-precision test, and without it (the
  // direct scan of the dense gas), a piston run ends in the same state, bit for bit, in the dilute
  // and the dense gas, reflective and periodic.
  const std::size_t n = 2000;
  for (bool periodic : {false, true}) {
    for (double eta : {0.012, 0.3}) {
      const Box box = gas_box(n, eta, eta < 0.1 ? 10.0 : 40.0, periodic);
      auto run = [&](double margin, Simulation::Prefilter mode) {
        Simulation sim(box, CollisionRule{0.9, 0.0, 0.0, false}, 5.0, default_cell_size(box.d, number_density(eta)),
                       random_disks(box, n, 13), -1.0);
        sim.set_filter_margin(margin);
        sim.set_prefilter(mode);
        sim.advance_to(0.0);
        sim.start_piston();
        sim.advance_to(1.0);
        return sim;
      };
      const Simulation filtered = run(1.0, Simulation::Prefilter::On);
      EXPECT_GT(filtered.counters.collisions, n / 2);
      for (const Simulation& other : {run(1e30, Simulation::Prefilter::On), run(1.0, Simulation::Prefilter::Off)}) {
        ASSERT_EQ(filtered.counters.events, other.counters.events) << "eta " << eta;
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_EQ(filtered.disks()[i].x_at(1.0), other.disks()[i].x_at(1.0)) << i;
          ASSERT_EQ(filtered.disks()[i].vx, other.disks()[i].vx) << i;
          ASSERT_EQ(filtered.disks()[i].vy, other.disks()[i].vy) << i;
        }
      }
    }
  }
}

TEST(Dynamics, HeapAndCalendarQueuesGiveTheSameRun) {
  // Any EventQueue breaks ties by disk index: the scheduler on the binary heap and on the calendar
  // queue processes the same events in the same order, so a piston run with inelastic collisions
  // ends in the same state, bit for bit, reflective and periodic.
  const std::size_t n = 2000;
  for (bool periodic : {false, true}) {
    const Box box = gas_box(n, 0.05, 10.0, periodic);
    auto run = [&](auto sim) {
      sim.advance_to(0.0);
      sim.start_piston();
      sim.advance_to(1.5);
      return sim;
    };
    auto make = [&]<class Queue>() {
      return BasicSimulation<Queue>(box, CollisionRule{0.9, 0.0, 0.0, false}, 5.0,
                                    default_cell_size(box.d, number_density(0.05)), random_disks(box, n, 17), -1.0);
    };
    const auto calendar = run(make.template operator()<CalendarQueue>());
    const auto heap = run(make.template operator()<HeapQueue>());
    ASSERT_EQ(calendar.counters.events, heap.counters.events);
    ASSERT_EQ(calendar.counters.collisions, heap.counters.collisions);
    EXPECT_GT(calendar.counters.inelastic, 0u);
    EXPECT_EQ(calendar.piston_work, heap.piston_work);
    EXPECT_EQ(calendar.dissipated, heap.dissipated);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(calendar.disks()[i].x_at(1.5), heap.disks()[i].x_at(1.5)) << i;
      ASSERT_EQ(calendar.disks()[i].vx, heap.disks()[i].vx) << i;
      ASSERT_EQ(calendar.disks()[i].vy, heap.disks()[i].vy) << i;
    }
  }
}
