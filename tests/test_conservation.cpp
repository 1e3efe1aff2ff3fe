// Conservation laws of the semi-discrete equations and the integrator, and results that
// do not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "cases/geometry.hpp"
#include "sph/simulation.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace surfsph::sph {
// test names and failure messages show the integrator by name
void PrintTo(IntegratorType i, std::ostream* os) { *os << integrator_name(i); }
}  // namespace surfsph::sph

namespace {

std::string box_case(const std::string& extra_sph, double gravity, const std::string& block, double tank = 1.0) {
  return "[geometry]\ntank_length = " + std::to_string(tank) + "\ntank_height = " + std::to_string(tank) +
         "\n[[geometry.fluid]]\n" + block + "\n[fluid]\ngravity = " + std::to_string(gravity) +
         "\nc0 = 20.0\n[sph]\ndx = 0.01\n" + extra_sph + "\n[time]\nt_end = 1.0\n";
}

sph::Simulation make_sim(const cases::CaseConfig& c) {
  cases::Scene s = cases::build_scene(c);
  return sph::Simulation(c.solver, std::move(s.particles), s.box);
}

}  // namespace

TEST(Conservation, MassIsExactAndNoParticleIsLostInADamBreak) {
  cases::CaseConfig c = surfsph::testing::load_project_case("dambreak_lobovsky.toml");
  c.solver.dx = 0.02;
  c.solver.h = c.solver.dx / c.dx_over_h;
  sph::Simulation sim = make_sim(c);
  const sph::Diagnostics d0 = sim.diagnostics();
  for (int i = 0; i < 1500; ++i) sim.step();  // the surge is well under way
  const sph::Diagnostics d1 = sim.diagnostics();
  EXPECT_GT(sim.time(), 0.15);
  EXPECT_EQ(d1.mass, d0.mass);
  EXPECT_EQ(d1.fluid, d0.fluid);
  EXPECT_EQ(d1.lost, 0u);
  EXPECT_GT(d1.kinetic, 0.05 * (d0.potential - d1.potential));  // it did move
}

TEST(Conservation, LinearMomentumInAGravityFreeBox) {
  // A blob with random velocities far from the walls: only internal, pairwise
  // antisymmetric forces act, so total momentum stays at its initial value to round-off.
  const auto file = surfsph::testing::write_case(
      "momentum", box_case("viscosity = \"artificial\"\nalpha = 0.1\ndensity = \"fourtakas2019\"\nxsph_epsilon = 0.5", 0.0,
                           "x = [0.4, 0.6]\nz = [0.4, 0.6]"));
  sph::Simulation sim = make_sim(cases::load_case(file));
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  sph::Particles& P = sim.particles();
  double p_scale = 0;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) {
      P.u[a] = noise(rng);
      P.w[a] = noise(rng);
      p_scale += P.m[a] * std::hypot(P.u[a], P.w[a]);
    }
  const sph::Diagnostics d0 = sim.diagnostics();
  for (int i = 0; i < 300; ++i) sim.step();
  const sph::Diagnostics d1 = sim.diagnostics();
  EXPECT_NEAR(d1.px, d0.px, 1e-12 * p_scale);
  EXPECT_NEAR(d1.pz, d0.pz, 1e-12 * p_scale);
  EXPECT_LT(d1.kinetic, 0.9 * d0.kinetic);  // viscosity acted: forces were not all zero
}

// A column collapsing in a closed box, no viscosity, no diffusion: kinetic + potential
// + internal (EOS) energy, walls' internal energy included, is conserved by both integrators.
class EnergyConservation : public ::testing::TestWithParam<sph::IntegratorType> {};

TEST_P(EnergyConservation, InAnInviscidSloshingBox) {
  const auto file = surfsph::testing::write_case(
      "energy", box_case("viscosity = \"artificial\"\nalpha = 0.0", 9.81, "x = [0.0, 0.15]\nz = [0.0, 0.2]", 0.4));
  cases::CaseConfig c = cases::load_case(file);
  c.solver.integrator = GetParam();
  sph::Simulation sim = make_sim(c);
  const sph::Diagnostics d0 = sim.diagnostics();
  double drift_max = 0, kinetic_max = 0;
  for (int i = 0; i < 400; ++i) {
    sim.step();
    const sph::Diagnostics d = sim.diagnostics();
    drift_max = std::max(drift_max, std::abs(d.total() - d0.total()));
    kinetic_max = std::max(kinetic_max, d.kinetic);
  }
  std::printf("sloshing box: max |E - E0| / E0 = %.3e over 400 steps (t = %.3f s), max kinetic / E0 = %.3e\n",
              drift_max / d0.total(), sim.time(), kinetic_max / d0.total());
  EXPECT_LT(drift_max, 1e-3 * d0.total()) << "E0 = " << d0.total() << " J/m";
  EXPECT_GT(kinetic_max, 0.02 * d0.total());  // a real exchange of potential and kinetic energy
}

INSTANTIATE_TEST_SUITE_P(Integrators, EnergyConservation,
                         ::testing::Values(sph::IntegratorType::symplectic, sph::IntegratorType::leapfrog, sph::IntegratorType::verlet),
                         [](const auto& info) { return std::string(sph::integrator_name(info.param)); });

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalParticles) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  cases::CaseConfig c = surfsph::testing::load_project_case("dambreak_lobovsky.toml");
  c.solver.dx = 0.02;
  c.solver.h = c.solver.dx / c.dx_over_h;
  c.solver.density = sph::DensityTreatment::fourtakas2019;
  c.solver.xsph_eps = 0.5;
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    sph::Simulation sim = make_sim(c);
    for (int i = 0; i < 300; ++i) sim.step();
    return sim.particles();
  };
  const int saved = omp_get_max_threads();
  auto same = [](const std::vector<double>& p, const std::vector<double>& q) {
    return p.size() == q.size() && std::memcmp(p.data(), q.data(), p.size() * sizeof(double)) == 0;
  };
  for (const sph::IntegratorType integrator : {sph::IntegratorType::symplectic, sph::IntegratorType::leapfrog, sph::IntegratorType::verlet}) {
    c.solver.integrator = integrator;
    const sph::Particles a = run(1), b = run(2);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(same(a.x, b.x));
    EXPECT_TRUE(same(a.z, b.z));
    EXPECT_TRUE(same(a.u, b.u));
    EXPECT_TRUE(same(a.w, b.w));
    EXPECT_TRUE(same(a.rho, b.rho));
    ASSERT_EQ(a.carried.size(), b.carried.size());
    for (std::size_t k = 0; k < a.carried.size(); ++k) EXPECT_TRUE(same(a.carried[k], b.carried[k])) << k;
    EXPECT_EQ(a.carried_dt, b.carried_dt);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.carried.size(), integrator == sph::IntegratorType::symplectic ? 0u : integrator == sph::IntegratorType::verlet ? 3u : 5u);
    double moved = 0;
    for (std::size_t i = 0; i < a.size(); ++i) moved = std::max(moved, std::hypot(a.u[i], a.w[i]));
    EXPECT_GT(moved, 0.5);  // the comparison is made on a flow, not on particles at rest
  }
  omp_set_num_threads(saved);
#endif
}
