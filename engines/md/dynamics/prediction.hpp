// Event prediction of the MD engine (Pöschel & Schwager ch. 3, with a moving wall): times, relative
// to "now", until the next contact of a pair, the piston, or a boundary (cell edge or wall). Every
// function returns +inf for "never" and never a negative time, so round-off cannot schedule an
// event in the past; an approaching pair already in (round-off) overlap collides at once, a
// separating pair never.
#pragma once
#include <cmath>
#include <limits>

#include "support/select.hpp"

namespace granular::md {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// Pair with separation r = r_j - r_i and relative velocity v = v_j - v_i, diameter² d2: contact
// when |r + v t|² = d², i.e. v² t² + 2 b t + c = 0 with b = r·v, c = r² - d²; discriminant
// disc = b² - v² c. The pair meets only if it approaches (b < 0) and disc > 0 (the scans test this
// several pairs at a time, Simulation::scan_direct and scan_prefiltered); then the earlier root, (-b - √disc)/v², written
// without cancellation; c < 0 (a round-off overlap) gives 0.
inline double contact_time(double b, double c, double disc) {
  const double t = c / (-b + std::sqrt(disc));
  return t > 0.0 ? t : 0.0;
}

// A boundary at coordinate b ahead (a cell edge, or a wall's contact position w -/+ r; -inf for
// none) reached by a disk at s moving with v: the time to get there (0 if round-off put the disk
// just past it), or never for v = 0.
inline double boundary_time(double b, double s, double v) {
  const double t = (b - s) / v;
  return v == 0.0 ? kNever : (t > 0.0 ? t : 0.0);
}

// The piston face x_p(t) = x_p(now) + u_p (t - now), disk at x with velocity vx: contact when
// x - r = x_p, approaching in the piston frame (vx < u_p).
// (Both sides computed, no branch: whether a disk approaches the piston is a coin flip.)
inline double piston_time(double x, double vx, double xp, double up, double r) {
  const double closing = up - vx;
  const double t = (x - r - xp) / closing;
  return select(closing > 0.0, positive_part(t), kNever);
}

}  // namespace granular::md
