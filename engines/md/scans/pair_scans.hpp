// The pair scans of the scheduler: the earliest collision of disk i (at now) with the disks of a set
// of cells (the 3 x 3 around it, or the 3 newly adjacent after a crossing), by the test of
// dynamics/prediction.hpp (approaching, b < 0, and meeting, disc > 0; then the contact time). Two
// ways, identical in their results:
//  - pre-tested: a single-precision pre-test (scans/pair_filter.hpp) on 16-byte tracks, eight disks
//    at once, then the double-precision test for the few that pass (when few pairs meet: cells of
//    many diameters);
//  - direct: the double-precision test on every disk line, four at once, fetched together (when
//    many meet: the pre-test would make their fetches wait for it).
// Only disk i records the earliest pair as its candidate: also handing it to the partner was
// measured to cost more than it saves, as it multiplies stale events.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "cells/cell_grid.hpp"
#include "cells/cell_size.hpp"
#include "dynamics/disks.hpp"
#include "dynamics/prediction.hpp"
#include "scans/pair_filter.hpp"
#include "support/huge_pages.hpp"

namespace granular::md {

// The scan: pre-tested automatically (cells of at least kPrefilterCells diameters), always or never
// (benchmarks, tests: the results are the same).
enum class Prefilter { Auto, On, Off };

class PairScans {
 public:
  void reset(const Box& box, std::size_t n) {
    d_ = box.d;
    d2_ = box.d * box.d;
    ly_ = box.ly;
    periodic_ = box.periodic;
    tracks_.resize(n);
  }
  // Bound of |x|, |y| of the disks for the pre-test's round-off (periodic y: beyond [0, L_y) by the
  // hysteresis band).
  void set_extent(double extent) { extent_ = extent; }
  // Room for the ids of 9 whole cell rows and the padding (the rows widen when a cell fills up).
  void size_buffer(const CellGrid& cells) {
    const std::size_t need = 9 * static_cast<std::size_t>(std::max(cells.max_count(), CellGrid::kInline) + 2) + 8;
    if (ids_.size() < need) ids_.resize(need);
  }
  // The scan for cells of the given side, and the tracks it reads (from now; none for the direct scan).
  void choose(Prefilter mode, double cell_size, const DiskVector& disks, double now) {
    mode_ = mode;
    prefilter_ = mode == Prefilter::On || (mode == Prefilter::Auto && cell_size >= kPrefilterCells * d_);
    rebase(disks, now);
  }
  void choose(double cell_size, const DiskVector& disks, double now) { choose(mode_, cell_size, disks, now); }
  bool prefiltered() const { return prefilter_; }
  // Widens the pre-test's error bounds by a factor (tests: a huge one lets every pair through).
  void set_margin(double margin, const DiskVector& disks, double now) {
    margin_ = margin;
    rebase(disks, now);
  }

  // The single-precision track of disk i after its velocity or position changed.
  [[gnu::always_inline]] void update(std::int32_t i, const DiskVector& disks, double now) {
    if (!prefilter_) return;  // (the direct scans do not read them: rebuilt when switched on)
    const Disk& di = disks[i];
    tracks_[i] = {static_cast<float>(di.x_at(t_ref_)), static_cast<float>(di.y_at(t_ref_)), static_cast<float>(di.vx),
                  static_cast<float>(di.vy)};
    const double v = std::abs(di.vx) + std::abs(di.vy);
    if (v > vmax_) {  // (rare after the first few collisions)
      if ((now - t_ref_) * v > extent_) return rebase(disks, now);
      vmax_ = v;
      // extent: positions now and at the reference time, which is at most extent_ / vmax_ ago
      bounds_ = FilterBounds(4 * extent_, vmax_, d_, ly_, margin_);
    }
  }
  // All tracks from a new reference time (now), which keeps the pre-test's error bounds small.
  void rebase(const DiskVector& disks, double now) {
    t_ref_ = now;
    vmax_ = -1.0;  // (the first track sets the bounds)
    for (std::size_t i = 0; i < disks.size(); ++i) update(static_cast<std::int32_t>(i), disks, now);
  }
  // (rarely: keeps the pre-test's bounds tight)
  [[gnu::always_inline]] void rebase_if_stale(const DiskVector& disks, double now) {
    if ((now - t_ref_) * vmax_ > extent_) rebase(disks, now);
  }

