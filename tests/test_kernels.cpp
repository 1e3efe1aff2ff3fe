// Kernels: 2-D normalisation, gradient antisymmetry, gradient = derivative of W.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/kernels.hpp"

using namespace surfsph::sph;

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<CubicSpline, Wendland>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, IntegratesToOneIn2D) {
  const double h = 0.013;
  const TypeParam k(h);
  // midpoint rule in r over the support: ∫ W 2πr dr
  const int n = 200000;
  const double dr = k.support() / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    sum += k.W(r) * 2.0 * M_PI * r * dr;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

TYPED_TEST(KernelTest, LatticeSumTendsToOneAsNeighboursIncrease) {
  // Σ_b dx^2 W_ab over a square lattice, the normalisation a particle actually sees: off
  // by ~1 % at h = 1.3 dx for Wendland (1.0105), it must approach 1 as h/dx grows.
  const double dx = 0.01;
  auto lattice_sum = [&](double h_over_dx) {
    const TypeParam k(h_over_dx * dx);
    double sum = 0;
    for (int i = -8; i <= 8; ++i)
      for (int j = -8; j <= 8; ++j) sum += dx * dx * k.W(dx * std::hypot(i, j));
    return sum;
  };
  EXPECT_NEAR(lattice_sum(1.3), 1.0, 0.015);
  EXPECT_NEAR(lattice_sum(2.0), 1.0, 0.002);
  EXPECT_NEAR(lattice_sum(3.0), 1.0, 0.0005);
}

TYPED_TEST(KernelTest, GradientIsAntisymmetricAndMatchesDerivative) {
  const double h = 0.02;
  const TypeParam k(h);
  for (double r : {0.1 * h, 0.5 * h, 0.99 * h, 1.01 * h, 1.5 * h, 1.95 * h}) {
    const double rx = r * 0.6, rz = r * 0.8;
    const double F = k.grad_factor(r);
    // ∇_a W(r_ab) = -∇_b W(r_ba): with r_ba = -r_ab the factor is the same, the vector flips
    const double gax = rx * F, gbx = -rx * k.grad_factor(std::hypot(-rx, -rz));
    EXPECT_DOUBLE_EQ(gax, -gbx);
    const double eps = 1e-7 * h;
    const double dWdr = (k.W(r + eps) - k.W(r - eps)) / (2 * eps);
    EXPECT_NEAR(F * r, dWdr, 1e-6 * std::abs(k.W(0) / h)) << "r/h = " << r / h;
  }
  EXPECT_EQ(k.W(k.support()), 0.0);
  EXPECT_EQ(k.grad_factor(k.support() * 1.01), 0.0);
}
