// coupling/projector: particles to nodes (SPEC §3) on square and jittered lattices.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/projector.hpp"
#include "grid/cell_list.hpp"
#include "grid/finite_difference.hpp"
#include "sph/scheme.hpp"

using namespace surfsph;

namespace {

constexpr double rho0 = 1000.0;

// Fluid particles on a lattice of spacing dx filling [x0, x1] x [z0, z1] at (i + 1/2) dx,
// each moved by up to `jitter` dx in x and z (uniform, fixed seed).
struct Lattice {
  sph::Particles P;
  grid::CellList cells;
  Lattice(double dx, double h, double x0, double x1, double z0, double z1, double jitter = 0.0, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-jitter * dx, jitter * dx);
    for (double z = z0 + 0.5 * dx; z < z1; z += dx)
      for (double x = x0 + 0.5 * dx; x < x1; x += dx) P.add(sph::Kind::fluid, x + U(rng), z + U(rng), rho0 * dx * dx, rho0);
    cells = grid::CellList({x0 - 4 * h, z0 - 4 * h, x1 + 4 * h, z1 + 4 * h}, 2 * h);
    cells.build(P.x, P.z);
  }
  std::vector<double> field(auto f) const {
    std::vector<double> v(P.size());
    for (std::size_t a = 0; a < P.size(); ++a) v[a] = f(P.x[a], P.z[a]);
    return v;
  }
  coupling::ParticleSource source() const { return coupling::particle_source(P, cells); }
};

// Projects f onto the single node (xn, zn), returning the node's value and state.
std::pair<double, grid::NodeState> project_at(const coupling::Projector& pr, const Lattice& L,
                                              const std::vector<double>& f, double xn, double zn) {
  grid::NodeFields out;
  out.spec = grid::GridSpec{xn, zn, 1.0, 1, 1};
  pr.project(L.source(), {}, {{"f", "1", f}}, out);
  return {out.at("f").values[0], out.state[0]};
}

}  // namespace

// The convolution's error on a linear field comes from the lattice quadrature of the
// kernel moments. At a fixed kernel (h) it falls as the particles per kernel grow;
// reported with the fitted order. Nodes sit off the lattice, at random points.
TEST(Projector, LinearFieldInteriorConvergesAtSecondOrder) {
  const double h = 0.03;
  auto f = [](double x, double z) { return 1.0 + 2.0 * x - 3.0 * z; };
  for (double jitter : {0.0, 0.1}) {
    std::vector<double> err;
    const std::vector<double> dxs{h / 1.3, h / 2.0, h / 3.0};
    for (double dx : dxs) {
      Lattice L(dx, h, 0, 1, 0, 1, jitter);
      const coupling::Projector pr(sph::KernelType::wendland, h);
      const std::vector<double> fp = L.field(f);
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> U(0.3, 0.7);
      coupling::NodeStencil s;
      double e2 = 0;
      const int nodes = 200;
      for (int i = 0; i < nodes; ++i) {
        const double xn = U(rng), zn = U(rng);
        pr.stencil(L.source(), xn, zn, s);
        e2 += std::pow(coupling::convolve(s, fp) - f(xn, zn), 2);
      }
      err.push_back(std::sqrt(e2 / nodes));
    }
    const double order = std::log(err.front() / err.back()) / std::log(dxs.front() / dxs.back());
    std::printf("  jitter %.2f dx: rms error %.3e %.3e %.3e at dx = h/1.3, h/2, h/3: order %.2f\n", jitter, err[0], err[1],
                err[2], order);
    EXPECT_GE(order, 1.8) << "jitter " << jitter;
    EXPECT_LT(err.front(), jitter > 0 ? 0.03 : 0.02);  // at h = 1.3 dx: 2-3 % of a field of order 1
  }
}

