// A shock-tube problem: the states --left and --right (ρ, u, p) split at --x0, free (zero-gradient)
// ends; outputs in the units of the given states. With --eos ideal, Toro's tests ("Riemann Solvers
// and Numerical Methods for Fluid Dynamics", 3rd ed., section 4.3.3) and Sod's.
#include "problems/problem.hpp"

namespace granular::euler {

Problem riemann_problem(const Flags& f) {
  Problem problem;
  Boundaries& bc = problem.boundaries;
  bc.y_lo = bc.y_hi = f.wall_kind() == WallKind::periodic ? Bc::periodic : Bc::reflective;
  bc.x_lo = bc.x_hi = Bc::outflow;
  const std::vector<double> left = f.left, right = f.right;
  const double x0 = f.x0;
  problem.initial = [left, right, x0](double x, double) {
    const auto& w = x < x0 ? left : right;
    return PrimState{w[0], w[1], 0.0, w[2]};
  };
  problem.units = {1.0, 1.0, 1.0, false};
  return problem;
}

}  // namespace granular::euler
