// Cell grid of the MD engine: the box cut into nx x ny cells of side >= d (so a disk can only
// touch disks in its own and the 8 neighbouring cells), each cell a doubly linked list threaded
// through the disks (Disk::next/prev), so that a cell crossing costs O(1). Cell size is tuned to
// the density by the caller.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "disks.hpp"

namespace granular::md {

class CellGrid {
 public:
  void build(double lx, double ly, double size) {
    nx = std::max(1, static_cast<int>(lx / size));
    ny = std::max(1, static_cast<int>(ly / size));
    wx = lx / nx;
    wy = ly / ny;
    head.assign(static_cast<std::size_t>(nx) * ny, -1);
  }
  int index(int ix, int iy) const { return iy * nx + ix; }
  int column_of(double x) const { return clamp(static_cast<int>(x / wx), nx); }
  int row_of(double y) const { return clamp(static_cast<int>(y / wy), ny); }

  void insert(DiskVector& s, std::int32_t i, int ix, int iy) {
    s[i].cx = ix;
    s[i].cy = iy;
    const int c = index(ix, iy);
    s[i].cell = c;
    s[i].prev = -1;
    s[i].next = head[c];
    if (head[c] >= 0) s[head[c]].prev = i;
    head[c] = i;
  }
  void remove(DiskVector& s, std::int32_t i) {
    if (s[i].prev >= 0) s[s[i].prev].next = s[i].next;
    else head[s[i].cell] = s[i].next;
    if (s[i].next >= 0) s[s[i].next].prev = s[i].prev;
  }
  void move(DiskVector& s, std::int32_t i, int ix, int iy) {
    remove(s, i);
    insert(s, i, ix, iy);
  }

  int nx = 1, ny = 1;
  double wx = 1.0, wy = 1.0;
  std::vector<std::int32_t> head;

 private:
  static int clamp(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
};

}  // namespace granular::md
