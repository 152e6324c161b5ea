// Per-strip collision tallies of one output interval, strips of width dx in the piston frame
// (SPEC section 3): virial sums Σ J_a r_a, collisions, inelastic collisions, energy dissipated, each
// collision assigned to the strip of its contact point.
#pragma once
#include <cstdint>
#include <vector>

namespace granular::md {

struct StripTally {
  double dx = 0.5;
  std::vector<double> jxrx, jyry, dissipation;
  std::vector<std::int32_t> collisions, inelastic;

  void resize(std::size_t n) {
    jxrx.assign(n, 0.0); jyry.assign(n, 0.0); dissipation.assign(n, 0.0);
    collisions.assign(n, 0); inelastic.assign(n, 0);
  }
  void clear() { resize(jxrx.size()); }
  [[gnu::always_inline]] void add(double xprime, double jx_rx, double jy_ry, double q, bool is_inelastic) {
    if (jxrx.empty()) return;
    long s = static_cast<long>(xprime / dx);
    if (s < 0) s = 0;
    if (s >= static_cast<long>(jxrx.size())) s = static_cast<long>(jxrx.size()) - 1;
    jxrx[s] += jx_rx;
    jyry[s] += jy_ry;
    dissipation[s] += q;
    collisions[s] += 1;
    inelastic[s] += is_inelastic ? 1 : 0;
  }
};

}  // namespace granular::md