  // Lowers best to the earliest collision of disk i (at now) with the disks of the Count cells,
  // leaving out disk `excluded`.
  template <int Count>
  [[gnu::always_inline]] void scan(std::int32_t i, const int* cells, const CellGrid& grid, const DiskVector& disks,
                                   double now, Candidate& best, std::int32_t excluded) {
    // The ids of the cells' disks in one buffer (whole rows copied, no branch on the counts),
    // padded with i itself to a multiple of eight (a disk never meets itself).
    std::int32_t* ids = ids_.data();
    const int len = grid.copy_members<Count>(cells, ids);
    for (int u = 0; u < 8; ++u) ids[len + u] = i;
    if (prefilter_) {
      if (periodic_) prefiltered<true>(i, ids, len, disks, now, best, excluded);
      else prefiltered<false>(i, ids, len, disks, now, best, excluded);
    } else {
      if (periodic_) direct<true>(i, ids, len, disks, now, best, excluded);
      else direct<false>(i, ids, len, disks, now, best, excluded);
    }
  }
  // What a scan of the given cells reads first: the tracks (four to a line) or the disk lines of
  // their first members.
  void prefetch_first_members(const int* cells, const CellGrid& grid, const DiskVector& disks) const {
    if (prefilter_) {
      for (int c = 0; c < 9; ++c)
        for (int k = 0; k < 3; ++k) __builtin_prefetch(&tracks_[grid.first_id(cells[c], k)]);
    } else {
      for (int c = 0; c < 9; ++c) {
        __builtin_prefetch(&disks[grid.first_id(cells[c], 0)]);
        __builtin_prefetch(&disks[grid.first_id(cells[c], 1)]);
      }
    }
  }

 private:
  template <bool Periodic>
  [[gnu::always_inline]] inline void prefiltered(std::int32_t i, const std::int32_t* ids, int len, const DiskVector& disks,
                                          double now, Candidate& best, std::int32_t excluded) const;
  template <bool Periodic>
  [[gnu::always_inline]] inline void direct(std::int32_t i, const std::int32_t* ids, int len, const DiskVector& disks,
                                     double now, Candidate& best, std::int32_t excluded) const;

  double d_ = 0.0, d2_ = 0.0, ly_ = 0.0;
  bool periodic_ = false;
  std::vector<std::int32_t> ids_;  // ids of the disks of the cells being scanned
  std::vector<Track, HugePageAllocator<Track>> tracks_;  // per disk, for the pre-test
  double t_ref_ = 0.0;   // reference time of the tracks
  double vmax_ = 0.0;    // bound of |vx| + |vy| over the tracks
  FilterBounds bounds_;  // of the pre-test's round-off, from extent_ and vmax_
  double margin_ = 1.0;
  double extent_ = 0.0;
  Prefilter mode_ = Prefilter::Auto;
  bool prefilter_ = true;
};

template <bool Periodic>
void PairScans::prefiltered(std::int32_t i, const std::int32_t* ids, int len, const DiskVector& disks, double now,
                            Candidate& best, std::int32_t excluded) const {
  const Disk& di = disks[i];
  const double xi = di.x, yi = di.y, vxi = di.vx, vyi = di.vy, d2 = d2_, ly = ly_;
  const Track ti = tracks_[i];
  const float tau = static_cast<float>(now - t_ref_);
  for (int g = 0; g < len; g += 8) {
    // (1) Eight disks at once, in single precision on their tracks: which may meet disk i (never i
    // itself). Most do not.
    unsigned meet = may_meet8<Periodic>(tracks_.data(), ids + g, ti, tau, bounds_);
    // (2) Those that may: the test in double precision on the disks' own data, then their contact
    // time; the earliest is disk i's candidate.
    while (meet) {
      const int u = __builtin_ctz(meet);
      meet &= meet - 1;
      const std::int32_t j = ids[g + u];
      const Disk& dj = disks[j];
      const double dt = now - dj.t;
      const double rx = dj.x + dj.vx * dt - xi;
      double ry = dj.y + dj.vy * dt - yi;
      if constexpr (Periodic) {
        if (ry > 0.5 * ly) ry -= ly;
        if (ry < -0.5 * ly) ry += ly;
      }
      const double wx = dj.vx - vxi, wy = dj.vy - vyi;
      const double b = rx * wx + ry * wy;
      const double c = rx * rx + ry * ry - d2;
      const double disc = b * b - (wx * wx + wy * wy) * c;
      if (b < 0.0 && disc > 0.0) {
        const double t = now + contact_time(b, c, disc);
        if (t < best.t && j != excluded) best = {t, j, dj.count};
      }
    }
  }
}

namespace scan_detail {
// Four doubles (one AVX register, two SSE2 ones): GCC/Clang vector extensions, element-wise IEEE
// arithmetic, so the results are bit for bit those of the scalar formulas.
using Double4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));
}  // namespace scan_detail

