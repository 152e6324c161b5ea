// A problem of granular-continuum: its boundaries, its initial state per cell, the units of its outputs,
// and the check after each output time that the solution is still the problem's. Problems:
// problems/piston.cpp (SPEC section 4, the paper's), problems/riemann.cpp (shock tubes, Toro's tests).
// A new problem: a function returning one of these, and a --problem word in flags.cpp.
#pragma once
#include <functional>
#include <string>

#include "bvals/boundaries.hpp"
#include "flags.hpp"
#include "grid.hpp"
#include "simulation.hpp"

namespace granular::euler {

// Output units: SPEC section 1 (ρ1, T1, p1 in code units) for the piston; a Riemann problem is in the
// units of its given states.
struct Units {
  double rho = 1.0, T = 1.0, p = 1.0;
  bool spec = true;  // the units of SPEC section 1
  std::string of(const char* spec_unit) const { return spec ? spec_unit : "code (of --left, --right)"; }
};

struct Problem {
  Boundaries boundaries;
  std::function<PrimState(double x, double y)> initial;  // the state of the cell centred at (x, y) at t = 0
  Units units;
  // After the output time t with the mean piston-frame velocity ux_far of the last cell column:
  // throws StateError when the solution is no longer the problem's.
  std::function<void(double t, double ux_far)> check = [](double, double) {};
};

// The Options of the solver for the flags (EOS, solver, limiter, CFL, cooling of the piston problem).
Options solver_options(const Flags& f);
Problem piston_problem(const Flags& f, const Grid& grid, const Options& options);
Problem riemann_problem(const Flags& f);

}  // namespace granular::euler
