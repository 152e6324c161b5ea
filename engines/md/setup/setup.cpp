// Random non-overlapping initial disks with equal speeds (SPEC section 3); see setup.hpp.
#include "setup/setup.hpp"

#include "cells/cell_size.hpp"
#include "closures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace granular::md {

Box gas_box(std::size_t n, double eta, double ly, bool periodic) {
  Box box;
  box.d = diameter(eta);
  box.ly = ly;
  box.lx = static_cast<double>(n) / (number_density(eta) * ly);
  box.periodic = periodic;
  return box;
}

Disks random_disks(const Box& box, std::size_t n, std::uint64_t seed) {
  Random rng(seed);
  Disks s;
  s.resize(n);
  const double r = 0.5 * box.d, d2 = box.d * box.d;
  // Bins of side >= d: a new disk can only overlap disks in the 3 x 3 bins around it. In a dilute
  // gas they are wider, about one disk each, and the bins are lists threaded through the disks
  // (head per bin, next per disk): bins of side d alone would be 65 per disk at eta = 0.012.
  const double side = std::max(box.d, std::sqrt(box.lx * box.ly / static_cast<double>(n)));
  const int bx = std::max(1, static_cast<int>(box.lx / side));
  const int by = std::max(1, static_cast<int>(box.ly / side));
  const double wx = box.lx / bx, wy = box.ly / by;
  std::vector<std::int32_t> head(static_cast<std::size_t>(bx) * by, -1), next(n, -1);
  const double y_lo = box.periodic ? 0.0 : r, y_span = box.periodic ? box.ly : box.ly - 2 * r;
  const double x_lo = r, x_span = box.lx - 2 * r;
  if (x_span <= 0 || y_span <= 0) throw std::runtime_error("box smaller than a disk");
  const std::size_t max_tries = 1000000;
  for (std::size_t i = 0; i < n; ++i) {
    bool placed = false;
    for (std::size_t attempt = 0; attempt < max_tries && !placed; ++attempt) {
      const double x = x_lo + x_span * rng.uniform();
      const double y = y_lo + y_span * rng.uniform();
      const int ix = std::min(static_cast<int>(x / wx), bx - 1), iy = std::min(static_cast<int>(y / wy), by - 1);
      bool free = true;
      for (int dy = -1; dy <= 1 && free; ++dy) {
        int jy = iy + dy;
        if (jy < 0 || jy >= by) {
          if (!box.periodic) continue;
          jy = (jy + by) % by;
        }
        for (int jx = std::max(ix - 1, 0); jx <= std::min(ix + 1, bx - 1) && free; ++jx)
          for (std::int32_t k = head[static_cast<std::size_t>(jy) * bx + jx]; k >= 0; k = next[k]) {
            const double rx = s[k].x - x;
            double ry = s[k].y - y;
            if (box.periodic) ry -= box.ly * std::round(ry / box.ly);
            if (rx * rx + ry * ry < d2) { free = false; break; }
          }
      }
      if (!free) continue;
      s[i].x = x;
      s[i].y = y;
      std::int32_t& bin = head[static_cast<std::size_t>(iy) * bx + ix];
      next[i] = bin;
      bin = static_cast<std::int32_t>(i);
      placed = true;
    }
    if (!placed)
      throw SetupJammed("random sequential addition could not place disk " + std::to_string(i) + " of " +
                        std::to_string(n) + " in " + std::to_string(max_tries) + " tries");
  }
  // Store the disks in the order of the cells of the event loop (columns of cells, then rows), so
  // that the disks of neighbouring cells are close in memory and neighbour checks hit the cache.
  {
    const double cell = default_cell_size(box.d, static_cast<double>(n) / (box.lx * box.ly), box.ly);
    const long cx = std::max(1L, static_cast<long>(box.lx / cell)), cy = std::max(1L, static_cast<long>(box.ly / cell));
    const double sx = box.lx / cx, sy = box.ly / cy;
    std::vector<std::int32_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::int32_t>(i);
    auto key = [&](std::int32_t i) {
      const long ix = std::min(static_cast<long>(s[i].x / sx), cx - 1);
      const long iy = std::min(static_cast<long>(s[i].y / sy), cy - 1);
      return ix * cy + iy;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
    Disks sorted;
    sorted.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      sorted[i].x = s[order[i]].x;
      sorted[i].y = s[order[i]].y;
    }
    s = std::move(sorted);
  }
  // Equal speeds u_rms1 = 1, uniformly random directions.
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * rng.uniform();
    s[i].vx = std::cos(a);
    s[i].vy = std::sin(a);
  }
  return s;
}

}  // namespace granular::md
