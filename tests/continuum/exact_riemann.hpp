// Exact solution of the Riemann problem of the 1D Euler equations for an ideal gas, after Toro,
// "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., chapter 4: pressure
// function f_L + f_R + Δu = 0 solved by Newton's method (section 4.3.1), then sampling (4.5).
#pragma once
#include <cmath>
#include <stdexcept>

namespace exact {

struct State {
  double rho, u, p;
};

class RiemannSolution {
 public:
  RiemannSolution(State l, State r, double gamma) : l_(l), r_(r), g_(gamma) {
    cl_ = std::sqrt(g_ * l.p / l.rho);
    cr_ = std::sqrt(g_ * r.p / r.rho);
    if (2.0 / (g_ - 1.0) * (cl_ + cr_) <= r.u - l.u) throw std::domain_error("vacuum generated");
    // Two-rarefaction guess (Toro eq. 4.46), Newton iteration on the pressure function.
    const double z = (g_ - 1.0) / (2.0 * g_);
    double p = std::pow((cl_ + cr_ - 0.5 * (g_ - 1.0) * (r.u - l.u)) /
                            (cl_ / std::pow(l.p, z) + cr_ / std::pow(r.p, z)),
                        1.0 / z);
    p = std::max(p, 1e-10);
    for (int it = 0; it < 100; ++it) {
      double fl, dfl, fr, dfr;
      f(p, l_, cl_, fl, dfl);
      f(p, r_, cr_, fr, dfr);
      const double p_new = std::max(p - (fl + fr + r.u - l.u) / (dfl + dfr), 1e-12);
      const double change = 2.0 * std::fabs(p_new - p) / (p_new + p);
      p = p_new;
      if (change < 1e-14) break;
    }
    double fl, dfl, fr, dfr;
    f(p, l_, cl_, fl, dfl);
    f(p, r_, cr_, fr, dfr);
    ps_ = p;
    us_ = 0.5 * (l.u + r.u) + 0.5 * (fr - fl);
  }
  double p_star() const { return ps_; }
  double u_star() const { return us_; }

  // Sample at speed s = x/t (Toro section 4.5).
  State sample(double s) const {
    const double g = g_, gm = (g - 1) / (g + 1), ps = ps_, us = us_;
    if (s <= us) {  // left of the contact
      const State& k = l_;
      const double c = cl_;
      if (ps > k.p) {  // left shock
        const double sl = k.u - c * std::sqrt((g + 1) / (2 * g) * ps / k.p + (g - 1) / (2 * g));
        if (s <= sl) return k;
        return {k.rho * (ps / k.p + gm) / (gm * ps / k.p + 1), us, ps};
      }
      const double shl = k.u - c, cs = c * std::pow(ps / k.p, (g - 1) / (2 * g)), stl = us - cs;
      if (s <= shl) return k;
      if (s >= stl) return {k.rho * std::pow(ps / k.p, 1 / g), us, ps};
      const double u = 2 / (g + 1) * (c + (g - 1) / 2 * k.u + s);
      const double cc = 2 / (g + 1) * (c + (g - 1) / 2 * (k.u - s));
      return {k.rho * std::pow(cc / c, 2 / (g - 1)), u, k.p * std::pow(cc / c, 2 * g / (g - 1))};
    }
    const State& k = r_;
    const double c = cr_;
    if (ps > k.p) {  // right shock
      const double sr = k.u + c * std::sqrt((g + 1) / (2 * g) * ps / k.p + (g - 1) / (2 * g));
      if (s >= sr) return k;
      return {k.rho * (ps / k.p + gm) / (gm * ps / k.p + 1), us, ps};
    }
    const double shr = k.u + c, cs = c * std::pow(ps / k.p, (g - 1) / (2 * g)), str = us + cs;
    if (s >= shr) return k;
    if (s <= str) return {k.rho * std::pow(ps / k.p, 1 / g), us, ps};
    const double u = 2 / (g + 1) * (-c + (g - 1) / 2 * k.u + s);
    const double cc = 2 / (g + 1) * (c - (g - 1) / 2 * (k.u - s));
    return {k.rho * std::pow(cc / c, 2 / (g - 1)), u, k.p * std::pow(cc / c, 2 * g / (g - 1))};
  }

 private:
  // Toro eq. 4.6-4.7 and derivative (4.37).
  void f(double p, const State& k, double c, double& val, double& der) const {
    const double g = g_;
    if (p > k.p) {
      const double A = 2 / ((g + 1) * k.rho), B = (g - 1) / (g + 1) * k.p, q = std::sqrt(A / (p + B));
      val = (p - k.p) * q;
      der = q * (1 - 0.5 * (p - k.p) / (B + p));
    } else {
      val = 2 * c / (g - 1) * (std::pow(p / k.p, (g - 1) / (2 * g)) - 1);
      der = 1 / (k.rho * c) * std::pow(p / k.p, -(g + 1) / (2 * g));
    }
  }
  State l_, r_;
  double g_, cl_, cr_, ps_ = 0, us_ = 0;
};

}  // namespace exact
