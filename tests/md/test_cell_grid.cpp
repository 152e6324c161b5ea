// The cell grid (a 32-byte row per cell: six inline ids and an overflow list) against a brute-force
// model (a set of ids per cell) under random inserts, moves and removals, including crowded cells
// that overflow and cells that empty and fill again; and the always-empty cell outside.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "cells/cell_grid.hpp"

using namespace granular::md;

namespace {
std::vector<std::int32_t> members(const CellGrid& g, int c) {
  std::vector<std::int32_t> out(g.count(c) + CellGrid::kInline + 2);
  out.resize(static_cast<std::size_t>(g.copy_members<1>(&c, out.data())));
  std::vector<std::int32_t> walked;
  g.for_each_member(c, [&](std::int32_t k) { walked.push_back(k); });
  EXPECT_EQ(walked, out) << "copy_members and for_each_member disagree in cell " << c;
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(CellGrid, AgreesWithBruteForce) {
  const int n = 400;
  CellGrid grid;
  grid.build(4.0, 3.0, 1.0, n);  // 4 x 3 cells: about 33 disks per cell, most of them in overflow lists
  ASSERT_EQ(grid.nx, 4);
  ASSERT_EQ(grid.ny, 3);
  DiskVector disks(n);
  std::vector<std::set<std::int32_t>> model(grid.nx * grid.ny);
  std::vector<bool> present(n, false);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick(0, n - 1), col(0, grid.nx - 1), row(0, grid.ny - 1);
  // A crowded phase, then a sparse one (most disks out: cells empty and hand back their rows).
  for (int step = 0; step < 60000; ++step) {
    const int i = pick(rng);
    const bool sparse = step > 30000;
    if (!present[i]) {
      if (sparse && rng() % 4 != 0) continue;
      const int ix = col(rng), iy = row(rng);
      grid.insert(disks, i, ix, iy);
      model[grid.index(ix, iy)].insert(i);
      present[i] = true;
    } else if (sparse || rng() % 3 == 0) {
      model[grid.index(disks[i].cx, disks[i].cy)].erase(i);
      grid.remove(disks, i);
      present[i] = false;
    } else {
      model[grid.index(disks[i].cx, disks[i].cy)].erase(i);
      const int ix = col(rng), iy = row(rng);
      grid.move(disks, i, ix, iy);
      model[grid.index(ix, iy)].insert(i);
    }
    if (step % 97 == 0)
      for (int c = 0; c < grid.nx * grid.ny; ++c) {
        ASSERT_EQ(grid.count(c), static_cast<int>(model[c].size())) << "step " << step << ", cell " << c;
        ASSERT_EQ(members(grid, c), std::vector<std::int32_t>(model[c].begin(), model[c].end())) << "step " << step;
      }
  }
  EXPECT_GT(grid.max_count(), 2 * CellGrid::kInline);  // overflow lists were exercised
  for (int c = 0; c < grid.nx * grid.ny; ++c) EXPECT_EQ(grid.count(c), static_cast<int>(model[c].size()));
}

TEST(CellGrid, OutsideIsTheEmptyCell) {
  CellGrid grid;
  grid.build(5.0, 4.0, 1.0, 10);
  DiskVector disks(10);
  for (int i = 0; i < 10; ++i) grid.insert(disks, i, i % 5, i % 4);
  const int outside = grid.cell_at(-1, 0, false);
  EXPECT_EQ(outside, grid.cell_at(5, 2, false));
  EXPECT_EQ(outside, grid.cell_at(2, 4, false));
  EXPECT_EQ(grid.count(outside), 0);
  // periodic rows wrap, columns never do
  EXPECT_EQ(grid.cell_at(2, -1, true), grid.index(2, 3));
  EXPECT_EQ(grid.cell_at(2, 4, true), grid.index(2, 0));
  EXPECT_EQ(grid.cell_at(-1, 1, true), outside);
}
