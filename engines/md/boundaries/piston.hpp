// The piston (SPEC section 1): the left wall, at rest at x = 0 while the gas thermalises, then from
// its start moving into the gas at constant u_p, x_p(t) = u_p (t - t_start). A disk meets it when
// its centre is a radius from the face, approaching in the piston frame (dynamics/prediction.hpp,
// piston_time), and reflects elastically in the piston frame, v_x' = 2 u_p - v_x
// (dynamics/collision_rule.hpp, piston_reflect); the work done on the gas is the energy it gains.
#pragma once
#include "dynamics/collision_rule.hpp"
#include "dynamics/disks.hpp"
#include "dynamics/prediction.hpp"

namespace granular::md {

class Piston {
 public:
  explicit Piston(double up) : up_(up) {}
  // The piston moves at u_p from now on (t = 0 of SPEC section 3).
  void start(double now) {
    moving_ = true;
    t_start_ = now;
  }
  bool moving() const { return moving_; }
  double position(double t) const { return moving_ ? up_ * (t - t_start_) : 0.0; }
  double velocity() const { return moving_ ? up_ : 0.0; }
  // Time from now until a disk at x with velocity vx and radius r meets the face (+inf: never).
  double time_to_hit(double x, double vx, double now, double r) const {
    return piston_time(x, vx, position(now), velocity(), r);
  }
  // Reflects disk d, at the face; returns the work done on it (m = 1).
  double hit(Disk& d) const {
    const double v0 = d.vx;
    const double v1 = piston_reflect(v0, velocity());
    d.vx = v1;
    return 0.5 * (v1 * v1 - v0 * v0);
  }

 private:
  double up_;
  bool moving_ = false;
  double t_start_ = 0.0;
};

}  // namespace granular::md
