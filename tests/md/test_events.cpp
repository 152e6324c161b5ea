// Single events against hand-computed results (SPEC section 1): a head-on elastic collision, an
// oblique collision on either side of the threshold u*, the TC model, a moving-piston hit, walls.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "simulation.hpp"

using namespace granular::md;

namespace {
Disks make(std::initializer_list<std::array<double, 4>> list) {
  Disks s;
  s.resize(list.size());
  std::size_t i = 0;
  for (const auto& a : list) {
    s[i].x = a[0]; s[i].y = a[1]; s[i].vx = a[2]; s[i].vy = a[3];
    ++i;
  }
  return s;
}
Box box10() { return Box{10.0, 10.0, 1.0, false}; }
}  // namespace

TEST(SingleEvents, HeadOnElasticSwapsVelocities) {
  Simulation sim(box10(), CollisionRule{1.0, 0.0, 0.0, false}, 0.0, 1.0, make({{3, 5, 1, 0}, {6, 5, -1, 0}}), 0.0);
  sim.advance_to(1.5);  // contact at t = 1 (gap 2, closing speed 2)
  const Disks& s = sim.disks();
  EXPECT_EQ(sim.counters.collisions, 1u);
  EXPECT_DOUBLE_EQ(s[0].vx, -1.0);
  EXPECT_DOUBLE_EQ(s[1].vx, 1.0);
  EXPECT_NEAR(s[0].x_at(1.5), 3.5, 1e-14);
  EXPECT_NEAR(s[1].x_at(1.5), 5.5, 1e-14);
  EXPECT_DOUBLE_EQ(sim.dissipated, 0.0);
}

// Disk 0 at (3, 5) with v = (2, 0) meets disk 1 at rest at (5, 5.6), d = 1: contact at t = 0.6 with
// n = (0.8, 0.6) and g_n = 1.6.
TEST(SingleEvents, ObliqueInelasticAboveThreshold) {
  Simulation sim(box10(), CollisionRule{0.5, 1.0, 0.0, false}, 0.0, 1.0, make({{3, 5, 2, 0}, {5, 5.6, 0, 0}}), 0.0);
  sim.advance_to(0.7);
  const Disks& s = sim.disks();
  ASSERT_EQ(sim.counters.collisions, 1u);
  EXPECT_EQ(sim.counters.inelastic, 1u);
  // impulse ½(1 + 0.5)·1.6 = 1.2 along n
  EXPECT_NEAR(s[0].vx, 1.04, 1e-14);
  EXPECT_NEAR(s[0].vy, -0.72, 1e-14);
  EXPECT_NEAR(s[1].vx, 0.96, 1e-14);
  EXPECT_NEAR(s[1].vy, 0.72, 1e-14);
  EXPECT_NEAR(sim.dissipated, 0.48, 1e-14);  // ¼(1 - ε²) g_n²
  EXPECT_NEAR(sim.kinetic_energy(), 2.0 - 0.48, 1e-14);
}

TEST(SingleEvents, ObliqueElasticBelowThreshold) {
  Simulation sim(box10(), CollisionRule{0.5, 2.0, 0.0, false}, 0.0, 1.0, make({{3, 5, 2, 0}, {5, 5.6, 0, 0}}), 0.0);
  sim.advance_to(0.7);
  const Disks& s = sim.disks();
  ASSERT_EQ(sim.counters.collisions, 1u);
  EXPECT_EQ(sim.counters.inelastic, 0u);
  EXPECT_NEAR(s[0].vx, 0.72, 1e-14);
  EXPECT_NEAR(s[0].vy, -0.96, 1e-14);
  EXPECT_NEAR(s[1].vx, 1.28, 1e-14);
  EXPECT_NEAR(s[1].vy, 0.96, 1e-14);
  EXPECT_EQ(sim.dissipated, 0.0);
  EXPECT_NEAR(sim.kinetic_energy(), 2.0, 1e-14);
}

TEST(SingleEvents, ElasticDuringThermalisation) {
  Simulation sim(box10(), CollisionRule{0.5, 0.0, 0.0, true}, 0.0, 1.0, make({{3, 5, 2, 0}, {5, 5.6, 0, 0}}), 0.0);
  sim.advance_to(0.7);
  EXPECT_EQ(sim.counters.inelastic, 0u);
  EXPECT_NEAR(sim.kinetic_energy(), 2.0, 1e-14);
}

TEST(CollisionRule, ThresholdAndTcModel) {
  const CollisionRule r{0.8, 10.0, 0.1, false};
  EXPECT_EQ(r.restitution(9.99, 5.0, 0.0, 0.0), 1.0);
  EXPECT_EQ(r.restitution(10.0, 5.0, 0.0, 0.0), 1.0);  // g_n = u* is not above the threshold
  EXPECT_EQ(r.restitution(10.01, 5.0, 0.0, 0.0), 0.8);
  EXPECT_EQ(r.restitution(20.0, 5.0, 4.95, 0.0), 1.0);  // within t_c of disk i's last collision
  EXPECT_EQ(r.restitution(20.0, 5.0, 0.0, 4.95), 1.0);
  EXPECT_EQ(r.restitution(20.0, 5.0, 4.85, 4.85), 0.8);
  const CollisionOutcome o = collision_outcome(2.0, 0.5);
  EXPECT_DOUBLE_EQ(o.impulse, 1.5);
  EXPECT_DOUBLE_EQ(o.dissipated, 0.75);
  EXPECT_TRUE(o.inelastic);
}

