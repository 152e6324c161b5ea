// Single events against hand-computed results (SPEC section 1): a head-on elastic collision, an
// oblique collision on either side of the threshold u* (on g_n, not |g|), the TC model, a
// moving-piston hit, walls; the per-strip virial tally of a collision (SPEC section 3, piston
// frame); a collision predicted with a partner that has since been deflected is not carried out.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "cells/cell_size.hpp"
#include "scheduler/simulation.hpp"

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

// Five periodic rows of 10 d with the crossing hysteresis: two disks in adjacent rows, each turned
// back deep into its band by a head-on collision at t = 4 (A by C at y = 7, B by D at y = 33), are
// 26 d apart, more than L_y / 2 = 25 d, while both stay in their rows until they meet. The nearer
// image is then the wrong one; the y band is capped so that it never is: A and B must meet head-on
// at t = 16.5 (y = 19.5 and 20.5), with the hysteresis and without.
TEST(SingleEvents, PeriodicHysteresisKeepsTheNearerImageTheRightOne) {
  const Box box{20.0, 50.0, 1.0, true};
  for (const double hysteresis : {kCellHysteresis, 0.0}) {
    Simulation sim(box, CollisionRule{}, 0.0, 10.0,
                   make({{5, 11, 0, -1}, {5, 29, 0, 1}, {5, 2, 0, 1}, {5, 38, 0, -1}}), 0.0);
    ASSERT_EQ(sim.cells().ny, 5);
    sim.set_hysteresis(hysteresis);
    sim.advance_to(4.5);
    ASSERT_EQ(sim.counters.collisions, 2u);
    ASSERT_DOUBLE_EQ(sim.disks()[0].vy, 1.0);
    ASSERT_DOUBLE_EQ(sim.disks()[1].vy, -1.0);
    sim.advance_to(16.4);
    EXPECT_EQ(sim.counters.collisions, 3u) << "hysteresis " << hysteresis;  // (C and D meet across the seam at 14.5)
    sim.advance_to(16.6);
    EXPECT_EQ(sim.counters.collisions, 4u) << "hysteresis " << hysteresis;
    EXPECT_DOUBLE_EQ(sim.disks()[0].vy, -1.0) << "hysteresis " << hysteresis;
    EXPECT_DOUBLE_EQ(sim.disks()[1].vy, 1.0) << "hysteresis " << hysteresis;
    EXPECT_LE(sim.max_overlap(), 1e-12);
  }
}

// The threshold is on the normal impact speed g_n, not on |g|: in the oblique pair above |g| = 2
// and g_n = 1.6, so u* = 1.8 (between them) must be elastic, which only the g_n rule gives; u* = 1.5
// (inelastic under either rule) shows that the set-up does reach the threshold.
TEST(SingleEvents, ThresholdIsOnTheNormalImpactSpeed) {
  Simulation below(box10(), CollisionRule{0.5, 1.8, 0.0, false}, 0.0, 1.0, make({{3, 5, 2, 0}, {5, 5.6, 0, 0}}), 0.0);
  below.advance_to(0.7);
  ASSERT_EQ(below.counters.collisions, 1u);
  EXPECT_EQ(below.counters.inelastic, 0u);
  EXPECT_NEAR(below.disks()[0].vx, 0.72, 1e-14);  // impulse g_n = 1.6 along n = (0.8, 0.6)
  EXPECT_NEAR(below.disks()[1].vy, 0.96, 1e-14);
  EXPECT_EQ(below.dissipated, 0.0);
  EXPECT_NEAR(below.kinetic_energy(), 2.0, 1e-14);
  Simulation above(box10(), CollisionRule{0.5, 1.5, 0.0, false}, 0.0, 1.0, make({{3, 5, 2, 0}, {5, 5.6, 0, 0}}), 0.0);
  above.advance_to(0.7);
  ASSERT_EQ(above.counters.collisions, 1u);
  EXPECT_EQ(above.counters.inelastic, 1u);
  EXPECT_NEAR(above.disks()[0].vx, 1.04, 1e-14);  // impulse ½(1 + 0.5)·1.6 = 1.2
  EXPECT_NEAR(above.dissipated, 0.48, 1e-14);
}

namespace {
double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }
int sum(const std::vector<std::int32_t>& v) { return std::accumulate(v.begin(), v.end(), 0); }
}  // namespace

