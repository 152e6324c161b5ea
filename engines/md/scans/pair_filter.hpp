// A conservative single-precision pre-test for the pair scans of the MD engine: "may disks i and j
// meet?" for eight neighbours at once, on 16-byte tracks (position at a common reference time,
// velocity) instead of the 64-byte disk lines. Most pairs of a scan do not meet; only those that
// pass are tested again in double precision (Simulation::scan_prefiltered), on the disks' own data, so
// the events are exactly those of the double-precision test alone (bit for bit).
//
// The test (prediction.hpp) is: the pair approaches, b = r·w < 0, and the line of relative motion
// passes within d, |r × w| < d |w| (the same as disc = b² - w²(r² - d²) > 0), with r = r_j - r_i
// and w = v_j - v_i at the same time. In single precision r and w carry errors of at most `pos`
// and `vel` (bounded by FilterBounds from the sizes involved, with a 32-fold margin), so b and
// r × w err by at most tol = pos |w| + vel |r|; the pre-test widens both conditions by that much
// (written with squares, no square roots) and so passes every pair that meets.
#pragma once
#include <cstdint>
#include <cstring>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace granular::md {

// A disk's position at the reference time and its velocity, rounded to single precision.
struct alignas(16) Track {
  float x = 0, y = 0, vx = 0, vy = 0;
};
static_assert(sizeof(Track) == 16);

struct FilterBounds {
  float pos2 = 0;      // pos²: the error bound of a separation
  float vel2 = 0;      // vel²: the error bound of a relative velocity
  float d_wide2 = 0;   // (1 + 2^-10) (d + 2 pos)²
  float d2 = 0;        // d²
  float ly = 0, half_ly = 0;  // periodic y

  FilterBounds() = default;
  // Positions within `extent` of the origin (at the reference time and now), speeds (|vx| + |vy|)
  // below vmax: single-precision round-off is below 6·2^-24 of the sizes, bounded here by 2^-19
  // of them. margin > 1 widens the test (tests: with a huge margin every pair passes).
  FilterBounds(double extent, double vmax, double d, double ly_, double margin = 1.0) {
    const double k = 0x1p-19 * margin, pos = k * extent, vel = k * vmax;
    pos2 = static_cast<float>(pos * pos);
    vel2 = static_cast<float>(vel * vel);
    d_wide2 = static_cast<float>((1 + 0x1p-10) * (d + 2 * pos) * (d + 2 * pos));
    d2 = static_cast<float>(d * d);
    ly = static_cast<float>(ly_);
    half_ly = static_cast<float>(0.5 * ly_);
  }
};

namespace filter_detail {
using Float4 = float __attribute__((vector_size(16)));
using Float8 = float __attribute__((vector_size(32)));
using Int8 = std::int32_t __attribute__((vector_size(32)));
}  // namespace filter_detail

// Bit k set: disk ids[k] (k < 8) may meet disk i (whose track is ti) now;
// tau: now - the reference time of the tracks.
template <bool Periodic>
inline unsigned may_meet8(const Track* tracks, const std::int32_t* ids, const Track& ti, float tau, const FilterBounds& f) {
  using namespace filter_detail;
  // (1) Eight tracks, transposed to x, y, vx, vy vectors (records k and k + 4 share a register).
  Float8 c[4];
  for (int k = 0; k < 4; ++k) {
    Float4 lo, hi;
    std::memcpy(&lo, &tracks[ids[k]], sizeof lo);
    std::memcpy(&hi, &tracks[ids[k + 4]], sizeof hi);
    c[k] = __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
  }
  const Float8 t0 = __builtin_shufflevector(c[0], c[1], 0, 8, 1, 9, 4, 12, 5, 13);
  const Float8 t1 = __builtin_shufflevector(c[2], c[3], 0, 8, 1, 9, 4, 12, 5, 13);
  const Float8 t2 = __builtin_shufflevector(c[0], c[1], 2, 10, 3, 11, 6, 14, 7, 15);
  const Float8 t3 = __builtin_shufflevector(c[2], c[3], 2, 10, 3, 11, 6, 14, 7, 15);
  const Float8 x = __builtin_shufflevector(t0, t1, 0, 1, 8, 9, 4, 5, 12, 13);
  const Float8 y = __builtin_shufflevector(t0, t1, 2, 3, 10, 11, 6, 7, 14, 15);
  const Float8 vx = __builtin_shufflevector(t2, t3, 0, 1, 8, 9, 4, 5, 12, 13);
  const Float8 vy = __builtin_shufflevector(t2, t3, 2, 3, 10, 11, 6, 7, 14, 15);
  // (2) r and w now, b = r·w, r × w, and the widened conditions
  const Float8 wx = vx - ti.vx, wy = vy - ti.vy;
  const Float8 rx = (x - ti.x) + wx * tau;
  Float8 ry = (y - ti.y) + wy * tau;
  if constexpr (Periodic) {
    const Float8 zero = Float8{}, up = zero + f.ly;
    ry -= ry > f.half_ly ? up : zero;
    ry += ry < -f.half_ly ? up : zero;
  }
  const Float8 w2 = wx * wx + wy * wy, r2 = rx * rx + ry * ry;
  const Float8 b = rx * wx + ry * wy, cross = rx * wy - ry * wx;
  const Float8 tol2 = 2 * (f.pos2 * w2 + f.vel2 * r2);  // ≥ tol²
  // b < tol, and |r × w| < d (|w| + vel) + 2 tol, squared with (a + e)² ≤ (1 + 2^-10) a² + 1025 e²
  const Int8 approaching = (b < 0.0f) | (b * b < tol2);
  const Int8 passing = cross * cross < f.d_wide2 * w2 + 2050.0f * f.vel2 * (f.d2 + 4.0f * r2);
  const Int8 m = approaching & passing;
#if defined(__AVX__)
  return static_cast<unsigned>(_mm256_movemask_ps(reinterpret_cast<__m256>(m)));
#else
  unsigned bits = 0;
  for (int k = 0; k < 8; ++k) bits |= static_cast<unsigned>(m[k] & 1) << k;
  return bits;
#endif
}

}  // namespace granular::md
