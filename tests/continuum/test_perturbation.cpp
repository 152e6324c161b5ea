// The 2D density perturbations of SPEC section 4 (perturbation.hpp): Gaussian δ with the stated
// standard deviation, clipped at ±3σ, fixed per gas cell and reproducible from the seed, and the
// cell average used for grid cells (and for the inflow, at gas coordinate x + u_p t).
#include <gtest/gtest.h>

#include <cmath>

#include "perturbation.hpp"

using granular::euler::Perturbation;

TEST(Perturbation, GaussianStatisticsClippedAndSeeded) {
  const double sigma = 0.1;
  const Perturbation p(sigma, 0.5, 1), q(sigma, 0.5, 1), other(sigma, 0.5, 2);
  double sum = 0, sum2 = 0, worst = 0, same = 0;
  const int n = 400;
  for (long a = -n / 2; a < n / 2; ++a)
    for (long b = 0; b < n; ++b) {
      const double d = p.delta(a, b);
      sum += d;
      sum2 += d * d;
      worst = std::max(worst, std::fabs(d));
      EXPECT_EQ(d, q.delta(a, b));
      same += d == other.delta(a, b);
    }
  const double N = double(n) * n, mean = sum / N, sd = std::sqrt(sum2 / N - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(N));
  EXPECT_NEAR(sd / sigma, 1.0, 0.01);  // clipping at 3σ lowers σ by 0.4 %
  EXPECT_LE(worst, 3 * sigma + 1e-15);
  EXPECT_GT(worst, 2.9 * sigma);
  EXPECT_LT(same, 10);
}

TEST(Perturbation, CellAveragesAreExact) {
  const Perturbation p(0.1, 0.5, 5);
  // A rectangle covering exactly one gas cell gives 1 + δ of that cell.
  EXPECT_DOUBLE_EQ(p.factor(1.0, 1.5, 2.5, 3.0), 1.0 + p.delta(2, 5));
  // Covering four cells: their mean; a grid cell straddling a boundary: the area-weighted mean.
  EXPECT_NEAR(p.factor(0.0, 1.0, 0.0, 1.0), 1.0 + 0.25 * (p.delta(0, 0) + p.delta(1, 0) + p.delta(0, 1) + p.delta(1, 1)),
              1e-15);
  EXPECT_NEAR(p.factor(0.4, 0.6, 0.1, 0.2), 1.0 + 0.5 * (p.delta(0, 0) + p.delta(1, 0)), 1e-15);
  // Any gas coordinate, negative cells too (the field is unbounded).
  EXPECT_DOUBLE_EQ(p.factor(-0.5, 0.0, 0.0, 0.5), 1.0 + p.delta(-1, 0));
  EXPECT_EQ(Perturbation(0.0, 0.5, 1).factor(0.1, 0.3, 0.0, 1.0), 1.0);
}
