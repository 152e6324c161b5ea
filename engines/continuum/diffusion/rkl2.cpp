// RKL2 super-time-stepping of the diffusive terms (see rkl2.hpp).
#include "diffusion/rkl2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granular::euler {

namespace {
constexpr int kConserved[3] = {MX, MY, EN};
}

int Diffusion::stages_for(double dt, double dt_fe) {
  if (!(dt_fe < std::numeric_limits<double>::infinity())) return 3;
  const double s = std::ceil(0.5 * (std::sqrt(9.0 + 16.0 * dt / dt_fe) - 1.0));
  return std::max(3, static_cast<int>(s));
}

double Diffusion::load(const GranularEos& eos, const TransportModel& transport, const Grid& g, Fields& f,
                       const Boundaries& bc, double t, double cooled_to, const std::array<std::vector<double>, 3>* d) {
  double* W[4] = {f.W[0].data(), f.W[1].data(), f.W[2].data(), f.W[3].data()};
  for (int j = 0; j < g.ny; ++j) {
    const int k0 = g.index(0, j);
    for (int k = k0; k < k0 + g.nx; ++k) {
      const double rho = f.U[RHO][k];
      const double mx = d ? y0_[0][k] + (*d)[0][k] : f.U[MX][k];
      const double my = d ? y0_[1][k] + (*d)[1][k] : f.U[MY][k];
      const double en = d ? y0_[2][k] + (*d)[2][k] : f.U[EN][k];
      const double u = mx / rho, v = my / rho, e = en / rho - 0.5 * (u * u + v * v);
      W[PRHO][k] = rho;
      W[PU][k] = u;
      W[PV][k] = v;
      W[PP][k] = eos.pressure(rho, e);
    }
  }
  bc.apply(g, f, t, cooled_to);
  double rate_max = 0.0;  // max D over the interior
  for (int k = 0; k < g.size(); ++k) {
    const double rho = W[PRHO][k];
    cells_.u[k] = W[PU][k];
    cells_.v[k] = W[PV][k];
    const double T = eos.temperature(rho, W[PP][k]);
    cells_.T[k] = T;
    const Transport c = transport.at(rho, T);
    cells_.mu[k] = c.shear;
    cells_.mu_b[k] = c.bulk;
    cells_.kappa[k] = c.conductivity;
    rate_max = std::max(rate_max, std::max(c.conductivity, 2.0 * c.shear + c.bulk) / rho);
  }
  const double inv_h2 = 1.0 / (g.dx * g.dx) + (g.dim == 2 ? 1.0 / (g.dy * g.dy) : 0.0);
  return rate_max > 0.0 ? 0.5 / (rate_max * inv_h2) : std::numeric_limits<double>::infinity();
}

void Diffusion::step(const GranularEos& eos, const TransportModel& transport, const Grid& g, Fields& f,
                     const Boundaries& bc, double t, double cooled_to, double dt) {
  if (cells_.u.size() != static_cast<std::size_t>(g.size())) {
    cells_.allocate(g);
    for (auto* set : {&y0_, &d_prev_, &d_prev2_, &rate0_, &rate_})
      for (auto& a : *set) a.assign(g.size(), 0.0);
  }
  for (int q = 0; q < 3; ++q) y0_[q] = f.U[kConserved[q]];
  const double dt_fe = load(eos, transport, g, f, bc, t, cooled_to, nullptr);
  const int s = stages_for(dt, dt_fe);
  last_stages_ = s;
  total_stages_ += s;
  viscous_rate(g, cells_, rate0_);
  // Meyer, Balsara & Aslam (2014) eq. (17): b_j = (j² + j - 2)/(2j(j+1)), b_0 = b_1 = b_2 = 1/3,
  // a_j = 1 - b_j, w1 = 4/(s² + s - 2); μ̃_1 = b_1 w1; μ_j = (2j-1)/j b_j/b_{j-1},
  // ν_j = -(j-1)/j b_j/b_{j-2}, μ̃_j = μ_j w1, γ̃_j = -a_{j-1} μ̃_j.
  auto b = [](int j) { return j <= 2 ? 1.0 / 3.0 : (j * j + j - 2.0) / (2.0 * j * (j + 1.0)); };
  const double w1 = 4.0 / (s * s + s - 2.0);
  const int n = g.size();
  {
    const double m1 = b(1) * w1 * dt;
    for (int q = 0; q < 3; ++q) {
      std::fill(d_prev2_[q].begin(), d_prev2_[q].end(), 0.0);  // D_0 = 0
      for (int k = 0; k < n; ++k) d_prev_[q][k] = m1 * rate0_[q][k];
    }
  }
  for (int j = 2; j <= s; ++j) {
    const double mu = (2.0 * j - 1.0) / j * b(j) / b(j - 1), nu = -(j - 1.0) / j * b(j) / b(j - 2);
    const double mt = mu * w1 * dt, gt = -(1.0 - b(j - 1)) * mu * w1 * dt;
    load(eos, transport, g, f, bc, t, cooled_to, &d_prev_);
    viscous_rate(g, cells_, rate_);
    for (int q = 0; q < 3; ++q) {
      double *d1 = d_prev_[q].data(), *d2 = d_prev2_[q].data();
      const double *r = rate_[q].data(), *r0 = rate0_[q].data();
      for (int k = 0; k < n; ++k) {
        const double dj = mu * d1[k] + nu * d2[k] + mt * r[k] + gt * r0[k];
        d2[k] = d1[k];
        d1[k] = dj;
      }
    }
  }
  for (int jrow = 0; jrow < g.ny; ++jrow) {
    const int k0 = g.index(0, jrow);
    for (int q = 0; q < 3; ++q)
      for (int k = k0; k < k0 + g.nx; ++k) f.U[kConserved[q]][k] = y0_[q][k] + d_prev_[q][k];
  }
}

}  // namespace granular::euler
