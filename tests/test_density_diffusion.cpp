// The density-diffusion terms on a density field they should leave alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "grid/cell_list.hpp"
#include "sph/particles.hpp"
#include "sph/scheme.hpp"

namespace surfsph::sph {
namespace {

// A block [0, x1] x [0, z1] of still fluid on a lattice of dx (jittered by `jitter` dx), each
// particle's density rho_of(x, z), with the flume's kernel and c0; fills P and returns the
// rates of one evaluation with `cfg`'s terms (P re-sorted into the cell list's order).
struct Block {
  double dx = 0.01, x1 = 0.3, z1 = 0.15, rho0 = 1000.0, c0 = 18.3, jitter = 0.0;
  SolverConfig config(double g) const {
    SolverConfig cfg;
    cfg.kernel = KernelType::wendland;
    cfg.dx = dx;
    cfg.h = dx / 0.58;
    cfg.c0 = c0;
    cfg.g = g;
    cfg.still_level = z1;
    return cfg;
  }
  template <class RhoOf>
  Rates evaluate(const SolverConfig& cfg, RhoOf rho_of, Particles& P, double& support) const {
    P = Particles{};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-jitter * dx, jitter * dx);
    for (double z = 0.5 * dx; z < z1; z += dx)
      for (double x = 0.5 * dx; x < x1; x += dx) {
        const double xa = x + U(rng), za = z + U(rng);
        P.add(Kind::fluid, xa, za, rho0 * dx * dx, rho_of(xa, za));
      }
    auto scheme = make_scheme(cfg);
    support = scheme->support();
    const double s = support;
    grid::CellList cells({-2 * s, -2 * s, x1 + 2 * s, z1 + 2 * s}, 0.5 * s * 1.05, 2);
    std::vector<std::uint8_t> skip;
    std::vector<int> order;
    sort_by_cell(P, cells, skip, order);
    Rates R;
    R.resize(P.size());
    scheme->evaluate(P, cells, R);
    return R;
  }
};

// A linear density field on a block of still fluid jittered by 0.05 dx, without gravity or
// walls: continuity is zero, so drho/dt is the diffusion alone. In the interior Molteni's and
// Fourtakas' terms (one and the same without gravity) are a discrete Laplacian of the field,
// small but not zero on the jittered particles; on the rows whose support the block's edges
// cut they see the cut kernel's first moment, several times more. δ-SPH's renormalised
// gradient removes the linear part exactly, on any arrangement, so its rate is round-off there
// as well (corners included). (With gravity no density field makes Fourtakas' term vanish
// exactly: its rho_ba^H is the Tait column's difference at the surface, and the column's
// slope grows with depth.)
TEST(DensityDiffusion, AntuonoLeavesALinearFieldAloneWhereTheSupportIsCut) {
  Block block;
  block.jitter = 0.05;
  const double x1 = block.x1, z1 = block.z1, rho0 = block.rho0;
  auto rho_of = [&](double x, double z) { return rho0 * (1.0 + 0.01 * x / x1 - 0.004 * z / z1); };
  // Molteni, Fourtakas, δ-SPH, and Fourtakas renormalised where the support is cut
  double worst_cut[4] = {0, 0, 0, 0}, worst_interior[4] = {0, 0, 0, 0};
  std::vector<double> rate[4];  // drho/dt per particle (the same particles in the same order each time)
  std::vector<bool> deep;       // two supports or more from every edge
  const DensityTreatment kinds[4] = {DensityTreatment::molteni2009, DensityTreatment::fourtakas2019, DensityTreatment::antuono2010,
                                     DensityTreatment::fourtakas2019};
  for (int k = 0; k < 4; ++k) {
    SolverConfig cfg = block.config(0.0);
    cfg.density = kinds[k];
    cfg.renormalise_where_cut = k == 3;
    Particles P;
    double s = 0;
    const Rates R = block.evaluate(cfg, rho_of, P, s);
    rate[k] = R.drho;
    deep.assign(P.size(), false);
    for (std::size_t a = 0; a < P.size(); ++a) {
      deep[a] = P.x[a] > 2 * s && P.x[a] < x1 - 2 * s && P.z[a] > 2 * s && P.z[a] < z1 - 2 * s;
      const bool cut = P.x[a] < s || P.x[a] > x1 - s || P.z[a] < s || P.z[a] > z1 - s;
      double& worst = cut ? worst_cut[k] : worst_interior[k];
      worst = std::max(worst, std::abs(R.drho[a]));
    }
  }
  std::printf("  largest |drho/dt| (kg/m^3/s) on cut / interior rows: Molteni %.3g / %.3g, Fourtakas %.3g / %.3g, "
              "Antuono %.3g / %.3g, Fourtakas renormalised where cut %.3g / %.3g\n", worst_cut[0], worst_interior[0],
              worst_cut[1], worst_interior[1], worst_cut[2], worst_interior[2], worst_cut[3], worst_interior[3]);
  // the cut rows are where the first two act (so the last check can fail) ...
  EXPECT_GT(worst_cut[0], 3 * worst_interior[0]);
  EXPECT_GT(worst_cut[1], 3 * worst_interior[1]);
  // ... and δ-SPH acts nowhere: round-off against their rates, on the cut rows and inside
  EXPECT_LT(worst_cut[2], 1e-9 * worst_cut[1]);
  EXPECT_LT(worst_interior[2], 1e-9 * worst_interior[1]);
  // Fourtakas renormalised where cut: about half of Fourtakas' rate on the cut rows (the pairs
  // with a full-support neighbour keep half of it), and Fourtakas' own two supports inside
  EXPECT_LT(worst_cut[3], 0.6 * worst_cut[1]);
  double deep_diff = 0;
  for (std::size_t a = 0; a < deep.size(); ++a)
    if (deep[a]) deep_diff = std::max(deep_diff, std::abs(rate[3][a] - rate[1][a]));
  std::printf("  two supports inside: largest |Fourtakas renormalised where cut - Fourtakas| %.3g kg/m^3/s\n", deep_diff);
  EXPECT_LT(deep_diff, 1e-3 * worst_interior[1]);
}

// Still water's Tait column, rho0 (1 + rho0 g (z_s - z) / B)^(1/γ), on a lattice block without
// walls: with the column removed as a field (δ-SPH, and Fourtakas renormalised where cut) the
// rate is round-off on every row; Fourtakas' pair difference rho_ba^H is the column's at the
// surface only, so on the rows whose support the block's bottom and sides cut it leaves a rate.
TEST(DensityDiffusion, StillWaterFeelsNoneWithTheColumnRemovedAsAField) {
  const Block block;
  const double g = 9.81, rho0 = block.rho0, B = block.c0 * block.c0 * rho0 / 7.0;
  auto column = [&](double, double z) { return rho0 * std::pow(1.0 + rho0 * g * (block.z1 - z) / B, 1.0 / 7.0); };
  double worst[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    SolverConfig cfg = block.config(g);
    cfg.density = k == 1 ? DensityTreatment::antuono2010 : DensityTreatment::fourtakas2019;
    cfg.renormalise_where_cut = k == 2;
    Particles P;
    double s = 0;
    const Rates R = block.evaluate(cfg, column, P, s);
    for (double v : R.drho) worst[k] = std::max(worst[k], std::abs(v));
  }
  std::printf("  still water, largest |drho/dt| (kg/m^3/s): Fourtakas %.3g, Antuono %.3g, Fourtakas renormalised where cut %.3g\n",
              worst[0], worst[1], worst[2]);
  EXPECT_GT(worst[0], 0.1);  // what the column removed as a field takes away (so the checks below can fail)
  EXPECT_LT(worst[1], 1e-8 * worst[0]);
  EXPECT_LT(worst[2], 1e-8 * worst[0]);
}

// δ-SPH's gradient lags one force evaluation, as the SPS stress does: an evaluation uses the
// gradient the previous one left in the particles and leaves its own (summed in its pair loop).
// A first evaluation computes it from its own state, so on a linear field it is round-off; so
// is the next one, with the gradient the first left. After the field's slope doubles, the next
// evaluation still removes the old slope only (a rate), and leaves the new one: the one after
// is round-off again, as is a fresh evaluation without a stored gradient.
TEST(DensityDiffusion, TheGradientLagsOneEvaluation) {
  Block block;
  block.jitter = 0.05;
  const double x1 = block.x1, z1 = block.z1, rho0 = block.rho0;
  SolverConfig cfg = block.config(0.0);
  cfg.density = DensityTreatment::antuono2010;
  auto rho_of = [&](double x, double z) { return rho0 * (1.0 + 0.01 * x / x1 - 0.004 * z / z1); };
  Particles P;
  double s = 0;
  block.evaluate(cfg, rho_of, P, s);  // the block, in the cell list's order (its rates not adopted)
  auto scheme = make_scheme(cfg);
  grid::CellList cells({-2 * s, -2 * s, x1 + 2 * s, z1 + 2 * s}, 0.5 * s * 1.05, 2);
  std::vector<std::uint8_t> skip;
  std::vector<int> order;
  sort_by_cell(P, cells, skip, order);  // in order already: the same particles as R1's
  ASSERT_TRUE(P.grho_x.empty());
  auto largest = [](const Rates& R) {
    double w = 0;
    for (double v : R.drho) w = std::max(w, std::abs(v));
    return w;
  };
  // the scale: Fourtakas' rate on this field (no gradient)
  SolverConfig fourtakas = cfg;
  fourtakas.density = DensityTreatment::fourtakas2019;
  Rates RF;
  make_scheme(fourtakas)->evaluate(P, cells, RF);
  const double scale = largest(RF);
  Rates R2, R3, R4, R5;
  scheme->evaluate(P, cells, R2);  // fresh
  adopt_lagged(P, R2);
  ASSERT_EQ(P.grho_x.size(), P.size());
  const double gx = 0.01 * rho0 / x1, gz = -0.004 * rho0 / z1;
  double worst_g = 0;
  for (std::size_t a = 0; a < P.size(); ++a) worst_g = std::max({worst_g, std::abs(P.grho_x[a] - gx), std::abs(P.grho_z[a] - gz)});
  EXPECT_LT(worst_g, 1e-9 * std::abs(gx)) << "the pair loop's gradient of a linear field";
  scheme->evaluate(P, cells, R3);  // with the stored gradient
  EXPECT_LT(largest(R2), 1e-9 * scale);
  EXPECT_LT(largest(R3), 1e-9 * scale);
  adopt_lagged(P, R3);
  for (std::size_t a = 0; a < P.size(); ++a) P.rho[a] = 2.0 * P.rho[a] - rho0;  // twice the slope
  scheme->evaluate(P, cells, R4);  // the old slope's gradient
  adopt_lagged(P, R4);
  std::printf("  largest |drho/dt| (kg/m^3/s): Fourtakas %.3g; δ-SPH fresh %.3g, lagged %.3g; the slope doubled, lagged %.3g",
              scale, largest(R2), largest(R3), largest(R4));
  EXPECT_GT(largest(R4), 0.5 * scale) << "the lagged gradient was not used";  // it is Molteni's rate of the old field
  scheme->evaluate(P, cells, R5);  // the new slope's
  std::printf(", then %.3g\n", largest(R5));
  EXPECT_LT(largest(R5), 1e-9 * scale);
}

}  // namespace
}  // namespace surfsph::sph
