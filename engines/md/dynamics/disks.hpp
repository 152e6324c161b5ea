// Disk state of the event-driven MD engine (SPEC section 3): each disk with its own local time (lazy
// update, Pöschel & Schwager, "Computational Granular Dynamics", ch. 3) and an event counter that
// invalidates events predicted with an older trajectory. The data touched when a neighbour is
// examined or processed (position, velocity, local time, counter, cell, predicted collision) sit in
// one 64-byte cache line per disk: a neighbour check costs one memory access.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "support/huge_pages.hpp"

namespace granular::md {

// A predicted collision: time (+inf: none), the other disk, and that disk's event counter when
// predicted (the prediction is stale once the counter has moved on).
struct Candidate {
  double t = std::numeric_limits<double>::infinity();
  std::int32_t partner = -1;
  std::uint32_t partner_count = 0;
};

struct alignas(64) Disk {
  double x = 0, y = 0;    // position at the local time t
  double vx = 0, vy = 0;  // velocity (lab frame)
  double t = 0;           // local time
  std::uint32_t count = 0;  // incremented whenever the velocity changes
  std::int16_t cx = 0, cy = 0;  // cell column and row
  Candidate candidate;  // earliest collision predicted for it (a lower bound for the scheduler)

  double x_at(double now) const { return x + vx * (now - t); }
  double y_at(double now) const { return y + vy * (now - t); }
  // Lazy update: free flight to time now.
  void advance(double now) {
    const double dt = now - t;
    x += vx * dt;
    y += vy * dt;
    t = now;
  }
};
static_assert(sizeof(Disk) == 64);
static_assert(offsetof(Disk, y) == 8 && offsetof(Disk, vx) == 16 && offsetof(Disk, vy) == 24,
              "the direct scan loads x, y, vx, vy as one vector");

using DiskVector = std::vector<Disk, HugePageAllocator<Disk>>;

struct Disks {
  DiskVector disk;
  std::vector<double> last;  // time of each disk's previous disk-disk collision (TC model only)

  std::size_t size() const { return disk.size(); }
  void resize(std::size_t n) {
    disk.assign(n, Disk{});
    last.assign(n, -1e300);
  }
  Disk& operator[](std::size_t i) { return disk[i]; }
  const Disk& operator[](std::size_t i) const { return disk[i]; }
};

// The box [0, lx] x [0, ly]; the piston is the left wall (x = 0 until t = 0, then x_p = u_p t).
struct Box {
  double lx = 1.0, ly = 1.0;
  double d = 0.1;        // disk diameter
  bool periodic = false; // y periodic instead of reflective walls
};

}  // namespace granular::md
