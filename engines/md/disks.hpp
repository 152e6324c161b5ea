// Disk state of the event-driven MD engine (SPEC section 3): structure-of-arrays, each disk with
// its own local time (lazy update, Pöschel & Schwager, "Computational Granular Dynamics", ch. 3)
// and an event counter that invalidates events predicted with an older trajectory.
#pragma once
#include <cstdint>
#include <vector>

namespace granular::md {

struct Disks {
  std::vector<double> x, y, vx, vy;  // position at the disk's local time t, velocity (lab frame)
  std::vector<double> t;             // local time of (x, y)
  std::vector<double> last_collision;  // time of the disk's previous disk-disk collision (TC model)
  std::vector<std::uint32_t> count;    // incremented whenever the velocity changes

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.assign(n, 0.0); y.assign(n, 0.0); vx.assign(n, 0.0); vy.assign(n, 0.0);
    t.assign(n, 0.0); last_collision.assign(n, -1e300); count.assign(n, 0);
  }
  // Lazy update: free flight of disk i to time now.
  void advance(std::size_t i, double now) {
    const double dt = now - t[i];
    x[i] += vx[i] * dt;
    y[i] += vy[i] * dt;
    t[i] = now;
  }
  double x_at(std::size_t i, double now) const { return x[i] + vx[i] * (now - t[i]); }
  double y_at(std::size_t i, double now) const { return y[i] + vy[i] * (now - t[i]); }
};

// The box [0, lx] x [0, ly]; the piston is the left wall (x = 0 until t = 0, then x_p = u_p t).
struct Box {
  double lx = 1.0, ly = 1.0;
  double d = 0.1;        // disk diameter
  bool periodic = false; // y periodic instead of reflective walls
};

}  // namespace granular::md
