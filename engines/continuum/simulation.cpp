// The driver of granular-continuum (see simulation.hpp).
#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "muscl_hancock.hpp"
#include "parallel.hpp"
#include "reconstruct/limiters.hpp"
#include "rsolvers/hllc.hpp"
#include "rsolvers/hlle.hpp"
#include "rsolvers/hybrid.hpp"

namespace granular::euler {

namespace {

template <class Eos>
const Eos& eos_of(const Options& o);
template <>
const GranularEos& eos_of<GranularEos>(const Options& o) { return o.granular; }
template <>
const IdealEos& eos_of<IdealEos>(const Options& o) { return o.ideal; }

template <EquationOfState Eos, RiemannSolver<Eos> Solver, SlopeLimiter Limiter>
void hydro(const Options& o, const Grid& g, Fields& f, double dt, FaceFluxes& faces) {
  muscl_hancock_step<Eos, Solver, Limiter>(eos_of<Eos>(o), g, f, dt, faces);
}

[[noreturn]] void bad_state(const Grid& g, double t, int k, const char* variable, double value) {
  const int NX = g.NX();
  const int i = k % NX - g.gx, j = k / NX - g.gy;
  char msg[320];
  if (g.dim == 2)
    std::snprintf(msg, sizeof msg, "non-physical state at t = %.6g in cell (i = %d, j = %d; x = %.6g, y = %.6g): %s = %.6g",
                  t, i, j, g.xc(i), g.yc(j), variable, value);
  else
    std::snprintf(msg, sizeof msg, "non-physical state at t = %.6g in cell i = %d (x = %.6g): %s = %.6g", t, i,
                  g.xc(i), variable, value);
  throw StateError(msg);
}

// Cooling of U by cool_dt (granular EOS only), conversion to W, state checks, CFL signal speed: per
// tile its signal speed and its first non-physical cell, combined in tile order (the first such cell
// in row-major order is the one reported, for any number of threads).
template <class Eos>
double primitive_pass(const Options& o, const Grid& g, Fields& f, double cool_dt, double t) {
  const Eos& eos = eos_of<Eos>(o);
  constexpr bool granular = std::is_same_v<Eos, GranularEos>;
  const bool cool = granular && o.cooling.on && cool_dt > 0.0;
  const bool two_d = g.dim == 2;
  const double idx = 1.0 / g.dx, idy = 1.0 / g.dy;
  struct Bad { int k = -1; const char* variable = nullptr; double value = 0.0; };
  const Tiles tiles(0, g.ny, 0, g.nx);
  std::vector<double> signal(tiles.count(), 0.0);
  std::vector<Bad> bad(tiles.count());
  tiles.run([&](long tile, int j, int a, int b) {
    const int k0 = g.index(0, j);
    double s_max = 0.0;
    for (int k = k0 + a; k < k0 + b; ++k) {
      const double rho = f.U[RHO][k];
      if (!(rho > 0.0) || !std::isfinite(rho)) { bad[tile] = {k, "density", rho}; return; }
      if (!eos.admissible(rho)) {
        bad[tile] = {k, "packing fraction (beyond close packing)", o.granular.eta1 * rho};
        return;
      }
      const double irho = 1.0 / rho, u = f.U[MX][k] * irho, v = f.U[MY][k] * irho;
      const double kinetic = 0.5 * rho * (u * u + v * v);
      double e = (f.U[EN][k] - kinetic) * irho;
      if (!(e > 0.0) || !std::isfinite(e) || !std::isfinite(kinetic)) {
        bad[tile] = {k, "internal energy (temperature)", e};
        return;
      }
      if (cool) {
        e = o.cooling.cool(e, rho, cool_dt);  // granular: e = T
        f.U[EN][k] = kinetic + rho * e;       // energy removed from E only
      }
      const double p = eos.pressure(rho, e);
      f.W[PRHO][k] = rho;
      f.W[PU][k] = u;
      f.W[PV][k] = v;
      f.W[PP][k] = p;
      const double c = std::sqrt(eos.sound_speed2(rho, p));
      const double s = two_d ? (std::fabs(u) + c) * idx + (std::fabs(v) + c) * idy : (std::fabs(u) + c) * idx;
      s_max = std::max(s_max, s);
    }
    signal[tile] = s_max;
  });
  double s = 0.0;
  for (long tile = 0; tile < tiles.count(); ++tile) {
    if (bad[tile].k >= 0) bad_state(g, t, bad[tile].k, bad[tile].variable, bad[tile].value);
    s = std::max(s, signal[tile]);
  }
  return s;
}

using HydroFn = void (*)(const Options&, const Grid&, Fields&, double, FaceFluxes&);

template <class Eos, class Solver>
HydroFn hydro_for_limiter(LimiterKind limiter) {
  switch (limiter) {
    case LimiterKind::none: return hydro<Eos, Solver, LimiterNone>;
    case LimiterKind::central: return hydro<Eos, Solver, LimiterCentral>;
    case LimiterKind::minmod: return hydro<Eos, Solver, LimiterMinmod>;
    case LimiterKind::vanleer: return hydro<Eos, Solver, LimiterVanLeer>;
    case LimiterKind::mc: return hydro<Eos, Solver, LimiterMC>;
    case LimiterKind::superbee: return hydro<Eos, Solver, LimiterSuperbee>;
  }
  throw std::invalid_argument("unknown limiter");
}

template <class Eos>
HydroFn hydro_for(const Options& o) {
  switch (o.riemann) {
    case RiemannKind::hllc: return hydro_for_limiter<Eos, SolverHllc>(o.limiter);
    case RiemannKind::hlle: return hydro_for_limiter<Eos, SolverHlle>(o.limiter);
    case RiemannKind::hybrid: return hydro_for_limiter<Eos, SolverHybrid>(o.limiter);
  }
  throw std::invalid_argument("unknown Riemann solver");
}

}  // namespace

Simulation::Simulation(const Grid& grid, const Options& options, Boundaries boundaries)
    : grid_(grid), options_(options), boundaries_(std::move(boundaries)) {
  if (options_.model == ModelKind::navier_stokes && options_.eos != EosKind::granular)
    throw std::invalid_argument("the Navier-Stokes model needs the granular EOS");
  fields_.allocate(grid_);
  switch (options_.eos) {
    case EosKind::granular:
      hydro_ = hydro_for<GranularEos>(options_);
      prim_ = primitive_pass<GranularEos>;
      break;
    case EosKind::ideal:
      hydro_ = hydro_for<IdealEos>(options_);
      prim_ = primitive_pass<IdealEos>;
      break;
  }
}

void Simulation::set_primitive(int i, int j, const PrimState& w) {
  const int k = grid_.index(i, j);
  const double e = with_eos([&](const auto& eos) { return eos.internal_energy(w.rho, w.p); });
  fields_.U[RHO][k] = w.rho;
  fields_.U[MX][k] = w.rho * w.u;
  fields_.U[MY][k] = w.rho * w.v;
  fields_.U[EN][k] = w.rho * (e + 0.5 * (w.u * w.u + w.v * w.v));
}

double Simulation::to_primitive(double cool_dt) { return prim_(options_, grid_, fields_, cool_dt, time_); }

void Simulation::initialise(double t0) {
  time_ = t0;
  steps_ = 0;
  signal_ = to_primitive(0.0);
}

double Simulation::step(double dt_max) {
  double dt = options_.cfl / signal_;
  if (!(dt > 0.0) || !std::isfinite(dt)) throw StateError("time step is not positive at t = " + std::to_string(time_));
  dt = std::min(dt, dt_max);
  const bool cooling = options_.cools();
  if (cooling) to_primitive(0.5 * dt);  // C(Δt/2); the CFL step of the uncooled state is safe
  boundaries_.apply(grid_, fields_, time_, cooling ? time_ + 0.5 * dt : time_);
  hydro_(options_, grid_, fields_, dt, faces_);
  if (options_.model == ModelKind::navier_stokes)
    diffusion_.step(options_.granular, options_.transport, grid_, fields_, boundaries_, time_ + dt,
                    cooling ? time_ + 0.5 * dt : time_ + dt, dt);
  time_ += dt;
  ++steps_;
  signal_ = to_primitive(cooling ? 0.5 * dt : 0.0);  // C(Δt/2) and the state of t^{n+1}
  return dt;
}

void Simulation::advance_to(double t) {
  while (time_ < t) {
    const double remaining = t - time_;
    const double dt = step(remaining);
    if (dt >= remaining) time_ = t;  // land exactly
  }
}

PrimState Simulation::primitive(int i, int j) const {
  const int k = grid_.index(i, j);
  return {fields_.W[PRHO][k], fields_.W[PU][k], fields_.W[PV][k], fields_.W[PP][k]};
}

double Simulation::temperature(int i, int j) const {
  const PrimState w = primitive(i, j);
  return with_eos([&](const auto& eos) { return eos.temperature(w.rho, w.p); });
}

double Simulation::sound_speed(int i, int j) const {
  const PrimState w = primitive(i, j);
  return std::sqrt(with_eos([&](const auto& eos) { return eos.sound_speed2(w.rho, w.p); }));
}

double Simulation::total_mass() const {
  double m = 0.0;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) m += fields_.U[RHO][grid_.index(i, j)];
  return m * grid_.dx * grid_.dy;
}

double Simulation::total_energy() const {
  double m = 0.0;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) m += fields_.U[EN][grid_.index(i, j)];
  return m * grid_.dx * grid_.dy;
}

}  // namespace granular::euler
