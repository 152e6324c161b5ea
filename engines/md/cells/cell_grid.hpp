// Cell grid of the MD engine: the box cut into nx x ny cells of side >= d (so a disk can only
// touch disks in its own and the 8 neighbouring cells). Each cell is a 32-byte row: its count, the
// head of an overflow list, and the ids of its first six disks; further disks (rare when the cell
// size is tuned to the density) are chained through an overflow link per disk. A scan thus reads
// one small row per cell and can fetch all its disks at once, and a cell crossing touches only the
// two rows (no list neighbours). The cell size is tuned to the density by the caller; at most
// 32767 cells per side (the column and row of a disk are 16-bit).
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "dynamics/disks.hpp"
#include "support/huge_pages.hpp"

namespace granular::md {

class CellGrid {
 public:
  static constexpr int kInline = 6;  // disks whose ids sit in the row itself

  void build(double lx, double ly, double size, std::size_t disks) {
    nx = std::clamp(static_cast<int>(lx / size), 1, kMaxSide);
    ny = std::clamp(static_cast<int>(ly / size), 1, kMaxSide);
    wx = lx / nx;
    wy = ly / ny;
    // + the always-empty cell, + one row read past it by copy_members
    rows_.assign(static_cast<std::size_t>(nx) * ny + 2, Row{});
    overflow_next_.assign(disks, -1);
    max_count_ = 0;
  }
  int index(int ix, int iy) const { return iy * nx + ix; }
  int column_of(double x) const { return clamp(static_cast<int>(x / wx), nx); }
  int row_of(double y) const { return clamp(static_cast<int>(y / wy), ny); }
  // The cell at column ix, row iy (rows wrapped if periodic), or an always-empty cell outside the
  // grid, so that a scan always visits the same number of cells (no branches on the edges).
  int cell_at(int ix, int iy, bool periodic) const {
    if (periodic) iy = iy < 0 ? iy + ny : (iy >= ny ? iy - ny : iy);
    const bool inside = static_cast<unsigned>(ix) < static_cast<unsigned>(nx) &&
                        static_cast<unsigned>(iy) < static_cast<unsigned>(ny);
    return inside ? index(ix, iy) : nx * ny;
  }

  int count(int c) const { return rows_[c].count; }
  void prefetch(int c) const { __builtin_prefetch(&rows_[c]); }
  // The first id slots of cell c, k < 6 (past the count: stale ids, still valid disk indices).
  std::int32_t first_id(int c, int k) const { return rows_[c].ids[k]; }
  int max_count() const { return max_count_; }  // most disks a cell has held since build()
  // Appends the ids of Count cells to out, one cell after the other, and returns their number (out
  // has room for kInline + 2 more entries than that: a cell's inline ids are copied as a whole, no
  // branch on its count).
  template <int Count>
  int copy_members(const int* cells, std::int32_t* out) const {
    const Row* const rows = rows_.data();  // (held here: the stores to out could alias the vector's)
    int len = 0;
#pragma GCC unroll 9
    for (int c = 0; c < Count; ++c) len += copy_row(rows[cells[c]], out + len);
    return len;
  }
  template <class F>
  void for_each_member(int c, F&& f) const {
    const Row& row = rows_[c];
    for (int m = 0; m < std::min<int>(row.count, kInline); ++m) f(row.ids[m]);
    for (std::int32_t k = row.overflow; k >= 0; k = overflow_next_[k]) f(k);
  }

  void insert(DiskVector& s, std::int32_t i, int ix, int iy) {
    s[i].cx = static_cast<std::int16_t>(ix);
    s[i].cy = static_cast<std::int16_t>(iy);
    Row& row = rows_[index(ix, iy)];
    if (row.count < kInline) {
      row.ids[row.count] = i;
    } else {
      overflow_next_[i] = row.overflow;
      row.overflow = i;
    }
    if (++row.count > max_count_) max_count_ = row.count;
  }
  // Removes disk i from its cell.
  void remove(const DiskVector& s, std::int32_t i) {
    Row& row = rows_[index(s[i].cx, s[i].cy)];
    const int m = inline_slot(row, i);
    if (m < kInline) {  // inline: the last disk takes its place (from the overflow list if any)
      if (row.count > kInline) {
        row.ids[m] = row.overflow;
        row.overflow = overflow_next_[row.overflow];
      } else {
        row.ids[m] = row.ids[row.count - 1];
      }
    } else {  // in the overflow list
      std::int32_t* link = &row.overflow;
      while (*link != i) link = &overflow_next_[*link];
      *link = overflow_next_[i];
    }
    --row.count;
  }
  void move(DiskVector& s, std::int32_t i, int ix, int iy) {
    remove(s, i);
    insert(s, i, ix, iy);
  }

  int nx = 1, ny = 1;
  double wx = 1.0, wy = 1.0;

 private:
  static constexpr int kMaxSide = 32767;
  struct alignas(32) Row {
    std::int32_t count = 0;
    std::int32_t overflow = -1;      // first disk beyond the inline ones
    std::int32_t ids[kInline] = {};  // the first disks
  };
  static_assert(sizeof(Row) == 32 && offsetof(Row, ids) + 8 * sizeof(std::int32_t) == 40);
  static int clamp(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  int copy_row(const Row& row, std::int32_t* out) const {
    // the 6 ids and 2 past them (not counted), as one 32-byte move
#if defined(__AVX__)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row.ids)));
#else
    std::memcpy(out, row.ids, 8 * sizeof(std::int32_t));
#endif
    if (row.count <= kInline) return row.count;
    int n = kInline;
    for (std::int32_t k = row.overflow; k >= 0; k = overflow_next_[k]) out[n++] = k;
    return n;
  }
  // The inline slot of disk i in row, kInline if it is not inline: branch-free (where i sits is a
  // coin flip), the six ids compared at once when AVX2 is there.
  static int inline_slot(const Row& row, std::int32_t i) {
#if defined(__AVX2__)
    const __m256i lanes = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&row));  // count, overflow, ids
    const unsigned equal = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(lanes, _mm256_set1_epi32(i)))));
    const unsigned found = (equal >> 2) & ((1u << std::min(row.count, kInline)) - 1u);
    return __builtin_ctz(found | (1u << kInline));  // (kInline when not found)
#else
    int m = kInline;
    for (int k = 0; k < kInline; ++k) m = ((k < row.count) & (row.ids[k] == i)) ? k : m;
    return m;
#endif
  }

  std::vector<Row, HugePageAllocator<Row>> rows_;
  std::vector<std::int32_t> overflow_next_;  // per disk: next disk of its cell's overflow list
  int max_count_ = 0;
};

}  // namespace granular::md
