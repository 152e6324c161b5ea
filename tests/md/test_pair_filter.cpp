// The single-precision pre-test of the pair scans (pair_filter.hpp) against the double-precision
// test it stands in front of (b = r·w < 0 and disc = b² - w²(r² - d²) > 0): it must pass every pair
// that meets, including grazing and nearly parallel ones, far from the origin, long after the
// reference time and across the periodic seam, and should let few others through.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "scans/pair_filter.hpp"

using namespace granular::md;

namespace {
struct State {
  double x, y, vx, vy;  // now
};
bool meets(const State& i, const State& j, double d, double ly, bool periodic) {
  const double rx = j.x - i.x;
  double ry = j.y - i.y;
  if (periodic) {
    if (ry > 0.5 * ly) ry -= ly;
    if (ry < -0.5 * ly) ry += ly;
  }
  const double wx = j.vx - i.vx, wy = j.vy - i.vy;
  const double b = rx * wx + ry * wy, c = rx * rx + ry * ry - d * d;
  return b < 0.0 && b * b - (wx * wx + wy * wy) * c > 0.0;
}
// The track as the engine keeps it: position back at the reference time (tau ago), velocity.
Track track(const State& s, double tau) {
  return {static_cast<float>(s.x - s.vx * tau), static_cast<float>(s.y - s.vy * tau), static_cast<float>(s.vx),
          static_cast<float>(s.vy)};
}
}  // namespace

TEST(PairFilter, PassesEveryPairThatMeetsAndFewOthers) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double d = 0.039, lx = 1000.0, ly = 17.2, vmax = 40.0;
  long meeting = 0, passed = 0, total = 0;
  for (bool periodic : {false, true}) {
    for (int trial = 0; trial < 40000; ++trial) {
      const double tau = (trial % 4 == 0 ? 0.0 : u(rng)) * lx / vmax;  // up to the rebase limit
      const FilterBounds bounds(4 * (lx + d), vmax, d, ly, 1.0);
      State si{u(rng) * lx, u(rng) * ly, vmax * (u(rng) - 0.5), vmax * (u(rng) - 0.5)};
      std::vector<State> sj(8);
      for (int k = 0; k < 8; ++k) {
        // neighbours within a few diameters; aimed at i with an impact parameter near d (grazing),
        // or nearly parallel to it, or anywhere
        const double a = 2 * M_PI * u(rng), dist = d * (1 + 20 * u(rng));
        State s{si.x + dist * std::cos(a), si.y + dist * std::sin(a), 0, 0};
        if (periodic && k < 2) s.y += (s.y > 0.5 * ly ? -ly : ly);  // across the seam
        const int kind = k % 4;
        if (kind == 0 || kind == 1) {
          const double speed = 1e-3 + vmax * 0.4 * u(rng);
          const double impact = d * (1 + (kind == 0 ? 1e-6 : 1e-3) * (2 * u(rng) - 1));
          const double off = std::asin(std::min(1.0, impact / dist)) * (u(rng) < 0.5 ? -1 : 1);
          const double dir = a + M_PI + off;  // relative velocity of j, towards i
          s.vx = si.vx + speed * std::cos(dir);
          s.vy = si.vy + speed * std::sin(dir);
        } else if (kind == 2) {
          s.vx = si.vx * (1 + 1e-7 * (u(rng) - 0.5));
          s.vy = si.vy * (1 - 1e-7 * (u(rng) - 0.5));
        } else {
          s.vx = vmax * (u(rng) - 0.5);
          s.vy = vmax * (u(rng) - 0.5);
        }
        sj[k] = s;
      }
      std::vector<Track> tracks(9);
      std::vector<std::int32_t> ids(8);
      for (int k = 0; k < 8; ++k) {
        tracks[k] = track(sj[k], tau);
        ids[k] = k;
      }
      const Track ti = track(si, tau);
      const unsigned bits = periodic ? may_meet8<true>(tracks.data(), ids.data(), ti, static_cast<float>(tau), bounds)
                                     : may_meet8<false>(tracks.data(), ids.data(), ti, static_cast<float>(tau), bounds);
      for (int k = 0; k < 8; ++k) {
        const bool m = meets(si, sj[k], d, ly, periodic), p = (bits >> k) & 1u;
        ASSERT_TRUE(!m || p) << "a meeting pair was filtered out: trial " << trial << " lane " << k;
        if (k % 4 == 3) {  // the typical pairs of a scan
          meeting += m;
          passed += p;
          ++total;
        }
      }
    }
  }
  // and it is tight: of the typical pairs (about 5 % meet) few pass that do not meet, even with
  // the bounds of a box 1000 long, a reference time 25 ago and speeds up to 40 (widening the
  // impact parameter by up to 0.2 d here; 0.03 d in the paper's box)
  EXPECT_GT(meeting, total / 100);
  EXPECT_LT(passed, 1.6 * meeting);
  EXPECT_LT(passed, total / 10);
  std::printf("typical pairs: %ld, meeting %ld, passing %ld\n", total, meeting, passed);
}

TEST(PairFilter, NeverPassesTheDiskItself) {
  const FilterBounds bounds(400.0, 10.0, 0.04, 17.2, 1.0);
  std::vector<Track> tracks(1, Track{123.4f, 5.6f, -3.0f, 2.0f});
  std::vector<std::int32_t> ids(8, 0);
  EXPECT_EQ(may_meet8<false>(tracks.data(), ids.data(), tracks[0], 3.0f, bounds), 0u);
  EXPECT_EQ(may_meet8<true>(tracks.data(), ids.data(), tracks[0], 3.0f, bounds), 0u);
}
