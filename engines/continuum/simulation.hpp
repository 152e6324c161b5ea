// The finite-volume driver of granular-continuum (SPEC section 4): conserved (ρ, ρu, ρv, E) on a
// uniform grid, second-order MUSCL-Hancock (muscl_hancock.hpp), Riemann solver, limiter and EOS
// chosen at run time (choices.hpp: enums, dispatched once to templates), CFL time step, and the cooling source by Strang splitting:
//   U^{n+1} = C(Δt/2) H(Δt) C(Δt/2) U^n   (C: cooling per cell, H: hydrodynamics),
// and with the Navier–Stokes model the diffusive terms D(Δt) (diffusion/rkl2.hpp) after H:
//   U^{n+1} = C(Δt/2) D(Δt) H(Δt) C(Δt/2) U^n.
// A state that becomes non-finite, non-positive or beyond close packing stops the run with a
// StateError naming the time, the cell and the variable.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "bvals/boundaries.hpp"
#include "choices.hpp"
#include "diffusion/rkl2.hpp"
#include "diffusion/transport.hpp"
#include "eos/granular.hpp"
#include "eos/ideal.hpp"
#include "grid.hpp"
#include "muscl_hancock.hpp"
#include "rsolvers/state.hpp"
#include "sources/cooling.hpp"

namespace granular::euler {

struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  EosKind eos = EosKind::granular;
  RiemannKind riemann = RiemannKind::hybrid;  // hybrid: HLLC, HLLE across strong shocks
  LimiterKind limiter = LimiterKind::vanleer;
  double cfl = 0.4;                 // Δt = cfl / max(Σ_d (|u_d| + c)/Δx_d)
  GranularEos granular;
  IdealEos ideal;
  Cooling cooling;                  // only with the granular EOS
  ModelKind model = ModelKind::euler;  // navier_stokes: the diffusive step D after H (granular EOS only)
  TransportModel transport;            // μ, μ_b, κ of the Navier–Stokes model
  bool cools() const { return eos == EosKind::granular && cooling.on; }
};

class Simulation {
 public:
  Simulation(const Grid& grid, const Options& options, Boundaries boundaries);

  const Grid& grid() const { return grid_; }
  Fields& fields() { return fields_; }
  const Fields& fields() const { return fields_; }
  const Options& options() const { return options_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  long cell_updates() const { return steps_ * grid_.cells(); }
  long diffusion_stages() const { return diffusion_.total_stages(); }  // RKL2 stages over the run

  // Initial condition cell by cell (interior indices), then initialise() before stepping.
  void set_primitive(int i, int j, const PrimState& w);
  void initialise(double t0 = 0.0);

  // One step of at most dt_max (and the CFL step); returns the step taken.
  double step(double dt_max);
  // Steps until time t (landing on it exactly).
  void advance_to(double t);

  PrimState primitive(int i, int j) const;  // primitive state of an interior cell
  double temperature(int i, int j) const;   // from the EOS (granular: e; ideal: p/ρ)
  double sound_speed(int i, int j) const;
  double total_mass() const;                // Σ ρ ΔV over the interior
  double total_energy() const;
  // max Σ_d (|u_d| + c) / Δx_d of the current state: the next step is cfl / signal_speed().
  double signal_speed() const { return signal_; }

 private:
  // Cooling by dt (if dt > 0) fused with the conversion U -> W; returns max Σ_d (|u_d|+c)/Δx_d.
  double to_primitive(double cool_dt);
  Grid grid_;
  Options options_;
  Boundaries boundaries_;
  Fields fields_;
  FaceFluxes faces_;
  Diffusion diffusion_;
  double time_ = 0.0, signal_ = 0.0;
  long steps_ = 0;
  using HydroFn = void (*)(const Options&, const Grid&, Fields&, double, FaceFluxes&);
  using PrimFn = double (*)(const Options&, const Grid&, Fields&, double, double);
  HydroFn hydro_ = nullptr;
  PrimFn prim_ = nullptr;
  // f(eos) with the EOS of the options.
  template <class F>
  decltype(auto) with_eos(F&& f) const {
    return options_.eos == EosKind::granular ? f(options_.granular) : f(options_.ideal);
  }
};

}  // namespace granular::euler
