// The flags of granular-continuum (SPEC section 7) and the checks across them, run before any work
// (states of a Riemann problem, the EOS a problem needs, perturbation range, output intervals, grid
// size and memory, time-step count).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "choices.hpp"
#include "cli.hpp"

namespace granular::euler {

// Limits of the flags beyond their physical ranges: speeds whose square still leaves the internal
// energy (T1 = 1/2) above round-off, states far from overflow, fields and steps this machine can do.
inline constexpr double kMaxSpeed = 1e4, kMaxState = 1e30, kMaxFieldGiB = 8.0, kMaxSteps = 1e9;

struct Flags {
  long dim = 1;
  double eps = 0.95, ustar = 10.0, up = 20.0, eta = 0.012, length = 60.0, height = 17.2, dx = 0.039;
  long cells = 0;
  double t_end = 6.0, dt_out = 0.05, perturb = 0.10, perturb_cell = 0.5;
  long seed = 1;
  std::vector<double> snapshots{0.3, 1.5, 2.7, 3.9};
  std::string problem = "piston", eos = "granular", model = "euler";
  double gamma = 1.4;
  std::vector<double> left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  double x0 = 0.5, cfl = 0.4, eta_elastic = 0.0;
  std::string limiter = "vanleer", riemann = "hybrid", walls = "reflective", out = "run.h5", timing = "on";
  std::string perturb_mode = "entropy";
  long threads = 0;  // 0: all cores

  // The words as the choices they name (the parser accepted only the tables' words).
  ProblemKind problem_kind() const { return from_name(kProblemNames, problem); }
  bool piston() const { return problem_kind() == ProblemKind::piston; }
  EosKind eos_kind() const { return from_name(kEosNames, eos); }
  ModelKind model_kind() const { return from_name(kModelNames, model); }
  RiemannKind riemann_kind() const { return from_name(kRiemannNames, riemann); }
  LimiterKind limiter_kind() const { return from_name(kLimiterNames, limiter); }
  WallKind wall_kind() const { return from_name(kWallNames, walls); }
  PerturbModeKind perturb_mode_kind() const { return from_name(kPerturbModeNames, perturb_mode); }
  // Cells along x and y: nx from --cells or --dx (length/nx an integer), square cells in 2D (ny
  // rounded from height/dx); as doubles, so that absurd values are caught by the checks, not wrapped.
  std::pair<double, double> grid_cells() const;
  double cell_side() const { return length / grid_cells().first; }  // Δx (and about Δy)
};

// Declares every flag of f on cli, with its range, and the checks across flags.
void declare_flags(Cli& cli, Flags& f);

}  // namespace granular::euler
