// Periodic y (--walls periodic, SPEC section 1): a pair's separation is taken to its nearest image,
// and a disk crossing out of the bottom (top) cell row re-enters at the top (bottom): its y moves by
// L_y with it, so that its row and its position agree.
#pragma once
#include <cmath>

namespace granular::md {

// The nearest image of a separation along y.
inline double nearest_image(double ry, double ly) { return ry - ly * std::round(ry / ly); }

// Row iy (one past either end after a crossing) brought back into [0, ny), y shifted with it;
// returns whether it wrapped.
inline bool wrap_row(int& iy, double& y, int ny, double ly) {
  if (iy < 0) {
    iy = ny - 1;
    y += ly;
    return true;
  }
  if (iy >= ny) {
    iy = 0;
    y -= ly;
    return true;
  }
  return false;
}

}  // namespace granular::md