// Disk at (3, 5), v = (-1, 0), d = 1; the piston starts at t = 0 with u_p = 2: x - ½ = 2t at
// t = 5/6, v_x' = 2·2 - (-1) = 5, work ½(25 - 1) = 12; then the far wall (x = 9.5) at t = 2.3.
TEST(SingleEvents, MovingPistonHitAndFarWall) {
  Simulation sim(box10(), CollisionRule{1.0, 0.0, 0.0, false}, 2.0, 1.0, make({{3, 5, -1, 0}}), 0.0);
  sim.start_piston();
  sim.advance_to(1.0);
  const Disks& s = sim.disks();
  EXPECT_EQ(sim.counters.piston_hits, 1u);
  EXPECT_DOUBLE_EQ(s[0].vx, 5.0);
  EXPECT_NEAR(s[0].x_at(1.0), 3.0, 1e-13);
  EXPECT_NEAR(sim.piston_work, 12.0, 1e-13);
  EXPECT_NEAR(sim.piston_position(1.0), 2.0, 1e-15);
  sim.advance_to(2.5);
  EXPECT_EQ(sim.counters.wall_hits, 1u);
  EXPECT_DOUBLE_EQ(s[0].vx, -5.0);
  EXPECT_NEAR(s[0].x_at(2.5), 9.5 - 5.0 * 0.2, 1e-12);
}

TEST(SingleEvents, PistonAtRestAndSideWalls) {
  // Moves down-left: bottom wall at y = 0.5 (t = 1), then the resting piston at x = 0.5 (t = 2.5).
  Simulation sim(box10(), CollisionRule{}, 3.0, 1.0, make({{3, 1.5, -1, -1}}), 0.0);
  sim.advance_to(3.0);
  const Disks& s = sim.disks();
  EXPECT_EQ(sim.counters.wall_hits, 1u);
  EXPECT_EQ(sim.counters.piston_hits, 1u);
  EXPECT_DOUBLE_EQ(s[0].vx, 1.0);
  EXPECT_DOUBLE_EQ(s[0].vy, 1.0);
  EXPECT_NEAR(s[0].x_at(3.0), 1.0, 1e-13);
  EXPECT_NEAR(s[0].y_at(3.0), 2.5, 1e-13);
  EXPECT_EQ(sim.piston_work, 0.0);  // a resting piston does no work
}

TEST(SingleEvents, TouchingApproachingPairCollidesAtOnceSeparatingNever) {
  Simulation a(box10(), CollisionRule{}, 0.0, 1.0, make({{4, 5, 1, 0}, {5, 5, 0, 0}}), 0.0);
  a.advance_to(0.0);
  EXPECT_EQ(a.counters.collisions, 1u);
  EXPECT_DOUBLE_EQ(a.disks()[1].vx, 1.0);
  Simulation b(box10(), CollisionRule{}, 0.0, 1.0, make({{4, 5, -1, 0}, {5, 5, 0, 0}}), 0.0);
  b.advance_to(3.0);
  EXPECT_EQ(b.counters.collisions, 0u);
}

TEST(SingleEvents, PeriodicWrapCollision) {
  // Disk 0 near the top moving up meets disk 1 near the bottom through the periodic boundary.
  Box box{10.0, 10.0, 1.0, true};
  Simulation sim(box, CollisionRule{}, 0.0, 1.0, make({{5, 9.5, 0, 1}, {5, 0.5, 0, 0}}), 0.0);
  sim.advance_to(0.5);  // gap 1 - 1 = 0 after the wrap: contact at once
  EXPECT_EQ(sim.counters.collisions, 1u);
  EXPECT_DOUBLE_EQ(sim.disks()[1].vy, 1.0);
}

// Periodic y needs at least 5 cell rows: with 3, every row is next to every other both ways round,
// a scan takes the nearer image of each pair, and a pair approaching through the other one was
// never tested (the disks passed through each other). 3 or 4 rows are refused; with 5 (L_y = 3,
// cells of 0.6, d = 0.3) a disk at rest at y = 0.05 and one at y = 1.6 coming down at unit speed
// meet head-on at t = (1.55 - 0.3) / 1 = 1.25 and swap velocities.
TEST(SingleEvents, PeriodicNeedsFiveRowsAndThenMeetsThroughTheNearImage) {
  const Box box{10.0, 3.0, 0.3, true};
  const Disks pair = make({{5, 0.05, 0, 0}, {5, 1.6, 0, -1}});
  EXPECT_THROW(Simulation(box, CollisionRule{}, 0.0, 1.0, pair, 0.0), std::invalid_argument);   // 3 rows
  EXPECT_THROW(Simulation(box, CollisionRule{}, 0.0, 0.75, pair, 0.0), std::invalid_argument);  // 4 rows
  Simulation sim(box, CollisionRule{}, 0.0, 0.6, pair, 0.0);
  sim.advance_to(1.2);
  EXPECT_EQ(sim.counters.collisions, 0u);
  sim.advance_to(1.5);
  EXPECT_EQ(sim.counters.collisions, 1u);
  EXPECT_DOUBLE_EQ(sim.disks()[0].vy, -1.0);
  EXPECT_DOUBLE_EQ(sim.disks()[1].vy, 0.0);
  EXPECT_LE(sim.max_overlap(), 1e-12);
}
