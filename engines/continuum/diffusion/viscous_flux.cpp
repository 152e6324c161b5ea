// The diffusive operator of the Navier–Stokes model (see viscous_flux.hpp).
#include "diffusion/viscous_flux.hpp"

namespace granular::euler {

namespace {

struct FaceFlux {
  double mx, my, en;
};

// Flux through the face between cells a (behind) and b (ahead) along the face normal n (x: 0, y: 1),
// given the normal derivatives (across the face) and the tangential ones (along it) of u, v.
inline FaceFlux face_flux(const DiffusiveCells& c, int a, int b, int n, double inv_h, double du_t, double dv_t) {
  const double mu = 0.5 * (c.mu[a] + c.mu[b]), mu_b = 0.5 * (c.mu_b[a] + c.mu_b[b]);
  const double kappa = 0.5 * (c.kappa[a] + c.kappa[b]);
  const double uf = 0.5 * (c.u[a] + c.u[b]), vf = 0.5 * (c.v[a] + c.v[b]);
  const double du_n = (c.u[b] - c.u[a]) * inv_h, dv_n = (c.v[b] - c.v[a]) * inv_h, dT_n = (c.T[b] - c.T[a]) * inv_h;
  if (n == 0) {  // x face: ∂_x = normal, ∂_y = tangential
    const double div = du_n + dv_t;
    const double txx = mu * (du_n - dv_t) + mu_b * div, txy = mu * (dv_n + du_t);
    return {-txx, -txy, -(txx * uf + txy * vf) - kappa * dT_n};
  }
  const double div = du_t + dv_n;  // y face: ∂_y = normal, ∂_x = tangential
  const double tyy = mu * (dv_n - du_t) + mu_b * div, txy = mu * (du_n + dv_t);
  return {-txy, -tyy, -(txy * uf + tyy * vf) - kappa * dT_n};
}

}  // namespace

void viscous_rate(const Grid& g, const DiffusiveCells& c, std::array<std::vector<double>, 3>& rate) {
  const int NX = g.NX();
  const bool two_d = g.dim == 2;
  const double idx = 1.0 / g.dx, idy = 1.0 / g.dy, qy = 0.25 * idy, qx = 0.25 * idx;
  for (auto& r : rate) r.assign(g.size(), 0.0);
  double *rx = rate[0].data(), *ry = rate[1].data(), *re = rate[2].data();
  const double *u = c.u.data(), *v = c.v.data();
  // x faces, row by row: face i between cells i-1 and i.
  for (int j = 0; j < g.ny; ++j) {
    const int k0 = g.index(0, j);
    FaceFlux left{};
    for (int i = 0; i <= g.nx; ++i) {
      const int b = k0 + i, a = b - 1;
      double du_t = 0.0, dv_t = 0.0;
      if (two_d) {
        du_t = ((u[a + NX] - u[a - NX]) + (u[b + NX] - u[b - NX])) * qy;
        dv_t = ((v[a + NX] - v[a - NX]) + (v[b + NX] - v[b - NX])) * qy;
      }
      const FaceFlux right = face_flux(c, a, b, 0, idx, du_t, dv_t);
      if (i > 0) {
        rx[a] -= (right.mx - left.mx) * idx;
        ry[a] -= (right.my - left.my) * idx;
        re[a] -= (right.en - left.en) * idx;
      }
      left = right;
    }
  }
  if (!two_d) return;
  // y faces, one row of faces at a time: face row j between cell rows j-1 and j.
  for (int j = 0; j <= g.ny; ++j) {
    const int k0 = g.index(0, j);
    for (int i = 0; i < g.nx; ++i) {
      const int b = k0 + i, a = b - NX;
      const double du_t = ((u[a + 1] - u[a - 1]) + (u[b + 1] - u[b - 1])) * qx;
      const double dv_t = ((v[a + 1] - v[a - 1]) + (v[b + 1] - v[b - 1])) * qx;
      const FaceFlux f = face_flux(c, a, b, 1, idy, du_t, dv_t);
      if (j > 0) {  // the face above row j-1
        rx[a] -= f.mx * idy;
        ry[a] -= f.my * idy;
        re[a] -= f.en * idy;
      }
      if (j < g.ny) {  // the face below row j
        rx[b] += f.mx * idy;
        ry[b] += f.my * idy;
        re[b] += f.en * idy;
      }
    }
  }
}

}  // namespace granular::euler