// The oblique pair (contact at t = 0.6, r = r_1 - r_0 = (0.8, 0.6) = n, g_n = 1.6), piston at rest:
// the virial sums are J n_x r_x = 0.64 J and J n_y r_y = 0.36 J, J = ½(1+e) g_n (1.2 inelastic,
// 1.6 elastic), in the strip of the contact point x_c = (4.2 + 5)/2 = 4.6: strip 9 of 0.5.
TEST(SingleEvents, VirialTallyOfAnObliqueCollision) {
  struct Case {
    double ustar, impulse, dissipated;
    bool inelastic;
  };
  for (const Case c : {Case{1.0, 1.2, 0.48, true}, Case{2.0, 1.6, 0.0, false}}) {
    Simulation sim(box10(), CollisionRule{0.5, c.ustar, 0.0, false}, 0.0, 1.0, make({{3, 5, 2, 0}, {5, 5.6, 0, 0}}), 0.0);
    StripTally tally;
    tally.resize(20);  // [0, 10) in strips of 0.5
    sim.tally = &tally;
    sim.advance_to(0.7);
    ASSERT_EQ(sim.counters.collisions, 1u);
    const double jxrx = c.impulse * 0.8 * 0.8, jyry = c.impulse * 0.6 * 0.6;
    EXPECT_NEAR(sum(tally.jxrx), jxrx, 1e-12 * jxrx) << "u* " << c.ustar;
    EXPECT_NEAR(sum(tally.jyry), jyry, 1e-12 * jyry) << "u* " << c.ustar;
    EXPECT_NEAR(tally.jxrx[9], jxrx, 1e-12 * jxrx);
    EXPECT_NEAR(tally.jyry[9], jyry, 1e-12 * jyry);
    EXPECT_EQ(sum(tally.collisions), 1);
    EXPECT_EQ(tally.collisions[9], 1);
    EXPECT_EQ(sum(tally.inelastic), c.inelastic ? 1 : 0);
    EXPECT_EQ(tally.inelastic[9], c.inelastic ? 1 : 0);
    EXPECT_NEAR(sum(tally.dissipation), c.dissipated, 1e-14);
    EXPECT_NEAR(tally.dissipation[9], c.dissipated, 1e-14);
  }
}

// The same pair further out, the piston moving at u_p = 1.5 from t = 0 (disk 0 outruns it): disk 0
// at (3, 5) with v = (2, 0) touches disk 1 at rest at (9, 5.6) at t = 2.6, when x_p = 3.9; the
// contact point x_c = (8.2 + 9)/2 = 8.6 is at x' = x_c - x_p = 4.7 in the piston frame: strip 9,
// not the lab frame's strip 17.
TEST(SingleEvents, VirialTallyIsInThePistonFrame) {
  const Box box{20.0, 10.0, 1.0, false};
  Simulation sim(box, CollisionRule{0.5, 1.0, 0.0, false}, 1.5, 1.0, make({{3, 5, 2, 0}, {9, 5.6, 0, 0}}), 0.0);
  sim.start_piston();
  StripTally tally;
  tally.resize(40);
  sim.tally = &tally;
  sim.advance_to(2.7);
  ASSERT_EQ(sim.counters.collisions, 1u);
  EXPECT_EQ(sim.counters.piston_hits, 0u);
  EXPECT_NEAR(sim.piston_position(2.6), 3.9, 1e-14);
  EXPECT_EQ(tally.collisions[9], 1);
  EXPECT_EQ(tally.collisions[17], 0);
  EXPECT_EQ(sum(tally.collisions), 1);
  EXPECT_EQ(tally.inelastic[9], 1);
  EXPECT_NEAR(tally.jxrx[9], 1.2 * 0.64, 1e-12);
  EXPECT_NEAR(tally.jyry[9], 1.2 * 0.36, 1e-12);
  EXPECT_NEAR(tally.dissipation[9], 0.48, 1e-14);
}

