// grid/: the node layout and the finite-difference operators on wet nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "grid/finite_difference.hpp"
#include "grid/grid.hpp"

using namespace surfsph::grid;

namespace {
GridSpec small_grid() { return GridSpec{-0.3, 0.1, 0.05, 13, 9}; }
Eigen::ArrayXd sample(const GridSpec& g, auto f) {
  Eigen::ArrayXd v(g.nodes());
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) v[g.index(i, k)] = f(g.x(i), g.z(k));
  return v;
}
}  // namespace

TEST(GridSpec, CoveringSpansTheRegion) {
  const GridSpec g = GridSpec::covering(0.0, 1.0, -0.1, 0.5, 0.01);
  EXPECT_EQ(g.nx, 101);
  EXPECT_EQ(g.nz, 61);
  EXPECT_NEAR(g.x(g.nx - 1), 1.0, 1e-12);
  EXPECT_NEAR(g.z(g.nz - 1), 0.5, 1e-12);
  const GridSpec h = GridSpec::covering(0.0, 1.005, 0.0, 0.5, 0.01);  // overshoots by less than a spacing
  EXPECT_EQ(h.nx, 102);
  EXPECT_EQ(h.index(3, 2), std::size_t(2 * 102 + 3));
}

TEST(FiniteDifference, ExactForQuadraticsOnAllWetNodes) {
  // central and three-point one-sided differences are exact for quadratics
  const GridSpec g = small_grid();
  const std::vector<NodeState> wet(g.nodes(), NodeState::interior);
  const Eigen::ArrayXd f = sample(g, [](double x, double z) { return 1 + 2 * x - 3 * z + 4 * x * x - 5 * z * z + 6 * x * z; });
  const Eigen::ArrayXd fx = derivative(g, wet, f, 0), fz = derivative(g, wet, f, 1);
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.x(i), z = g.z(k);
      EXPECT_NEAR(fx[g.index(i, k)], 2 + 8 * x + 6 * z, 1e-10);
      EXPECT_NEAR(fz[g.index(i, k)], -3 - 10 * z + 6 * x, 1e-10);
    }
}

TEST(FiniteDifference, OneSidedNextToDryAndSolidNodes) {
  GridSpec g = small_grid();
  std::vector<NodeState> st(g.nodes(), NodeState::interior);
  // a free surface above row 6, the bed below row 1, a lone wet node in the air
  for (int i = 0; i < g.nx; ++i) {
    for (int k = 7; k < g.nz; ++k) st[g.index(i, k)] = NodeState::dry;
    st[g.index(i, 0)] = NodeState::solid;
  }
  st[g.index(4, 8)] = NodeState::surface;
  st[g.index(6, 6)] = NodeState::surface;
  const Eigen::ArrayXd f = sample(g, [](double x, double z) { return x * x + z * z; });
  const Eigen::ArrayXd fz = derivative(g, st, f, 1);
  // top wet row (k = 6): three-point backward, exact for the quadratic
  EXPECT_NEAR(fz[g.index(3, 6)], 2 * g.z(6), 1e-10);
  // lowest wet row (k = 1): three-point forward
  EXPECT_NEAR(fz[g.index(3, 1)], 2 * g.z(1), 1e-10);
  // masked nodes get NaN, and so does a wet node with no wet neighbour along the axis
  EXPECT_TRUE(std::isnan(fz[g.index(3, 0)]));
  EXPECT_TRUE(std::isnan(fz[g.index(3, 7)]));
  EXPECT_TRUE(std::isnan(fz[g.index(4, 8)]));
  // a two-node stretch is differenced to first order: exact for a linear field
  std::vector<NodeState> pair(g.nodes(), NodeState::dry);
  pair[g.index(2, 3)] = pair[g.index(3, 3)] = NodeState::interior;
  const Eigen::ArrayXd lin = sample(g, [](double x, double) { return 7 * x; });
  const Eigen::ArrayXd lx = derivative(g, pair, lin, 0);
  EXPECT_NEAR(lx[g.index(2, 3)], 7.0, 1e-10);
  EXPECT_NEAR(lx[g.index(3, 3)], 7.0, 1e-10);
}

TEST(FiniteDifference, SolidBodyRotationAndShear) {
  const GridSpec g = small_grid();
  const std::vector<NodeState> wet(g.nodes(), NodeState::interior);
  const double Omega = 1.7;  // counter-clockwise: u = -Omega (z - zc), w = Omega (x - xc)
  const Eigen::ArrayXd u = sample(g, [&](double, double z) { return -Omega * (z - 0.3); });
  const Eigen::ArrayXd w = sample(g, [&](double x, double) { return Omega * (x + 0.1); });
  const Eigen::ArrayXd om = vorticity(g, wet, u, w);
  const Eigen::ArrayXd s_rot = strain_rate(g, wet, u, w);
  for (Eigen::Index n = 0; n < om.size(); ++n) {
    EXPECT_NEAR(om[n], -2 * Omega, 1e-10);  // du/dz - dw/dx
    EXPECT_NEAR(s_rot[n], 0.0, 1e-10);      // rotation strains nothing
  }
  const double gamma = 0.8;  // simple shear u = gamma z: |S| = gamma, omega = gamma
  const Eigen::ArrayXd us = sample(g, [&](double, double z) { return gamma * z; });
  const Eigen::ArrayXd zero = Eigen::ArrayXd::Zero(g.nodes());
  const Eigen::ArrayXd s = strain_rate(g, wet, us, zero), o = vorticity(g, wet, us, zero);
  for (Eigen::Index n = 0; n < s.size(); ++n) {
    EXPECT_NEAR(s[n], gamma, 1e-10);
    EXPECT_NEAR(o[n], gamma, 1e-10);
  }
}

TEST(NodeFields, AddFindAndMissingField) {
  NodeFields f;
  f.spec = small_grid();
  NodeField& u = f.add("u", "m/s");
  EXPECT_EQ(u.values.size(), Eigen::Index(f.spec.nodes()));
  EXPECT_TRUE(std::isnan(u.values[0]));  // masked until projected
  EXPECT_EQ(&f.add("u", "m/s"), &f.fields[0]);
  EXPECT_EQ(f.find("w"), nullptr);
  EXPECT_THROW(f.at("w"), std::out_of_range);
}
