// The viscoelastic threshold collision rule of SPEC section 1 (Sirmas & Radulescu): a binary
// collision with normal impact speed g_n > u* is inelastic with constant restitution ε, otherwise
// elastic; post-collision v_i' = v_i - ½(1+e) g_n n, v_j' = v_j + ½(1+e) g_n n.
// Optional TC model (Luding & McNamara 1998): a collision within t_c of either disk's previous
// collision is elastic, which prevents inelastic collapse in u* = 0 runs.
#pragma once
#include <cmath>

#include "dynamics/disks.hpp"

namespace granular::md {

struct CollisionRule {
  double eps = 1.0;    // ε, restitution of inelastic collisions
  double ustar = 0.0;  // u*, impact-speed threshold
  double tc = 0.0;     // t_c of the TC model (0: off)
  bool elastic_only = false;  // thermalisation: every collision elastic

  // Restitution e for a collision with normal impact speed g_n at time now, the two disks having
  // last collided at last_i and last_j.
  double restitution(double g_n, double now, double last_i, double last_j) const {
    if (elastic_only || eps == 1.0) return 1.0;
    if (!(g_n > ustar)) return 1.0;                                   // below threshold: elastic
    if (tc > 0.0 && (now - last_i < tc || now - last_j < tc)) return 1.0;  // TC model
    return eps;
  }
};

// Outcome of one collision of unit-mass disks along unit normal n (from i to j).
struct CollisionOutcome {
  double impulse;     // ½(1+e) g_n: velocity change of each disk along n (= impulse on j, m = 1)
  double dissipated;  // ¼(1-e²) g_n², kinetic energy lost
  bool inelastic;
};

inline CollisionOutcome collision_outcome(double g_n, double e) {
  return {0.5 * (1.0 + e) * g_n, 0.25 * (1.0 - e * e) * g_n * g_n, e < 1.0};
}

// The collision of SPEC section 1 for disks i and j in contact, n the unit vector from i to j and
// g_n = (v_i - v_j)·n > 0 the normal impact speed, with restitution e:
//   v_i' = v_i - ½(1+e) g_n n,   v_j' = v_j + ½(1+e) g_n n.
inline CollisionOutcome collide(Disk& i, Disk& j, double nx, double ny, double g_n, double e) {
  const CollisionOutcome out = collision_outcome(g_n, e);
  i.vx -= out.impulse * nx;
  i.vy -= out.impulse * ny;
  j.vx += out.impulse * nx;
  j.vy += out.impulse * ny;
  return out;
}

// A disk hitting the piston (moving at u_p) reflects elastically in the piston frame:
// v_x' = 2 u_p - v_x (SPEC section 1).
inline double piston_reflect(double vx, double up) { return 2.0 * up - vx; }

}  // namespace granular::md
