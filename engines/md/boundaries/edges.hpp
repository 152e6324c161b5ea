// Where a disk next leaves its cell or meets a wall or the piston: per cell column (row) and sign of
// the velocity, the coordinate ahead and the event there, so that one lookup per axis gives the next
// boundary event of a disk without a branch. x: the next cell edge, or the far wall (x = L_x - r)
// from the last column; nothing on the left of the first column but the piston. y: the next cell
// edge, or from the first/last row the wrap (periodic) or a wall (y = r, L_y - r).
//
// Each cell edge lies a hysteresis band h past the cell (cells/cell_size.hpp): a disk is within h of
// its cell, disks two cells apart are more than d apart, and the 3 x 3 scans still see every disk
// that can touch (about 20 % fewer events in both gases).
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

#include "boundaries/piston.hpp"
#include "cells/cell_grid.hpp"
#include "cells/cell_size.hpp"
#include "dynamics/disks.hpp"
#include "dynamics/events.hpp"
#include "dynamics/prediction.hpp"
#include "support/select.hpp"

namespace granular::md {

// A disk's next event other than a collision, and its time.
struct Boundary {
  double t;
  EventKind kind;
};

class Edges {
 public:
  // The edges of the given grid in the box, with a hysteresis band of `hysteresis` of its largest value.
  void build(const CellGrid& cells, const Box& box, double hysteresis) {
    const int nx = cells.nx, ny = cells.ny;
    const bool periodic = box.periodic;
    radius_ = 0.5 * box.d;
    const double hx = hysteresis_band(cells.wx, box.d, hysteresis);
    double hy = hysteresis_band(cells.wy, box.d, hysteresis);
    // Periodic y: disks in adjacent rows are up to 2 w + 2h apart, and the scans take the nearer
    // image, the right one only below L_y / 2: the band keeps them d short of that (with 5 rows
    // h <= w / 4 - d / 2; from 6 rows on this does not bind).
    if (periodic) hy = std::clamp(0.5 * (0.5 * box.ly - box.d - 2 * cells.wy), 0.0, hy);
    x_.resize(2 * static_cast<std::size_t>(nx));
    y_.resize(2 * static_cast<std::size_t>(ny));
    for (int cx = 0; cx < nx; ++cx) {
      const bool last = cx == nx - 1;
      x_[2 * cx] = {cx > 0 ? cx * cells.wx - hx : -kNever, EventKind::CellLeft};
      x_[2 * cx + 1] = {last ? box.lx - radius_ : (cx + 1) * cells.wx + hx, last ? EventKind::FarWall : EventKind::CellRight};
    }
    for (int cy = 0; cy < ny; ++cy) {
      const bool first = cy == 0, last = cy == ny - 1;
      y_[2 * cy] = {first ? (periodic ? -hy : radius_) : cy * cells.wy - hy,
                    first && !periodic ? EventKind::BottomWall : EventKind::CellDown};
      y_[2 * cy + 1] = {last ? (periodic ? box.ly + hy : box.ly - radius_) : (cy + 1) * cells.wy + hy,
                        last && !periodic ? EventKind::TopWall : EventKind::CellUp};
    }
  }

  // The first of: the edge ahead along x, the piston, the edge ahead along y, for disk state di in
  // cell (cx, cy) at time now (at equal times the first of these). The signs of vx and vy are coin
  // flips: the edge ahead is picked by indexing, the event by selects (compilers turn a ternary into
  // a branch here), so that no branch depends on them.
  [[gnu::always_inline]] Boundary next(const Disk& di, int cx, int cy, double now, const Piston& piston) const {
    const double x = di.x_at(now), y = di.y_at(now), vx = di.vx, vy = di.vy;
    const Edge& ex = x_[2 * static_cast<std::size_t>(cx) + (vx > 0.0)];
    Boundary first{now + boundary_time(ex.at, x, vx), ex.kind};
    auto consider = [&](double dt, EventKind kind) {
      const double t = now + dt;
      first.kind = static_cast<EventKind>(select(t < first.t, static_cast<std::int32_t>(kind), static_cast<std::int32_t>(first.kind)));
      first.t = std::min(t, first.t);  // (first of equal times kept, as the kind)
    };
    consider(piston.time_to_hit(x, vx, now, radius_), EventKind::Piston);
    const Edge& ey = y_[2 * static_cast<std::size_t>(cy) + (vy > 0.0)];
    consider(boundary_time(ey.at, y, vy), ey.kind);
    return first;
  }

 private:
  struct Edge {
    double at;
    EventKind kind;
  };
  std::vector<Edge> x_, y_;  // [2 column + (vx > 0)], [2 row + (vy > 0)]
  double radius_ = 0.0;
};

}  // namespace granular::md