// Next to the free surface the kernel sum is truncated: the convolution of a constant
// falls short by a measurable amount, the truncated Shepard branch recovers it.
TEST(Projector, ShepardBranchRecoversAConstantAtTheSurface) {
  const double dx = 0.01, h = dx / 0.77;
  for (double jitter : {0.0, 0.15}) {
    Lattice L(dx, h, 0, 1, 0, 0.5, jitter);  // water up to z = 0.5
    const std::vector<double> one(L.P.size(), 2.5);
    const coupling::Projector pr(sph::KernelType::wendland, h);
    coupling::NodeStencil s;
    int checked = 0;
    for (double zn = 0.5 - 2 * h; zn <= 0.5 + 0.5 * h; zn += 0.25 * dx) {
      pr.stencil(L.source(), 0.503, zn, s);
      const double conv = coupling::convolve(s, one);
      const auto [v, st] = project_at(pr, L, one, 0.503, zn);
      if (s.kernel_sum < pr.complete_kernel_sum()) {
        EXPECT_EQ(st, grid::NodeState::surface) << "z = " << zn;
        EXPECT_LT(conv, 0.97 * 2.5 + 1e-12);           // convolution: at least 3 % short
        EXPECT_NEAR(v, 2.5, 0.01 * 2.5) << "z = " << zn;  // Shepard: within 1 %
        ++checked;
      } else {
        EXPECT_EQ(st, grid::NodeState::interior);
        EXPECT_NEAR(v, 2.5 * s.kernel_sum, 1e-12);
      }
    }
    EXPECT_GE(checked, 4);
    // at the surface itself the convolution gives about half
    pr.stencil(L.source(), 0.503, 0.5, s);
    EXPECT_NEAR(coupling::convolve(s, one) / 2.5, 0.5, 0.06);
  }
}

TEST(Projector, DryNodesAreMaskedAndOneParticleIsEnough) {
  const double dx = 0.01, h = 0.013;
  sph::Particles P;
  P.add(sph::Kind::fluid, 0.5, 0.5, rho0 * dx * dx, rho0);
  P.add(sph::Kind::wall, 0.52, 0.5, rho0 * dx * dx, rho0);  // walls never count
  grid::CellList cells({0, 0, 1, 1}, 2 * h);
  cells.build(P.x, P.z);
  const std::vector<double> f{4.0, 99.0};
  const coupling::Projector pr(sph::KernelType::cubic, h);
  grid::NodeFields out;
  out.spec = grid::GridSpec{0.49, 0.49, 0.005, 9, 9};
  pr.project(coupling::particle_source(P, cells), {}, {{"f", "1", f}}, out);
  int wet = 0;
  for (std::size_t n = 0; n < out.spec.nodes(); ++n) {
    const double r = std::hypot(out.spec.x(n % 9) - 0.5, out.spec.z(n / 9) - 0.5);
    if (r < 2 * h) {
      EXPECT_EQ(out.state[n], grid::NodeState::surface);
      EXPECT_DOUBLE_EQ(out.at("f").values[n], 4.0);  // the one particle's value, no 0/0
      ++wet;
    } else {
      EXPECT_EQ(out.state[n], grid::NodeState::dry);
      EXPECT_TRUE(std::isnan(out.at("f").values[n]));  // masked, not zero
      EXPECT_EQ(out.kernel_sum[n], 0.0);
    }
  }
  EXPECT_GT(wet, 20);
  // solid nodes stay solid whatever lies near
  std::vector<std::uint8_t> solid(out.spec.nodes(), 1);
  pr.project(coupling::particle_source(P, cells), solid, {{"f", "1", f}}, out);
  for (std::size_t n = 0; n < out.spec.nodes(); ++n) EXPECT_EQ(out.state[n], grid::NodeState::solid);
}