// TC model: every disk-disk collision (elastic ones too) starts a disk's t_c. On y = 5: B at x = 2
// moving at 0.5 hits A at rest at x = 3.5 at t = 1, below u* = 1 (elastic: A takes 0.5, B stops at
// 2.5); A then meets C, coming at -2 from x = 7.75, at t = 1.5 (A at 3.75, C at 4.75), with
// g_n = 2.5 > u*. With t_c = 1 that is within t_c of A's elastic collision: elastic, A and C swap
// velocities. With t_c = 0.4 it is not: inelastic, impulse ½(1 + 0.5)·2.5 = 1.875, A: -1.375,
// C: -0.125, dissipated ¼(1 - 0.25)·6.25 = 1.171875. (A then reaches B again at t > 1.6.)
TEST(SingleEvents, TcModelCountsElasticCollisionsToo) {
  const Disks abc = make({{3.5, 5, 0, 0}, {2, 5, 0.5, 0}, {7.75, 5, -2, 0}});
  const Box box{20.0, 10.0, 1.0, false};
  {
    Simulation sim(box, CollisionRule{0.5, 1.0, 1.0, false}, 0.0, 1.0, abc, 0.0);
    const double ke0 = sim.kinetic_energy();
    sim.advance_to(1.2);
    ASSERT_EQ(sim.counters.collisions, 1u);
    EXPECT_EQ(sim.counters.inelastic, 0u);
    EXPECT_DOUBLE_EQ(sim.disks()[0].vx, 0.5);
    sim.advance_to(1.55);
    ASSERT_EQ(sim.counters.collisions, 2u);
    EXPECT_EQ(sim.counters.inelastic, 0u);
    EXPECT_NEAR(sim.kinetic_energy(), ke0, 1e-14 * ke0);
    EXPECT_EQ(sim.dissipated, 0.0);
    EXPECT_NEAR(sim.disks()[0].vx, -2.0, 1e-14);
    EXPECT_NEAR(sim.disks()[1].vx, 0.0, 1e-14);
    EXPECT_NEAR(sim.disks()[2].vx, 0.5, 1e-14);
  }
  {
    Simulation sim(box, CollisionRule{0.5, 1.0, 0.4, false}, 0.0, 1.0, abc, 0.0);
    const double ke0 = sim.kinetic_energy();
    sim.advance_to(1.55);
    ASSERT_EQ(sim.counters.collisions, 2u);
    EXPECT_EQ(sim.counters.inelastic, 1u);
    EXPECT_NEAR(sim.disks()[0].vx, -1.375, 1e-14);
    EXPECT_NEAR(sim.disks()[2].vx, -0.125, 1e-14);
    EXPECT_NEAR(sim.dissipated, 1.171875, 1e-14);
    EXPECT_NEAR(sim.kinetic_energy(), ke0 - 1.171875, 1e-13);
  }
}

// A stale prediction is not carried out. A at (2, 5) moving at (1, 0) is predicted to touch B at
// rest at (5, 5) at t = 2; but C at (5, 6.1) coming down at 0.2 hits B head-on at t = 0.5 (B takes
// (0, -0.2), C stops). At t = 2, B - A = (1, -0.3): 1.044 apart, still approaching (a collision
// there would be at a distance). The real contact: B - A = (3 - t, 0.1 - 0.2 t), |B - A|² = 1, i.e.
// 1.04 t² - 6.04 t + 8.01 = 0, t* = (6.04 - √3.16)/2.08 = 2.0492; elastic, g_n = (1, 0.2)·n.
TEST(SingleEvents, CollisionWithADeflectedPartnerIsNotCarriedOut) {
  // (cells of 5: A and B are neighbours from the start, so A predicts B at t = 2)
  Simulation sim(box10(), CollisionRule{}, 0.0, 5.0, make({{2, 5, 1, 0}, {5, 5, 0, 0}, {5, 6.1, 0, -0.2}}), 0.0);
  ASSERT_EQ(sim.disks()[0].candidate.partner, 1);
  EXPECT_NEAR(sim.disks()[0].candidate.t, 2.0, 1e-14);
  sim.advance_to(0.6);
  ASSERT_EQ(sim.counters.collisions, 1u);
  EXPECT_NEAR(sim.disks()[1].vy, -0.2, 1e-15);
  sim.advance_to(2.01);
  EXPECT_EQ(sim.counters.collisions, 1u);  // nothing at t = 2
  EXPECT_GE(sim.counters.stale, 1u);       // A's prediction was discarded
  EXPECT_EQ(sim.disks()[0].vx, 1.0);
  EXPECT_EQ(sim.disks()[0].vy, 0.0);
  sim.advance_to(2.1);
  ASSERT_EQ(sim.counters.collisions, 2u);
  const double ts = (6.04 - std::sqrt(3.16)) / 2.08;
  const double nx = 3 - ts, ny = 0.1 - 0.2 * ts;  // |n| = 1 at contact
  const double gn = 1.0 * nx + 0.2 * ny;
  const Disks& s = sim.disks();
  EXPECT_NEAR(s[0].vx, 1.0 - gn * nx, 1e-12);
  EXPECT_NEAR(s[0].vy, 0.0 - gn * ny, 1e-12);
  EXPECT_NEAR(s[1].vx, 0.0 + gn * nx, 1e-12);
  EXPECT_NEAR(s[1].vy, -0.2 + gn * ny, 1e-12);
  // at the contact time the pair is exactly d apart
  const double rx = s[1].x_at(ts) - s[0].x_at(ts), ry = s[1].y_at(ts) - s[0].y_at(ts);
  EXPECT_NEAR(std::sqrt(rx * rx + ry * ry), 1.0, 1e-9);
  EXPECT_LT(sim.max_overlap(), 1e-12);
}