template <bool Periodic>
void PairScans::direct(std::int32_t i, const std::int32_t* ids, int len, const DiskVector& disk_vector, double now,
                       Candidate& best, std::int32_t excluded) const {
  using scan_detail::Double4;
  using scan_detail::Mask4;
  const Disk* const disks = disk_vector.data();  // (held here: the writes to best could alias the vector's)
  const Disk& di = disks[i];
  const double xi = di.x, yi = di.y, vxi = di.vx, vyi = di.vy, d2 = d2_, ly = ly_;
  for (int g = 0; g < len; g += 4) {
    // (1) Four disks at once, branch-free, all their lines fetched together: separation r and
    // relative velocity w at now, and the terms b, c, disc of the test.
    const Disk& d0 = disks[ids[g]];
    const Disk& d1 = disks[ids[g + 1]];
    const Disk& d2k = disks[ids[g + 2]];
    const Disk& d3 = disks[ids[g + 3]];
    // (x, y, vx, vy lie side by side in a disk's line: four whole loads, transposed)
    Double4 r0, r1, r2, r3;
    std::memcpy(&r0, &d0.x, sizeof r0);
    std::memcpy(&r1, &d1.x, sizeof r1);
    std::memcpy(&r2, &d2k.x, sizeof r2);
    std::memcpy(&r3, &d3.x, sizeof r3);
    const Double4 lo01 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6), hi01 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
    const Double4 lo23 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6), hi23 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
    const Double4 x = __builtin_shufflevector(lo01, lo23, 0, 1, 4, 5), vx = __builtin_shufflevector(lo01, lo23, 2, 3, 6, 7);
    const Double4 y = __builtin_shufflevector(hi01, hi23, 0, 1, 4, 5), vy = __builtin_shufflevector(hi01, hi23, 2, 3, 6, 7);
    const Double4 dt = now - Double4{d0.t, d1.t, d2k.t, d3.t};
    const Double4 rx = x + vx * dt - xi;
    Double4 ry = y + vy * dt - yi;
    if constexpr (Periodic) {
      const Double4 zero = Double4{}, up = zero + ly;
      ry -= ry > 0.5 * ly ? up : zero;
      ry += ry < -0.5 * ly ? up : zero;
    }
    const Double4 wx = vx - vxi, wy = vy - vyi;
    const Double4 b = rx * wx + ry * wy;
    const Double4 c = rx * rx + ry * ry - d2;
    const Double4 disc = b * b - (wx * wx + wy * wy) * c;
    // approaching and meeting (never i itself: r = w = 0, so b = 0)
    const Mask4 m = (b < 0.0) & (disc > 0.0);
#if defined(__AVX__)
    int meet = _mm256_movemask_pd(reinterpret_cast<__m256d>(m));
#else
    int meet = static_cast<int>((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
#endif
    // (2) those that meet: their contact time; the earliest is disk i's candidate
    while (meet) {
      const int u = __builtin_ctz(static_cast<unsigned>(meet));
      meet &= meet - 1;
      const double t = now + contact_time(b[u], c[u], disc[u]);
      if (t < best.t && ids[g + u] != excluded) best = {t, ids[g + u], disks[ids[g + u]].count};
    }
  }
}

}  // namespace granular::md
