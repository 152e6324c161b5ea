// Threads over the grid (OpenMP, SPEC section 9): a block of rows j0 <= j < j1 of cells i0 <= i < i1
// cut into tiles, at most kTileCells cells of one row each (so a 1D row is cut too: one code path for
// 1D and 2D), run in parallel. Each tile does its own cells' work and writes only its own cells, so
// the results are the same for any number of threads; a reduction (the CFL signal speed, the first
// non-physical cell) keeps one partial result per tile and combines them in tile order. A loop over
// fewer than kParallelCells cells runs on one thread: the threads' start and barriers, and a sibling
// thread waiting for a core on a shared machine, would cost more than its work.
#pragma once
#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace granular::euler {

inline constexpr int kTileCells = 512;
inline constexpr long kParallelCells = 16384;

struct Tiles {
  int j0, j1, i0, i1, per_row, width;
  Tiles(int j0_, int j1_, int i0_, int i1_) : j0(j0_), j1(j1_), i0(i0_), i1(i1_) {
    const int n = std::max(i1 - i0, 1);
    per_row = (n + kTileCells - 1) / kTileCells;
    width = (n + per_row - 1) / per_row;  // tiles of one row about equal
  }
  long count() const { return static_cast<long>(std::max(j1 - j0, 0)) * per_row; }
  // f(tile, j, a, b): cells a <= i < b of row j.
  template <class F>
  void run(F&& f) const {
    const long n = count();
    [[maybe_unused]] const bool parallel = n * width >= kParallelCells;
#pragma omp parallel for schedule(static) if (parallel)
    for (long t = 0; t < n; ++t) {
      const int j = j0 + static_cast<int>(t / per_row), a = i0 + static_cast<int>(t % per_row) * width;
      f(t, j, a, std::min(i1, a + width));
    }
  }
};

// The threads of the parallel loops (n <= 0: all cores).
inline void set_threads(int n) {
#ifdef _OPENMP
  omp_set_num_threads(n > 0 ? n : omp_get_num_procs());
#else
  (void)n;
#endif
}

inline int threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace granular::euler
