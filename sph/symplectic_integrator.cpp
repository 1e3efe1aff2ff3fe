#include "sph/symplectic_integrator.hpp"

#include <algorithm>
#include <cmath>

namespace surfsph::sph {

double SymplecticIntegrator::step(Particles& P, grid::CellList& cells, Scheme& scheme, double t, std::int64_t,
                                  const Paddle* paddle) {
  const int n = static_cast<int>(P.size());
  const bool walls_evolve = scheme.wall_density_evolves();
  const double dt = evaluate(P, cells, scheme);
  const double half = 0.5 * dt;

  // the step-start state is copied in the predictor's own loop: a serial copy left the second
  // thread waiting
  for (auto* v : {&s0_.x, &s0_.z, &s0_.u, &s0_.w, &s0_.rho}) v->resize(n);
  const std::vector<double>&x0_ = s0_.x, &z0_ = s0_.z, &u0_ = s0_.u, &w0_ = s0_.w, &rho0_ = s0_.rho;
  const Rates& R = rates_;
  // the paddle's motion once per stage, not once per paddle particle (a sea sums hundreds of components)
  const double paddle_x_half = paddle ? paddle->position(t + half) : 0.0, paddle_u_half = paddle ? paddle->velocity(t + half) : 0.0;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    s0_.x[a] = P.x[a]; s0_.z[a] = P.z[a]; s0_.u[a] = P.u[a]; s0_.w[a] = P.w[a]; s0_.rho[a] = P.rho[a];
    if (P.kind[a] == Kind::fluid) {
      P.x[a] += half * (P.u[a] + R.xu[a]);
      P.z[a] += half * (P.w[a] + R.xw[a]);
      P.u[a] += half * R.ax[a];
      P.w[a] += half * R.az[a];
      P.rho[a] += half * R.drho[a];
    } else if (P.kind[a] == Kind::wall) {
      if (walls_evolve) P.rho[a] = wall_rho(P.rho[a] + half * R.drho[a]);
      if (paddle && P.moving[a]) { P.x[a] = P.rest_x[a] + paddle_x_half; P.u[a] = paddle_u_half; }
    }
  }

  // the step's cell list still finds every neighbour while no particle has moved more than
  // half the skin since it was built (the start of the step: s0_)
  const double allowed = 0.5 * (cells.reach_radius() - scheme.support());
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (int a = 0; a < n; ++a) {
    if (P.kind[a] == Kind::lost) continue;
    const double dx = P.x[a] - x0_[a], dz = P.z[a] - z0_[a];
    moved2 = std::max(moved2, dx * dx + dz * dz);
  }
  if (!(moved2 <= allowed * allowed)) {
    if (sort_by_cell(P, cells, skip_, order_))
      for (auto* v : {&s0_.x, &s0_.z, &s0_.u, &s0_.w, &s0_.rho}) permute_array(*v, order_, scratch_);
    ++mid_step_sorts_;
  }
  scheme.prepare_walls(P, cells);
  scheme.evaluate(P, cells, rates_);
  adopt_lagged(P, rates_);
  // the paddle's motion once per stage, not once per paddle particle (a sea sums hundreds of components)
  const double paddle_x_dt = paddle ? paddle->position(t + dt) : 0.0, paddle_u_dt = paddle ? paddle->velocity(t + dt) : 0.0;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    if (P.kind[a] == Kind::lost) continue;
    const double eps = -R.drho[a] / P.rho[a] * dt;
    const double rho = rho0_[a] * (2.0 - eps) / (2.0 + eps);
    if (P.kind[a] == Kind::wall) {
      if (walls_evolve) P.rho[a] = wall_rho(rho);
      if (paddle && P.moving[a]) { P.x[a] = P.rest_x[a] + paddle_x_dt; P.u[a] = paddle_u_dt; }
      continue;
    }
    P.rho[a] = rho;
    P.u[a] = u0_[a] + dt * R.ax[a];
    P.w[a] = w0_[a] + dt * R.az[a];
    P.x[a] = x0_[a] + half * (u0_[a] + P.u[a]) + dt * R.xu[a];
    P.z[a] = z0_[a] + half * (w0_[a] + P.w[a]) + dt * R.xw[a];
  }
  return dt;
}

}  // namespace surfsph::sph
