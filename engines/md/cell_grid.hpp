// Cell grid of the MD engine: the box cut into nx x ny cells of side >= d (so a disk can only
// touch disks in its own and the 8 neighbouring cells). Each cell is a small array of the ids of
// its disks (a count, then the ids; 64 bytes for up to 15 disks), so that a scan reads one cache
// line per cell and fetches all its disks at once, and a cell crossing touches only the two cells
// (no list neighbours). A cell that fills up doubles the capacity of all cells. The cell size is
// tuned to the density by the caller.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "disks.hpp"
#include "huge_pages.hpp"

namespace granular::md {

class CellGrid {
 public:
  void build(double lx, double ly, double size) {
    nx = std::max(1, static_cast<int>(lx / size));
    ny = std::max(1, static_cast<int>(ly / size));
    wx = lx / nx;
    wy = ly / ny;
    stride_ = kLine;
    slots_.assign((static_cast<std::size_t>(nx) * ny + 2) * stride_, 0);  // + the empty cell, + 1 read past it
  }
  int index(int ix, int iy) const { return iy * nx + ix; }
  // The cell at column ix, row iy (rows wrapped if periodic), or an always-empty cell outside the
  // grid, so that a scan always visits the same number of cells (no branches on the edges).
  int cell_at(int ix, int iy, bool periodic) const {
    if (periodic) iy = iy < 0 ? iy + ny : (iy >= ny ? iy - ny : iy);
    const bool inside = static_cast<unsigned>(ix) < static_cast<unsigned>(nx) &&
                        static_cast<unsigned>(iy) < static_cast<unsigned>(ny);
    return inside ? index(ix, iy) : nx * ny;
  }
  int column_of(double x) const { return clamp(static_cast<int>(x / wx), nx); }
  int row_of(double y) const { return clamp(static_cast<int>(y / wy), ny); }

  int count(int c) const { return slots_[static_cast<std::size_t>(c) * stride_]; }
  const std::int32_t* members(int c) const { return &slots_[static_cast<std::size_t>(c) * stride_ + 1]; }
  // Copies the ids of cell c to out, as a whole row of capacity() + 1 entries (no branch on the
  // count; the entries beyond the count are garbage for the caller to overwrite), returns the count.
  int copy_members(int c, std::int32_t* out) const {
    const std::int32_t* row = &slots_[static_cast<std::size_t>(c) * stride_];
    std::memcpy(out, row + 1, kLine * sizeof(std::int32_t));
    for (int o = kLine; o < stride_; o += kLine) std::memcpy(out + o, row + 1 + o, kLine * sizeof(std::int32_t));
    return row[0];
  }
  int capacity() const { return stride_ - 1; }

  void insert(DiskVector& s, std::int32_t i, int ix, int iy) {
    const int c = index(ix, iy);
    s[i].cx = ix;
    s[i].cy = iy;
    s[i].cell = c;
    if (count(c) + 1 >= stride_) grow();
    std::int32_t* cell = &slots_[static_cast<std::size_t>(c) * stride_];
    cell[1 + cell[0]++] = i;
  }
  // Removes disk i from its cell (the last id of the cell takes its place).
  void remove(const DiskVector& s, std::int32_t i) {
    std::int32_t* cell = &slots_[static_cast<std::size_t>(s[i].cell) * stride_];
    std::int32_t* ids = cell + 1;
    const int n = cell[0];
    int m = 0;
    if (n <= kLine - 1) {  // one line: a branch-free search
      for (int k = 0; k < kLine - 1; ++k) m = (k < n) & (ids[k] == i) ? k : m;
    } else {
      while (ids[m] != i) ++m;
    }
    ids[m] = ids[n - 1];
    cell[0] = n - 1;
  }
  void move(DiskVector& s, std::int32_t i, int ix, int iy) {
    remove(s, i);
    insert(s, i, ix, iy);
  }

  int nx = 1, ny = 1;
  double wx = 1.0, wy = 1.0;

 private:
  static constexpr int kLine = 16;  // int32 slots per cache line: a count and 15 ids
  static int clamp(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  // Doubles every cell's capacity, keeping the contents.
  void grow() {
    const std::size_t cells = static_cast<std::size_t>(nx) * ny;
    const int wider = 2 * stride_;
    std::vector<std::int32_t, HugePageAllocator<std::int32_t>> grown((cells + 2) * wider, 0);
    for (std::size_t c = 0; c < cells; ++c)
      std::copy_n(&slots_[c * stride_], stride_, &grown[c * wider]);
    slots_.swap(grown);
    stride_ = wider;
  }

  int stride_ = kLine;
  std::vector<std::int32_t, HugePageAllocator<std::int32_t>> slots_;  // per cell: count, ids
};

}  // namespace granular::md