// Solid-body rotation u = -Omega (z - zc), w = Omega (x - xc) has omega = du/dz - dw/dx =
// -2 Omega everywhere. Both routes recover it on interior nodes: finite differences of the
// projected velocity, and the particles' own vorticity (SPEC §2) projected.
TEST(Projector, SolidBodyRotationVorticityByBothRoutes) {
  const double dx = 0.01, Omega = 2.0;
  using K = sph::KernelType;
  using I = coupling::Interior;
  struct Variant { K kernel; double jitter; I interior; double tol_grid, tol_projected; };
  // On square lattices the convolution carries the lattice kernel sum S (1 +- 1.2e-3 for the
  // cubic spline, up to 1.0105 for Wendland); jittered, it carries the scatter of S, which
  // finite differences amplify; a Shepard interior removes S. The particles' corrected
  // vorticity is exact for this linear field on any arrangement.
  for (const Variant v : {Variant{K::cubic, 0.0, I::convolution, 2e-3, 2e-3}, Variant{K::wendland, 0.0, I::convolution, 0.012, 0.011},
                          Variant{K::wendland, 0.0, I::shepard, 1e-9, 1e-12}, Variant{K::wendland, 0.05, I::shepard, 0.05, 1e-12},
                          Variant{K::wendland, 0.1, I::shepard, 0.1, 1e-12}}) {
    sph::SolverConfig cfg;
    cfg.kernel = v.kernel;
    cfg.dx = dx;
    cfg.h = dx / 0.77;
    Lattice L(dx, cfg.h, 0, 0.6, 0, 0.6, v.jitter);
    for (std::size_t a = 0; a < L.P.size(); ++a) {
      L.P.u[a] = -Omega * (L.P.z[a] - 0.3);
      L.P.w[a] = Omega * (L.P.x[a] - 0.3);
    }
    std::vector<double> omega_p;
    sph::make_scheme(cfg)->vorticity(L.P, L.cells, omega_p);
    const coupling::Projector pr(v.kernel, cfg.h, 0.5, v.interior);
    grid::NodeFields out;
    out.spec = grid::GridSpec::covering(0.1, 0.5, 0.1, 0.5, dx);
    pr.project(L.source(), {}, {{"u", "m/s", L.P.u}, {"w", "m/s", L.P.w}, {"vp", "1/s", omega_p}}, out);
    const Eigen::ArrayXd om = grid::vorticity(out.spec, out.state, out.at("u").values, out.at("w").values);
    double e_grid = 0, e_part = 0;
    for (std::size_t n = 0; n < out.spec.nodes(); ++n) {
      ASSERT_EQ(out.state[n], grid::NodeState::interior);
      e_grid = std::max(e_grid, std::abs(om[n] / (-2 * Omega) - 1));
    }
    // the particle route: every particle's corrected vorticity, and its projection
    double e_proj = 0;
    for (std::size_t a = 0; a < L.P.size(); ++a)
      if (std::abs(L.P.x[a] - 0.3) < 0.25 && std::abs(L.P.z[a] - 0.3) < 0.25)
        e_part = std::max(e_part, std::abs(omega_p[a] / (-2 * Omega) - 1));
    for (std::size_t n = 0; n < out.spec.nodes(); ++n) e_proj = std::max(e_proj, std::abs(out.at("vp").values[n] / (-2 * Omega) - 1));
    std::printf("  %s, jitter %.2f dx, %s interior: max relative vorticity error, grid route %.2e, particles %.2e (projected %.2e)\n",
                v.kernel == K::cubic ? "cubic" : "wendland", v.jitter, v.interior == I::shepard ? "shepard" : "convolution", e_grid,
                e_part, e_proj);
    EXPECT_LT(e_grid, v.tol_grid);
    EXPECT_LT(e_part, 1e-9);
    EXPECT_LT(e_proj, v.tol_projected);
  }
}

// The reason for Interior::shepard: on a jittered lattice (0.05 dx, about the disorder of
// a dam break after 0.2 s) finite differences of convolved velocities are dominated by
// the scatter of S, ten times the error of the normalised interior.
TEST(Projector, ConvolutionScatterSpoilsGridVorticityOnDisorderedParticles) {
  const double dx = 0.01, h = dx / 0.77, Omega = 2.0;
  Lattice L(dx, h, 0, 0.6, 0, 0.6, 0.05);
  for (std::size_t a = 0; a < L.P.size(); ++a) {
    L.P.u[a] = -Omega * (L.P.z[a] - 0.3);
    L.P.w[a] = Omega * (L.P.x[a] - 0.3);
  }
  double err[2];
  for (int mode = 0; mode < 2; ++mode) {
    const coupling::Projector pr(sph::KernelType::wendland, h, 0.5, mode ? coupling::Interior::shepard : coupling::Interior::convolution);
    grid::NodeFields out;
    out.spec = grid::GridSpec::covering(0.1, 0.5, 0.1, 0.5, dx);
    pr.project(L.source(), {}, {{"u", "m/s", L.P.u}, {"w", "m/s", L.P.w}}, out);
    const Eigen::ArrayXd om = grid::vorticity(out.spec, out.state, out.at("u").values, out.at("w").values);
    err[mode] = std::sqrt((om / (-2 * Omega) - 1).square().mean());
  }
  std::printf("  jitter 0.05 dx: rms relative grid vorticity error %.3f (convolution) vs %.3f (Shepard interior)\n", err[0], err[1]);
  EXPECT_GT(err[0], 0.1);
  EXPECT_GT(err[0], 10 * err[1]);
}
